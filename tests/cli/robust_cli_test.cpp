// The `microrov robust` CLI contract and analyze's disk margin: published and closed-form
// margins, the file forms agreeing with each other and with the SISO analysis, and one-line errors
// naming the file and the field.
#include <gtest/gtest.h>

#include <ostream>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "microrov/lti/disk_margin.hpp"
#include "microrov/lti/interconnect.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "run_cli.hpp"

namespace microrov {
namespace {

using nlohmann::json;
using testing::run_cli;

std::string dir() { return testing::scratch_dir("microrov_robust_"); }

// Writes text to name in the test's directory; returns the path.
std::string write(const std::string& name, const std::string& text) { return testing::write_text(dir(), name, text); }

// The spinning satellite of MATLAB's diskmargin documentation (a = 10), as a state space and as
// its transfer matrix C (sI - A)^-1 B = [[s - 100, 10 s + 10], [-10 s - 10, s - 100]] / (s^2 + 100).
const char* satellite_ss = R"({"A": [[0, 10], [-10, 0]], "B": [[1, 0], [0, 1]], "C": [[1, 10], [-10, 1]], "D": [[0, 0], [0, 0]], "ts": 0})";
const char* satellite_tf = R"({"tf": [[{"num": [1, -100], "den": [1, 0, 100]}, {"num": [10, 10], "den": [1, 0, 100]}],
                                      [{"num": [-10, -10], "den": [1, 0, 100]}, {"num": [1, -100], "den": [1, 0, 100]}]], "ts": 0})";
const char* coupling_k = R"({"A": [], "B": [], "C": [], "D": [[1, -2], [0, 1]]})";
const char* identity_k = R"({"A": [], "B": [], "C": [], "D": [[1, 0], [0, 1]], "ts": 0})";

json robust(const std::string& plant, const std::string& controller, const std::string& extra = "") {
  const auto r = run_cli("robust --plant " + write("P.json", plant) + " --controller " + write("K.json", controller) + " --json " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  return r.exit_code == 0 ? json::parse(r.out) : json::object();
}

json analyze(const std::string& args) {
  const auto r = run_cli("analyze " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json::object();
}

double num(const json& j) { return j.get<double>(); }

TEST(RobustCli, SpinningSatelliteWithCouplingControllerMatchesMatlab) {
  // MATLAB and python-control print 0.3754, 3.3 dB, 21.26 deg from their frequency grids; the exact
  // value (DC, mu over all diagonal scalings) is 0.37615.
  const json j = robust(satellite_ss, coupling_k);
  ASSERT_TRUE(j["stable"].get<bool>());
  const json& out = j["multiloop"]["output"];
  EXPECT_NEAR(num(out["alpha"]), 0.3762, 2e-4);
  EXPECT_NEAR(num(out["gain_margin_db"][1]), 3.3, 0.05);
  EXPECT_LT(num(out["gain_margin_db"][0]), -3.0);
  EXPECT_NEAR(num(out["phase_margin_deg"]), 21.3, 0.05);
  EXPECT_TRUE(out["certified"].get<bool>());
  EXPECT_NEAR(num(out["mu_upper_bound"]), 1.0 / num(out["alpha"]), 1e-9);
  EXPECT_NE(out["note"].get<std::string>().find("upper bound"), std::string::npos);
  EXPECT_EQ(j["plant"]["form"], "state_space");
  EXPECT_EQ(j["controller"]["states"], 0);
  EXPECT_EQ(j["skew"], 0.0);
  for (const json& m : j["loop_at_a_time"]["output"]) EXPECT_GT(num(m["alpha"]), 2.0 * num(out["alpha"]));
}

TEST(RobustCli, SpinningSatelliteWithIdentityControllerHasPoorMultiloopMargin) {
  const json j = robust(satellite_ss, identity_k);
  ASSERT_TRUE(j["stable"].get<bool>());
  for (const char* side : {"input", "output"}) {
    ASSERT_EQ(j["loop_at_a_time"][side].size(), 2u);
    for (const json& m : j["loop_at_a_time"][side]) {
      EXPECT_NEAR(num(m["alpha"]), 2.0, 1e-9);
      EXPECT_EQ(m["gain_margin_db"], json::array({"-inf", "inf"}));
      EXPECT_NEAR(num(m["phase_margin_deg"]), 90.0, 1e-6);
    }
    EXPECT_NEAR(num(j["multiloop"][side]["alpha"]), 1.0 / (5.0 + std::sqrt(101.0) / 2.0), 1e-6) << side;
  }
  EXPECT_EQ(j["poles"].size(), 2u);
}

TEST(RobustCli, TransferMatrixFormGivesTheStateSpaceNumbers) {
  for (const char* k : {coupling_k, identity_k}) {
    const json a = robust(satellite_ss, k), b = robust(satellite_tf, k);
    ASSERT_TRUE(b["stable"].get<bool>()) << "the realisation must have no hidden modes at +/-10j";
    EXPECT_EQ(b["plant"]["form"], "transfer_matrix");
    EXPECT_EQ(b["plant"]["states"], 2);  // minimal
    for (const char* side : {"input", "output"}) {
      EXPECT_NEAR(num(b["multiloop"][side]["alpha"]), num(a["multiloop"][side]["alpha"]), 1e-6);
      for (std::size_t i = 0; i < 2; ++i)
        EXPECT_NEAR(num(b["loop_at_a_time"][side][i]["alpha"]), num(a["loop_at_a_time"][side][i]["alpha"]), 1e-8);
    }
    EXPECT_NEAR(num(b["peaks"]["sensitivity"]["value"]), num(a["peaks"]["sensitivity"]["value"]), 1e-8);
  }
}

TEST(RobustCli, SisoPiFormAgreesWithAnalyze) {
  const std::string heave = R"({"tf": [[{"num": [0.001124, 0.0007853], "den": [1, 0.4956, 0.1273]}]]})";
  const std::string pi = R"({"pi": [{"kp": 400, "ki": 104}]})";
  for (const char* skew : {"0", "0.5"}) {
    const json r = robust(heave, pi, std::string("--skew ") + skew);
    const json a = analyze(std::string("--model paper:heave --pi 400,104 --skew ") + skew)["open_loop"]["disk_margin"];
    EXPECT_EQ(num(a["skew"]), std::stod(skew));
    for (const json* m : {&r["loop_at_a_time"]["input"][0], &r["loop_at_a_time"]["output"][0], &r["multiloop"]["output"]}) {
      EXPECT_NEAR(num((*m)["alpha"]), num(a["alpha"]), 1e-6 * num(a["alpha"])) << "skew " << skew;
      EXPECT_NEAR(num((*m)["phase_margin_deg"]), num(a["phase_margin_deg"]), 1e-4);
      EXPECT_NEAR(num((*m)["gain_margin_db"][0]), num(a["gain_margin_db"][0]), 1e-4);
      EXPECT_NEAR(num((*m)["frequency"]), num(a["frequency"]), 1e-3 * num(a["frequency"]));
    }
    EXPECT_EQ(r["controller"]["pi"], json::parse(R"([{"kp": 400.0, "ki": 104.0}])"));
  }
}

TEST(RobustCli, UnstableLoopReportsZeroMargins) {
  const json j = robust(satellite_ss, R"({"A": [], "B": [], "C": [], "D": [[-1, 0], [0, -1]]})");
  EXPECT_FALSE(j["stable"].get<bool>());
  for (const char* side : {"input", "output"}) {
    for (const json& m : j["loop_at_a_time"][side]) {
      EXPECT_EQ(num(m["alpha"]), 0.0);
      EXPECT_TRUE(m["frequency"].is_null());
    }
    EXPECT_EQ(num(j["multiloop"][side]["alpha"]), 0.0);
    EXPECT_TRUE(j["multiloop"][side]["frequency"].is_null());
  }
  EXPECT_EQ(j["peaks"]["sensitivity"]["value"], "inf");
  EXPECT_TRUE(j["peaks"]["sensitivity"]["frequency"].is_null());
}

TEST(RobustCli, HumanOutputHasTheTableAndTheVerdict) {
  const auto r = run_cli("robust --plant " + write("P.json", satellite_ss) + " --controller " + write("K.json", identity_k));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"input  1", "output 2", "multiloop input", "multiloop output", "Ms", "Mt", "KS",
                        "is smaller than the worst loop-at-a-time margin"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

double siso_alpha(vehicle::PiGains g, const lti::TransferFunction& plant) { return lti::diskmargin(lti::pid(g.kp, g.ki) * plant).alpha; }

TEST(RobustCli, VehicleWithGivenGainsHasTheWorseAxisAsMultiloopMargin) {
  // The plant and the controller are lower triangular, so det(I + L) factors into the two axes'.
  const double ah = siso_alpha({400, 104}, vehicle::paper_heave()), ay = siso_alpha({270, 68}, vehicle::paper_yaw());
  for (const char* ff : {"0", "auto"}) {
    const auto r = run_cli(std::string("robust --models paper --heave-pi 400,104 --yaw-pi 270,68 --json --ff ") + ff);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_TRUE(j["stable"].get<bool>());
    EXPECT_FALSE(j["pipeline_run"].get<bool>());
    EXPECT_EQ(j["heave_pi"]["kp"], 400.0);
    EXPECT_EQ(j["yaw_pi"]["ki"], 68.0);
    EXPECT_EQ(j["models"], "paper");
    EXPECT_EQ(j["channels"], json::array({"heave", "yaw"}));
    EXPECT_NEAR(num(j["loop_at_a_time"]["input"][0]["alpha"]), ah, 1e-6 * ah);
    EXPECT_NEAR(num(j["loop_at_a_time"]["input"][1]["alpha"]), ay, 1e-6 * ay);
    for (const char* side : {"input", "output"}) EXPECT_NEAR(num(j["multiloop"][side]["alpha"]), std::min(ah, ay), 1e-6) << side << " ff " << ff;
    if (std::string(ff) == "auto") {
      EXPECT_LT(num(j["ff"]), 0.0);
    }
  }
}

TEST(RobustCli, VehicleWithDesignedGainsRunsTheDesigns) {
  const auto r = run_cli("robust --models paper --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["pipeline_run"].get<bool>());
  EXPECT_NE(j["heave_pi"]["source"].get<std::string>().find("MPA design"), std::string::npos);
  ASSERT_TRUE(j["stable"].get<bool>());
  const double ah = siso_alpha({num(j["heave_pi"]["kp"]), num(j["heave_pi"]["ki"])}, vehicle::paper_heave());
  const double ay = siso_alpha({num(j["yaw_pi"]["kp"]), num(j["yaw_pi"]["ki"])}, vehicle::paper_yaw());
  EXPECT_NEAR(num(j["multiloop"]["output"]["alpha"]), std::min(ah, ay), 1e-6);
}

// ---- analyze's disk margin ----------------------------------------------------------------

TEST(AnalyzeDiskMargin, PaperHeaveMatchesTheLibrary) {
  const lti::DiskMargin m = lti::diskmargin(lti::pid(400, 104) * vehicle::paper_heave());
  const json d = analyze("--model paper:heave --pi 400,104")["open_loop"]["disk_margin"];
  EXPECT_NEAR(num(d["alpha"]), m.alpha, 1e-9 * m.alpha);
  EXPECT_NEAR(num(d["gain_margin_db"][0]), m.gain_margin_low_db(), 1e-9);
  EXPECT_NEAR(num(d["gain_margin_db"][1]), m.gain_margin_high_db(), 1e-9);
  EXPECT_NEAR(num(d["phase_margin_deg"]), m.phase_margin_deg, 1e-9);
  EXPECT_NEAR(num(d["frequency"]), *m.frequency, 1e-6 * *m.frequency);
  EXPECT_EQ(num(d["skew"]), 0.0);
}

TEST(AnalyzeDiskMargin, ClosedFormOfTwoOverSTimesSPlusOne) {
  // L = 2 / (s (s + 1)): |S - T| = |s^2 + s - 2| / |s^2 + s + 2| peaks at 3 at w = sqrt(2), so
  // alpha = 2/3, the gain interval [1/2, 2] and the phase 2 atan(1/3).
  const json d = analyze("--num 2 --den '1 1 0'")["open_loop"]["disk_margin"];
  EXPECT_NEAR(num(d["alpha"]), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(num(d["gain_margin_db"][0]), -6.0206, 1e-4);
  EXPECT_NEAR(num(d["gain_margin_db"][1]), 6.0206, 1e-4);
  EXPECT_NEAR(num(d["phase_margin_deg"]), 36.87, 1e-2);
  EXPECT_NEAR(num(d["frequency"]), std::sqrt(2.0), 1e-6);
  const auto r = run_cli("analyze --num 2 --den '1 1 0'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("disk margin  alpha 0.6667: gain [-6.021, 6.021] dB, phase \u00b136.87 deg at 1.414 rad/s"), std::string::npos) << r.out;
}

TEST(AnalyzeDiskMargin, UnstableLoopHasZeroAlphaAndNoFrequency) {
  const json d = analyze("--num 10 --den 1,3,3,1")["open_loop"]["disk_margin"];
  EXPECT_EQ(num(d["alpha"]), 0.0);
  EXPECT_TRUE(d["frequency"].is_null());
}

// ---- bad input ------------------------------------------------------------------------------

struct BadRobust {
  const char* name;
  const char* plant;       // P.json's text; nullptr: not written (the path does not exist)
  const char* controller;  // K.json's text
  const char* extra;       // more arguments
  const char* message;     // must appear in the one-line error
};

// A model file is bounded: absurd sizes are refused at once, not analysed for hours.
TEST(RobustCli, AbsurdModelSizesAreRefusedNamingTheFile) {
  auto zeros = [](int rows, int cols) {
    std::string m = "[";
    for (int r = 0; r < rows; ++r) {
      m += r ? ",[" : "[";
      for (int c = 0; c < cols; ++c) m += c ? ",0" : "0";
      m += "]";
    }
    return m + "]";
  };
  const std::string k1 = write("K1.json", R"({"pi": [{"kp": 1, "ki": 1}]})");
  const std::string big = write("P.json", "{\"A\": " + zeros(201, 201) + ", \"B\": " + zeros(201, 1) + ", \"C\": " + zeros(1, 201) +
                                              ", \"D\": [[0]]}");
  auto r = run_cli("robust --plant " + big + " --controller " + k1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("P.json: 201 states; at most 200 are analysed"), std::string::npos) << r.err;

  const std::string wide = write("P.json", R"({"A": [], "B": [], "C": [], "D": )" + zeros(17, 17) + "}");
  r = run_cli("robust --plant " + wide + " --controller " + k1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("P.json: 17 x 17 channels; at most 16 are analysed"), std::string::npos) << r.err;

  std::string den = "[1";
  for (int i = 0; i < 900; ++i) den += ",1";
  const std::string high = write("P.json", R"({"tf": [[{"num": [1], "den": )" + den + "]}]]}");
  r = run_cli("robust --plant " + high + " --controller " + k1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("P.json: tf[0][0]: the entries so far have 900 states; at most 800"), std::string::npos) << r.err;

  const std::string huge = write("P.json", std::string(17u << 20, ' ') + "{}");
  r = run_cli("robust --plant " + huge + " --controller " + k1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bytes; a model file is at most 16777216 bytes"), std::string::npos) << r.err;
}

// gtest prints a parameter in test listings: by its name, not as raw bytes.
void PrintTo(const BadRobust& b, std::ostream* os) { *os << b.name; }

class RobustCliBadInput : public ::testing::TestWithParam<BadRobust> {};

TEST_P(RobustCliBadInput, ExitsTwoNamingFileAndField) {
  const BadRobust& c = GetParam();
  std::string args = "robust";
  if (c.plant) args += " --plant " + write("P.json", c.plant);
  else if (c.controller) args += " --plant " + dir() + "missing.json";
  if (c.controller) args += " --controller " + write("K.json", c.controller);
  const auto r = run_cli(args + " " + c.extra);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

const char* const k2 = R"({"A": [], "B": [], "C": [], "D": [[1, 0], [0, 1]]})";

INSTANTIATE_TEST_SUITE_P(
    Cases, RobustCliBadInput,
    ::testing::Values(
        BadRobust{"unreadable", nullptr, k2, "", "missing.json: cannot read the file"},
        BadRobust{"invalid_json", "{\"A\": [[0, 1],\n  [1, 0]\n", k2, "", "P.json: invalid JSON: parse error at line 3"},
        BadRobust{"number_overflow", R"({"A": [], "B": [], "C": [], "D": [[1e999, 0], [0, 1]]})", k2, "", "P.json: invalid JSON: number overflow"},
        // Finite numbers whose loop overflows: named with the files, not a bare matrix.
        BadRobust{"loop_overflow", R"({"A": [[-1, 0], [0, -1]], "B": [[1e308, 0], [0, 1]], "C": [[1e308, 0], [0, 1]], "D": [[0, 0], [0, 0]]})",
                  k2, "", "P.json, "},
        BadRobust{"not_an_object", "[1, 2]", k2, "", "P.json: expected a JSON object"},
        BadRobust{"no_form", R"({"ts": 0})", k2, "", "P.json: expected a state space"},
        BadRobust{"missing_field", R"({"A": [[0]], "B": [[1]], "C": [[1]]})", k2, "", "P.json: missing field D"},
        BadRobust{"mistyped_field", R"({"A": [[0]], "B": "one", "C": [[1]], "D": [[0]]})", k2, "", "P.json: B is not an array"},
        BadRobust{"not_rectangular", R"({"A": [[0, 1], [1]], "B": [[1], [0]], "C": [[1, 0]], "D": [[0]]})", k2, "",
                  "P.json: A is not rectangular: row 1 has 1 entry, row 0 has 2 entries"},
        BadRobust{"b_rows", R"({"A": [[0, 1], [-1, 0]], "B": [[1], [0], [0]], "C": [[1, 0]], "D": [[0]]})", k2, "", "P.json: B has 3 rows, A has 2"},
        BadRobust{"c_columns", R"({"A": [[0, 1], [-1, 0]], "B": [[1], [0]], "C": [[1, 0, 0]], "D": [[0]]})", k2, "",
                  "P.json: C has 3 columns, A has 2"},
        BadRobust{"d_size", R"({"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[0, 0]]})", k2, "", "P.json: D has 2 columns, B has 1"},
        BadRobust{"non_square_plant", R"({"A": [[-1]], "B": [[1, 0]], "C": [[1]], "D": [[0, 0]]})", k2, "",
                  "P.json: the plant has 2 inputs and 1 outputs; robust needs a square plant"},
        BadRobust{"controller_size", satellite_ss, R"({"A": [], "B": [], "C": [], "D": [[1]]})", "",
                  "K.json: the controller has 1 inputs and 1 outputs"},
        BadRobust{"nan_string", R"({"A": [], "B": [], "C": [], "D": [["nan", 0], [0, 1]]})", k2, "", "P.json: D[0][0] is not a number (string)"},
        BadRobust{"null_entry", R"({"A": [[0, null], [1, 0]], "B": [[1, 0], [0, 1]], "C": [[1, 0], [0, 1]], "D": [[0, 0], [0, 0]]})", k2, "",
                  "P.json: A[0][1] is not a number (null)"},
        BadRobust{"mixed_ts", R"({"A": [[0.5]], "B": [[1]], "C": [[1]], "D": [[0]], "ts": 0.1})", R"({"A": [], "B": [], "C": [], "D": [[1]]})", "",
                  "K.json: ts is 0, "},
        BadRobust{"mixed_ts_in_tf", R"({"tf": [[{"num": [1], "den": [1, -0.5], "ts": 0.1}, {"num": [1], "den": [1, 1]}]]})", k2, "",
                  "P.json: tf[0][1].ts is 0, tf[0][0].ts is 0.1"},
        BadRobust{"negative_ts", R"({"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[0]], "ts": -1})", k2, "", "P.json: ts is -1"},
        BadRobust{"improper", R"({"tf": [[{"num": [1, 2, 3], "den": [1, 1]}]]})", R"({"pi": [{"kp": 1, "ki": 1}]})", "",
                  "P.json: tf[0][0] is improper"},
        BadRobust{"leading_zero_den", R"({"tf": [[{"num": [1], "den": [0, 1]}]]})", R"({"pi": [{"kp": 1, "ki": 1}]})", "",
                  "P.json: tf[0][0].den: the leading coefficient is 0"},
        BadRobust{"pi_channels", satellite_ss, R"({"pi": [{"kp": 1, "ki": 1}]})", "", "K.json: pi has 1 channels"},
        BadRobust{"pi_missing_ki", satellite_ss, R"({"pi": [{"kp": 1, "ki": 1}, {"kp": 1}]})", "", "K.json: missing field ki"},
        BadRobust{"pi_with_discrete_plant", R"({"A": [[0.5]], "B": [[1]], "C": [[1]], "D": [[0]], "ts": 0.1})", R"({"pi": [{"kp": 1, "ki": 1}]})", "",
                  "K.json: the PI form is continuous"},
        BadRobust{"pi_as_plant", R"({"pi": [{"kp": 1, "ki": 1}]})", R"({"pi": [{"kp": 1, "ki": 1}]})", "", "P.json: pi: the PI form is for controllers only"},
        BadRobust{"ill_posed", R"({"A": [], "B": [], "C": [], "D": [[1]]})", R"({"A": [], "B": [], "C": [], "D": [[-1]]})", "",
                  "the loop is not well posed"},
        BadRobust{"skew_nan", satellite_ss, k2, "--skew nan", "--skew: 'nan' is not a finite number"},
        BadRobust{"skew_inf", satellite_ss, k2, "--skew inf", "--skew: 'inf' is not a finite number"},
        BadRobust{"vehicle_option_with_files", satellite_ss, k2, "--heave-pi 1,2", "--heave-pi: an option of the built-in vehicle"},
        BadRobust{"plant_only", nullptr, nullptr, "--plant P.json", "--controller: give both --plant and --controller"},
        BadRobust{"unknown_models", nullptr, nullptr, "--models foo", "--models: 'foo' is not paper or identified"},
        BadRobust{"bad_gains", nullptr, nullptr, "--heave-pi 400", "--heave-pi: expected two numbers"},
        BadRobust{"bad_ff", nullptr, nullptr, "--heave-pi 1,1 --yaw-pi 1,1 --ff x", "--ff: 'x' is not a number"}),
    [](const ::testing::TestParamInfo<BadRobust>& c) { return std::string(c.param.name); });

TEST(AnalyzeDiskMargin, NonFiniteSkewIsRefused) {
  const auto r = run_cli("analyze --model paper:heave --skew inf");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--skew: 'inf' is not a finite number"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace microrov
