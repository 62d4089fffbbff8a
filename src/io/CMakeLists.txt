# File output that never leaves a half-written result: used by every library that writes one.
add_library(microrov_io atomic_file.cpp)
add_library(microrov::io ALIAS microrov_io)
target_include_directories(microrov_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
microrov_warnings(microrov_io)
