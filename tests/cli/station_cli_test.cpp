// `microrov station` end to end: missions headless with their exit codes, logs that are never
// overwritten and survive a kill, bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using microrov::testing::run_cli;
using microrov::testing::slurp;

std::string temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("microrov-station-cli-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::vector<std::string> files_with(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

const std::string missions = MICROROV_SOURCE_DIR "/data/missions/";

TEST(StationCli, ScenarioOneMissionHeadlessThenIdentifyReadsTheLog) {
  const std::string dir = temp_dir("s1");
  const auto r = run_cli("station --sim --mission " + missions + "scenario1.toml --log " + dir + "/log --save-params " + dir +
                         "/params.json --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("completed").get<bool>());
  EXPECT_EQ(j.at("link").at("crc_errors"), 0);
  EXPECT_EQ(j.at("link").at("lost"), 0);
  EXPECT_GT(j.at("link").at("frames").get<int>(), 5000);
  const auto csv = files_with(dir + "/log", ".csv");
  ASSERT_EQ(csv.size(), 1u);
  EXPECT_EQ(files_with(dir + "/log", ".tlog").size(), 1u);
  EXPECT_EQ(files_with(dir + "/log", ".json").size(), 1u);
  const std::vector<std::string> rows = lines_of(slurp(csv[0]));
  ASSERT_GT(rows.size(), 1000u);  // 110 s at 10 Hz
  EXPECT_EQ(rows[0].rfind("t,depth_m,yaw_rad,depth_sp_m,yaw_sp_rad,u_heave,u_yaw,yaw_rate_rad_s,depth_true_m", 0), 0u);
  const nlohmann::json params = nlohmann::json::parse(slurp(dir + "/params.json"));
  EXPECT_FLOAT_EQ(params.at("HV_KP").get<float>(), 750.85f);
  EXPECT_FLOAT_EQ(params.at("YAW_KP").get<float>(), 147.80f);
  EXPECT_EQ(params.size(), 21u);
  const auto id = run_cli("identify --data " + csv[0] + " --input u_heave --output depth_m --model tf --orders 2,1 --json");
  ASSERT_EQ(id.exit_code, 0) << id.err;
  EXPECT_GT(nlohmann::json::parse(id.out).at("fit_pct").get<double>(), 50.0);
}

TEST(StationCli, AFailedMissionExitsOneAndItsLogSaysWhy) {
  const std::string dir = temp_dir("fail");
  std::ofstream(dir + "/m.toml") << "[[step]]\naction = \"arm\"\n[[step]]\naction = \"wait_until\"\ndepth = 3.0\ntimeout = 2\n";
  const auto r = run_cli("station --sim --mission " + dir + "/m.toml --log " + dir + "/log --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("m.toml:3: step 'wait_until': not within 0.05 of the target after 2 s"), std::string::npos) << r.err;
  const auto sidecar = files_with(dir + "/log", ".json");
  ASSERT_EQ(sidecar.size(), 1u);
  const nlohmann::json j = nlohmann::json::parse(slurp(sidecar[0]));
  EXPECT_FALSE(j.at("completed").get<bool>());
  EXPECT_NE(j.at("failure").get<std::string>().find("wait_until"), std::string::npos);
}

TEST(StationCli, LogsAreNeverOverwritten) {
  const std::string dir = temp_dir("names");
  for (int i = 0; i < 3; ++i) {
    const auto r = run_cli("station --sim --duration 2 --log " + dir + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(files_with(dir, ".csv").size(), 3u);
  EXPECT_EQ(files_with(dir, ".tlog").size(), 3u);
}

// Killed mid-run (SIGKILL: no clean-up at all), the CSV parses to the last whole row and misses
// at most the last 100 ms of the vehicle's telemetry.
TEST(StationCli, AKilledStationLosesAtMostTheLast100ms) {
  const std::string dir = temp_dir("kill");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(MICROROV_BIN, MICROROV_BIN, "station", "--sim", "--speed", "1", "--duration", "60", "--log", dir.c_str(),
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for the log to start, then note the vehicle time against the wall clock.
  auto last_t = [&](std::size_t* rows) {
    const auto csv = files_with(dir, ".csv");
    if (csv.empty()) return -1.0;
    const std::vector<std::string> l = lines_of(slurp(csv[0]));
    if (rows) *rows = l.size() > 0 ? l.size() - 1 : 0;
    for (auto it = l.rbegin(); it != l.rend(); ++it)
      if (!it->empty() && it->back() != ',' && it->find(',') != std::string::npos && (*it)[0] != 't') return std::stod(*it);
    return -1.0;
  };
  double t0 = -1.0;
  auto w0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 500 && t0 < 0.5; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    t0 = last_t(nullptr);
    w0 = std::chrono::steady_clock::now();
  }
  ASSERT_GE(t0, 0.5) << "no log rows";
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto csv = files_with(dir, ".csv");
  ASSERT_EQ(csv.size(), 1u);
  const std::string text = slurp(csv[0]);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "a half-written row";
  const std::vector<std::string> l = lines_of(text);
  const std::size_t columns = static_cast<std::size_t>(std::count(l[0].begin(), l[0].end(), ',')) + 1;
  for (std::size_t i = 1; i < l.size(); ++i) EXPECT_EQ(std::count(l[i].begin(), l[i].end(), ',') + 1, static_cast<long>(columns)) << i;
  std::size_t rows = 0;
  const double t_end = last_t(&rows);
  // The vehicle's clock kept real time (pacing), so at the kill it read about t0 + elapsed; 0.1 s
  // of loss is allowed, and 0.15 s more for the pacing's own lag on a loaded machine.
  std::printf("killed at %.2f s of vehicle time (expected about %.2f); %zu rows\n", t_end, t0 + elapsed, rows);
  EXPECT_GE(t_end, t0 + elapsed - 0.25);
  EXPECT_LE(t_end, t0 + elapsed + 0.15);
}

TEST(StationCli, BadInputExitsTwoNamingTheCulprit) {
  const std::string dir = temp_dir("bad");
  struct Case {
    std::string args, message;
  };
  std::ofstream(dir + "/bad.toml") << "[[step]]\naction = \"fly\"\n";
  std::ofstream(dir + "/gains.json") << "{\"best\": {\"kp\": 1}}";
  const Case cases[] = {
      {"station --log " + dir, "choose one of --port DEVICE, --sim or --fil"},
      {"station --sim --fil --log " + dir, "choose one of --port DEVICE, --sim or --fil"},
      {"station --port /nonexistent/ttyUSB9 --log " + dir, "--port: /nonexistent/ttyUSB9: cannot open"},
      {"station --sim --mission " + dir + "/bad.toml --log " + dir, "bad.toml:1: unknown action 'fly'"},
      {"station --sim --gains " + dir + "/gains.json --log " + dir, "gains.json: not a `microrov tune --json` result"},
      {"station --fil --elf " + dir + "/none.elf --log " + dir, "none.elf: no such file"},
      {"station --sim --duration -1 --log " + dir, "--duration"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
