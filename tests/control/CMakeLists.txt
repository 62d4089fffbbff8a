add_executable(control_tests pi_test.cpp)
target_link_libraries(control_tests PRIVATE microrov::control GTest::gtest_main)
microrov_warnings(control_tests)
gtest_discover_tests(control_tests DISCOVERY_TIMEOUT 60)

# The shared controller code as the firmware compiles it: C++14, freestanding, no exceptions.
add_library(control_freestanding_check OBJECT freestanding_check.cpp)
target_link_libraries(control_freestanding_check PRIVATE microrov::control)
set_target_properties(control_freestanding_check PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS ON)
target_compile_options(control_freestanding_check PRIVATE -ffreestanding -fno-exceptions -fno-rtti -nostdinc++)
microrov_warnings(control_freestanding_check)
