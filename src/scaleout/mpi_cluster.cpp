// The MPI cluster: the module libmicrorov_scaleout_mpi.so, which alone links libmpi (MPI's C API).
// Loaded by load_mpi_module only under an MPI launch.
#include <mpi.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "microrov/scaleout/cluster.hpp"
#include "mpi_entry.hpp"

namespace microrov::scaleout {

namespace {

std::string mpi_error(int code) {
  char text[MPI_MAX_ERROR_STRING] = {};
  int length = 0;
  if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) return "MPI error " + std::to_string(code);
  return std::string(text, static_cast<std::size_t>(length));
}

// MPI's counts are ints: a message of more than INT_MAX elements is refused on every rank alike
// (each rank knows the same total), so that none is left waiting.
int message_count(unsigned long long n, const char* what) {
  if (n > static_cast<unsigned long long>(INT_MAX))
    throw std::length_error(std::string("scaleout: ") + what + " of " + std::to_string(n) +
                            " elements is more than one MPI message holds (2^31 - 1)");
  return static_cast<int>(n);
}

// MPI errors stay fatal (MPI_ERRORS_ARE_FATAL, the default on MPI_COMM_WORLD): a failed operation
// ends the whole job, so no rank is left waiting for another.
class MpiCluster final : public Cluster {
 public:
  MpiCluster() : main_(std::this_thread::get_id()) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void barrier() override {
    on_main_thread();
    MPI_Barrier(MPI_COMM_WORLD);
  }

  void broadcast(std::vector<double>& data, int root) override {
    check(root);
    unsigned long long n = rank_ == root ? data.size() : 0;
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
    const int count = message_count(n, "a broadcast");
    data.resize(static_cast<std::size_t>(count));
    MPI_Bcast(data.data(), count, MPI_DOUBLE, root, MPI_COMM_WORLD);
  }

  void broadcast(std::string& text, int root) override {
    check(root);
    unsigned long long n = rank_ == root ? text.size() : 0;
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
    const int count = message_count(n, "a broadcast");
    text.resize(static_cast<std::size_t>(count));
    MPI_Bcast(text.data(), count, MPI_CHAR, root, MPI_COMM_WORLD);
  }

  std::vector<double> gather(const std::vector<double>& local, int root) override {
    check(root);
    const Layout l = layout(local);
    std::vector<double> out(rank_ == root ? l.total : 0);
    MPI_Gatherv(local.data(), l.counts[static_cast<std::size_t>(rank_)], MPI_DOUBLE, out.data(), l.counts.data(),
                l.offsets.data(), MPI_DOUBLE, root, MPI_COMM_WORLD);
    return out;
  }

  std::vector<double> all_gather(const std::vector<double>& local) override {
    on_main_thread();
    const Layout l = layout(local);
    std::vector<double> out(l.total);
    MPI_Allgatherv(local.data(), l.counts[static_cast<std::size_t>(rank_)], MPI_DOUBLE, out.data(), l.counts.data(),
                   l.offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    return out;
  }

  void abort(int code) override {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);  // MPI_Abort does not return
  }

 private:
  // Every rank's count and where it goes in the concatenation, the same on every rank.
  struct Layout {
    std::vector<int> counts, offsets;
    std::size_t total = 0;
  };

  Layout layout(const std::vector<double>& local) const {
    const unsigned long long mine = local.size();
    std::vector<unsigned long long> all(static_cast<std::size_t>(size_));
    MPI_Allgather(&mine, 1, MPI_UNSIGNED_LONG_LONG, all.data(), 1, MPI_UNSIGNED_LONG_LONG, MPI_COMM_WORLD);
    Layout l;
    unsigned long long total = 0;
    for (const unsigned long long n : all) {
      l.offsets.push_back(message_count(total, "a gather"));
      l.counts.push_back(message_count(n, "a gather"));
      total += n;
    }
    l.total = static_cast<std::size_t>(message_count(total, "a gather"));
    return l;
  }

  // MPI_THREAD_FUNNELED: only the thread that started MPI may call it.
  void on_main_thread() const {
    if (std::this_thread::get_id() != main_)
      throw std::logic_error("scaleout: the cluster is called from a worker thread; only the main thread communicates");
  }

  void check(int root) const {
    on_main_thread();
    if (root < 0 || root >= size_)
      throw std::invalid_argument("scaleout: root " + std::to_string(root) + " is outside 0.." +
                                  std::to_string(size_ - 1));
  }

  std::thread::id main_;
  int rank_ = 0, size_ = 1;
};

// At exit, MPI_Finalize, which waits for every rank to finalize too: after a success. A rank that
// exits with a failure (main returning non-zero, std::exit) skips it, and mpirun, seeing a rank end
// without finalizing, ends the job with that rank's exit code instead of leaving the others waiting
// in a collective operation for a rank that is gone.
void finalize_at_exit(int status, void*) {
  if (status != 0) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void register_finalize() {
#if defined(__GLIBC__)
  ::on_exit(finalize_at_exit, nullptr);  // sees the exit status
#else
  std::atexit([] { finalize_at_exit(0, nullptr); });  // always finalizes: a failure calls abort()
#endif
}

MpiCluster* start() {
  int initialized = 0, provided = MPI_THREAD_SINGLE;
  MPI_Initialized(&initialized);
  if (!initialized) {
    const int rc = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (rc != MPI_SUCCESS) throw std::runtime_error("scaleout: MPI_Init_thread failed: " + mpi_error(rc));
    register_finalize();
  } else {
    MPI_Query_thread(&provided);
  }
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error("scaleout: this MPI gives thread level " + std::to_string(provided) +
                             ", less than MPI_THREAD_FUNNELED, which the campaigns' worker threads need");
  return new MpiCluster;  // lives as long as the process, as MPI does
}

}  // namespace

}  // namespace microrov::scaleout

extern "C" __attribute__((visibility("default"))) microrov::scaleout::Cluster* microrov_scaleout_mpi_open() {
  static microrov::scaleout::Cluster* const cluster = microrov::scaleout::start();
  return cluster;
}
