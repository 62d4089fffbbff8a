# File output that never leaves a half-written result, and the CSV reader: used by every library
# that writes a result or reads a table.
add_library(microrov_io atomic_file.cpp csv_table.cpp)
add_library(microrov::io ALIAS microrov_io)
target_include_directories(microrov_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
microrov_warnings(microrov_io)
