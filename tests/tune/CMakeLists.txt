add_executable(tune_tests bfe_test.cpp campaign_test.cpp engineered_cost_test.cpp evaluator_test.cpp mpa_test.cpp robust_cost_test.cpp)
target_link_libraries(tune_tests PRIVATE microrov::tune GTest::gtest_main)
microrov_warnings(tune_tests)
microrov_test_headers(tune_tests <Eigen/Dense> <pagmo/algorithm.hpp>)
gtest_discover_tests(tune_tests DISCOVERY_TIMEOUT 60)

# `microrov tune --robust` end to end, through the built binary as the CLI suite runs it
# (tests/cli/run_cli.hpp); apart from tune_tests so that the library's suite does not wait for the
# whole CLI to build.
add_executable(tune_cli_tests tune_cost_cli_test.cpp tune_robust_cli_test.cpp)
target_link_libraries(tune_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(tune_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(tune_cli_tests PRIVATE MICROROV_BIN="$<TARGET_FILE:microrov>")
add_dependencies(tune_cli_tests microrov)
microrov_warnings(tune_cli_tests)
microrov_test_headers(tune_cli_tests <nlohmann/json.hpp>)
gtest_discover_tests(tune_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
