add_executable(cli_tests analyze_cli_test.cpp simulate_cli_test.cpp tune_cli_test.cpp identify_cli_test.cpp reproduce_cli_test.cpp
                         station_cli_test.cpp robust_cli_test.cpp ensemble_cli_test.cpp bounds_cli_test.cpp
                         flash_cli_test.cpp)
# The robust tests compute reference margins with the library.
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json microrov::lti microrov::vehicle)
target_compile_definitions(cli_tests PRIVATE MICROROV_BIN="$<TARGET_FILE:microrov>" MICROROV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests microrov)
microrov_warnings(cli_tests)
target_precompile_headers(cli_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
# The CLI tests time real processes (a killed station, headless Chromium against a live one): they
# run alone, not beside the other suites (the test presets run two tests at a time).
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)

# The scale-out: an ensemble and a robust campaign on two ranks under mpirun give the one-process JSON.
set(run_mpi_equal ${CMAKE_COMMAND} -DMPIEXEC=${mpiexec} -DNP_FLAG=${MPIEXEC_NUMPROC_FLAG} -DNP=2 -DPROGRAM=$<TARGET_FILE:microrov>)
add_test(NAME cli.RobustEnsembleOnTwoRanksEqualsOneProcess
         COMMAND ${run_mpi_equal} "-DARGS=robust;--ensemble;6;--heave-pi;400,104;--yaw-pi;270,68;--threads;1;--json"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_equal.cmake)
add_test(NAME cli.TuneRobustOnTwoRanksEqualsOneProcess
         COMMAND ${run_mpi_equal} "-DARGS=tune;--axis;yaw;--robust;8;--aggregate;cvar:0.75;--runs;2;--agents;10;--iterations;6;--json"
                 -DIGNORE=elapsed_s -P ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_equal.cmake)
set_tests_properties(cli.RobustEnsembleOnTwoRanksEqualsOneProcess cli.TuneRobustOnTwoRanksEqualsOneProcess PROPERTIES ENVIRONMENT "${mpi_env}" TIMEOUT 120
                     SKIP_REGULAR_EXPRESSION "SKIPPED: " RUN_SERIAL TRUE)

# Every command of the README's and docs' shell blocks, run as written on the built tree
# (doc_commands.sh says which are not run and why). It flies the documented missions on the
# emulated firmware, minutes of work that the sanitizer build would multiply: the Release pass
# runs it. COST starts it first, beside the other suites.
if(NOT MICROROV_SANITIZE)
  add_test(NAME cli.DocCommandsWorkAsWritten
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_commands.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:microrov>
                   ${CMAKE_CURRENT_BINARY_DIR}/doc_commands)
  set_tests_properties(cli.DocCommandsWorkAsWritten PROPERTIES ENVIRONMENT "${mpi_env}" TIMEOUT 900 COST 1000)
endif()
