add_library(microrov_report
  document.cpp
  figure.cpp
  table.cpp)
add_library(microrov::report ALIAS microrov_report)
target_include_directories(microrov_report PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(microrov_report PRIVATE microrov::io)
microrov_warnings(microrov_report)
