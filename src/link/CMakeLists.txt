# Freestanding C++14, header-only: the same code builds for the host and the ATmega328P firmware.
add_library(microrov_link INTERFACE)
add_library(microrov::link ALIAS microrov_link)
target_include_directories(microrov_link INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
