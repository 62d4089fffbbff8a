# The built-in vehicle's TOML is compiled in, so the binaries work from any directory.
set(vehicle_toml ${PROJECT_SOURCE_DIR}/data/vehicle/microrov.toml)
file(READ ${vehicle_toml} MICROROV_VEHICLE_TOML_TEXT)
configure_file(builtin_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_config.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${vehicle_toml})

add_library(microrov_vehicle
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_config.cpp
  config.cpp
  coupled_loop.cpp
  dynamics.cpp
  linear_plant.cpp
  linearize.cpp
  paper_models.cpp
  record.cpp
  scenario.cpp
  scenario_metrics.cpp
  sensors.cpp
  simulator.cpp
  turbidity.cpp
  uncertainty.cpp)
add_library(microrov::vehicle ALIAS microrov_vehicle)
target_include_directories(microrov_vehicle PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(microrov_vehicle PUBLIC microrov::lti microrov::excitation microrov::control nlohmann_json::nlohmann_json
                      PRIVATE microrov::io tomlplusplus::tomlplusplus)
microrov_warnings(microrov_vehicle)
