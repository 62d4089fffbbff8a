// `microrov fil` as a user runs it: bad input is refused naming the file, and with the firmware
// a short Scenario I writes the telemetry CSV, its sidecar and the timing summary.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

#include "fil_test_support.hpp"
#include "microrov/vehicle/record.hpp"

namespace microrov::fil {
namespace {

struct CliRun {
  int code = -1;
  std::string out;  // stdout and stderr
};

CliRun microrov(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string(MICROROV_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// One file per test: CTest may run them at the same time.
std::string out_path(const char* test) {
  return (std::filesystem::temp_directory_path() / (std::string("microrov_fil_cli_") + test + ".csv")).string();
}

TEST(FilCli, RefusesAMissingOrForeignFirmware) {
  const std::string out_csv = out_path("refuses");
  CliRun r = microrov("fil --scenario 1 --elf /nonexistent/fw.elf --out " + out_csv);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent/fw.elf"), std::string::npos) << r.out;
  r = microrov("fil --scenario 1 --elf " + test::probe("atmega2560") + " --out " + out_csv);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("probe_atmega2560.elf"), std::string::npos) << r.out;
  r = microrov("fil --scenario 3 --out " + out_csv);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--scenario"), std::string::npos) << r.out;
  // A valid AVR image that is not the vehicle: it never answers.
  r = microrov("fil --scenario 1 --elf " + test::probe("echo") + " --out " + out_csv);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("HEARTBEAT"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out_csv));
}

#ifdef MICROROV_FIL_HAVE_FIRMWARE
TEST(FilCli, FliesScenarioOneOnTheFirmwareAndWritesTheRecord) {
  const std::string out_csv = out_path("flies");
  const CliRun r = microrov("fil --scenario 1 --duration 4 --seed 2 --heave-pi 400,104 --json --out " + out_csv);
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rows"], 201);
  EXPECT_EQ(j["columns"].get<std::vector<std::string>>(), vehicle::telemetry_columns());
  EXPECT_GT(j["emulated_s_per_wall_s"].get<double>(), 0.0);
  EXPECT_GT(j["control_step_cycles"]["max"].get<double>(), 0.0);
  EXPECT_GE(j["control_step_cycles"]["max"].get<double>(), j["control_step_cycles"]["mean"].get<double>());
  std::ifstream csv(out_csv);
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,depth_m,yaw_rad,", 0), 0u) << header;
  const nlohmann::json meta = nlohmann::json::parse(std::ifstream(out_csv + ".json"));
  EXPECT_EQ(meta["scenario"], 1);
  EXPECT_EQ(meta["seed"], 2);
  EXPECT_EQ(meta["heave_pi"]["kp"], 400.0);
  std::filesystem::remove(out_csv);
  std::filesystem::remove(out_csv + ".json");
}
#endif

}  // namespace
}  // namespace microrov::fil
