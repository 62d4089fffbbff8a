// Compiled as C++14 without exceptions, RTTI or the hosted library — and by avr-g++ for the
// ATmega328P (see CMakeLists.txt): the link code must build the way the firmware builds it.
// Laid out like the firmware will use it — one decoder whose handler dispatches on the message
// id, one transmit buffer — and every message of the subset goes out and back in, so the AVR
// object's size is the cost of the whole subset.
#include "microrov/link/link.hpp"

namespace {

namespace link = microrov::link;

struct Inbox {
  link::Heartbeat heartbeat;
  link::ParamRequestRead param_request_read;
  link::ParamRequestList param_request_list;
  link::ParamValue param_value;
  link::ParamSet param_set;
  link::ScaledPressure scaled_pressure;
  link::Attitude attitude;
  link::LocalPositionNed local_position_ned;
  link::ServoOutputRaw servo_output_raw;
  link::ManualControl manual_control;
  link::CommandLong command_long;
  link::CommandAck command_ack;
  link::SetPositionTargetLocalNed set_position_target;
  link::NamedValueFloat named_value_float;
  link::Statustext statustext;
  unsigned received = 0;
};

link::Sender tx(1, 1);
link::Decoder rx;
link::LinkStats<1> stats;
Inbox inbox;
uint8_t tx_buf[link::frame_capacity<link::Statustext>()];  // the longest message of the subset

template <typename Msg>
void unpack(Msg& m, const link::Frame& f) {
  m.unpack(f.payload(), f.payload_len());
}

void dispatch(const link::Frame& f) {
  stats.record(f);
  ++inbox.received;
  switch (f.msgid()) {
    case link::Heartbeat::id: unpack(inbox.heartbeat, f); break;
    case link::ParamRequestRead::id: unpack(inbox.param_request_read, f); break;
    case link::ParamRequestList::id: unpack(inbox.param_request_list, f); break;
    case link::ParamValue::id: unpack(inbox.param_value, f); break;
    case link::ParamSet::id: unpack(inbox.param_set, f); break;
    case link::ScaledPressure::id: unpack(inbox.scaled_pressure, f); break;
    case link::Attitude::id: unpack(inbox.attitude, f); break;
    case link::LocalPositionNed::id: unpack(inbox.local_position_ned, f); break;
    case link::ServoOutputRaw::id: unpack(inbox.servo_output_raw, f); break;
    case link::ManualControl::id: unpack(inbox.manual_control, f); break;
    case link::CommandLong::id: unpack(inbox.command_long, f); break;
    case link::CommandAck::id: unpack(inbox.command_ack, f); break;
    case link::SetPositionTargetLocalNed::id: unpack(inbox.set_position_target, f); break;
    case link::NamedValueFloat::id: unpack(inbox.named_value_float, f); break;
    case link::Statustext::id: unpack(inbox.statustext, f); break;
    default: break;
  }
}

// The UART receive path, byte by byte.
void receive(uint16_t n) {
  for (uint16_t i = 0; i < n; ++i) rx.push(tx_buf[i], dispatch);
}

template <typename Msg>
void loop_back(const Msg& m) {
  receive(tx.encode(tx_buf, m));
}

}  // namespace

unsigned microrov_link_freestanding_round_trips(float depth, float yaw) {
  loop_back(link::vehicle_heartbeat(link::Mode::depth_heading_hold));
  link::ParamRequestRead prr;
  link::set_text(prr.param_id, "DEPTH_KP");
  loop_back(prr);
  loop_back(link::ParamRequestList{});
  link::ParamValue pv;
  link::set_text(pv.param_id, "DEPTH_KP");
  pv.param_value = 400.0f;
  loop_back(pv);
  link::ParamSet ps;
  link::set_text(ps.param_id, "YAW_KI");
  loop_back(ps);
  link::ScaledPressure sp;
  sp.press_abs = 1013.25f + depth * 98.1f;
  loop_back(sp);
  link::Attitude at;
  at.yaw = yaw;
  loop_back(at);
  link::LocalPositionNed lp;
  lp.z = depth;
  loop_back(lp);
  link::ServoOutputRaw so;
  so.servo_raw[0] = 1500;
  loop_back(so);
  loop_back(link::ManualControl{});
  link::CommandLong cl;
  cl.command = link::mav_cmd_component_arm_disarm;
  cl.param[0] = 1.0f;
  loop_back(cl);
  loop_back(link::CommandAck{});
  loop_back(link::depth_yaw_target(depth, yaw, 1, 1, 0));
  link::NamedValueFloat nv;
  link::set_text(nv.name, "depth_err");
  loop_back(nv);
  link::Statustext st;
  link::set_text(st.text, "armed");
  loop_back(st);
  return inbox.received + static_cast<unsigned>(rx.stats().crc_errors + stats.lost()) +
         (link::text_equals(inbox.param_set.param_id, "YAW_KI") ? 1u : 0u);
}
