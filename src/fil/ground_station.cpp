#include "microrov/fil/ground_station.hpp"

namespace microrov::fil {

namespace {
constexpr std::uint8_t vehicle_sysid = 1, vehicle_compid = 1;
constexpr std::uint8_t mav_type_gcs = 6, mav_autopilot_invalid = 8;

template <std::size_t N>
std::string text_of(const char (&s)[N]) {
  char buf[N + 1];
  const std::size_t n = link::copy_text(buf, sizeof buf, s);
  return std::string(buf, n);
}
}  // namespace

template <typename Msg>
void GroundStation::send(const Msg& m) {
  std::uint8_t buf[link::frame_capacity<Msg>()];
  const std::uint16_t n = sender_.encode(buf, m);
  uart_.send(buf, n);
}

void GroundStation::heartbeat() {
  link::Heartbeat h;
  h.type = mav_type_gcs;
  h.autopilot = mav_autopilot_invalid;
  h.system_status = link::mav_state_active;
  send(h);
}

void GroundStation::param_set(const std::string& id, float value) {
  link::ParamSet p;
  p.param_value = value;
  p.target_system = vehicle_sysid;
  p.target_component = vehicle_compid;
  link::set_text(p.param_id, id.c_str());
  send(p);
}

void GroundStation::param_request(const std::string& id) {
  link::ParamRequestRead r;
  r.target_system = vehicle_sysid;
  r.target_component = vehicle_compid;
  link::set_text(r.param_id, id.c_str());
  send(r);
}

void GroundStation::command(std::uint16_t cmd, float p1, float p2, float p3, float p4) {
  link::CommandLong c;
  c.command = cmd;
  c.param[0] = p1;
  c.param[1] = p2;
  c.param[2] = p3;
  c.param[3] = p4;
  c.target_system = vehicle_sysid;
  c.target_component = vehicle_compid;
  send(c);
}

void GroundStation::setpoint(float depth_m, float yaw_rad, std::uint32_t time_boot_ms) {
  send(link::depth_yaw_target(depth_m, yaw_rad, vehicle_sysid, vehicle_compid, time_boot_ms));
}

void GroundStation::manual(std::int16_t z, std::int16_t r) {
  link::ManualControl m;
  m.z = z;
  m.r = r;
  m.target = vehicle_sysid;
  send(m);
}

void GroundStation::poll() {
  const std::vector<std::uint8_t> bytes = uart_.receive();
  decoder_.push(bytes.data(), bytes.size(), [this](const link::Frame& f) {
    ++view_.frames;
    if (f.sysid() != vehicle_sysid) return;
    link::Heartbeat hb;
    link::Attitude att;
    link::LocalPositionNed pos;
    link::ServoOutputRaw servo;
    link::NamedValueFloat nv;
    link::ParamValue pv;
    link::CommandAck ack;
    link::Statustext st;
    if (link::decode(f, hb)) {
      view_.heartbeat = hb;
      ++view_.heartbeats;
    } else if (link::decode(f, att)) {
      view_.attitude = att;
    } else if (link::decode(f, pos)) {
      view_.position = pos;
    } else if (link::decode(f, servo)) {
      view_.servo = servo;
    } else if (link::decode(f, nv)) {
      view_.named[text_of(nv.name)] = nv.value;
    } else if (link::decode(f, pv)) {
      view_.params[text_of(pv.param_id)] = pv.param_value;
    } else if (link::decode(f, ack)) {
      view_.acks.push_back(ack);
    } else if (link::decode(f, st)) {
      view_.statustext.push_back(text_of(st.text));
    }
  });
}

}  // namespace microrov::fil
