// The MPI module's one entry point, looked up by name (dlsym) by load_mpi_module.
#pragma once

#include "microrov/scaleout/cluster.hpp"

// Starts MPI on the first call and returns the process's MPI cluster (the same one on every call).
// Throws std::runtime_error when MPI cannot start or gives less than MPI_THREAD_FUNNELED.
extern "C" microrov::scaleout::Cluster* microrov_scaleout_mpi_open();
using MicrorovScaleoutMpiOpen = decltype(&microrov_scaleout_mpi_open);
