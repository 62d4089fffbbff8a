#include "microrov/vehicle/uncertainty.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "microrov/vehicle/config.hpp"

namespace microrov::vehicle {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_uncertainty(text, "my.toml", default_params());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Uncertainty, NormalQuantileMatchesKnownValues) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.8413447460685429), 1.0, 1e-13);  // Phi(1)
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-11);
  EXPECT_NEAR(normal_quantile(0.01), -2.326347874040841, 1e-13);
  EXPECT_NEAR(normal_quantile(0.99), 2.326347874040841, 1e-13);  // the upper tail branch
}

TEST(Uncertainty, BuiltInTableIsPhysicalAndComplete) {
  const Uncertainty u = default_uncertainty(default_params());
  EXPECT_EQ(u.sampling, Sampling::latin_hypercube);
  ASSERT_GE(u.parameters.size(), 25u);
  EXPECT_TRUE(std::is_sorted(u.parameters.begin(), u.parameters.end(),
                             [](const auto& a, const auto& b) { return a.key < b.key; }));
  for (const ParameterDistribution& d : u.parameters) {
    EXPECT_LE(d.lo, d.nominal) << d.key;
    EXPECT_GE(d.hi, d.nominal) << d.key;
    if (d.nominal > 0.0 && d.key != "heave.net_buoyancy_n") {  // the trim may cross neutral
      EXPECT_GT(d.lo, 0.0) << d.key;
    }
  }
  const auto mass = std::find_if(u.parameters.begin(), u.parameters.end(), [](const auto& d) { return d.key == "rigid_body.mass_kg"; });
  ASSERT_NE(mass, u.parameters.end());
  EXPECT_NEAR(mass->lo, 1.68 * 0.92, 1e-12);
  EXPECT_NEAR(mass->hi, 1.68 * 1.08, 1e-12);
  // The vehicle file with its [uncertainty] table still loads as a vehicle.
  EXPECT_DOUBLE_EQ(parse_config(default_config_text(), "microrov.toml").mass_kg, 1.68);
}

TEST(Uncertainty, DistributionsResolveAgainstTheNominal) {
  const Uncertainty u = parse_uncertainty(
      "[uncertainty]\nsampling = \"monte_carlo\"\n"
      "[uncertainty.rigid_body]\nmass_kg = { uniform_pct = [-10, 20] }\n"
      "[uncertainty.heave]\nnet_buoyancy_n = { normal = 0.1, truncate_sigma = 2 }\n"
      "linear_drag_n_s_per_m = { range = [4, 6] }\n"
      "[uncertainty.yaw]\nthruster_reaction_m = { fixed = true }\n", "my.toml", default_params());
  ASSERT_EQ(u.parameters.size(), 3u);
  EXPECT_EQ(u.sampling, Sampling::monte_carlo);
  const ParameterDistribution& b = u.parameters[0];  // sorted: heave.linear..., heave.net..., rigid_body...
  EXPECT_EQ(b.key, "heave.linear_drag_n_s_per_m");
  EXPECT_DOUBLE_EQ(b.quantile(0.25), 4.5);
  const ParameterDistribution& n = u.parameters[1];
  EXPECT_EQ(n.kind, ParameterDistribution::Kind::normal);
  EXPECT_NEAR(n.quantile(0.5), 0.05, 1e-15);  // the median is the nominal
  EXPECT_NEAR(n.lo, 0.05 - 0.2, 1e-15);
  EXPECT_NEAR(n.quantile(0.0), n.lo, 1e-12);
  EXPECT_NEAR(n.quantile(1.0), n.hi, 1e-12);
  // Truncated at 2 sigma: the 0.8413 point of the untruncated normal (mean + sigma) sits at
  // u = (Phi(1) - Phi(-2)) / (Phi(2) - Phi(-2)).
  EXPECT_NEAR(n.quantile((0.8413447460685429 - 0.02275013194817921) / (0.9772498680518208 - 0.02275013194817921)), 0.15, 1e-12);
  EXPECT_NEAR(u.parameters[2].lo, 1.512, 1e-12);
  EXPECT_NEAR(u.parameters[2].hi, 2.016, 1e-12);
}

TEST(Uncertainty, LatinHypercubeHasOneSampleInEachStratum) {
  const Uncertainty u = default_uncertainty(default_params());
  for (const std::size_t n : {1u, 7u, 64u}) {
    const EnsembleDesign d = design(u, n, 42);
    for (std::size_t j = 0; j < d.dimension; ++j) {
      std::vector<int> hits(n, 0);
      for (std::size_t i = 0; i < n; ++i) {
        const double v = d.row(i)[j];
        ASSERT_GT(v, 0.0);
        ASSERT_LT(v, 1.0);
        ++hits[static_cast<std::size_t>(v * static_cast<double>(n))];
      }
      EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; })) << "parameter " << j << ", n " << n;
    }
  }
  // The strata are permuted independently per parameter: two columns are not in lockstep.
  const EnsembleDesign d = design(u, 64, 42);
  int same = 0;
  for (std::size_t i = 0; i < 64; ++i) same += static_cast<int>(d.row(i)[0] * 64) == static_cast<int>(d.row(i)[1] * 64);
  EXPECT_LT(same, 10);
}

TEST(Uncertainty, MonteCarloIsUniform) {
  Uncertainty u = default_uncertainty(default_params());
  u.sampling = Sampling::monte_carlo;
  const EnsembleDesign d = design(u, 4000, 3);
  double sum = 0.0;
  for (double v : d.unit) sum += v;
  const double mean = sum / static_cast<double>(d.unit.size());
  EXPECT_NEAR(mean, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / static_cast<double>(d.unit.size())));
}

TEST(Uncertainty, SamplesAreReproducibleFromSeedAndIndex) {
  const Uncertainty u = default_uncertainty(default_params());
  const EnsembleDesign a = design(u, 50, 7), b = design(u, 50, 7), c = design(u, 50, 8);
  EXPECT_EQ(a.unit, b.unit);
  EXPECT_NE(a.unit, c.unit);
  const VehicleSample s1 = sample(default_params(), u, a, 17), s2 = sample(default_params(), u, b, 17);
  EXPECT_EQ(s1.sensor_seed, s2.sensor_seed);
  EXPECT_NE(s1.sensor_seed, sample(default_params(), u, a, 18).sensor_seed);
  for (std::size_t j = 0; j < s1.values.size(); ++j) {
    EXPECT_TRUE(same_bits(s1.values[j], s2.values[j]));
    EXPECT_TRUE(same_bits(parameter(s1.params, u.parameters[j].key), s1.values[j]));
  }
  // A fixed point of the stream: the first design value of seed 7 never changes between builds
  // or machines (splitmix64 and the strata only).
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafull);
}

TEST(Uncertainty, WrittenSampleReplaysBitForBit) {
  const Uncertainty u = default_uncertainty(default_params());
  const VehicleSample s = sample(default_params(), u, design(u, 10, 5), 3);
  const std::string text = format_config(s.params, "sample 3 of 10, seed 5\nreplay: microrov simulate --config this.toml");
  EXPECT_EQ(text.rfind("# sample 3 of 10, seed 5\n", 0), 0u);
  const VehicleParams back = parse_config(text, "sample.toml");
  for (const auto& [key, value] : flatten(s.params)) EXPECT_TRUE(same_bits(flatten(back).at(key), value)) << key;
}

TEST(Uncertainty, BadTablesNameFileLineAndKey) {
  EXPECT_NE(error_of("[uncertainty.rigid_body]\nmas_kg = { uniform_pct = 5 }\n").find("my.toml:2: key 'uncertainty.rigid_body.mas_kg' names no vehicle parameter"),
            std::string::npos);
  EXPECT_NE(error_of("[uncertainty.rigid_body]\nmass_kg = { uniform_pct = -5 }\n").find("must not be negative"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.rigid_body]\nmass_kg = { uniform_pct = nan }\n").find("must be finite"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.heave]\nlinear_drag_n_s_per_m = { range = [6, 4] }\n").find("empty range"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.rigid_body]\nmass_kg = { uniform_pct = 100 }\n").find("non-physical vehicle"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.rigid_body]\nmass_kg = { normal_pct = 40 }\n").find("non-physical vehicle"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.thrusters.rear]\ndead_band_units = { range = [1, 400] }\n").find("reaches the command limit"),
            std::string::npos);
  EXPECT_NE(error_of("[uncertainty.simulation]\ninternal_step_s = { uniform_pct = 10 }\n").find("cannot be uncertain"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.sensors.depth]\nrate_hz = { uniform_pct = 10 }\n").find("cannot be uncertain"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.rigid_body]\nmass_kg = { uniform_pct = 5, normal = 1 }\n").find("exactly one"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.rigid_body]\nmass_kg = { uniform_pct = 5, spread = 1 }\n").find("unknown field 'spread'"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.rigid_body]\nmass_kg = 5\n").find("must be a distribution"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty.sensors.gyro]\nbias_initial_rad_s = { uniform_pct = 5 }\n").find("is 0 in the vehicle"), std::string::npos);
  EXPECT_NE(error_of("[uncertainty]\nsampling = \"sobol\"\n").find("my.toml:2: key 'uncertainty.sampling'"), std::string::npos);
  EXPECT_THROW(design(default_uncertainty(default_params()), 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace microrov::vehicle
