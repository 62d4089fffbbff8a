add_executable(lti_tests
  discretize_test.cpp
  interconnect_test.cpp
  margin_test.cpp
  paper_claims_test.cpp
  paper_loops_test.cpp
  polynomial_test.cpp
  rlocus_test.cpp
  robustness_test.cpp
  step_info_test.cpp
  time_response_test.cpp
  transfer_function_test.cpp)
target_link_libraries(lti_tests PRIVATE microrov::lti microrov::vehicle GTest::gtest_main)
microrov_warnings(lti_tests)
microrov_test_headers(lti_tests <Eigen/Dense>)
gtest_discover_tests(lti_tests DISCOVERY_TIMEOUT 60)
