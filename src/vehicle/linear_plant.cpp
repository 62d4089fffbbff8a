#include "microrov/vehicle/linear_plant.hpp"

#include <cmath>
#include <stdexcept>

#include "microrov/lti/discretize.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::vehicle {

LinearPlant::Channel LinearPlant::make_channel(const lti::TransferFunction& g, double dt) {
  if (g.is_discrete() || !g.is_proper()) throw std::invalid_argument("LinearPlant: models must be continuous and proper");
  const lti::StateSpace d = lti::c2d(lti::tf2ss(g), dt);
  Channel c;
  c.a = d.a;
  c.b = d.b;
  c.c = d.c;
  c.d = d.d(0, 0);
  c.x = Eigen::VectorXd::Zero(d.order());
  return c;
}

void LinearPlant::Channel::step(double u) {
  x = a * x + b * u;
}

void LinearPlant::Channel::settle(double u) {
  const Eigen::MatrixXd i_minus_a = Eigen::MatrixXd::Identity(a.rows(), a.cols()) - a;
  x = i_minus_a.fullPivLu().solve(b * u);
}

double LinearPlant::Channel::dcgain() const {
  const Eigen::MatrixXd i_minus_a = Eigen::MatrixXd::Identity(a.rows(), a.cols()) - a;
  return (c * i_minus_a.fullPivLu().solve(b))(0, 0) + d;
}

Commands LinearPlant::settle(double depth_m, std::optional<double> yaw_rad) {
  const double gh = heave_.dcgain(), gy = yaw_.dcgain(), gc = coupled_.dcgain();
  if (!std::isfinite(gh) || gh == 0.0 || !std::isfinite(gy) || gy == 0.0)
    throw std::invalid_argument("LinearPlant: settle needs finite, non-zero DC gains (no integrators)");
  const double u_heave = depth_m / gh;
  const double u_yaw = yaw_rad ? (*yaw_rad - gc * u_heave) / gy : 0.0;
  heave_.settle(u_heave);
  coupled_.settle(u_heave);
  yaw_.settle(u_yaw);
  u_ = mix(u_heave, u_yaw);
  steps_ = 0;
  depth_ = DepthSensor(p_.depth_sensor, seed_);
  last_yaw_ = truth().yaw_rad;
  yaw_rate_ = 0.0;
  gyro_ = Gyro(p_.gyro, seed_, last_yaw_);
  return u_;
}

LinearPlant::LinearPlant(const lti::TransferFunction& heave, const lti::TransferFunction& yaw,
                         const lti::TransferFunction& coupled, const VehicleParams& p, std::uint64_t seed)
    : heave_(make_channel(heave, p.internal_step_s)),
      yaw_(make_channel(yaw, p.internal_step_s)),
      coupled_(make_channel(coupled, p.internal_step_s)),
      dt_(p.internal_step_s),
      p_(p),
      seed_(seed),
      depth_(p.depth_sensor, seed),
      gyro_(p.gyro, seed, 0.0) {}

LinearPlant LinearPlant::paper(std::uint64_t seed, const VehicleParams& p) {
  return LinearPlant(paper_heave(), paper_yaw(), paper_coupled_tf(), p, seed);
}

void LinearPlant::advance(double duration_s) {
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) throw std::invalid_argument("advance: duration must be >= 0");
  const auto steps = static_cast<long long>(std::llround(duration_s / dt_));
  const double u_heave = u_.vertical, u_yaw = (u_.left - u_.right) / 2.0;
  for (long long i = 0; i < steps; ++i) {
    heave_.step(u_heave);
    yaw_.step(u_yaw);
    coupled_.step(u_heave);
    ++steps_;
    const Truth tr = truth();
    yaw_rate_ = (tr.yaw_rad - last_yaw_) / dt_;
    last_yaw_ = tr.yaw_rad;
    depth_.sample(time(), tr.depth_m);
    gyro_.sample(time(), yaw_rate_, tr.yaw_rad);
  }
}

Measurement LinearPlant::measure() {
  const Truth tr = truth();
  return {depth_.sample(time(), tr.depth_m), gyro_.heading(), gyro_.rate()};
}

Truth LinearPlant::truth() const {
  const double u_heave = u_.vertical, u_yaw = (u_.left - u_.right) / 2.0;
  Truth t;
  t.depth_m = heave_.output(u_heave);
  t.yaw_rad = yaw_.output(u_yaw) + coupled_.output(u_heave);
  t.yaw_rate_rad_s = yaw_rate_;
  return t;
}

}  // namespace microrov::vehicle
