// The vehicle firmware: boot (reset cause, parameters, sensors), then the main loop: feed the
// received bytes to the MAVLink decoder with the time they are read, copy a byte of changed
// parameters to EEPROM, and at each control tick read the sensors, run the control step and
// send the telemetry. The watchdog is petted once per pass.
#include <avr/eeprom.h>
#include <avr/interrupt.h>

#include "avr/hal.hpp"
#include "avr/sensors.hpp"
#include "logic/vehicle.hpp"
#include "microrov/link/decoder.hpp"

using namespace microrov;
using namespace microrov::fw;

namespace {
// The checks of the messages the vehicle acts on; every other id is dropped by the decoder (a
// smaller switch than link::message_check_of, and no time spent on frames it would ignore).
link::MessageCheck received_check(uint32_t id) {
  if (id > 0xFF) return link::MessageCheck{0, 0};
  switch (static_cast<uint8_t>(id)) {
    case link::Heartbeat::id: return link::check_of<link::Heartbeat>();
    case link::ParamRequestList::id: return link::check_of<link::ParamRequestList>();
    case link::ParamRequestRead::id: return link::check_of<link::ParamRequestRead>();
    case link::ParamSet::id: return link::check_of<link::ParamSet>();
    case link::ManualControl::id: return link::check_of<link::ManualControl>();
    case link::CommandLong::id: return link::check_of<link::CommandLong>();
    case link::SetPositionTargetLocalNed::id: return link::check_of<link::SetPositionTargetLocalNed>();
    default: return link::MessageCheck{0, 0};
  }
}

// The largest frame the vehicle takes: SET_POSITION_TARGET_LOCAL_NED (no extensions: its length
// is common.xml's full one), signed.
constexpr uint16_t rx_capacity = link::frame_capacity<link::SetPositionTargetLocalNed>() + link::signature_len;
link::BasicDecoder<rx_capacity> rx(&received_check);
Vehicle vehicle;

// Copies the parameter image to EEPROM a byte at a time, never waiting for the EEPROM.
struct EepromWriter {
  uint16_t next = param_image_size;  // idle
  uint8_t generation = 0;

  void poll() {
    if (next >= param_image_size) {
      if (!vehicle.eeprom_dirty()) return;
      generation = vehicle.params().generation();
      next = 0;
    }
    if (!eeprom_is_ready()) return;
    if (vehicle.params().generation() != generation) {  // changed meanwhile: start over
      next = param_image_size;
      return;
    }
    eeprom_update_byte(reinterpret_cast<uint8_t*>(next), vehicle.params().image_byte(next));
    if (++next == param_image_size) vehicle.eeprom_written(generation);
  }
} eeprom_writer;

void on_frame(const link::Frame& f) { vehicle.on_frame(f, hal::millis()); }
}  // namespace

int main() {
  const uint8_t cause = hal::reset_cause();
  hal::marker_init();
  hal::pwm_init();  // thrusters neutral before anything else
  hal::watchdog_enable();
  {
    uint8_t img[param_image_size];
    hal::eeprom_read(0, img, param_image_size);
    vehicle.params().load(img);
  }
  hal::pwm_configure(servo_config(vehicle.params()));  // THR_MODE: H-bridges or ESCs
  uint8_t outputs_generation = vehicle.params().generation();
  vehicle.begin(&hal::uart_write, cause);
  hal::uart_init();
  hal::twi_init();
  hal::adc_init();
  hal::tick_init(vehicle.loop_period_ms());
  sei();
  const hal::SensorStart ds = hal::depth_sensor_begin();
  const bool depth_alive = ds == hal::SensorStart::ok;
  if (!depth_alive) vehicle.depth_sensor_dead(ds == hal::SensorStart::prom_crc_bad);
  const bool gyro_alive = hal::gyro_begin();
  if (!gyro_alive) vehicle.gyro_sensor_dead();

  for (;;) {
    // A requested reboot (disarmed only) stalls the loop: the transmit interrupt still sends
    // the reply, and the watchdog resets the vehicle within 120 ms, as for any stalled loop.
    if (vehicle.reboot_requested()) for (;;) {}
    hal::watchdog_pet();
    // Bytes carry the time they are read: a frame left incomplete for frame_gap_ms (a corrupted
    // length byte, a cut frame) is given up, and what came behind it parsed again.
    uint8_t b;
    const uint32_t rx_ms = hal::millis();
    while (hal::uart_read(b)) rx.push(b, rx_ms, on_frame);
    rx.expire(rx_ms, on_frame);
    eeprom_writer.poll();
    if (!hal::tick_due()) continue;
    const uint32_t now = hal::millis();
    if (gyro_alive) {  // a dead sensor is not polled: each failed transfer costs a timeout
      int16_t raw = 0;
      const bool gok = hal::gyro_read_z(raw);
      vehicle.gyro_sample(gok, raw);
    }
    if (depth_alive) {
      bool dok = false;
      ms5837::Reading r{0, 0};
      uint32_t d1 = 0, d2 = 0;
      if (hal::depth_sensor_poll(dok, r, d1, d2)) vehicle.depth_sample(dok, r, d1, d2);
    }
    vehicle.turbidity_sample(hal::adc_read());
    hal::marker(true);  // the control step: supervisor, mode logic, MimoController, mixing
    const Thrust u = vehicle.step(now);
    hal::marker(false);
    if (vehicle.params().generation() != outputs_generation) {  // a PARAM_SET: from this step on
      outputs_generation = vehicle.params().generation();
      hal::pwm_configure(servo_config(vehicle.params()));
    }
    hal::pwm_write(u);
    vehicle.send_telemetry(now);
    hal::tick_period(vehicle.loop_period_ms());  // CTRL_RATE_HZ is latched at arming
  }
}
