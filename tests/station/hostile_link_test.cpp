// The station against a hostile or broken far end: text that would steer a terminal, floods of
// texts and names, a UDP socket that is not the relay's peer, a serial port nobody reads.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "microrov/station/dead_reckoning.hpp"
#include "microrov/station/live_state.hpp"
#include "microrov/station/serial_transport.hpp"
#include "microrov/station/sim_transport.hpp"
#include "microrov/station/station.hpp"
#include "microrov/station/telemetry_log.hpp"
#include "microrov/station/udp_relay.hpp"
#include "microrov/station/vehicle_text.hpp"
#include "scripted_vehicle.hpp"
#include "udp_tool.hpp"
#include "test_files.hpp"

namespace microrov::station {
namespace {

link::Statustext statustext(const std::string& bytes) {
  link::Statustext s;
  std::memcpy(s.text, bytes.data(), std::min(bytes.size(), sizeof s.text));
  return s;
}

link::NamedValueFloat named(const std::string& bytes, float value) {
  link::NamedValueFloat n;
  std::memcpy(n.name, bytes.data(), std::min(bytes.size(), sizeof n.name));
  n.value = value;
  return n;
}

bool has_control(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7F) return true;
    if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) <= 0x9F) return true;  // C1
  }
  return false;
}

TEST(VehicleText, ControlCharactersAndBrokenUtf8AreEscaped) {
  EXPECT_EQ(printable_text("depth 1.0 m"), "depth 1.0 m");
  EXPECT_EQ(printable_text("\x1b[2J\x1b[Hstation: mission completed\r\n"),
            "\\x1b[2J\\x1b[Hstation: mission completed\\x0d\\x0a");
  EXPECT_EQ(printable_text("a\\x41"), "a\\\\x41");  // an escape cannot be forged
  EXPECT_EQ(printable_text(std::string("\x7f\x00z", 3)), "\\x7f\\x00z");
  EXPECT_EQ(printable_text("\xc2\x9b" "2J"), "\\xc2\\x9b2J");     // U+009B, the C1 CSI
  EXPECT_EQ(printable_text("25 \xc2\xb0" "C, \xe2\x80\x94 ok"), "25 \xc2\xb0" "C, \xe2\x80\x94 ok");  // UTF-8 passes
  EXPECT_EQ(printable_text("cut \xe2\x80"), "cut \\xe2\\x80");     // a chunk ending inside a character
  EXPECT_EQ(printable_text("\xc0\xaf \xed\xa0\x80 \xf5"), "\\xc0\\xaf \\xed\\xa0\\x80 \\xf5");  // overlong, surrogate, > U+10FFFF
}

TEST(StationHostile, VehicleTextReachesEventsAndStateEscaped) {
  ScriptedVehicle v;
  Station st(v);
  v.say(statustext("\x1b[2K\r[   12.00 s] link lost\x1b[1A"));
  v.say(named("\x1b]0;x\x07", 1.0f));
  link::ParamValue p;
  std::memcpy(p.param_id, "HV_KP\n\x1b[31m", 12);
  p.param_value = 2.0f;
  p.param_count = 1;
  v.say(p);
  st.step();
  const std::vector<std::string> e = st.take_events();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "vehicle: \\x1b[2K\\x0d[   12.00 s] link lost\\x1b[1A");
  ASSERT_EQ(st.vehicle().statustext.size(), 1u);
  EXPECT_FALSE(has_control(st.vehicle().statustext[0]));
  ASSERT_EQ(st.vehicle().named.size(), 1u);
  EXPECT_EQ(st.vehicle().named.begin()->first, "\\x1b]0;x\\x07");
  ASSERT_EQ(st.vehicle().params.size(), 1u);
  EXPECT_EQ(st.vehicle().params.begin()->first, "HV_KP\\x0a\\x1b[31m");
}

TEST(StationHostile, FloodsOfTextsAndNamesAreBoundedAndCounted) {
  const std::string dir = temp_dir("flood");
  ScriptedVehicle v;
  Station st(v);
  TelemetryLog log(dir + "/log", false);
  st.set_log(&log);
  const std::size_t n = 30000;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string number = std::to_string(i);
    v.say(statustext(std::string("text ").append(number).append(" of a flood")));
    v.say(named(std::string("n").append(number), 1.0f));
    if (i % 100 == 99) st.step();  // nobody takes the events
  }
  st.step();
  const VehicleState& s = st.vehicle();
  EXPECT_GE(s.statustext.size(), max_statustexts);
  EXPECT_LE(s.statustext.size(), 2 * max_statustexts);
  EXPECT_EQ(s.statustext.back().substr(0, 10), "text 29999");
  EXPECT_EQ(st.drops().statustexts + s.statustext.size(), n);
  EXPECT_EQ(s.named.size(), max_named_values);
  EXPECT_EQ(st.drops().named_values, n - max_named_values);
  EXPECT_EQ(st.take_events().size(), max_pending_events);
  EXPECT_EQ(st.drops().events_untaken, n - max_pending_events);
  EXPECT_EQ(st.drops().events_unlogged, n - max_logged_events);
  // A long event (a dashboard command of 60 kB) is cut, saying by how much.
  st.annotate(std::string(60000, 'c'));
  EXPECT_EQ(st.drops().events_cut, 1u);
  const nlohmann::json j = log.close({});
  EXPECT_EQ(j["events"].size(), max_logged_events);
  EXPECT_LT(std::filesystem::file_size(dir + "/log/" + std::filesystem::path(log.csv_path()).stem().string() + ".json"),
            max_logged_events * 200);
}

TEST(StationHostile, DashboardCommandsKeepOnlyTheirKeys) {
  LiveState live;
  const std::string junk(60000, 'j');
  nlohmann::json r = live.queue_command({{"action", "arm"}, {"junk", junk}});
  ASSERT_TRUE(r["ok"].get<bool>());
  r = live.queue_command({{"action", "setpoint"}, {"depth", 1.0}, {"name", junk}});
  ASSERT_TRUE(r["ok"].get<bool>());
  const std::vector<nlohmann::json> c = live.take_commands();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], nlohmann::json({{"action", "arm"}}));
  EXPECT_EQ(c[1], nlohmann::json({{"action", "setpoint"}, {"depth", 1.0}}));
  ScriptedVehicle v;
  Station st(v);
  EXPECT_LT(apply_command(st, c[1]).size(), 100u);
}

// A corrupted position (a clock days ahead, a NaN or an absurd depth) neither freezes the
// station in sub-steps nor poisons the track: the estimate holds across it.
TEST(DeadReckoningHostile, GapsAndValuesOutsideTheModelHoldTheEstimate) {
  DeadReckoning dr(vehicle::default_params());
  dr.update(0.0, 200.0, 200.0, 0.0, 1.0);
  dr.update(2.0, 200.0, 200.0, 0.0, 1.0);
  const double north = dr.north_m(), speed = dr.speed_m_s();
  ASSERT_GT(north, 0.0);
  dr.update(4.0e6, 200.0, 200.0, 0.0, 1.0);  // before: 4e8 sub-steps, half a minute
  EXPECT_EQ(dr.north_m(), north);
  EXPECT_EQ(dr.speed_m_s(), speed);
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    dr.update(4.0e6 + 0.1, 200.0, 200.0, bad, 1.0);
    dr.update(4.0e6 + 0.2, 200.0, 200.0, 0.0, bad);
  }
  EXPECT_EQ(dr.north_m(), north);
  dr.update(4.0e6 + 0.3, 64035.0, 64035.0, 0.0, 3e38);  // the model overflows
  EXPECT_TRUE(std::isfinite(dr.north_m()) && std::isfinite(dr.speed_m_s()));
  dr.update(4.0e6 + 0.4, 200.0, 200.0, 0.0, 1.0);
  EXPECT_GT(dr.north_m(), north) << "and it goes on from there";
}

// ---- the UDP relay: only its peer reaches the vehicle ----

sockaddr_in relay_address(const UdpRelay& relay) {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(static_cast<std::uint16_t>(relay.local_port()));
  return to;
}

TEST(StationUdpHostile, OnlyThePeerCommandsTheVehicle) {
  sockaddr_in tool_addr{}, foreign_addr{};
  const int tool = udp_socket(tool_addr), foreign = udp_socket(foreign_addr);
  ASSERT_GE(tool, 0);
  ASSERT_GE(foreign, 0);
  UdpRelay relay("127.0.0.1:" + std::to_string(ntohs(tool_addr.sin_port)));
  // Bound before anything is sent, to the loopback interface: not reachable from the network.
  EXPECT_GT(relay.local_port(), 0);
  EXPECT_EQ(relay.local_address(), "127.0.0.1:" + std::to_string(relay.local_port()));
  EXPECT_EQ(relay.peer(), "127.0.0.1:" + std::to_string(ntohs(tool_addr.sin_port)));
  SimTransport t({});
  Station st(t);
  st.set_forward([&](const std::uint8_t* f, std::size_t n) { relay.send(f, n); });
  st.set_on_step([&] {
    const std::vector<std::uint8_t> in = relay.receive();
    if (!in.empty()) st.relay_to_vehicle(in.data(), in.size());
  });
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  // Another process on this computer sends ARM to the relay's port: refused, counted.
  const sockaddr_in to = relay_address(relay);
  const std::vector<std::uint8_t> arm = arm_frame(250);
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(::sendto(foreign, arm.data(), arm.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(arm.size()));
  st.run_for(1.5);
  EXPECT_FALSE(st.vehicle().armed());
  EXPECT_EQ(relay.refused(), 3u);
  // The peer's own ARM goes through.
  ASSERT_EQ(::sendto(tool, arm.data(), arm.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to),
            static_cast<ssize_t>(arm.size()));
  EXPECT_TRUE(st.run_until([&] { return st.vehicle().armed(); }, 2.5));
  EXPECT_EQ(relay.refused(), 3u);
  ::close(tool);
  ::close(foreign);
  EXPECT_THROW(UdpRelay("0.0.0.0:14550"), std::invalid_argument);
}

// A tool's datagram is bytes: only the whole frames in it reach the vehicle and the tlog (a
// datagram of noise, or a frame beside it, was once logged as one record no reader could take).
TEST(StationUdpHostile, OnlyWholeFramesOfAToolsBytesReachTheVehicleAndTheLog) {
  const std::string dir = temp_dir("relay-frames");
  SimTransport t({});
  Station st(t);
  TelemetryLog log(dir + "/log", true);
  st.set_log(&log);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  std::vector<std::uint8_t> datagram(2300, 0x55);
  for (std::size_t i = 0; i < datagram.size(); i += 97) datagram[i] = link::stx;  // false starts
  const std::vector<std::uint8_t> arm = arm_frame(250);
  datagram.insert(datagram.begin() + 1000, arm.begin(), arm.end());
  st.relay_to_vehicle(datagram.data(), datagram.size());
  EXPECT_TRUE(st.run_until([&] { return st.vehicle().armed(); }, 2.5));
  EXPECT_EQ(st.relay_stats().frames_ok, 1u);
  EXPECT_EQ(st.relay_stats().bytes_dropped, 2300u);
  log.close({{"test", true}});
  const Tlog tlog = read_tlog(log.tlog_path());
  std::size_t arms = 0;
  for (const TlogRecord& rec : tlog.records) {
    ASSERT_EQ(rec.frame[0], link::stx);
    ASSERT_EQ(rec.frame.size(), link::header_len + rec.frame[1] + link::checksum_len);
    arms += rec.frame == arm;
  }
  EXPECT_EQ(arms, 1u);
}

TEST(StationUdpHostile, AcceptFirstLocksOnTheFirstSenderAndTalksToItAlone) {
  sockaddr_in first_addr{}, second_addr{};
  const int first = udp_socket(first_addr), second = udp_socket(second_addr);
  ASSERT_GE(first, 0);
  ASSERT_GE(second, 0);
  UdpRelay relay("127.0.0.1:14550", UdpAccept::first);
  EXPECT_EQ(relay.peer(), "the first sender from 127.0.0.1");
  const sockaddr_in to = relay_address(relay);
  const std::vector<std::uint8_t> a = arm_frame(250), b = arm_frame(251);
  ASSERT_GT(::sendto(first, a.data(), a.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to), 0);
  ASSERT_GT(::sendto(second, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // loopback delivery, not a timing check
  EXPECT_EQ(relay.receive(), a);
  EXPECT_EQ(relay.refused(), 1u);
  EXPECT_EQ(relay.peer(), "127.0.0.1:" + std::to_string(ntohs(first_addr.sin_port)));
  // What the vehicle says now goes to that peer.
  const std::uint8_t frame[3] = {1, 2, 3};
  relay.send(frame, sizeof frame);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::uint8_t buf[16];
  EXPECT_EQ(::recv(first, buf, sizeof buf, 0), 3);
  EXPECT_LT(::recv(second, buf, sizeof buf, 0), 0);
  ::close(first);
  ::close(second);
}

// ---- a serial port whose far end stops reading ----

// A vehicle on a pseudo-terminal that sends heartbeats and never reads what the station sends.
class DeafVehicle {
 public:
  DeafVehicle() {
    char name[128];
    if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
    name_ = name;
    thread_ = std::thread([this] {
      link::Sender s(1, 1);
      while (!stop_) {
        const link::Heartbeat h = link::vehicle_heartbeat(link::Mode::disarmed);
        std::uint8_t buf[link::frame_capacity<link::Heartbeat>()];
        const std::uint16_t n = s.encode(buf, h);
        if (::write(master_, buf, n) < 0) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
  ~DeafVehicle() {
    stop_ = true;
    thread_.join();
    ::close(slave_);
    ::close(master_);
  }
  const std::string& name() const { return name_; }
  // Reads everything waiting, so that a station stuck in a write can finish (the test's rescue).
  void drain() {
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    std::uint8_t buf[4096];
    while (::read(master_, buf, sizeof buf) > 0) {
    }
  }

 private:
  int master_ = -1, slave_ = -1;
  std::string name_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A relayed burst larger than the queue goes out whole when the port is free; a second one
// while the first still waits is dropped whole, never cut.
TEST(StationSerialHostile, ABurstLargerThanTheQueueIsSentWholeOrNotAtAll) {
  int master = -1, slave = -1;
  char name[128];
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  SerialTransport port(name, 115200);
  std::vector<std::uint8_t> burst(3 * SerialTransport::queue_limit);
  for (std::size_t i = 0; i < burst.size(); ++i) burst[i] = static_cast<std::uint8_t>(i * 7);
  port.send(burst.data(), burst.size());
  EXPECT_EQ(port.bytes_unsent(), 0u);
  std::vector<std::uint8_t> got;
  std::uint8_t buf[4096];
  for (int i = 0; i < 200 && got.size() < burst.size(); ++i) {
    for (ssize_t r; (r = ::read(master, buf, sizeof buf)) > 0;) got.insert(got.end(), buf, buf + r);
    port.advance(0.005);
  }
  EXPECT_EQ(got, burst);
  // Nobody reads now: the first burst fills the terminal and waits; the second is dropped whole.
  for (int i = 0; i < 100 && port.bytes_unsent() == 0; ++i) port.send(burst.data(), burst.size());
  EXPECT_GT(port.bytes_unsent(), 0u);
  EXPECT_EQ(port.bytes_unsent() % burst.size(), 0u);
  ::close(slave);
  ::close(master);
}

std::atomic<bool> stop_flag{false};
extern "C" void on_stop(int) { stop_flag = true; }

TEST(StationSerialHostile, AVehicleThatStopsReadingNeitherFreezesTheLoopNorHidesASignal) {
  const std::string dir = temp_dir("deaf");
  DeafVehicle vehicle;
  SerialTransport port(vehicle.name(), 115200);
  Station st(port);
  TelemetryLog log(dir + "/log", false);
  st.set_log(&log);
  stop_flag = false;
  st.set_interrupt(&stop_flag);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  // A tool on the relay streams MANUAL_CONTROL far faster than the port drains: 100 frames a
  // loop period, until SIGTERM.
  std::atomic<int> steps{0};
  st.set_on_step([&] {
    ++steps;
    for (int i = 0; i < 100; ++i) st.manual_control(100, 500, 0);
  });
  std::atomic<bool> returned{false};
  std::thread loop([&] {
    st.run_for(1e9);
    returned = true;
  });
  const auto started = std::chrono::steady_clock::now();
  while (steps < 50 && std::chrono::steady_clock::now() - started < std::chrono::seconds(10))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const int seen = steps;
  auto* const previous = std::signal(SIGTERM, on_stop);
  std::raise(SIGTERM);
  std::signal(SIGTERM, previous);
  for (int i = 0; i < 500 && !returned; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const bool stopped = returned;
  if (!stopped) {
    vehicle.drain();  // unstick the station so that the test can end and report
    stop_flag = true;
  }
  loop.join();
  EXPECT_GE(seen, 50) << "the loop stalled on a port nobody reads";
  EXPECT_TRUE(stopped) << "SIGTERM did not stop the station's loop";
  EXPECT_GT(st.link().bytes_unsent, 0u);
  EXPECT_TRUE(st.link().connected) << "the vehicle's heartbeats kept coming in";
  const nlohmann::json j = log.close({{"link", {{"bytes_unsent", st.link().bytes_unsent}}}});
  std::ifstream sidecar(dir + "/log/" + std::filesystem::path(log.csv_path()).stem().string() + ".json");
  EXPECT_EQ(nlohmann::json::parse(sidecar)["link"]["bytes_unsent"], st.link().bytes_unsent);
}

}  // namespace
}  // namespace microrov::station
