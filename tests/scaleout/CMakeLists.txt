add_executable(scaleout_tests launch_test.cpp single_process_test.cpp slice_test.cpp)
target_link_libraries(scaleout_tests PRIVATE microrov::scaleout GTest::gtest_main)
microrov_warnings(scaleout_tests)
gtest_discover_tests(scaleout_tests TEST_PREFIX scaleout. DISCOVERY_TIMEOUT 60)
