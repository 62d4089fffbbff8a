#include "microrov/station/fil_transport.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "microrov/fil/emulator.hpp"
#include "microrov/fil/rig.hpp"

namespace microrov::station {

struct FilTransport::Impl {
  explicit Impl(const fil::RigOptions& o) : rig(o), elf(o.elf) {}
  fil::Rig rig;
  std::string elf;
  double wall_s = 0.0;  // spent stepping, for the speed report
  bool held = false;
};

namespace {
fil::RigOptions rig_options(const FilTransportOptions& opt) {
  fil::RigOptions o;
  o.elf = opt.elf.empty() ? fil::default_firmware_elf() : opt.elf;
  if (o.elf.empty()) throw std::runtime_error("--fil: this build has no firmware; name the firmware ELF");
  if (!std::filesystem::exists(o.elf)) throw std::runtime_error(o.elf + ": no such file (build the firmware target)");
  o.seed = opt.start.seed;
  o.params = opt.params;
  o.eeprom = opt.eeprom;
  return o;
}
}  // namespace

FilTransport::FilTransport(const FilTransportOptions& opt) : impl_(std::make_unique<Impl>(rig_options(opt))) {
  impl_->rig.settle(opt.start.depth_m, opt.start.yaw_rad);
}

FilTransport::~FilTransport() = default;

void FilTransport::send(const std::uint8_t* data, std::size_t n) { impl_->rig.uart().send(data, n); }

std::vector<std::uint8_t> FilTransport::advance(double dt_s) {
  if (!(dt_s >= 0.0)) throw std::invalid_argument("FilTransport::advance: dt must be >= 0");
  const auto wall0 = std::chrono::steady_clock::now();
  const double h = impl_->rig.physics_step_s();
  const auto steps = static_cast<long long>(std::llround(dt_s / h));
  for (long long k = 0; k < steps; ++k) {
    if (impl_->held) impl_->rig.hold();
    else impl_->rig.step();
  }
  impl_->wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return impl_->rig.uart().receive();
}

double FilTransport::now_s() const { return impl_->rig.emulator().seconds(); }

std::string FilTransport::describe() const { return fmt::format("firmware in the emulator ({})", impl_->elf); }

std::optional<vehicle::Truth> FilTransport::truth() const { return impl_->rig.simulator().truth(); }

std::optional<double> FilTransport::true_turbidity_ntu() const {
  const vehicle::Truth t = impl_->rig.simulator().truth();
  return impl_->rig.water().ntu(t.north_m, t.east_m, t.depth_m);
}

void FilTransport::force_turbidity_volts(std::optional<double> v) { impl_->rig.force_turbidity_volts(v); }

fil::CycleStats FilTransport::control_step_cycles() const { return impl_->rig.cycles().stats(); }

void FilTransport::clear_control_step_cycles() { impl_->rig.cycles().clear(); }

void FilTransport::hold(bool on) { impl_->held = on; }

vehicle::Commands FilTransport::settle(double depth_m, std::optional<double> yaw_rad) {
  return impl_->rig.settle(depth_m, yaw_rad);
}

vehicle::Measurement FilTransport::measurement() { return impl_->rig.simulator().measure(); }

vehicle::Commands FilTransport::thruster_commands() const { return impl_->rig.outputs().commands(); }
fil::Pulse FilTransport::thruster_pulse(int index) const { return impl_->rig.outputs().pulse(index); }

std::vector<std::uint8_t> FilTransport::eeprom() const { return impl_->rig.emulator().eeprom(); }

int FilTransport::resets() const { return impl_->rig.emulator().resets(); }

double FilTransport::emulated_s_per_wall_s() const { return impl_->wall_s > 0.0 ? now_s() / impl_->wall_s : 0.0; }

}  // namespace microrov::station
