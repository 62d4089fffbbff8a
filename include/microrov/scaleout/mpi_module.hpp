// The MPI cluster lives in a module (libmicrorov_scaleout_mpi.so, linking libmpi) that cluster()
// loads only under an MPI launch, so that a program linking scaleout neither links libmpi nor needs
// MPI installed to run, and starts as fast without it.
#pragma once

#include <string>

#include "microrov/scaleout/cluster.hpp"

namespace microrov::scaleout {

// Where the build put the module (compiled in); empty when it was built without MPI.
const char* mpi_module_path();

// Loads the module at `path` (once; later calls return the same cluster) and starts MPI in it
// (MPI_Init_thread with MPI_THREAD_FUNNELED, MPI_Finalize at exit). Throws std::runtime_error naming
// the module with the loader's message (dlerror()) when it cannot be loaded or has no entry point,
// and naming MPI's error when MPI cannot start.
Cluster& load_mpi_module(const std::string& path);

}  // namespace microrov::scaleout
