add_executable(sysid_tests signals_test.cpp)
target_link_libraries(sysid_tests PRIVATE microrov::sysid GTest::gtest_main)
microrov_warnings(sysid_tests)
gtest_discover_tests(sysid_tests DISCOVERY_TIMEOUT 60)
