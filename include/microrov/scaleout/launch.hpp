// Whether the process was launched as one of several MPI ranks, from its environment alone (no MPI
// is loaded to find out): what cluster() chooses by.
#pragma once

#include <functional>

namespace microrov::scaleout {

// The value of an environment variable, nullptr when unset (std::getenv's contract).
using Environment = std::function<const char*(const char* name)>;

// MICROROV_MPI=1: yes; MICROROV_MPI=0: no. Otherwise yes when a launcher's variables are set and
// the number of processes they give is more than 1: Open MPI's OMPI_COMM_WORLD_SIZE, PMI_SIZE
// (MPICH's Hydra, Slurm's srun --mpi=pmi2), or PMIx's PMIX_RANK (srun --mpi=pmix, Open MPI 5),
// whose size comes from OMPI_COMM_WORLD_SIZE, PMI_SIZE or SLURM_STEP_NUM_TASKS and is taken as more
// than 1 when none is set. `mpirun -n 1` is a single process. Throws std::invalid_argument for
// MICROROV_MPI other than 0 or 1.
bool launched_by_mpi(const Environment& env);
bool launched_by_mpi();  // the process's environment

}  // namespace microrov::scaleout
