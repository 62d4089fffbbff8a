// The ground station against the native simulator (the firmware's logic on the host), the
// emulated firmware and a pseudo-terminal: missions, logs, parameters, link loss.
#include "microrov/station/station.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "microrov/station/fil_transport.hpp"
#include "microrov/station/mission.hpp"
#include "microrov/station/serial_transport.hpp"
#include "microrov/station/sim_transport.hpp"
#include "microrov/station/telemetry_log.hpp"
#include "microrov/sysid/id_data.hpp"
#include "test_files.hpp"
#include "udp_tool.hpp"

namespace microrov::station {
namespace {

namespace fs = std::filesystem;

const std::string scenario_one = "name = \"Scenario I, short\"\n" + tuned_gains + R"([[step]]
action = "setpoint"
depth = 0.5
yaw = 0.0
[[step]]
action = "arm"
[[step]]
action = "mode"
mode = "depth_heading_hold"
[[step]]
action = "setpoint"
at = 10.0
depth = 1.0
[[step]]
action = "wait_until"
at = 25.0
depth = 1.0
tolerance = 0.05
timeout_s = 5.0
[[step]]
action = "disarm"
)";

TEST(StationSim, ScenarioOneMissionCompletesAndTheLogFeedsIdentification) {
  const std::string dir = temp_dir("sim1");
  const Mission m = load_mission(write_mission(dir, scenario_one));
  SimTransport t({});
  Station st(t);
  TelemetryLog log(dir + "/log", true);
  st.set_log(&log);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  const MissionResult r = run_mission(st, m);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_EQ(r.steps_done, m.steps.size());
  EXPECT_NEAR(r.duration_s, 25.0, 2.0);
  // The wait_until step saw the vehicle within 5 cm of 1.0 m; it ends disarmed.
  EXPECT_FALSE(st.vehicle().armed());
  // The gains the mission applied, read back from the vehicle.
  ASSERT_TRUE(st.read_all_params());
  EXPECT_EQ(st.vehicle().params.size(), st.vehicle().param_count);
  EXPECT_FLOAT_EQ(st.vehicle().params.at("HV_KP"), 750.85f);
  EXPECT_FLOAT_EQ(st.vehicle().params.at("YAW_KI"), 46.61f);
  EXPECT_FLOAT_EQ(st.vehicle().params.at("HV_FF"), -0.1016f);
  const LinkReport l = st.link();
  EXPECT_EQ(l.crc_errors, 0u);
  EXPECT_EQ(l.lost, 0u);
  EXPECT_GT(l.latency_samples, 5u);
  log.close({{"test", true}});
  // A row per LOCAL_POSITION_NED at 10 Hz, uniform in time: identify reads it unchanged.
  EXPECT_GT(log.rows(), 240u);
  const sysid::IdData d = sysid::read_csv(log.csv_path(), {"u_heave"}, "depth_m");
  EXPECT_NEAR(d.ts, 0.1, 1e-9);
  EXPECT_EQ(d.y.size(), log.rows());
  const sysid::IdData truth = sysid::read_csv(log.csv_path(), {"u_heave"}, "depth_true_m");
  EXPECT_NEAR(truth.y.back(), 1.0, 0.05);
  // The tlog: 8-byte time then a frame, every record, none torn.
  const Tlog tlog = read_tlog(log.tlog_path());
  EXPECT_EQ(tlog.torn_bytes, 0u);
  for (const TlogRecord& rec : tlog.records) {
    ASSERT_GE(rec.frame.size(), link::header_len + link::checksum_len);
    ASSERT_EQ(rec.frame[0], link::stx);
    ASSERT_EQ(rec.frame.size(), link::header_len + rec.frame[1] + link::checksum_len);
  }
  EXPECT_GT(tlog.records.size(), l.frames);  // received and sent
  // In the vehicle's time: the records span the run (the simulation ran it in a fraction of a
  // second), in order.
  for (std::size_t i = 1; i < tlog.records.size(); ++i) ASSERT_GE(tlog.records[i].time_us, tlog.records[i - 1].time_us);
  const double span_s = 1e-6 * static_cast<double>(tlog.records.back().time_us - tlog.records.front().time_us);
  EXPECT_NEAR(span_s, r.duration_s, 2.0);
  EXPECT_TRUE(fs::exists(dir + "/log/" + fs::path(log.csv_path()).stem().string() + ".json"));
}

TEST(StationSim, LinkLossFailsafesTheVehicleWhichReArmsOnlyOnCommand) {
  SimTransport t({});
  Station st(t);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  ASSERT_TRUE(st.arm(true));
  ASSERT_TRUE(st.run_until([&] { return st.vehicle().armed(); }, 2.0));
  // The station hangs for 3 s: the vehicle stops hearing it and disarms.
  st.go_silent(3.0);
  st.run_for(3.0);
  EXPECT_FALSE(st.vehicle().armed());
  bool said = false;
  for (const std::string& e : st.take_events()) said = said || e == "vehicle: link lost: disarmed";
  EXPECT_TRUE(said);
  // Talking again: the vehicle stays disarmed until told.
  st.run_for(3.0);
  EXPECT_FALSE(st.vehicle().armed());
  EXPECT_GT(st.vehicle().named.count("flags"), 0u);
  EXPECT_TRUE(static_cast<unsigned>(st.vehicle().named.at("flags")) & (1u << 1)) << "link-lost flag";
  ASSERT_TRUE(st.arm(true));
  EXPECT_TRUE(st.run_until([&] { return st.vehicle().armed(); }, 2.0));
}

TEST(StationSim, VehicleSilenceIsALinkLossAndItsReturnIsReported) {
  // A vehicle whose link dies: a transport that stops delivering for 5 s.
  struct Cut final : Transport {
    SimTransport inner{{}};
    bool cut = false;
    void send(const std::uint8_t* d, std::size_t n) override {
      if (!cut) inner.send(d, n);
    }
    std::vector<std::uint8_t> advance(double dt) override {
      std::vector<std::uint8_t> b = inner.advance(dt);
      if (cut) b.clear();
      return b;
    }
    double now_s() const override { return inner.now_s(); }
    bool real_time() const override { return false; }
    std::string describe() const override { return "cut"; }
  } t;
  Station st(t);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  st.take_events();
  t.cut = true;
  st.run_for(5.0);
  EXPECT_FALSE(st.link().connected);
  t.cut = false;
  st.run_for(2.0);
  EXPECT_TRUE(st.link().connected);
  const std::vector<std::string> e = st.take_events();
  ASSERT_GE(e.size(), 2u);
  EXPECT_EQ(e[0], "link lost");
  EXPECT_EQ(std::count(e.begin(), e.end(), "link back"), 1);
  EXPECT_EQ(st.link().link_losses, 1);
  EXPECT_GT(st.link().lost, 0u) << "the frames the cut swallowed show as sequence gaps";
}

TEST(StationSim, IdentificationExperimentMissionEndsInManual) {
  const std::string dir = temp_dir("exp");
  const Mission m = load_mission(write_mission(dir, R"(
[[step]]
action = "arm"
[[step]]
action = "experiment"
profile = "prbs"
axis = "yaw"
amplitude = 20
step_s = 0.5
duration_s = 20
seed = 7
[[step]]
action = "disarm"
)"));
  SimTransportOptions o;
  o.start.depth_m = 1.0;
  SimTransport t(o);
  Station st(t);
  TelemetryLog log(dir + "/log", true);
  st.set_log(&log);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  const MissionResult r = run_mission(st, m);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_NEAR(r.duration_s, 21.0, 3.0);
  log.close({});
  const sysid::IdData d = sysid::read_csv(log.csv_path(), {"u_yaw"}, "yaw_rad");
  int plus = 0, minus = 0;
  for (double u : d.u[0]) {
    if (std::abs(u - 20.0) < 1e-3) ++plus;
    if (std::abs(u + 20.0) < 1e-3) ++minus;
  }
  EXPECT_GT(plus, 40);
  EXPECT_GT(minus, 40);
}

TEST(StationFil, ScenarioOneMissionOnTheFirmware) {
  const std::string dir = temp_dir("fil1");
  const Mission m = load_mission(write_mission(dir, scenario_one));
  FilTransport t({});
  Station st(t);
  TelemetryLog log(dir + "/log", true);
  st.set_log(&log);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  const MissionResult r = run_mission(st, m);
  ASSERT_TRUE(r.completed) << r.failure;  // its wait_until: within 5 cm of 1.0 m by 25 s
  ASSERT_TRUE(st.read_all_params());
  EXPECT_FLOAT_EQ(st.vehicle().params.at("HV_KI"), 188.51f);
  EXPECT_EQ(st.link().crc_errors, 0u);
  EXPECT_EQ(t.resets(), 0);
  log.close({});
  const sysid::IdData d = sysid::read_csv(log.csv_path(), {"u_heave"}, "depth_m");
  EXPECT_NEAR(d.ts, 0.1, 1e-9);
  EXPECT_GT(d.y.size(), 240u);
}

// A simulated vehicle at the far end of a pseudo-terminal, as a USB serial adapter presents one,
// keeping real time on its own thread until destroyed (the adapter unplugged).
class PtyVehicle {
 public:
  PtyVehicle() {
    int slave = -1;
    char name[128];
    if (::openpty(&master_, &slave, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
    name_ = name;
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    slave_ = slave;  // kept open until the station has its own descriptor
    thread_ = std::thread([this] { run(); });
  }
  ~PtyVehicle() {
    stop_ = true;
    thread_.join();
    if (slave_ >= 0) ::close(slave_);
    ::close(master_);
  }
  const std::string& name() const { return name_; }
  void release_slave() {
    ::close(slave_);
    slave_ = -1;
  }

 private:
  void run() {
    SimTransport sim({});
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::uint8_t> pending;
    while (!stop_) {
      std::uint8_t buf[512];
      for (ssize_t n; (n = ::read(master_, buf, sizeof buf)) > 0;) sim.send(buf, static_cast<std::size_t>(n));
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::vector<std::uint8_t> out = sim.advance(std::max(0.0, wall - sim.now_s()));
      pending.insert(pending.end(), out.begin(), out.end());
      // The terminal's queue holds a few kB: until the station opens (or reopens) the port and
      // reads, writes fail with EAGAIN or are partial. Keep what did not fit, as an adapter's
      // buffer would, instead of giving up (which silenced the vehicle when a loaded machine was
      // slow to reopen) or dropping bytes mid-frame.
      while (!pending.empty()) {
        const ssize_t n = ::write(master_, pending.data(), pending.size());
        if (n <= 0) break;
        pending.erase(pending.begin(), pending.begin() + n);
      }
      if (pending.size() > (1u << 20)) pending.clear();  // nobody has read for minutes
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  int master_ = -1, slave_ = -1;
  std::string name_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(StationSerial, PseudoTerminalCarriesTheLinkAndALostPortIsReopened) {
  // The station opens a stable device name (as a udev symlink such as /dev/serial/by-id/...),
  // which points at the first adapter, then at its replacement.
  const std::string dir = temp_dir("pty");
  const std::string device = dir + "/ttyVEHICLE";
  auto first = std::make_unique<PtyVehicle>();
  fs::create_symlink(first->name(), device);
  SerialTransport port(device, 115200);
  first->release_slave();
  Station st(port);
  EXPECT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  EXPECT_TRUE(st.apply_param("HV_KP", 430.0f));
  st.param_request("HV_KP");
  EXPECT_TRUE(st.run_until([&] { return st.vehicle().params.count("HV_KP") != 0; }, 2.0));
  st.run_for(1.0);
  std::printf("pty link: %llu frames, latency %.1f ms mean, %.1f ms max over %llu replies\n",
              static_cast<unsigned long long>(st.link().frames), st.link().latency_mean_ms, st.link().latency_max_ms,
              static_cast<unsigned long long>(st.link().latency_samples));
  EXPECT_EQ(st.link().crc_errors, 0u);
  EXPECT_GT(st.link().frames, 40u);  // about 70 a second
  EXPECT_GT(st.link().latency_samples, 0u);
  // Unplugged: the port closes and, 3 s without a heartbeat, the link is lost.
  first.reset();
  st.run_for(4.0);
  EXPECT_FALSE(port.open());
  EXPECT_FALSE(st.link().connected);
  EXPECT_EQ(st.link().link_losses, 1);
  // Plugged back (a new pty behind the same name): reopened within a second, link back.
  PtyVehicle second;
  fs::remove(device);
  fs::create_symlink(second.name(), device);
  EXPECT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  EXPECT_TRUE(port.open());
  EXPECT_EQ(port.reopens(), 1);
  EXPECT_TRUE(st.apply_param("HV_KP", 440.0f)) << "a fresh vehicle answers";
  bool back = false;
  for (const std::string& e : st.take_events()) back = back || e == "link back";
  EXPECT_TRUE(back);
  EXPECT_THROW(SerialTransport("/nonexistent/tty", 115200), std::runtime_error);
  EXPECT_THROW(SerialTransport(device, 12345), std::runtime_error);
  EXPECT_THROW(SerialTransport(dir, 115200), std::runtime_error);  // a directory
}

TEST(Mission, BadFilesAreRefusedWithTheirLine) {
  const std::string dir = temp_dir("bad");
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"[[step]]\naction = \"fly\"\n", "mission.toml:1: unknown action 'fly'"},
      {"[[step]]\naction = \"mode\"\nmode = \"auto\"\n", "mode 'auto' is not one of"},
      {"[[step]]\naction = \"wait\"\nsecond = 3\n", "mission.toml:3: 'second' is not a key of action 'wait'"},
      {"[[step]]\naction = \"setpoint\"\n", "'setpoint' needs depth or yaw"},
      {"[[step]]\naction = \"setpoint\"\ndepth = nan\n", "'depth' must be a finite number"},
      {"[[step]]\naction = \"arm\"\nat = 5\n[[step]]\naction = \"disarm\"\nat = 2\n", "mission.toml:4: 'at' = 2 s comes before"},
      {"[[step]]\naction = \"gains\"\nheave = [1]\n", "'heave' must be [kp, ki]"},
      {"[[step]]\naction = \"gains\"\nheave = \"missing.json\"\n", "missing.json: cannot open for reading"},
      {"name = \"x\"\n", "no [[step]] in the mission"},
      {"[[step]\n", "mission.toml:1:"},
      {"speed = 3\n[[step]]\naction = \"arm\"\n", "mission.toml:1: unknown key 'speed'"},
  };
  for (const Case& c : cases) {
    const std::string path = write_mission(dir, c.text);
    try {
      load_mission(path);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  // A missing file: no line to give.
  try {
    load_mission(dir + "/none.toml");
    ADD_FAILURE() << "a missing mission was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), (dir + "/none.toml: cannot open for reading").c_str());
  }
  try {
    load_mission(dir);
    ADD_FAILURE() << "a directory was read as a mission";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a file");
  }
}

// Spans of time in seconds end in _s (wait's duration_s, the timeouts' timeout_s and
// turn_timeout_s); the old names still read, each with a warning naming its line and the new
// name, and giving both is refused.
TEST(Mission, DeprecatedKeyNamesStillReadWithAWarning) {
  const std::string dir = temp_dir("deprecated");
  const Mission m = load_mission(write_mission(dir, R"([[step]]
action = "wait"
seconds = 2.5
[[step]]
action = "wait_until"
depth = 1.0
timeout = 7
[[step]]
action = "leg"
heading_deg = 90
duration_s = 5
turn_timeout = 12
[[step]]
action = "profile"
from = 0.5
to = 1.0
timeout = 9
[[step]]
action = "wait"
duration_s = 1.5
)"));
  ASSERT_EQ(m.steps.size(), 5u);
  EXPECT_EQ(m.steps[0].duration_s, 2.5);
  EXPECT_EQ(m.steps[1].timeout_s, 7.0);
  EXPECT_EQ(m.steps[2].turn_timeout_s, 12.0);
  EXPECT_EQ(m.steps[3].timeout_s, 9.0);
  EXPECT_EQ(m.steps[4].duration_s, 1.5);
  ASSERT_EQ(m.warnings.size(), 4u);
  EXPECT_EQ(m.warnings[0], dir + "/mission.toml:3: 'seconds' is deprecated in action 'wait': use 'duration_s'");
  EXPECT_EQ(m.warnings[1], dir + "/mission.toml:7: 'timeout' is deprecated in action 'wait_until': use 'timeout_s'");
  EXPECT_EQ(m.warnings[2], dir + "/mission.toml:12: 'turn_timeout' is deprecated in action 'leg': use 'turn_timeout_s'");
  EXPECT_EQ(m.warnings[3], dir + "/mission.toml:17: 'timeout' is deprecated in action 'profile': use 'timeout_s'");
  // The new names: no warning; both names: refused; an old name elsewhere is just unknown.
  EXPECT_TRUE(load_mission(write_mission(dir, "[[step]]\naction = \"wait\"\nduration_s = 1\n")).warnings.empty());
  const std::pair<const char*, const char*> refused[] = {
      {"[[step]]\naction = \"wait\"\nseconds = 1\nduration_s = 1\n", "'seconds' and 'duration_s' are one key"},
      {"[[step]]\naction = \"wait\"\nseconds = -1\n", "'wait' needs duration_s >= 0"},
      {"[[step]]\naction = \"wait\"\nseconds = \"x\"\n", "mission.toml:3: 'seconds' must be a finite number"},
      {"[[step]]\naction = \"wait\"\ntimeout = 1\n", "mission.toml:3: 'timeout' is not a key of action 'wait'"},
  };
  for (const auto& [text, message] : refused) {
    try {
      load_mission(write_mission(dir, text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// Every shipped mission loads without a warning.
TEST(Mission, ShippedMissionsUseTheCurrentKeyNames) {
  for (const auto& e : fs::directory_iterator(MICROROV_SOURCE_DIR "/data/missions")) {
    if (e.path().extension() != ".toml") continue;
    const Mission m = load_mission(e.path().string());
    EXPECT_TRUE(m.warnings.empty()) << e.path() << ": " << (m.warnings.empty() ? "" : m.warnings[0]);
  }
}

TEST(Mission, AStepTheVehicleRefusesStopsTheMissionThere) {
  const std::string dir = temp_dir("refuse");
  // Depth hold without arming first: DO_SET_MODE is DENIED.
  const Mission m = load_mission(write_mission(dir, "[[step]]\naction = \"mode\"\nmode = \"depth_hold\"\n[[step]]\naction = \"arm\"\n"));
  SimTransport t({});
  Station st(t);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  const MissionResult r = run_mission(st, m);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.steps_done, 0u);
  EXPECT_NE(r.failure.find("mission.toml:1: step 'mode'"), std::string::npos) << r.failure;
  EXPECT_FALSE(st.vehicle().armed());
}

}  // namespace
}  // namespace microrov::station

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include "microrov/station/udp_relay.hpp"

namespace microrov::station {
namespace {

// A second MAVLink tool on UDP (as QGroundControl on 14550): it sees the vehicle's frames and
// its own commands reach the vehicle through the relay.
TEST(StationUdp, RelayShowsTheVehicleToAnotherToolAndCarriesItsCommands) {
  sockaddr_in a{};
  const int tool = udp_socket(a);
  ASSERT_GE(tool, 0);
  UdpRelay relay("127.0.0.1:" + std::to_string(ntohs(a.sin_port)));
  SimTransport t({});
  Station st(t);
  st.set_forward([&](const std::uint8_t* f, std::size_t n) { relay.send(f, n); });
  st.set_on_step([&] {
    const std::vector<std::uint8_t> in = relay.receive();
    if (!in.empty()) st.relay_to_vehicle(in.data(), in.size());
  });
  link::Decoder d;
  std::map<std::uint32_t, int> seen;
  std::optional<link::CommandAck> ack;
  sockaddr_in from{};
  auto drain = [&] {
    std::uint8_t buf[2048];
    socklen_t fl = sizeof from;
    for (ssize_t r; (r = ::recvfrom(tool, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &fl)) > 0;) {
      d.push(buf, static_cast<std::size_t>(r), [&](const link::Frame& f) {
        ++seen[f.msgid()];
        link::CommandAck c;
        if (link::decode(f, c)) ack = c;
      });
    }
  };
  st.run_for(2.0);
  drain();
  EXPECT_GE(seen[link::Heartbeat::id], 2);
  EXPECT_GE(seen[link::Attitude::id], 15);
  EXPECT_EQ(seen.count(link::ParamSet::id), 0u);  // only the vehicle's frames go out
  // The tool arms the vehicle, as QGroundControl would, from its own system id.
  const std::vector<std::uint8_t> arm = arm_frame(250);
  ASSERT_EQ(::sendto(tool, arm.data(), arm.size(), 0, reinterpret_cast<sockaddr*>(&from), sizeof from),
            static_cast<ssize_t>(arm.size()));
  st.run_for(1.5);
  drain();
  ASSERT_TRUE(ack.has_value());
  EXPECT_EQ(ack->result, link::mav_result_accepted);
  EXPECT_TRUE(st.vehicle().armed());
  EXPECT_EQ(st.link().crc_errors, 0u);
  ::close(tool);
  EXPECT_THROW(UdpRelay("localhost:x"), std::invalid_argument);
  EXPECT_THROW(UdpRelay("myhost:14550"), std::invalid_argument);
  EXPECT_THROW(UdpRelay("70000"), std::invalid_argument);
}

}  // namespace
}  // namespace microrov::station
