# Probe firmwares for the device models, built with the AVR toolchain.
find_program(MICROROV_AVR_GXX avr-g++)
if(NOT MICROROV_AVR_GXX)
  message(WARNING "avr-g++ not found: the FIL tests are not built (install gcc-avr avr-libc)")
  return()
endif()
set(fil_probes twi pwm echo cycles)
set(fil_probe_elfs "")
foreach(probe IN LISTS fil_probes)
  set(elf ${CMAKE_CURRENT_BINARY_DIR}/probe_${probe}.elf)
  add_custom_command(
    OUTPUT ${elf}
    COMMAND ${MICROROV_AVR_GXX} -mmcu=atmega328p -Os -DF_CPU=16000000UL -std=gnu++14 -fno-exceptions
            -Wall -Wextra -Werror -o ${elf} ${CMAKE_CURRENT_SOURCE_DIR}/probe_${probe}.cpp
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/probe_${probe}.cpp ${CMAKE_CURRENT_SOURCE_DIR}/probe_common.hpp
    COMMENT "avr-g++ probe_${probe}.elf"
    VERBATIM)
  list(APPEND fil_probe_elfs ${elf})
endforeach()
# The same program built for another MCU, which the emulator must refuse.
set(elf ${CMAKE_CURRENT_BINARY_DIR}/probe_atmega2560.elf)
add_custom_command(
  OUTPUT ${elf}
  COMMAND ${MICROROV_AVR_GXX} -mmcu=atmega2560 -Os -DF_CPU=16000000UL -std=gnu++14 -fno-exceptions
          -o ${elf} ${CMAKE_CURRENT_SOURCE_DIR}/probe_cycles.cpp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/probe_cycles.cpp ${CMAKE_CURRENT_SOURCE_DIR}/probe_common.hpp
  COMMENT "avr-g++ probe_atmega2560.elf"
  VERBATIM)
list(APPEND fil_probe_elfs ${elf})
add_custom_target(fil_probes DEPENDS ${fil_probe_elfs})

add_executable(fil_tests
  devices_test.cpp
  emulator_test.cpp
  uart_test.cpp
  cli_test.cpp)
target_link_libraries(fil_tests PRIVATE microrov::fil microrov::vehicle nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(fil_tests PRIVATE MICROROV_FIL_PROBE_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                             MICROROV_FIL_FIRMWARE_ELF="${MICROROV_FIL_ELF}"
                                             MICROROV_CLI="$<TARGET_FILE:microrov>")
add_dependencies(fil_tests fil_probes microrov)

# The rig flown by the ground station (station::Station over station::FilTransport, a layer
# above fil): its decoding through the emulated UART and, when this build produces the
# firmware, the end-to-end tests with it (the scenarios, failsafes and telemetry).
add_executable(fil_station_tests ground_station_test.cpp)
target_link_libraries(fil_station_tests PRIVATE microrov::station microrov::fil microrov::vehicle GTest::gtest_main)
target_compile_definitions(fil_station_tests PRIVATE MICROROV_FIL_PROBE_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                                     MICROROV_FIL_FIRMWARE_ELF="${MICROROV_FIL_ELF}")
add_dependencies(fil_station_tests fil_probes)
if(TARGET firmware)
  target_compile_definitions(fil_tests PRIVATE MICROROV_FIL_HAVE_FIRMWARE=1)
  add_dependencies(fil_tests firmware)
  target_sources(fil_station_tests PRIVATE firmware_test.cpp firmware_bus_test.cpp)
  add_dependencies(fil_station_tests firmware)
endif()
foreach(t fil_tests fil_station_tests)
  microrov_warnings(${t})
  microrov_test_headers(${t} <nlohmann/json.hpp>)
  # Under LeakSanitizer: simavr keeps its symbol table and IRQ names until exit.
  gtest_discover_tests(${t} TEST_PREFIX fil. DISCOVERY_TIMEOUT 120
                       PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endforeach()
if(TARGET firmware)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/long_tests.cmake)
endif()

# The firmware's budget (flash, RAM, worst control step): bench/firmware_budget.sh, run by the
# firmware.BudgetWithCycles test (firmware/CMakeLists.txt).
