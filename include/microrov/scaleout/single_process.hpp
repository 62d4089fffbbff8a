// The cluster of one process: rank 0 of 1, every operation local. What cluster() is without mpirun.
// It keeps the MPI cluster's rules, so that a campaign that breaks them fails without MPI too: only
// the thread that made it communicates, and roots other than 0 are refused.
#pragma once

#include <string>
#include <thread>
#include <vector>

#include "microrov/scaleout/cluster.hpp"

namespace microrov::scaleout {

class SingleProcess final : public Cluster {
 public:
  SingleProcess();  // the calling thread is the one that communicates

  int rank() const override { return 0; }
  int size() const override { return 1; }
  // Each throws std::logic_error when called from another thread than the one that made the cluster.
  void barrier() override;
  void broadcast(std::vector<double>& data, int root) override;  // checks root, leaves data
  void broadcast(std::string& text, int root) override;          // checks root, leaves text
  std::vector<double> gather(const std::vector<double>& local, int root) override;  // local
  std::vector<double> all_gather(const std::vector<double>& local) override;        // local
  [[noreturn]] void abort(int code) override;  // flushes stdout and stderr, std::_Exit(code)

 private:
  void check(int root) const;
  std::thread::id main_;
};

}  // namespace microrov::scaleout
