add_executable(lti_bench lti_bench.cpp)
target_link_libraries(lti_bench PRIVATE microrov::lti microrov::vehicle benchmark::benchmark)
microrov_warnings(lti_bench)

add_executable(vehicle_bench vehicle_bench.cpp)
target_link_libraries(vehicle_bench PRIVATE microrov::vehicle benchmark::benchmark)
microrov_warnings(vehicle_bench)

add_executable(tune_bench tune_bench.cpp)
target_link_libraries(tune_bench PRIVATE microrov::tune benchmark::benchmark)
microrov_warnings(tune_bench)

add_executable(sysid_bench sysid_bench.cpp)
target_link_libraries(sysid_bench PRIVATE microrov::sysid microrov::excitation benchmark::benchmark)
microrov_warnings(sysid_bench)

add_executable(robust_bench robust_bench.cpp)
target_link_libraries(robust_bench PRIVATE microrov::lti microrov::vehicle benchmark::benchmark)
microrov_warnings(robust_bench)
