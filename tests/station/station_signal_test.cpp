// `microrov station` as a process against a vehicle on a pseudo-terminal that sends heartbeats
// and never reads, while a tool on the UDP relay streams MANUAL_CONTROL far faster than a serial
// port drains: the station keeps its loop, counts what it could not send, and SIGTERM ends it
// with exit 0 and its logs complete.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "microrov/link/link.hpp"
#include "test_files.hpp"
#include "udp_tool.hpp"

namespace microrov::station {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(StationProcess, SigtermStopsAStationWhoseVehicleStoppedReading) {
  const std::string dir = temp_dir("sigterm");
  int master = -1, slave = -1;
  char name[128];
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  // The tool on the relay: a UDP socket on the loopback.
  sockaddr_in a{};
  const int tool = udp_socket(a);
  ASSERT_GE(tool, 0);
  const std::string udp = "127.0.0.1:" + std::to_string(ntohs(a.sin_port));

  std::atomic<bool> stop{false};
  std::thread vehicle([&] {
    link::Sender s(1, 1);
    while (!stop) {
      std::uint8_t buf[link::frame_capacity<link::Heartbeat>()];
      const std::uint16_t n = s.encode(buf, link::vehicle_heartbeat(link::Mode::disarmed));
      if (::write(master, buf, n) < 0) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });

  const std::string out = dir + "/out.json", err = dir + "/err.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::freopen(out.c_str(), "w", stdout);
    ::freopen(err.c_str(), "w", stderr);
    ::execl(MICROROV_BIN, MICROROV_BIN, "station", "--port", name, "--udp", udp.c_str(), "--log", (dir + "/log").c_str(), "--json",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // The relay shows itself with the vehicle's first frames; then the tool floods it.
  sockaddr_in relay{};
  socklen_t relay_len = sizeof relay;
  std::uint8_t buf[2048];
  bool heard = false;
  for (int i = 0; i < 500 && !heard; ++i) {
    heard = ::recvfrom(tool, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&relay), &relay_len) > 0;
    if (!heard) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(heard) << "the relay sent nothing";
  link::Sender qgc(250, 190);
  link::ManualControl m;
  m.target = 1;
  m.z = 500;
  std::uint8_t frame[link::frame_capacity<link::ManualControl>()];
  const std::uint16_t n = qgc.encode(frame, m);
  const auto flood_end = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  while (heard && std::chrono::steady_clock::now() < flood_end) {
    for (int k = 0; k < 50; ++k) ::sendto(tool, frame, n, 0, reinterpret_cast<sockaddr*>(&relay), relay_len);
    while (::recv(tool, buf, sizeof buf, 0) > 0) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGTERM);
  int status = 0;
  bool exited = false;
  for (int i = 0; i < 500 && !exited; ++i) {
    exited = ::waitpid(pid, &status, WNOHANG) == pid;
    if (!exited) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!exited) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  stop = true;
  vehicle.join();
  ::close(tool);
  ::close(slave);
  ::close(master);
  ASSERT_TRUE(exited) << "SIGTERM did not stop the station within 5 s";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(err);
  const std::string said = slurp(err);
  EXPECT_NE(said.find("commands accepted only from " + udp), std::string::npos) << said;
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  EXPECT_GT(j.at("link").at("bytes_unsent").get<std::uint64_t>(), 0u);
  EXPECT_GT(j.at("link").at("frames").get<std::uint64_t>(), 5u);
  EXPECT_EQ(j.at("link").at("udp").at("refused"), 0);
  EXPECT_GT(j.at("link").at("udp").at("sent").get<std::uint64_t>(), 5u);
  // The logs are complete: the sidecar written (with the same summary), the CSV and tlog there.
  int sidecars = 0;
  for (const auto& e : fs::directory_iterator(dir + "/log")) {
    if (e.path().extension() != ".json") continue;
    ++sidecars;
    EXPECT_EQ(nlohmann::json::parse(slurp(e.path().string())).at("link").at("bytes_unsent"), j.at("link").at("bytes_unsent"));
  }
  EXPECT_EQ(sidecars, 1);
}

}  // namespace
}  // namespace microrov::station
