# Freestanding C++14, header-only: the same code builds for the host and the ATmega328P firmware.
add_library(microrov_control INTERFACE)
add_library(microrov::control ALIAS microrov_control)
target_include_directories(microrov_control INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
