add_executable(control_tests pi_test.cpp)
target_link_libraries(control_tests PRIVATE microrov::control GTest::gtest_main)
microrov_warnings(control_tests)
gtest_discover_tests(control_tests DISCOVERY_TIMEOUT 60)
