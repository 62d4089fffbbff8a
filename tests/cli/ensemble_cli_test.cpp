// `microrov robust --ensemble N`: the JSON contract, a worst sample that replays through
// `simulate --config`, and one-line errors naming the option, or the file, line and key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_cli.hpp"

namespace microrov {
namespace {

using nlohmann::json;
using testing::run_cli;

std::string dir() { return testing::scratch_dir("microrov_ensemble_"); }

std::string write(const std::string& name, const std::string& text) { return testing::write_text(dir(), name, text); }

const std::string gains = " --heave-pi 400,104 --yaw-pi 270,68";

TEST(EnsembleCli, JsonSummaryAndAReplayableWorstSample) {
  const std::string worst = dir() + "worst";
  const auto r = run_cli("robust --ensemble 4 --worst 1 --worst-dir " + worst + " --csv " + dir() + "all.csv --json" + gains);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["ensemble"]["size"], 4);
  EXPECT_EQ(j["ensemble"]["seed"], 1);
  EXPECT_EQ(j["ensemble"]["sampling"], "latin_hypercube");
  EXPECT_GE(j["ensemble"]["parameters"].size(), 25u);
  ASSERT_EQ(j["pass_rates"].size(), 7u);
  EXPECT_EQ(j["pass_rates"][6]["spec"], "all");
  const json& all = j["pass_rates"][6];
  EXPECT_LE(all["interval"][0].get<double>(), all["rate"].get<double>());
  EXPECT_GE(all["interval"][1].get<double>(), all["rate"].get<double>());
  EXPECT_EQ(j["metrics"].size(), 12u);
  EXPECT_EQ(j["gains"]["heave_pi"]["kp"], 400.0);
  ASSERT_EQ(j["worst"].size(), 1u);
  const json& w = j["worst"][0];
  ASSERT_TRUE(w["failure"].is_null());

  // The CSV has a header and one line a sample.
  std::ifstream csv(dir() + "all.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 5);

  // The written vehicle, flown by simulate with the sample's seed, is the sample.
  const std::string file = w["file"];
  const std::string text = testing::slurp(file);
  EXPECT_NE(text.find("# Replay: microrov simulate --scenario 1 --config " + file), std::string::npos);
  const auto s = run_cli("simulate --scenario 1 --config " + file + " --seed " + std::to_string(w["sensor_seed"].get<std::uint64_t>()) +
                         gains + " --heave-to-yaw-ff 0 --out " + dir() + "replay.csv");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  std::ifstream rec(dir() + "replay.csv");
  std::getline(rec, line);  // header: t, depth_m, yaw_rad, ...
  double peak = 0.0;
  while (std::getline(rec, line)) {
    std::stringstream fields(line);
    std::string t, depth, yaw;
    std::getline(fields, t, ',');
    std::getline(fields, depth, ',');
    std::getline(fields, yaw, ',');
    peak = std::max(peak, std::abs(std::stod(yaw)));
  }
  EXPECT_NEAR(peak, w["scenario1"]["yaw_peak_rad"].get<double>(), 1e-8 * peak);
}

TEST(EnsembleCli, BadInputsExit2NamingTheCause) {
  struct Case {
    std::string args, message;
  };
  const std::string unknown = write("unknown.toml", "[uncertainty.rigid_body]\nmas_kg = { uniform_pct = 5 }\n");
  const std::string negative = write("negative.toml", "[uncertainty.rigid_body]\nmass_kg = { uniform_pct = -5 }\n");
  const std::string not_a_number = write("nan.toml", "[uncertainty.heave]\nnet_buoyancy_n = { normal = nan }\n");
  const std::string unphysical = write("unphysical.toml", "[uncertainty.rigid_body]\nmass_kg = { uniform_pct = 120 }\n");
  const std::string none = write("none.toml", "[rigid_body]\nmass_kg = 1.7\n");
  const std::vector<Case> cases{
      {"robust --ensemble 0" + gains, "--ensemble: at least 1 vehicle"},
      {"robust --ensemble -5" + gains, "--ensemble: at least 1 vehicle"},
      {"robust --ensemble 1000000000000" + gains, "--ensemble: 1000000000000 vehicles; at most 1000000"},
      {"tune --robust 99999999", "--robust: 99999999 vehicles; at most 10000"},
      {"robust --ensemble 3 --uncertainty " + unknown + gains, unknown + ":2: key 'uncertainty.rigid_body.mas_kg' names no vehicle parameter"},
      {"robust --ensemble 3 --uncertainty " + negative + gains, negative + ":2: key 'uncertainty.rigid_body.mass_kg'"},
      {"robust --ensemble 3 --uncertainty " + not_a_number + gains, "must be finite"},
      {"robust --ensemble 3 --uncertainty " + unphysical + gains, "can produce a non-physical vehicle"},
      {"robust --ensemble 3 --uncertainty " + none + gains, none + ": has no [uncertainty] table"},
      {"robust --ensemble 3 --sampling sobol" + gains, "--sampling: 'sobol'"},
      {"robust --worst 2" + gains, "--worst: an option of --ensemble N"},
      {"robust --ensemble 3 --plant p.json --controller k.json", "--ensemble: flies the built-in vehicle's loop"},
  };
  for (const Case& c : cases) testing::expect_bad_input(c.args, c.message);
}

}  // namespace
}  // namespace microrov
