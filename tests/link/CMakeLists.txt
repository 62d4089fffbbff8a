add_executable(link_tests crc_test.cpp messages_test.cpp decoder_test.cpp link_stats_test.cpp)
target_link_libraries(link_tests PRIVATE microrov::link GTest::gtest_main)
microrov_warnings(link_tests)
microrov_test_headers(link_tests)
# Prefixed so that `ctest -R link` selects the whole library.
gtest_discover_tests(link_tests TEST_PREFIX link. DISCOVERY_TIMEOUT 60)

# The shared link code as the firmware compiles it: C++14, freestanding, no exceptions.
add_library(link_freestanding_check OBJECT freestanding_check.cpp)
target_link_libraries(link_freestanding_check PRIVATE microrov::link)
set_target_properties(link_freestanding_check PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS ON)
target_compile_options(link_freestanding_check PRIVATE -ffreestanding -fno-exceptions -fno-rtti -nostdinc++)
microrov_warnings(link_freestanding_check)

# The checks of a message declaration in messages.hpp fire: declaration_checks.cpp compiles as it
# is, and each broken declaration it has (-DBROKEN=n) fails with its check's message.
set(declaration_check ${CMAKE_CXX_COMPILER} -std=c++14 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
                      -I${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/declaration_checks.cpp)
add_test(NAME link.DeclarationChecks.Valid COMMAND ${declaration_check} -DBROKEN=0)
add_test(NAME link.DeclarationChecks.WireOrder COMMAND ${declaration_check} -DBROKEN=1)
add_test(NAME link.DeclarationChecks.BaseLength COMMAND ${declaration_check} -DBROKEN=2)
add_test(NAME link.DeclarationChecks.FullLength COMMAND ${declaration_check} -DBROKEN=3)
add_test(NAME link.DeclarationChecks.UnknownType COMMAND ${declaration_check} -DBROKEN=4)
set_tests_properties(link.DeclarationChecks.WireOrder PROPERTIES PASS_REGULAR_EXPRESSION "by type size, largest first")
set_tests_properties(link.DeclarationChecks.BaseLength PROPERTIES PASS_REGULAR_EXPRESSION "common.xml's base length")
set_tests_properties(link.DeclarationChecks.FullLength PROPERTIES PASS_REGULAR_EXPRESSION "common.xml's, or fewer")
set_tests_properties(link.DeclarationChecks.UnknownType PROPERTIES PASS_REGULAR_EXPRESSION "WireField<double>")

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

# libFuzzer target for the decoder. Only clang ships -fsanitize=fuzzer: with a clang build it is an
# ordinary target; otherwise clang++, when it can link a fuzzer, compiles it on the side (the link
# library is header-only), as the firmware is built with avr-g++.
set(fuzz_flags -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
               -I${PROJECT_SOURCE_DIR}/include)
set(fuzz_exe "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_executable(link_decoder_fuzz decoder_fuzz.cpp)
  target_link_libraries(link_decoder_fuzz PRIVATE microrov::link)
  target_compile_options(link_decoder_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(link_decoder_fuzz PRIVATE -fsanitize=fuzzer)
  microrov_warnings(link_decoder_fuzz)
  set(fuzz_exe $<TARGET_FILE:link_decoder_fuzz>)
else()
  find_program(MICROROV_CLANGXX NAMES clang++ clang++-14)
  if(MICROROV_CLANGXX)
    set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
    file(WRITE ${probe} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
    execute_process(COMMAND ${MICROROV_CLANGXX} -fsanitize=fuzzer ${probe} -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                    RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(MICROROV_CLANGXX AND probe_rc EQUAL 0)
    set(fuzz_exe ${CMAKE_CURRENT_BINARY_DIR}/link_decoder_fuzz)
    file(GLOB link_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/microrov/link/*.hpp)
    add_custom_command(OUTPUT ${fuzz_exe}
                       COMMAND ${MICROROV_CLANGXX} ${fuzz_flags} ${CMAKE_CURRENT_SOURCE_DIR}/decoder_fuzz.cpp -o ${fuzz_exe}
                       DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/decoder_fuzz.cpp ${link_headers}
                       COMMENT "clang++ link_decoder_fuzz (libFuzzer)" VERBATIM)
    add_custom_target(link_decoder_fuzzer ALL DEPENDS ${fuzz_exe})
  else()
    message(WARNING "clang++ with libFuzzer not found: the decoder's fuzz test is skipped (install clang libclang-rt-14-dev)")
  endif()
endif()
if(fuzz_exe)
  # A bounded campaign from a fixed seed; longer ones: link_decoder_fuzz -max_total_time=600 corpus/
  add_test(NAME link.DecoderFuzz COMMAND ${fuzz_exe} -seed=1 -max_total_time=20 -rss_limit_mb=1024 -print_final_stats=1)
endif()
