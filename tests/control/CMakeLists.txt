add_executable(control_tests mimo_test.cpp pi_test.cpp)
target_link_libraries(control_tests PRIVATE microrov::control GTest::gtest_main)
microrov_warnings(control_tests)
microrov_test_headers(control_tests)
gtest_discover_tests(control_tests DISCOVERY_TIMEOUT 60)

# The shared controller code as the firmware compiles it: C++14, freestanding, no exceptions.
add_library(control_freestanding_check OBJECT freestanding_check.cpp)
target_link_libraries(control_freestanding_check PRIVATE microrov::control)
set_target_properties(control_freestanding_check PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS ON)
target_compile_options(control_freestanding_check PRIVATE -ffreestanding -fno-exceptions -fno-rtti -nostdinc++)
microrov_warnings(control_freestanding_check)

# ...and for the vehicle's microcontroller, when the AVR toolchain is installed (scripts/setup.sh).
find_program(MICROROV_AVR_GXX avr-g++)
if(MICROROV_AVR_GXX)
  add_test(NAME control.CompilesForAtmega328p
           COMMAND ${MICROROV_AVR_GXX} -std=gnu++14 -mmcu=atmega328p -Os -Wall -Wextra -Werror -fno-exceptions -fno-rtti
                   -I${PROJECT_SOURCE_DIR}/include -c ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_check.cpp
                   -o ${CMAKE_CURRENT_BINARY_DIR}/freestanding_check.avr.o)
else()
  message(WARNING "avr-g++ not found: the firmware-side compile of control is not tested (install gcc-avr avr-libc)")
endif()
