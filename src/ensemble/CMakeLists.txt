add_library(microrov_ensemble
  ensemble.cpp
  sample_run.cpp
  statistics.cpp)
add_library(microrov::ensemble ALIAS microrov_ensemble)
target_include_directories(microrov_ensemble PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(microrov_ensemble PUBLIC microrov::vehicle microrov::control PRIVATE microrov::lti Threads::Threads)
microrov_warnings(microrov_ensemble)
