// The MPI cluster on real ranks: run as `mpirun -n 2 scaleout_mpi_ranks 2` by CTest
// (tests/scaleout/CMakeLists.txt). Checks the size, distinct ranks, gather and all_gather of
// vectors of different lengths in rank order, broadcasts of vectors and strings, that only the main
// thread may communicate, and that block() slices gathered equal the one-process result. Every rank
// checks; the ranks agree on the outcome, rank 0 alone reports success, each failing rank names its
// faults on stderr; exits 1 on any fault on any rank.
//
// `scaleout_mpi_ranks --abort CODE`: rank 1 aborts with CODE while rank 0 waits in a barrier;
// `--exit CODE`: rank 1 returns CODE from main instead. Either way the job must end with CODE at
// once instead of hanging (the CTests scaleout.MpiAbortEndsTheJob, scaleout.MpiFailingRankEndsTheJob).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "microrov/scaleout/cluster.hpp"
#include "microrov/scaleout/slice.hpp"

namespace {

using microrov::scaleout::Cluster;
using Values = std::vector<double>;

std::vector<std::string> faults;

void expect(bool ok, const std::string& what) {
  if (!ok) faults.push_back(what);
}

std::string show(const Values& v) {
  std::string s = "{";
  for (const double x : v) s += (s.size() > 1 ? ", " : "") + std::to_string(x);
  return s + "}";
}

void expect_equal(const Values& got, const Values& want, const std::string& what) {
  expect(got == want, what + ": " + show(got) + ", expected " + show(want));
}

// Rank r holds r + 1 values 100 r, 100 r + 1, ...: the concatenation in rank order.
Values own(int rank) {
  Values v;
  for (int i = 0; i <= rank; ++i) v.push_back(100.0 * rank + i);
  return v;
}

Values all_owned(int size) {
  Values v;
  for (int r = 0; r < size; ++r)
    for (const double x : own(r)) v.push_back(x);
  return v;
}

// The "campaign": item i's result, as any rank computes it.
double item(std::size_t i) { return 0.5 * static_cast<double>(i * i) - 3.0; }

void check(Cluster& c, int expected_size) {
  const int rank = c.rank(), size = c.size();
  expect(size == expected_size, "size " + std::to_string(size) + ", expected " + std::to_string(expected_size));
  expect(rank >= 0 && rank < size, "rank " + std::to_string(rank) + " outside 0.." + std::to_string(size - 1));
  expect(c.is_root() == (rank == 0), "is_root() disagrees with rank()");

  Values ranks;
  for (int r = 0; r < size; ++r) ranks.push_back(r);
  expect_equal(c.all_gather({static_cast<double>(rank)}), ranks, "all_gather of the ranks (distinct, in order)");

  for (int root = 0; root < size; ++root) {
    const Values g = c.gather(own(rank), root);
    expect_equal(g, rank == root ? all_owned(size) : Values{}, "gather of different lengths to root " + std::to_string(root));
  }
  expect_equal(c.all_gather(own(rank)), all_owned(size), "all_gather of different lengths");
  expect_equal(c.all_gather(rank == 0 ? Values{} : own(rank)),
               [&] {
                 Values v;
                 for (int r = 1; r < size; ++r)
                   for (const double x : own(r)) v.push_back(x);
                 return v;
               }(),
               "all_gather with an empty rank");

  const int last = size - 1;
  Values v = rank == last ? Values{2.5, -1.0, 7.0, 1e300, -0.0} : Values(static_cast<std::size_t>(9 + rank), 42.0);
  c.broadcast(v, last);
  expect_equal(v, {2.5, -1.0, 7.0, 1e300, -0.0}, "broadcast of a vector from rank " + std::to_string(last));
  Values empty = rank == 0 ? Values{} : Values{1.0, 2.0};
  c.broadcast(empty, 0);
  expect_equal(empty, {}, "broadcast of an empty vector");

  const std::string json = "{\"error\": \"rank 0 refused the model: \\\"x\\\"\", \"nul\": \"a\0b\"}";
  std::string s = rank == 0 ? json : std::string("something else, longer than the message on rank 0 to be replaced");
  c.broadcast(s, 0);
  expect(s == json, "broadcast of a string: '" + s + "'");
  std::string none = rank == 0 ? "" : "stale";
  c.broadcast(none, 0);
  expect(none.empty(), "broadcast of an empty string: '" + none + "'");

  std::vector<double> rooted{1.0};
  bool refused = false;
  try {
    c.broadcast(rooted, size);
  } catch (const std::invalid_argument&) {
    refused = true;
  }
  expect(refused, "a broadcast from root " + std::to_string(size) + " is refused");

  // Workers compute; only the main thread communicates.
  bool worker_refused = false;
  std::thread worker([&] {
    try {
      c.barrier();
    } catch (const std::logic_error&) {
      worker_refused = true;
    }
  });
  worker.join();
  expect(worker_refused, "a barrier from a worker thread is refused");
  c.barrier();

  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{2000}}) {
    Values whole;
    for (std::size_t i = 0; i < n; ++i) whole.push_back(item(i));
    const auto b = microrov::scaleout::block(n, rank, size);
    Values mine;
    for (std::size_t i = b.begin; i < b.end; ++i) mine.push_back(item(i));
    const Values reassembled = c.gather(mine, 0);
    expect(rank != 0 || reassembled == whole, "block() slices of " + std::to_string(n) + " items gathered on rank 0 differ from one process's");
    expect(c.all_gather(mine) == whole, "block() slices of " + std::to_string(n) + " items all-gathered differ from one process's");
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Cluster& c = microrov::scaleout::cluster();
    if (argc == 3 && (std::string(argv[1]) == "--abort" || std::string(argv[1]) == "--exit")) {
      const int code = std::atoi(argv[2]);
      if (c.rank() == 1 && std::string(argv[1]) == "--abort") {
        std::fprintf(stderr, "rank 1 fails and aborts the job\n");
        c.abort(code);
      }
      if (c.rank() == 1) {
        std::fprintf(stderr, "rank 1 fails and exits with %d\n", code);
        return code;
      }
      c.barrier();  // rank 1 never arrives
      std::fprintf(stderr, "rank %d passed a barrier rank 1 never reached\n", c.rank());
      return 1;
    }
    const int expected = argc == 2 ? std::atoi(argv[1]) : 2;
    check(c, expected);
    const Values bad = c.all_gather({static_cast<double>(faults.size())});
    int failing = 0;
    for (const double n : bad) failing += n > 0 ? 1 : 0;
    for (const std::string& f : faults) std::fprintf(stderr, "rank %d: %s\n", c.rank(), f.c_str());
    if (failing > 0) return 1;
    if (c.is_root()) std::printf("scaleout: %d rank%s agree on every collective operation\n", c.size(), c.size() == 1 ? "" : "s");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scaleout_mpi_ranks: %s\n", e.what());
    return 1;
  }
}
