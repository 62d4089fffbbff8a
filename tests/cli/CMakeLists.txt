add_executable(cli_tests analyze_cli_test.cpp simulate_cli_test.cpp tune_cli_test.cpp identify_cli_test.cpp reproduce_cli_test.cpp
                         station_cli_test.cpp robust_cli_test.cpp)
# The robust tests compute reference margins with the library.
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json microrov::lti microrov::vehicle)
target_compile_definitions(cli_tests PRIVATE MICROROV_BIN="$<TARGET_FILE:microrov>" MICROROV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests microrov)
microrov_warnings(cli_tests)
target_precompile_headers(cli_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
# The CLI tests time real processes (a killed station, headless Chromium against a live one): they
# run alone, not beside the other suites (the test presets run two tests at a time).
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
