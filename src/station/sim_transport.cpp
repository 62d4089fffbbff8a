#include "microrov/station/sim_transport.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "logic/vehicle.hpp"
#include "microrov/link/decoder.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::station {

namespace {
// The MS5837's view of the water (as the FIL rig serves it): 15 degC, fresh water.
constexpr double surface_mbar = 1013.25, rho = 997.0, g = 9.80665;
constexpr std::int32_t water_temp_centi_c = 1500;
}  // namespace

struct SimTransport::Impl {
  explicit Impl(const SimTransportOptions& o)
      : opt(o),
        sim(o.params, o.start.seed),
        water(o.water, o.start.seed),
        turbidity(o.turbidity_sensor, o.start.seed + 0x7475726262ull) {}

  SimTransportOptions opt;
  vehicle::Simulator sim;
  vehicle::TurbidityField water;
  vehicle::TurbiditySensor turbidity;
  fw::Vehicle fw;
  link::Decoder rx;  // the vehicle's side of the link
  std::vector<std::uint8_t> tx;
  std::uint32_t now_ms = 0;
  std::uint32_t next_tick_ms = 0;
  std::optional<double> forced_v;

  // fw::Vehicle sends through a plain function; the one transport running it is `current`.
  static thread_local Impl* current;
  static void write(const std::uint8_t* data, std::uint16_t n) { current->tx.insert(current->tx.end(), data, data + n); }

  void tick() {
    const vehicle::Measurement m = sim.measure();
    const double counts = std::round(m.yaw_rate_rad_s * 180.0 / std::numbers::pi * 131.0);
    fw.gyro_sample(true, static_cast<std::int16_t>(std::clamp(counts, -32768.0, 32767.0)));
    const double mbar = surface_mbar + rho * g * m.depth_m / 100.0;
    const fw::ms5837::Reading r{water_temp_centi_c, static_cast<std::int32_t>(std::lround(mbar * 10.0))};
    fw.depth_sample(true, r, 1, 1);
    const vehicle::State& x = sim.state();
    int adc = turbidity.sample(water.ntu(x.north, x.east, x.z), fw.loop_period_ms() * 1e-3);
    if (forced_v) adc = turbidity.counts_of(*forced_v);
    fw.turbidity_sample(static_cast<std::uint16_t>(adc));
    const fw::Thrust u = fw.step(now_ms);
    sim.set_commands({u.vertical, u.left, u.right});
    fw.send_telemetry(now_ms);
  }
};

thread_local SimTransport::Impl* SimTransport::Impl::current = nullptr;

SimTransport::SimTransport(const SimTransportOptions& opt) : impl_(std::make_unique<Impl>(opt)) {
  Impl::current = impl_.get();
  impl_->sim.settle(opt.start.depth_m, opt.start.yaw_rad);
  const vehicle::State& x = impl_->sim.state();
  impl_->turbidity.settle(impl_->water.ntu(x.north, x.east, x.z));
  impl_->fw.begin(&Impl::write, fw::reset_power);
}

SimTransport::~SimTransport() {
  if (Impl::current == impl_.get()) Impl::current = nullptr;
}

void SimTransport::send(const std::uint8_t* data, std::size_t n) {
  Impl& s = *impl_;
  Impl::current = &s;
  s.rx.push(data, n, [&](const link::Frame& f) { s.fw.on_frame(f, s.now_ms); });
}

std::vector<std::uint8_t> SimTransport::advance(double dt_s) {
  Impl& s = *impl_;
  Impl::current = &s;
  if (!(dt_s >= 0.0)) throw std::invalid_argument("SimTransport::advance: dt must be >= 0");
  const auto end_ms = static_cast<std::uint32_t>(std::llround(s.now_ms + dt_s * 1000.0));
  while (s.next_tick_ms <= end_ms) {
    s.sim.advance((s.next_tick_ms - s.now_ms) * 1e-3);
    s.now_ms = s.next_tick_ms;
    s.tick();
    s.next_tick_ms += s.fw.loop_period_ms();
  }
  s.sim.advance((end_ms - s.now_ms) * 1e-3);
  s.now_ms = end_ms;
  std::vector<std::uint8_t> out;
  out.swap(s.tx);
  return out;
}

double SimTransport::now_s() const { return impl_->now_ms * 1e-3; }

std::string SimTransport::describe() const {
  return fmt::format("native simulator (firmware logic on the host, seed {})", impl_->opt.start.seed);
}

std::optional<vehicle::Truth> SimTransport::truth() const { return impl_->sim.truth(); }

std::optional<double> SimTransport::true_turbidity_ntu() const {
  const vehicle::State& x = impl_->sim.state();
  return impl_->water.ntu(x.north, x.east, x.z);
}

void SimTransport::force_turbidity_volts(std::optional<double> v) { impl_->forced_v = v; }

}  // namespace microrov::station
