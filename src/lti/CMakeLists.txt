add_library(microrov_lti
  discretize.cpp
  disk_margin.cpp
  error_integrals.cpp
  feedback_loop.cpp
  frequency_response.cpp
  hinf_norm.cpp
  interconnect.cpp
  loop_analysis.cpp
  margin.cpp
  minreal.cpp
  mu.cpp
  pid.cpp
  polynomial.cpp
  response_evaluator.cpp
  rlocus.cpp
  robustness.cpp
  state_space.cpp
  step_info.cpp
  time_response.cpp
  transfer_function.cpp
  transfer_matrix.cpp)
add_library(microrov::lti ALIAS microrov_lti)
target_include_directories(microrov_lti PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(microrov_lti PUBLIC Eigen3::Eigen)
microrov_warnings(microrov_lti)
