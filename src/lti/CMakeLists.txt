add_library(microrov_lti
  discretize.cpp
  error_integrals.cpp
  frequency_response.cpp
  interconnect.cpp
  loop_analysis.cpp
  margin.cpp
  minreal.cpp
  pid.cpp
  polynomial.cpp
  rlocus.cpp
  state_space.cpp
  step_info.cpp
  time_response.cpp
  transfer_function.cpp)
add_library(microrov::lti ALIAS microrov_lti)
target_include_directories(microrov_lti PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(microrov_lti PUBLIC Eigen3::Eigen)
microrov_warnings(microrov_lti)
