// `microrov station` end to end: missions headless with their exit codes, logs that are never
// overwritten and survive a kill, bad input.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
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
  EXPECT_EQ(rows[0],
            "t,depth_m,yaw_rad,depth_sp_m,yaw_sp_rad,u_heave,u_yaw,yaw_rate_rad_s,u_surge,north_m,east_m,turbidity_ntu,"
            "turbidity_status,depth_true_m,yaw_true_rad,heave_velocity_true_m_s,yaw_rate_true_rad_s,thrust_vertical_n,"
            "thrust_left_n,thrust_right_n,north_true_m,east_true_m,turbidity_true_ntu");
  const nlohmann::json params = nlohmann::json::parse(slurp(dir + "/params.json"));
  EXPECT_FLOAT_EQ(params.at("HV_KP").get<float>(), 750.85f);
  EXPECT_FLOAT_EQ(params.at("YAW_KP").get<float>(), 147.80f);
  EXPECT_EQ(params.size(), 31u);  // every parameter of the firmware's table
  const auto id = run_cli("identify --data " + csv[0] + " --input u_heave --output depth_m --model tf --orders 2,1 --json");
  ASSERT_EQ(id.exit_code, 0) << id.err;
  EXPECT_GT(nlohmann::json::parse(id.out).at("fit_pct").get<double>(), 50.0);
}

TEST(StationCli, AFailedMissionExitsOneAndItsLogSaysWhy) {
  const std::string dir = temp_dir("fail");
  std::ofstream(dir + "/m.toml") << "[[step]]\naction = \"arm\"\n[[step]]\naction = \"wait_until\"\ndepth = 3.0\ntimeout_s = 2\n";
  const auto r = run_cli("station --sim --mission " + dir + "/m.toml --log " + dir + "/log --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("m.toml:3: step 'wait_until': not within 0.05 of the target after 2 s"), std::string::npos) << r.err;
  const auto sidecar = files_with(dir + "/log", ".json");
  ASSERT_EQ(sidecar.size(), 1u);
  const nlohmann::json j = nlohmann::json::parse(slurp(sidecar[0]));
  EXPECT_FALSE(j.at("completed").get<bool>());
  EXPECT_NE(j.at("failure").get<std::string>().find("wait_until"), std::string::npos);
}

// A survey flown headless with its product written at the end, then the product again from the
// log by `microrov survey`; a log it cannot read exits 2 naming the line.
TEST(StationCli, SurveyMissionWritesTheProductAndSurveyRereadsTheLog) {
  const std::string dir = temp_dir("survey");
  const auto r = run_cli("station --sim --mission " MICROROV_SOURCE_DIR "/data/missions/survey-profile.toml --log " + dir +
                         "/log --survey " + dir + "/product --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("survey"));
  EXPECT_EQ(j["survey"]["profile"].size(), 14u);
  EXPECT_LT(j["survey"]["truth"]["profile_error_max_ntu"].get<double>(), 0.1);
  EXPECT_EQ(j["survey"]["run"]["seed"], 1);
  for (const char* f : {"survey.csv", "profile.csv", "survey.json", "survey_profile.svg", "survey_track.png"})
    EXPECT_TRUE(fs::exists(dir + "/product/" + f)) << f;
  const auto csv = files_with(dir + "/log", ".csv");
  ASSERT_EQ(csv.size(), 1u);
  const auto again = run_cli("survey " + csv[0] + " --out " + dir + "/again --bin 0.2 --no-figures");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("profile error against the simulated water"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(dir + "/again/survey.csv"), slurp(dir + "/product/survey.csv"));  // the bins differ, the rows do not
  std::ofstream(dir + "/cut.csv") << slurp(csv[0]).substr(0, 2000) << "\n0.5,1\n";
  const auto bad = run_cli("survey " + dir + "/cut.csv --out " + dir + "/bad --no-figures");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("cut.csv:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("fields, the header has"), std::string::npos) << bad.err;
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

// The records of a tlog (each the 8-byte time, then a v2 frame: 12 bytes and the payload), which
// must be whole up to the file's last byte.
std::size_t whole_tlog_records(const std::string& path) {
  const std::string bytes = slurp(path);
  std::size_t at = 0, records = 0;
  while (at + 10 <= bytes.size() && static_cast<unsigned char>(bytes[at + 8]) == 0xFD) {
    at += 8 + 12 + static_cast<unsigned char>(bytes[at + 9]);
    ++records;
  }
  EXPECT_EQ(at, bytes.size()) << path << ": " << records << " whole records, then a torn one";
  return records;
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
  // of loss is allowed, and 0.25 s more for a station process the scheduler held back on a
  // machine busy with other tests (idle, the difference is under 0.02 s).
  std::printf("killed at %.2f s of vehicle time (expected about %.2f); %zu rows\n", t_end, t0 + elapsed, rows);
  EXPECT_GE(t_end, t0 + elapsed - 0.35);
  EXPECT_LE(t_end, t0 + elapsed + 0.15);
  const auto tlog = files_with(dir, ".tlog");
  ASSERT_EQ(tlog.size(), 1u);
  EXPECT_GT(whole_tlog_records(tlog[0]), 20u);
}

// At full simulation speed too: each tlog record reaches the file in one write, so a kill at any
// instant leaves none torn (a buffered stream cut one at its 4 kB boundaries).
TEST(StationCli, AKilledStationAtFullSpeedLeavesOnlyWholeTlogRecords) {
  const std::string dir = temp_dir("kill-fast");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(MICROROV_BIN, MICROROV_BIN, "station", "--sim", "--speed", "0", "--duration", "30000", "--log", dir.c_str(),
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::uintmax_t size = 0;
  for (int i = 0; i < 500 && size < 200'000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const auto tlog = files_with(dir, ".tlog");
    std::error_code ec;
    size = tlog.empty() ? 0 : fs::file_size(tlog[0], ec);
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill";
  const auto tlog = files_with(dir, ".tlog");
  ASSERT_EQ(tlog.size(), 1u);
  EXPECT_GT(whole_tlog_records(tlog[0]), 1000u);
}

// --gains takes what `microrov tune --json` and `microrov design --json` print, and the vehicle
// keeps those gains.
TEST(StationCli, GainsFromTuneAndFromDesign) {
  const std::string dir = temp_dir("gains");
  const auto tune = run_cli("tune --axis heave --agents 8 --iterations 4 --runs 1 --json");
  ASSERT_EQ(tune.exit_code, 0) << tune.err;
  std::ofstream(dir + "/tune.json") << tune.out;
  const auto design = run_cli("design --axis yaw --grid 20 --json");
  ASSERT_EQ(design.exit_code, 0) << design.err;
  std::ofstream(dir + "/design.json") << design.out;
  const auto r = run_cli("station --sim --duration 1 --gains " + dir + "/tune.json --gains " + dir + "/design.json --log " + dir +
                         "/log --save-params " + dir + "/params.json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json p = nlohmann::json::parse(slurp(dir + "/params.json"));
  const nlohmann::json t = nlohmann::json::parse(tune.out), d = nlohmann::json::parse(design.out);
  EXPECT_FLOAT_EQ(p.at("HV_KP").get<float>(), t["best"]["kp"].get<float>());
  EXPECT_FLOAT_EQ(p.at("HV_KI").get<float>(), t["best"]["ki"].get<float>());
  EXPECT_FLOAT_EQ(p.at("YAW_KP").get<float>(), d["gains"]["kp"].get<float>());
  EXPECT_FLOAT_EQ(p.at("YAW_KI").get<float>(), d["gains"]["ki"].get<float>());
  // A design file without its gains: the file and the keys, exit 2, one line.
  std::ofstream(dir + "/bad.json") << R"({"method": "mprl", "axis": "yaw", "gains": {"kp": 1}})";
  const auto bad = run_cli("station --sim --duration 1 --gains " + dir + "/bad.json --log " + dir + "/log");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--gains: " + dir + "/bad.json: key 'gains.ki' not found (a `microrov design --json` result has axis, gains.kp and gains.ki)"),
            std::string::npos)
      << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

// The log files are created once every start-up check has passed: a refused start leaves the
// log folder as it was (and creates none), a normal run writes both files.
TEST(StationCli, ARefusedStartLeavesNoLogFiles) {
  const std::string dir = temp_dir("refused");
  const std::string log = dir + "/log";
  fs::create_directories(log);
  std::ofstream(log + "/earlier.txt") << "kept\n";
  const std::string refused[] = {
      "--http 0.0.0.0:0",                       // another host without --token
      "--http 127.0.0.1:8080 --assets " + dir,  // no page in the assets directory
      "--udp 'no.such.host.invalid:14550'",
      "--http 'x:y'",
  };
  for (const std::string& extra : refused) {
    for (const std::string& where : {log, dir + "/new-log"}) {
      const auto r = run_cli("station --sim --duration 1 --log " + where + " " + extra);
      EXPECT_EQ(r.exit_code, 2) << extra << "\n" << r.err;
    }
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(log)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"earlier.txt"}) << extra;
    EXPECT_FALSE(fs::exists(dir + "/new-log")) << extra;
  }
  const auto ok = run_cli("station --sim --duration 1 --quiet --log " + log);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const std::vector<std::string> csv = files_with(log, ".csv"), tlog = files_with(log, ".tlog");
  ASSERT_EQ(csv.size(), 1u);
  ASSERT_EQ(tlog.size(), 1u);
  EXPECT_GT(lines_of(slurp(csv[0])).size(), 5u) << "a header and rows";
  EXPECT_GT(fs::file_size(tlog[0]), 100u);
  EXPECT_EQ(files_with(log, ".json").size(), 1u);
}

// A mission with a deprecated key runs, with the warning on stderr even with --quiet; a missing
// mission file is named without a line.
TEST(StationCli, DeprecatedMissionKeyWarnsAndAMissingMissionIsNamed) {
  const std::string dir = temp_dir("deprecated");
  std::ofstream(dir + "/m.toml") << "[[step]]\naction = \"wait\"\nseconds = 1\n";
  auto r = run_cli("station --sim --mission " + dir + "/m.toml --log " + dir + "/log --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "microrov: warning: " + dir + "/m.toml:3: 'seconds' is deprecated in action 'wait': use 'duration_s'\n");
  r = run_cli("station --sim --mission " + dir + "/none.toml --log " + dir + "/log");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "microrov: " + dir + "/none.toml: cannot open for reading\n");
}

TEST(StationCli, BadInputExitsTwoNamingTheCulprit) {
  const std::string dir = temp_dir("bad");
  struct Case {
    std::string args, message;
  };
  std::ofstream(dir + "/bad.toml") << "[[step]]\naction = \"fly\"\n";
  std::ofstream(dir + "/gains.json") << "{\"best\": {\"kp\": 1}}";
  std::ofstream(dir + "/buoyant.toml") << "[heave]\nnet_buoyancy_n = 100\n";
  const Case cases[] = {
      {"station --log " + dir, "choose one of --port DEVICE, --sim or --fil"},
      {"station --sim --fil --log " + dir, "choose one of --port DEVICE, --sim or --fil"},
      {"station --port /nonexistent/ttyUSB9 --log " + dir, "--port: /nonexistent/ttyUSB9: cannot open"},
      {"station --sim --mission " + dir + "/bad.toml --log " + dir, "bad.toml:1: unknown action 'fly'"},
      {"station --sim --gains " + dir + "/gains.json --log " + dir, "gains.json: keys 'settings.axis', 'best.ki' not found"},
      {"station --fil --elf " + dir + "/none.elf --log " + dir, "none.elf: no such file"},
      {"station --sim --duration -1 --log " + dir, "--duration"},
      // A vehicle that cannot trim: named with its file.
      {"station --sim --config " + dir + "/buoyant.toml --log " + dir, dir + "/buoyant.toml: trim: the vertical thruster cannot hold"},
  };
  for (const Case& c : cases) microrov::testing::expect_bad_input(c.args, c.message);
}

}  // namespace

namespace {

// A free TCP port on the loopback (bound, then released for the station).
int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(s);
  return ntohs(a.sin_port);
}

// One HTTP GET on the loopback; returns the status line.
std::string http_status(int port, const std::string& path) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(s);
    return "";
  }
  const std::string req = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  if (::write(s, req.data(), req.size()) < 0) return "";
  char buf[256] = {};
  const ssize_t n = ::read(s, buf, sizeof buf - 1);
  ::close(s);
  const std::string r(buf, n > 0 ? static_cast<std::size_t>(n) : 0u);
  return r.substr(0, r.find("\r\n"));
}

// The dashboard in Debian's headless Chromium against a live station: the charts and the track
// fill, a setpoint typed into the page reaches the vehicle, and without the token nothing is
// served.
TEST(StationCli, DashboardInHeadlessChromium) {
  const std::string dir = temp_dir("dash");
  const int port = free_port();
  const std::string token = "s3cret-token";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string http = "127.0.0.1:" + std::to_string(port);
    ::execl(MICROROV_BIN, MICROROV_BIN, "station", "--sim", "--http", http.c_str(), "--token", token.c_str(), "--log",
            dir.c_str(), "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string status;
  for (int i = 0; i < 200 && status.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    status = http_status(port, "/api/state");
  }
  EXPECT_NE(status.find("401"), std::string::npos) << status;
  EXPECT_NE(http_status(port, "/?token=wrong").find("401"), std::string::npos);
  EXPECT_NE(http_status(port, "/api/state?token=" + token).find("200"), std::string::npos);
  // The page drives itself: it posts the setpoint and waits to see it in the vehicle's telemetry.
  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/?token=" + token + "&selftest=setpoint&depth=1.3";
  const std::string dom = dir + "/dom.html";
  const std::string cmd = "chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --virtual-time-budget=8000 "
                          "--dump-dom '" + url + "' > " + dom + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  ::kill(pid, SIGTERM);
  int wstatus = 0;
  ::waitpid(pid, &wstatus, 0);
  ASSERT_EQ(rc, 0) << "chromium failed";
  const std::string html = slurp(dom);
  EXPECT_NE(html.find("data-selftest=\"setpoint-ok\""), std::string::npos) << html.substr(0, 400);
  auto attr = [&](const std::string& name) {
    const std::size_t at = html.find(name + "=\"");
    return at == std::string::npos ? -1 : std::stoi(html.substr(at + name.size() + 2));
  };
  EXPECT_GT(attr("data-snapshots"), 5);
  EXPECT_GT(attr("data-chart-points"), 10);
  // The sim's turbidity sensor reports at 10 Hz from the start, and the dead-reckoned track
  // starts with the first SERVO_OUTPUT_RAW (at 0,0 while disarmed, but drawn).
  EXPECT_GT(attr("data-turbidity-points"), 10);
  EXPECT_GT(attr("data-track-points"), 10);
  // A SIGTERM ends the station cleanly: exit 0 and the sidecar written.
  ASSERT_TRUE(WIFEXITED(wstatus));
  EXPECT_EQ(WEXITSTATUS(wstatus), 0);
  EXPECT_EQ(files_with(dir, ".json").size(), 1u);
}

}  // namespace
