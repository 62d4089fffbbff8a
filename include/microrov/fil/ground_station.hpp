// The ground station's side of the MAVLink link, scripted: sends station frames (sysid 255,
// compid 190) through the UART bridge and keeps the latest of what the vehicle reports.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "microrov/fil/uart_bridge.hpp"
#include "microrov/link/link.hpp"

namespace microrov::fil {

struct VehicleView {
  std::optional<link::Heartbeat> heartbeat;
  std::uint64_t heartbeats = 0;
  std::optional<link::Attitude> attitude;
  std::optional<link::LocalPositionNed> position;
  std::optional<link::ServoOutputRaw> servo;
  std::map<std::string, float> named;   // NAMED_VALUE_FLOAT by name
  std::map<std::string, float> params;  // PARAM_VALUE by id
  std::vector<link::CommandAck> acks;
  std::vector<std::string> statustext;
  std::uint64_t frames = 0;
};

class GroundStation {
 public:
  explicit GroundStation(UartBridge& uart) : uart_(uart) {}

  void heartbeat();
  void param_set(const std::string& id, float value);
  void param_request(const std::string& id);
  void command(std::uint16_t cmd, float p1 = 0, float p2 = 0, float p3 = 0, float p4 = 0);
  void arm(bool on) { command(link::mav_cmd_component_arm_disarm, on ? 1.0f : 0.0f); }
  void set_mode(link::Mode m) { command(link::mav_cmd_do_set_mode, 1.0f, static_cast<float>(m)); }
  void setpoint(float depth_m, float yaw_rad, std::uint32_t time_boot_ms);
  void manual(std::int16_t z, std::int16_t r);
  void raw(const std::vector<std::uint8_t>& bytes) { uart_.send(bytes); }

  // Decodes what the vehicle sent since the last call.
  void poll();
  const VehicleView& view() const { return view_; }
  VehicleView& view() { return view_; }
  const link::DecoderStats& decoder_stats() const { return decoder_.stats(); }

 private:
  template <typename Msg>
  void send(const Msg& m);

  UartBridge& uart_;
  link::Sender sender_{255, 190};
  link::Decoder decoder_;
  VehicleView view_;
};

}  // namespace microrov::fil
