# The firmware's hardware-independent logic (firmware/logic), compiled for the host.
add_executable(firmware_logic_tests params_test.cpp ms5837_test.cpp heading_test.cpp experiment_test.cpp servo_test.cpp
                                    telemetry_test.cpp
                                    vehicle_test.cpp)
target_include_directories(firmware_logic_tests PRIVATE ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(firmware_logic_tests PRIVATE microrov::control microrov::link GTest::gtest_main)
microrov_warnings(firmware_logic_tests)
microrov_test_headers(firmware_logic_tests)
gtest_discover_tests(firmware_logic_tests TEST_PREFIX firmware. DISCOVERY_TIMEOUT 60)
