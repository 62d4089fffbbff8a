add_executable(scaleout_tests launch_test.cpp single_process_test.cpp slice_test.cpp)
target_link_libraries(scaleout_tests PRIVATE microrov::scaleout GTest::gtest_main)
microrov_warnings(scaleout_tests)
gtest_discover_tests(scaleout_tests TEST_PREFIX scaleout. DISCOVERY_TIMEOUT 60)

# The MPI cluster on two real ranks, through mpirun. Only these tests start MPI.
add_executable(scaleout_mpi_ranks mpi_ranks_main.cpp)
target_link_libraries(scaleout_mpi_ranks PRIVATE microrov::scaleout)
microrov_warnings(scaleout_mpi_ranks)
# The test environment, for Open MPI's mpirun in a container or a CI machine:
# - the tests may run as root (containers), which mpirun refuses without both of these;
# - two ranks on a machine with one core: Open MPI gives one slot a core and refuses more
#   ("not enough slots") unless allowed to oversubscribe;
# - large shared-memory transfers between ranks use cross-memory attach (process_vm_readv), which
#   a container without CAP_SYS_PTRACE or with a strict seccomp profile refuses mid-run ("Read -1,
#   expected ..., errno = 1"): plain copies through the shared segment instead (where attach is
#   allowed this changes nothing the tests see);
# - the sanitizer build: Open MPI and PMIx leave allocations behind after MPI_Finalize, some made
#   by components they have unloaded by then (frames of no module, which no LeakSanitizer
#   suppression by library can match), and the leak report would change the ranks' exit codes.
#   The library's own code is leak-checked by scaleout_tests.
set(mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
            OMPI_MCA_btl_vader_single_copy_mechanism=none ASAN_OPTIONS=detect_leaks=0)
# Without the module (MPI not found) there is nothing to run: the tests say they are skipped.
set(mpiexec "")
if(TARGET microrov_scaleout_mpi)
  set(mpiexec ${MPIEXEC_EXECUTABLE})
endif()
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
