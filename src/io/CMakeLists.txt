# File output that never leaves a half-written result, reading a file named by the user, JSON
# that invalid UTF-8 cannot fail, and the CSV reader: used by every library that writes a result
# or reads a table.
add_library(microrov_io atomic_file.cpp csv_table.cpp json_text.cpp read_file.cpp)
add_library(microrov::io ALIAS microrov_io)
target_include_directories(microrov_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(microrov_io PUBLIC nlohmann_json::nlohmann_json)
microrov_warnings(microrov_io)
