add_executable(link_tests crc_test.cpp messages_test.cpp decoder_test.cpp link_stats_test.cpp)
target_link_libraries(link_tests PRIVATE microrov::link GTest::gtest_main)
microrov_warnings(link_tests)
# Prefixed so that `ctest -R link` selects the whole library.
gtest_discover_tests(link_tests TEST_PREFIX link. DISCOVERY_TIMEOUT 60)

# The shared link code as the firmware compiles it: C++14, freestanding, no exceptions.
add_library(link_freestanding_check OBJECT freestanding_check.cpp)
target_link_libraries(link_freestanding_check PRIVATE microrov::link)
set_target_properties(link_freestanding_check PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS ON)
target_compile_options(link_freestanding_check PRIVATE -ffreestanding -fno-exceptions -fno-rtti -nostdinc++)
microrov_warnings(link_freestanding_check)

# ...and for the vehicle's microcontroller, when the AVR toolchain is installed (scripts/setup.sh).
find_program(MICROROV_AVR_GXX avr-g++)
if(MICROROV_AVR_GXX)
  add_test(NAME link.CompilesForAtmega328p
           COMMAND ${MICROROV_AVR_GXX} -std=gnu++14 -mmcu=atmega328p -Os -Wall -Wextra -Werror -fno-exceptions -fno-rtti
                   -I${PROJECT_SOURCE_DIR}/include -c ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_check.cpp
                   -o ${CMAKE_CURRENT_BINARY_DIR}/freestanding_check.avr.o)
else()
  message(WARNING "avr-g++ not found: the firmware-side compile of link is not tested (install gcc-avr avr-libc)")
endif()

# libFuzzer target for the decoder: only clang ships -fsanitize=fuzzer (AppleClang does not).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_executable(link_decoder_fuzz decoder_fuzz.cpp)
  target_link_libraries(link_decoder_fuzz PRIVATE microrov::link)
  target_compile_options(link_decoder_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(link_decoder_fuzz PRIVATE -fsanitize=fuzzer)
  microrov_warnings(link_decoder_fuzz)
  # A short deterministic run; longer campaigns: ./link_decoder_fuzz -max_total_time=600 corpus/
  add_test(NAME link.DecoderFuzzSmoke COMMAND link_decoder_fuzz -runs=20000 -seed=1)
endif()
