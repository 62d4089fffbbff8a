// The processes a campaign runs on: one (the plain CLI) or the ranks mpirun or srun started
// (docs/scaleout.md). Every rank calls the collective operations in the same order with the same
// root; only the main thread calls them (MPI_THREAD_FUNNELED: std::thread workers compute, the
// main thread communicates). By convention only rank 0 prints results; the others print nothing on
// success. A rank that fails prints its message on stderr and exits with the CLI's exit code (1 or
// 2): the job ends with that code, the other ranks with it (MPI is finalized only after a success,
// and mpirun ends a job one of whose ranks exited without). abort(code) does the same at once,
// from anywhere on the main thread.
#pragma once

#include <string>
#include <vector>

namespace microrov::scaleout {

class Cluster {
 public:
  virtual ~Cluster() = default;

  virtual int rank() const = 0;  // 0 .. size() - 1
  virtual int size() const = 0;  // at least 1
  bool is_root() const { return rank() == 0; }

  // Returns when every rank has called it.
  virtual void barrier() = 0;
  // root's data on every rank (resized on the others). Throws std::invalid_argument for a root
  // outside 0 .. size() - 1.
  virtual void broadcast(std::vector<double>& data, int root) = 0;
  virtual void broadcast(std::string& text, int root) = 0;
  // On root: the ranks' vectors concatenated in rank order (lengths may differ); empty on the others.
  virtual std::vector<double> gather(const std::vector<double>& local, int root) = 0;
  // The ranks' vectors concatenated in rank order, on every rank.
  virtual std::vector<double> all_gather(const std::vector<double>& local) = 0;

  // Ends every rank's process now with exit code `code` (MPI_Abort; std::_Exit on one process),
  // after flushing this rank's stdout and stderr; no destructors run. For a failure on one rank
  // that cannot return to main: the others may be waiting for it in a collective operation.
  [[noreturn]] virtual void abort(int code) = 0;
};

// The process's cluster, made on the first call (which must come from the main thread): MPI when
// launched_by_mpi() (launch.hpp), loaded then from the MPI module (mpi_module.hpp); the single
// process (single_process.hpp) otherwise. Throws std::runtime_error naming the module and the loader's message when MPI is
// wanted and the module cannot be loaded, or MPI cannot start; std::invalid_argument for a bad
// MICROROV_MPI.
Cluster& cluster();

}  // namespace microrov::scaleout
