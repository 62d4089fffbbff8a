add_library(microrov_sysid
  ar.cpp
  armax.cpp
  arx.cpp
  compare.cpp
  continuous.cpp
  criteria.cpp
  estimate.cpp
  filter.cpp
  id_data.cpp
  id_tf.cpp
  iv4.cpp
  oe.cpp
  order_selection.cpp
  pem.cpp
  poly_model.cpp
  predict.cpp
  regression.cpp
  resid.cpp
  tfest.cpp)
add_library(microrov::sysid ALIAS microrov_sysid)
target_include_directories(microrov_sysid PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(microrov_sysid PUBLIC microrov::lti Eigen3::Eigen PRIVATE microrov::io)
microrov_warnings(microrov_sysid)
