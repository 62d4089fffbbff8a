add_executable(microrov
  main.cpp
  analyze.cpp
  simulate.cpp
  identify.cpp
  tune.cpp
  design.cpp
  specs_option.cpp
  model_option.cpp
  cli_support.cpp
  reproduce.cpp
  reproduce_pipeline.cpp
  reproduce_results.cpp
  reproduce_report.cpp
  fil.cpp
  flash.cpp
  station.cpp
  survey.cpp
  robust.cpp
  robust_ensemble.cpp
  ensemble_json.cpp
  lti_json.cpp)
target_link_libraries(microrov PRIVATE microrov::lti microrov::sysid microrov::vehicle microrov::tune microrov::ensemble microrov::scaleout microrov::report microrov::io microrov::fil microrov::station CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt tomlplusplus::tomlplusplus)
microrov_warnings(microrov)
# The firmware's flash budget, from firmware/CMakeLists.txt: flash refuses what firmware.Budget fails.
set_source_files_properties(flash.cpp PROPERTIES COMPILE_DEFINITIONS MICROROV_FLASH_BUDGET_BYTES=${MICROROV_FLASH_BUDGET_BYTES})
# CLI11, nlohmann-json and Eigen (through lti) are header-heavy: parse them once for all the
# subcommands instead of once per file (about a third of the CLI's build time).
target_precompile_headers(microrov PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/core.h> <Eigen/Dense>)
