// End to end on the simulator: the heave -> yaw coupling identified from one open-loop record
// and cross-validated on another (different excitation pattern and sensor noise), as Section 4.
#include <gtest/gtest.h>

#include "microrov/sysid/estimate.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::sysid {
namespace {

// `microrov simulate --scenario open-loop --axis heave --seed S`: 150 s, multistep of 40 units.
IdData record(std::uint64_t seed) {
  const vehicle::VehicleParams& p = vehicle::default_params();
  vehicle::Simulator sim(p, seed);
  vehicle::OpenLoopOptions o;
  o.axis = vehicle::Axis::heave;
  o.excitation.seed = seed;
  o.excitation.duration_s = 150.0;
  o.excitation.amplitude = 40.0;
  const vehicle::Record r = vehicle::run_open_loop(sim, p, o);
  IdData d(r.column("u_heave"), r.column("yaw_rad"), r.column("t")[1] - r.column("t")[0]);
  d.input_names = {"u_heave"};
  d.output_name = "yaw_rad";
  // The heading is the integrated gyro, whose bias drifts: remove lines, not just means.
  return detrend(d, DetrendType::linear);
}

TEST(EndToEnd, HeaveToYawCouplingCrossValidatesAbove85Percent) {
  const IdData est = record(1), val = record(2);
  ASSERT_EQ(est.size(), 7501u);
  struct Case {
    ModelType type;
    std::vector<int> orders;
  };
  for (const Case& c : {Case{ModelType::armax, {3, 2, 2, 1}}, Case{ModelType::tf, {2, 1}}, Case{ModelType::oe, {2, 2, 1}}}) {
    const Identified m = estimate(c.type, est, c.orders);
    const double fit_est = compare(m, est).fit_pct, fit_val = compare(m, val).fit_pct;
    EXPECT_GE(fit_val, 85.0) << to_string(c.type);
    EXPECT_GE(fit_est, 85.0) << to_string(c.type);
    // The input does not leak into the residuals (CCF inside the band) on either record.
    EXPECT_TRUE(resid(m, est).ccf_pass) << to_string(c.type);
    EXPECT_TRUE(resid(m, val).ccf_pass) << to_string(c.type);
    RecordProperty(std::string("validation_fit_") + to_string(c.type), std::to_string(fit_val));
  }
  // As the paper finds for its transfer-function model: the output-error residuals are not white.
  EXPECT_FALSE(resid(estimate(ModelType::tf, est, {2, 1}), est).acf_pass);
}

}  // namespace
}  // namespace microrov::sysid
