add_executable(tune_tests campaign_test.cpp evaluator_test.cpp mpa_test.cpp)
target_link_libraries(tune_tests PRIVATE microrov::tune GTest::gtest_main)
microrov_warnings(tune_tests)
gtest_discover_tests(tune_tests DISCOVERY_TIMEOUT 60)
