# Runs a program on ranks and checks the job's exit code; skipped (a message CTest's
# SKIP_REGULAR_EXPRESSION matches) when mpirun is missing.
# cmake -DMPIEXEC=.. -DNP_FLAG=-n -DNP=2 -DPROGRAM=.. [-DARGS=a;b] [-DEXPECT=0] -P run_mpi.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT MPIEXEC OR NOT EXISTS "${MPIEXEC}")
  message("SKIPPED: no mpirun (install openmpi-bin); the MPI cluster is not tested")
  return()
endif()
if(NOT DEFINED EXPECT)
  set(EXPECT 0)
endif()
execute_process(COMMAND ${MPIEXEC} ${NP_FLAG} ${NP} ${PROGRAM} ${ARGS} RESULT_VARIABLE rc)
if(NOT rc STREQUAL "${EXPECT}")
  message(FATAL_ERROR "${MPIEXEC} ${NP_FLAG} ${NP} ${PROGRAM} ${ARGS} exited with ${rc}, expected ${EXPECT}")
endif()
