#include "microrov/scaleout/single_process.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "microrov/scaleout/cluster.hpp"
#include "microrov/scaleout/launch.hpp"
#include "microrov/scaleout/slice.hpp"

namespace {

using microrov::scaleout::SingleProcess;

TEST(SingleProcess, IsRankZeroOfOne) {
  SingleProcess one;
  EXPECT_EQ(one.rank(), 0);
  EXPECT_EQ(one.size(), 1);
  EXPECT_TRUE(one.is_root());
  one.barrier();
}

TEST(SingleProcess, GatherIsTheIdentity) {
  SingleProcess one;
  const std::vector<double> local{1.5, -2.0, 3.25};
  EXPECT_EQ(one.gather(local, 0), local);
  EXPECT_EQ(one.all_gather(local), local);
  EXPECT_TRUE(one.gather({}, 0).empty());
}

TEST(SingleProcess, BroadcastLeavesTheData) {
  SingleProcess one;
  std::vector<double> v{4.0, 5.0};
  one.broadcast(v, 0);
  EXPECT_EQ(v, (std::vector<double>{4.0, 5.0}));
  std::string s = "{\"error\": \"none\"}";
  one.broadcast(s, 0);
  EXPECT_EQ(s, "{\"error\": \"none\"}");
}

TEST(SingleProcess, RefusesARootOtherThanZero) {
  SingleProcess one;
  std::vector<double> v{1.0};
  std::string s;
  EXPECT_THROW(one.broadcast(v, 1), std::invalid_argument);
  EXPECT_THROW(one.broadcast(s, -1), std::invalid_argument);
  EXPECT_THROW(one.gather(v, 1), std::invalid_argument);
}

TEST(SingleProcess, GatheringEachRanksBlockGivesTheItemsInOrder) {
  SingleProcess one;
  const auto b = microrov::scaleout::block(7, one.rank(), one.size());
  std::vector<double> mine;
  for (std::size_t i = b.begin; i < b.end; ++i) mine.push_back(static_cast<double>(i * i));
  EXPECT_EQ(one.gather(mine, 0), (std::vector<double>{0, 1, 4, 9, 16, 25, 36}));
}

TEST(SingleProcess, OnlyTheThreadThatMadeItCommunicates) {
  SingleProcess one;
  int refused = 0;
  std::thread worker([&] {
    std::vector<double> v{1.0};
    const auto refuses = [&](auto f) {
      try {
        f();
      } catch (const std::logic_error&) {
        ++refused;
      }
    };
    refuses([&] { one.barrier(); });
    refuses([&] { one.broadcast(v, 0); });
    refuses([&] { one.gather(v, 0); });
    refuses([&] { one.all_gather(v); });
  });
  worker.join();
  EXPECT_EQ(refused, 4) << "as under MPI (MPI_THREAD_FUNNELED)";
  EXPECT_EQ(one.all_gather({2.0}), (std::vector<double>{2.0}));
}

TEST(SingleProcessDeathTest, AbortEndsTheProcessWithTheCodeAndKeepsItsOutput) {
  EXPECT_EXIT(
      {
        std::fputs("partial result\n", stderr);
        SingleProcess().abort(3);
      },
      testing::ExitedWithCode(3), "partial result");
}

TEST(Cluster, WithoutALauncherIsTheSingleProcess) {
  if (microrov::scaleout::launched_by_mpi()) GTEST_SKIP() << "this test runs under an MPI launch";
  auto& c = microrov::scaleout::cluster();
  EXPECT_EQ(c.rank(), 0);
  EXPECT_EQ(c.size(), 1);
  EXPECT_EQ(&c, &microrov::scaleout::cluster()) << "one cluster for the process";
}

TEST(Cluster, WithoutALauncherLoadsNoMpi) {
  if (microrov::scaleout::launched_by_mpi()) GTEST_SKIP() << "this test runs under an MPI launch";
  microrov::scaleout::cluster().barrier();
  std::ifstream maps("/proc/self/maps");
  ASSERT_TRUE(maps.good());
  for (std::string line; std::getline(maps, line);) {
    EXPECT_EQ(line.find("libmpi"), std::string::npos) << line;
    EXPECT_EQ(line.find("microrov_scaleout_mpi"), std::string::npos) << line;
  }
}

}  // namespace
