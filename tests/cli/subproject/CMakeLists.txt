# Another project with microrov as a subdirectory, configured with only Eigen findable: the
# libraries that need nothing more are there, and nothing else is built by default.
cmake_minimum_required(VERSION 3.25)
project(microrov_subproject LANGUAGES CXX)
add_subdirectory(${MICROROV_SOURCE_DIR} microrov)

foreach(t microrov::lti microrov::control microrov::link microrov::excitation microrov::scaleout)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "${t} is missing: it needs Eigen alone")
  endif()
endforeach()
# Without nlohmann-json, toml++ and pagmo2, the libraries needing them are left out; the tests,
# benchmarks, firmware, FIL, station and CLI are off by default.
foreach(t microrov::io microrov::sysid microrov::vehicle microrov::tune microrov::ensemble microrov::report
          microrov::fil microrov::station microrov firmware lti_tests lti_bench)
  if(TARGET ${t})
    message(FATAL_ERROR "${t} is defined in a subproject build that should leave it out")
  endif()
endforeach()
message(STATUS "microrov as a subproject: lti, control, link, excitation, scaleout")
