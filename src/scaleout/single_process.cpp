#include "microrov/scaleout/single_process.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace microrov::scaleout {

SingleProcess::SingleProcess() : main_(std::this_thread::get_id()) {}

void SingleProcess::check(int root) const {
  if (std::this_thread::get_id() != main_)
    throw std::logic_error("scaleout: the cluster is called from a worker thread; only the main thread communicates");
  if (root != 0) throw std::invalid_argument("scaleout: root " + std::to_string(root) + " is outside 0..0 (one process)");
}

void SingleProcess::barrier() { check(0); }

void SingleProcess::broadcast(std::vector<double>&, int root) { check(root); }

void SingleProcess::broadcast(std::string&, int root) { check(root); }

std::vector<double> SingleProcess::gather(const std::vector<double>& local, int root) {
  check(root);
  return local;
}

std::vector<double> SingleProcess::all_gather(const std::vector<double>& local) {
  check(0);
  return local;
}

void SingleProcess::abort(int code) {
  // As MPI_Abort: the process ends now, without running destructors under threads that may still
  // be working; what it printed is not lost.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace microrov::scaleout
