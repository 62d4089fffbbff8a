add_executable(vehicle_tests
  calibration_test.cpp
  coupled_loop_test.cpp
  config_test.cpp
  dynamics_test.cpp
  fast_step_test.cpp
  record_test.cpp
  scenario_metrics_test.cpp
  scenario_test.cpp
  simulator_test.cpp
  turbidity_test.cpp
  uncertainty_test.cpp)
target_link_libraries(vehicle_tests PRIVATE microrov::vehicle GTest::gtest_main)
microrov_warnings(vehicle_tests)
microrov_test_headers(vehicle_tests <Eigen/Dense> <nlohmann/json.hpp>)
gtest_discover_tests(vehicle_tests DISCOVERY_TIMEOUT 60)
