add_executable(sysid_tests
  id_data_test.cpp
  arx_test.cpp
  armax_test.cpp
  tfest_test.cpp
  validation_test.cpp
  end_to_end_test.cpp)
target_link_libraries(sysid_tests PRIVATE microrov::sysid microrov::excitation microrov::vehicle GTest::gtest_main)
microrov_warnings(sysid_tests)
microrov_test_headers(sysid_tests <Eigen/Dense>)
gtest_discover_tests(sysid_tests DISCOVERY_TIMEOUT 60)
