# The vehicle firmware for the ATmega328P, built with avr-g++ by custom commands: the host project
# cannot switch toolchains, and the firmware is a handful of files. The logic headers in logic/
# are also compiled by the host into tests/firmware.

# The budget follows the chip: 32 KB of flash less Optiboot's 512 B and 3.5 KB kept free for
# the builder; 2 KB of RAM less 512 B kept for the stack. `microrov flash` refuses an image over
# the flash budget, also in a build without the AVR toolchain.
set(MICROROV_FLASH_BUDGET_BYTES 28672 CACHE INTERNAL "Flash the firmware may use, .text + .data")
set(MICROROV_RAM_BUDGET_BYTES 1536 CACHE INTERNAL "Static RAM the firmware may use, .data + .bss")

find_program(MICROROV_AVR_GXX avr-g++)
find_program(MICROROV_AVR_OBJCOPY avr-objcopy)
find_program(MICROROV_AVR_SIZE avr-size)
if(NOT MICROROV_AVR_GXX OR NOT MICROROV_AVR_OBJCOPY OR NOT MICROROV_AVR_SIZE)
  message(WARNING "avr-g++/avr-objcopy/avr-size not found: the firmware is not built (install gcc-avr avr-libc binutils-avr)")
  return()
endif()

set(fw_sources main.cpp avr/uart.cpp avr/twi.cpp avr/pwm.cpp avr/tick.cpp avr/system.cpp avr/eeprom.cpp
               avr/sensors.cpp avr/adc.cpp)
# -mcall-prologues, -mstrict-X and a low inline limit are worth about 2 KB of flash here; the
# -fno-* passes another 330 B (GCC 5's -Os unrolls, splits and threads jumps for speed), for
# about 60 cycles of the control step.
set(fw_flags -mmcu=atmega328p -DF_CPU=16000000UL -Os -std=gnu++14 -fno-exceptions -fno-rtti
             -ffunction-sections -fdata-sections -mcall-prologues -mstrict-X -finline-limit=3
             -fno-move-loop-invariants -fno-tree-loop-ivcanon -fno-split-wide-types -fno-tree-dominator-opts
             -Wall -Wextra -Werror
             -I${PROJECT_SOURCE_DIR}/include -I${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB fw_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/logic/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/avr/*.hpp
     ${PROJECT_SOURCE_DIR}/include/microrov/control/*.hpp ${PROJECT_SOURCE_DIR}/include/microrov/link/*.hpp)

set(fw_dir ${CMAKE_BINARY_DIR}/firmware)
set(fw_objects)
foreach(src IN LISTS fw_sources)
  string(REPLACE "/" "_" obj ${src})
  set(obj ${fw_dir}/obj/${obj}.o)
  add_custom_command(OUTPUT ${obj}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${fw_dir}/obj
                     COMMAND ${MICROROV_AVR_GXX} ${fw_flags} -c ${CMAKE_CURRENT_SOURCE_DIR}/${src} -o ${obj}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${fw_headers}
                     COMMENT "avr-g++ ${src}" VERBATIM)
  list(APPEND fw_objects ${obj})
endforeach()

set(fw_elf ${fw_dir}/microrov_fw.elf)
set(fw_hex ${fw_dir}/microrov_fw.hex)
add_custom_command(OUTPUT ${fw_elf} ${fw_hex}
                   COMMAND ${MICROROV_AVR_GXX} -mmcu=atmega328p -Os -Wl,--gc-sections -Wl,--relax
                           -Wl,-Map=${fw_dir}/microrov_fw.map -o ${fw_elf} ${fw_objects}
                   COMMAND ${MICROROV_AVR_OBJCOPY} -O ihex -R .eeprom ${fw_elf} ${fw_hex}
                   COMMAND ${MICROROV_AVR_SIZE} ${fw_elf}
                   DEPENDS ${fw_objects}
                   COMMENT "Linking microrov_fw.elf" VERBATIM)
add_custom_target(firmware ALL DEPENDS ${fw_elf} ${fw_hex})

# Writes the firmware to the board and verifies it (docs/flashing.md): `cmake --build B --target
# flash`, through Optiboot on MICROROV_FLASH_PORT.
set(MICROROV_FLASH_PORT /dev/ttyACM0 CACHE STRING "Serial port of the vehicle's board for the flash target")
add_custom_target(flash COMMAND $<TARGET_FILE:microrov> flash --elf ${fw_elf} --port ${MICROROV_FLASH_PORT}
                  DEPENDS ${fw_elf} COMMENT "avrdude: microrov_fw.elf to ${MICROROV_FLASH_PORT}" USES_TERMINAL VERBATIM)
add_dependencies(flash firmware microrov)

# For the firmware-in-the-loop tests.
set(MICROROV_FIRMWARE_ELF ${fw_elf} CACHE INTERNAL "The vehicle firmware ELF (ATmega328P)")

if(MICROROV_BUILD_TESTS)
  enable_testing()  # this directory comes before the top level's enable_testing()
  add_test(NAME firmware.Budget
           COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${MICROROV_AVR_SIZE} -DELF=${fw_elf} -DFLASH_MAX=${MICROROV_FLASH_BUDGET_BYTES}
                   -DRAM_MAX=${MICROROV_RAM_BUDGET_BYTES}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_budget.cmake)
  # The same limits and the worst control step in the emulator (needs microrov, built with the
  # tests): 20 emulated seconds of each scenario.
  add_test(NAME firmware.BudgetWithCycles
           COMMAND bash ${PROJECT_SOURCE_DIR}/bench/firmware_budget.sh ${CMAKE_BINARY_DIR} ${fw_elf})
  # Under LeakSanitizer: simavr keeps its symbol table and IRQ names until exit (tests/fil).
  set_tests_properties(firmware.BudgetWithCycles PROPERTIES COST 1000
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/fil/lsan.supp:print_suppressions=0")
endif()
