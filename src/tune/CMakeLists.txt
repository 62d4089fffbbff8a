add_library(microrov_tune
  campaign.cpp
  cost.cpp
  evaluator.cpp
  mpa.cpp
  mprl.cpp
  problem.cpp)
add_library(microrov::tune ALIAS microrov_tune)
target_include_directories(microrov_tune PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(microrov_tune PUBLIC microrov::lti microrov::vehicle microrov::control Pagmo::pagmo Threads::Threads)
microrov_warnings(microrov_tune)
