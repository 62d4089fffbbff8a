#include "microrov/scaleout/launch.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include "microrov/scaleout/mpi_module.hpp"

namespace {

using microrov::scaleout::launched_by_mpi;

bool launched(const std::map<std::string, std::string>& vars) {
  return launched_by_mpi([&vars](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  });
}

TEST(Launch, APlainStartIsOneProcess) {
  EXPECT_FALSE(launched({}));
  EXPECT_FALSE(launched({{"PATH", "/usr/bin"}}));
}

TEST(Launch, OpenMpisMpirunWithMoreThanOneProcess) {
  EXPECT_TRUE(launched({{"OMPI_COMM_WORLD_SIZE", "2"}, {"OMPI_COMM_WORLD_RANK", "1"}}));
  EXPECT_FALSE(launched({{"OMPI_COMM_WORLD_SIZE", "1"}, {"OMPI_COMM_WORLD_RANK", "0"}})) << "mpirun -n 1";
}

TEST(Launch, PmiAndPmixLaunchers) {
  EXPECT_TRUE(launched({{"PMI_SIZE", "4"}, {"PMI_RANK", "0"}}));  // MPICH's Hydra, srun --mpi=pmi2
  EXPECT_FALSE(launched({{"PMI_SIZE", "1"}}));
  EXPECT_TRUE(launched({{"PMIX_RANK", "0"}})) << "PMIx without a size: MPI tells";
  EXPECT_TRUE(launched({{"PMIX_RANK", "3"}, {"SLURM_STEP_NUM_TASKS", "8"}}));  // srun --mpi=pmix
  EXPECT_FALSE(launched({{"PMIX_RANK", "0"}, {"SLURM_STEP_NUM_TASKS", "1"}}));
}

TEST(Launch, SlurmAloneIsNoMpiLaunch) {
  // A batch script's own shell, or srun --mpi=none: no MPI to join.
  EXPECT_FALSE(launched({{"SLURM_STEP_NUM_TASKS", "8"}, {"SLURM_PROCID", "0"}, {"SLURM_NTASKS", "8"}}));
}

TEST(Launch, MicrorovMpiForcesEitherWay) {
  EXPECT_TRUE(launched({{"MICROROV_MPI", "1"}}));
  EXPECT_FALSE(launched({{"MICROROV_MPI", "0"}, {"OMPI_COMM_WORLD_SIZE", "4"}}));
  EXPECT_TRUE(launched({{"MICROROV_MPI", ""}, {"OMPI_COMM_WORLD_SIZE", "4"}})) << "empty is unset";
}

TEST(Launch, RefusesAnotherMicrorovMpiValueNamingIt) {
  try {
    launched({{"MICROROV_MPI", "yes"}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("MICROROV_MPI is 'yes'"), std::string::npos) << e.what();
  }
}

TEST(MpiModule, TheBuildsModuleExists) {
  const std::string path = microrov::scaleout::mpi_module_path();
  if (path.empty()) GTEST_SKIP() << "built without MPI";
  EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
}

std::string load_error(const std::string& path) {
  try {
    microrov::scaleout::load_mpi_module(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(MpiModule, AModuleThatCannotBeLoadedIsAnErrorNamingItAndWhy) {
  const std::string e = load_error("/nonexistent/libmicrorov_scaleout_mpi.so");
  EXPECT_NE(e.find("cannot load the MPI module /nonexistent/libmicrorov_scaleout_mpi.so: "), std::string::npos) << e;
  EXPECT_NE(e.find("No such file"), std::string::npos) << "dlerror()'s message: " << e;
}

TEST(MpiModule, ALibraryWithoutTheEntryPointIsAnErrorNamingIt) {
  const std::string e = load_error("libm.so.6");
  EXPECT_NE(e.find("the MPI module libm.so.6 has no microrov_scaleout_mpi_open"), std::string::npos) << e;
}

TEST(MpiModule, NoModuleIsAnErrorSayingWhatToInstall) {
  EXPECT_NE(load_error("").find("install libopenmpi-dev"), std::string::npos);
}

}  // namespace
