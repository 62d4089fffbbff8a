add_library(microrov_sysid
  signals.cpp)
add_library(microrov::sysid ALIAS microrov_sysid)
target_include_directories(microrov_sysid PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(microrov_sysid PUBLIC microrov::lti)
microrov_warnings(microrov_sysid)
