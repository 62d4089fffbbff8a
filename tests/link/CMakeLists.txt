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

# The decoder's libFuzzer program (the link library is header-only).
file(GLOB link_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/microrov/link/*.hpp)
microrov_fuzzer(NAME link_decoder_fuzz SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/decoder_fuzz.cpp LINK microrov::link
                FLAGS -std=c++17 DEPENDS ${link_headers})
set(fuzz_exe ${link_decoder_fuzz_exe})
if(fuzz_exe)
  # A bounded campaign from a fixed seed; longer ones: link_decoder_fuzz -max_total_time=600 corpus/
  add_test(NAME link.DecoderFuzz COMMAND ${fuzz_exe} -seed=1 -max_total_time=20 -rss_limit_mb=1024 -print_final_stats=1)
endif()
