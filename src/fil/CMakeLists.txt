# Firmware-in-the-loop: the firmware's ELF in simavr, flying the vehicle simulator.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)

# The firmware ELF flown by the FIL tests and `microrov fil`: the one this build produces
# (target `firmware`) unless MICROROV_FIRMWARE_ELF names another.
set(MICROROV_FIRMWARE_ELF "" CACHE FILEPATH "Firmware ELF for FIL (empty: the one this build produces)")
if(MICROROV_FIRMWARE_ELF)
  set(MICROROV_FIL_ELF ${MICROROV_FIRMWARE_ELF})
elseif(EXISTS ${PROJECT_SOURCE_DIR}/firmware/CMakeLists.txt)
  set(MICROROV_FIL_ELF ${CMAKE_BINARY_DIR}/firmware/microrov_fw.elf)
else()
  set(MICROROV_FIL_ELF "")
endif()
set(MICROROV_FIL_ELF ${MICROROV_FIL_ELF} PARENT_SCOPE)

add_library(microrov_fil
  analog_input.cpp
  cycle_probe.cpp
  emulator.cpp
  i2c_slave.cpp
  mpu6050.cpp
  ms5837.cpp
  rig.cpp
  thruster_outputs.cpp
  twi_bus.cpp
  uart_bridge.cpp)
add_library(microrov::fil ALIAS microrov_fil)
target_include_directories(microrov_fil PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(microrov_fil PUBLIC microrov::vehicle microrov::link PRIVATE PkgConfig::SIMAVR)
target_compile_definitions(microrov_fil PRIVATE MICROROV_DEFAULT_FIRMWARE_ELF="${MICROROV_FIL_ELF}")
microrov_warnings(microrov_fil)
# simavr's headers are C: keep its idioms out of the project's warnings.
get_target_property(_simavr_inc PkgConfig::SIMAVR INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(microrov_fil SYSTEM PRIVATE ${_simavr_inc})
