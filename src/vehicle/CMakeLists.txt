add_library(microrov_vehicle
  paper_models.cpp)
add_library(microrov::vehicle ALIAS microrov_vehicle)
target_include_directories(microrov_vehicle PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(microrov_vehicle PUBLIC microrov::lti)
microrov_warnings(microrov_vehicle)
