add_executable(lti_bench lti_bench.cpp)
target_link_libraries(lti_bench PRIVATE microrov::lti microrov::vehicle benchmark::benchmark)
microrov_warnings(lti_bench)
