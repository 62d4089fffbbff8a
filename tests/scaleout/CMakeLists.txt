add_executable(scaleout_tests launch_test.cpp single_process_test.cpp slice_test.cpp)
target_link_libraries(scaleout_tests PRIVATE microrov::scaleout GTest::gtest_main)
microrov_warnings(scaleout_tests)
gtest_discover_tests(scaleout_tests TEST_PREFIX scaleout. DISCOVERY_TIMEOUT 60)

# The MPI cluster on two real ranks, through mpirun. Only these tests start MPI.
add_executable(scaleout_mpi_ranks mpi_ranks_main.cpp)
target_link_libraries(scaleout_mpi_ranks PRIVATE microrov::scaleout)
microrov_warnings(scaleout_mpi_ranks)
set(run_mpi ${CMAKE_COMMAND} -DMPIEXEC=${mpiexec} -DNP_FLAG=${MPIEXEC_NUMPROC_FLAG} -DNP=2
            -DPROGRAM=$<TARGET_FILE:scaleout_mpi_ranks>)
add_test(NAME scaleout.MpiRanksAgree COMMAND ${run_mpi} -DARGS=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi.cmake)
add_test(NAME scaleout.MpiAbortEndsTheJob
         COMMAND ${run_mpi} "-DARGS=--abort;3" -DEXPECT=3 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi.cmake)
add_test(NAME scaleout.MpiFailingRankEndsTheJob
         COMMAND ${run_mpi} "-DARGS=--exit;2" -DEXPECT=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi.cmake)
# Seconds when it works; a hang (a rank waiting for a dead one) fails instead of stalling CI.
set_tests_properties(scaleout.MpiRanksAgree scaleout.MpiAbortEndsTheJob scaleout.MpiFailingRankEndsTheJob PROPERTIES
                     ENVIRONMENT "${mpi_env}" TIMEOUT 60 SKIP_REGULAR_EXPRESSION "SKIPPED: ")
