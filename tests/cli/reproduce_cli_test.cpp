// End to end: `microrov reproduce` on a reduced optimiser budget, checked as a reader would check
// the report: the models pass the residual tests the paper reports, every verdict is computed,
// every file is there, the HTML shows every figure, and one seed gives one results.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "run_cli.hpp"

namespace {

using microrov::testing::run_cli;
using microrov::testing::slurp;
using nlohmann::json;
namespace fs = std::filesystem;

const char* kReduced = " --runs 2 --agents 10 --iterations 5 --mprl-steps 16 --ensemble 24 --quiet";

struct Run {
  std::string dir;
  json results;
  json summary;
};

const Run& reduced_run() {
  static const Run run = [] {
    Run r;
    r.dir = ::testing::TempDir() + "microrov_reproduce_" + std::to_string(::getpid());
    fs::remove_all(r.dir);
    const auto res = run_cli("reproduce --out " + r.dir + kReduced + " --json");
    EXPECT_EQ(res.exit_code, 0) << res.err;
    EXPECT_TRUE(res.err.empty()) << "--quiet leaves stderr empty: " << res.err;
    r.summary = json::parse(res.out);
    r.results = json::parse(slurp(r.dir + "/results.json"));
    return r;
  }();
  return run;
}

TEST(ReproduceCli, IdentifiedModelsPassTheResidualTestsThePaperReports) {
  const json& id = reduced_run().results["identification"];
  // Fig 8: the TF model's residuals are uncorrelated with the input but not white.
  EXPECT_TRUE(id["coupling_tf"]["resid"]["ccf_pass"].get<bool>());
  EXPECT_FALSE(id["coupling_tf"]["resid"]["acf_pass"].get<bool>());
  // Fig 11: the ARMAX model passes both.
  EXPECT_TRUE(id["coupling_armax"]["resid"]["acf_pass"].get<bool>());
  EXPECT_TRUE(id["coupling_armax"]["resid"]["ccf_pass"].get<bool>());
  for (const char* key : {"coupling_tf", "coupling_armax", "heave", "yaw"}) {
    EXPECT_GT(id[key]["fit_pct"].get<double>(), 80.0) << key;
    EXPECT_GT(id[key]["validation"]["fit_pct"].get<double>(), 80.0) << key;
    EXPECT_TRUE(id[key]["model"]["continuous"]["den"].is_array()) << key;
  }
  // The saved models are what `--model F.json` reads.
  const auto a = run_cli("analyze --model " + reduced_run().dir + "/models/heave.json --pi 400,120 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_TRUE(json::parse(a.out)["closed_loop"]["stable"].get<bool>());
}

TEST(ReproduceCli, EverySpecVerdictIsComputed) {
  const json& design = reduced_run().results["design"];
  ASSERT_TRUE(design.contains("identified"));
  ASSERT_TRUE(design.contains("paper"));
  int verdicts = 0;
  for (const auto& [mode, m] : design.items()) {
    for (const char* axis : {"heave", "yaw"}) {
      const json& loops = m[axis]["loops"];
      ASSERT_GE(loops.size(), 2u) << mode << " " << axis;
      for (const json& l : loops) {
        for (const char* v : {"stable", "peak_time", "overshoot", "settling_time", "infinite_gain_margin", "phase_margin", "all"}) {
          ASSERT_TRUE(l["verdict"][v].is_boolean()) << mode << " " << axis << " " << l["controller"] << " " << v;
          ++verdicts;
        }
        EXPECT_TRUE(l["step"].is_object()) << mode << " " << axis << " " << l["controller"];
      }
    }
    EXPECT_EQ(m["phase_margin_rule"].size(), m["heave"]["loops"].size());
  }
  EXPECT_EQ(verdicts, 7 * 2 * (2 + 4));  // identified: MPRL, MPA; paper: those and the paper's two
  // The paper's own gains on its own models: Table 5's phase margins (columns as computed).
  const json& pl = design["paper"]["heave"]["loops"];
  for (const json& l : pl)
    if (l["controller"] == "paper MPA") {
      EXPECT_NEAR(l["phase_margin_deg"].get<double>(), 68.49, 0.01);
    }
}

TEST(ReproduceCli, VerificationAndFeedForwardAreReported) {
  const json& r = reduced_run().results;
  const json& runs = r["verification"]["runs"];
  ASSERT_EQ(runs.size(), 5u);  // I and II with MPRL and MPA, and I with the feed-forward
  for (const json& run : runs) {
    EXPECT_LT(run["metrics"]["yaw_error_rad"]["peak"].get<double>(), run["scenario"] == 1 ? 0.5 : 0.6) << run["label"];
    EXPECT_GE(run["metrics"]["saturated_s"].get<double>(), 0.0);
    EXPECT_TRUE(fs::file_size(reduced_run().dir + "/" + run["file"].get<std::string>()) > 1000) << run["file"];
  }
  const json& ff = r["feed_forward"];
  EXPECT_LT(ff["gain"].get<double>(), 0.0);
  EXPECT_GT(ff["yaw_peak_rad"]["reduction_pct"].get<double>(), 20.0);
  EXPECT_GT(ff["yaw_rms_rad"]["reduction_pct"].get<double>(), 20.0);
  EXPECT_EQ(reduced_run().summary["feed_forward"], ff);
}

// Section 8: every controller on the same ensemble, pass rates with intervals, and the
// feed-forward's effect on the heading error holding across the vehicles.
TEST(ReproduceCli, UncertainVehiclesAreReportedForEveryController) {
  const json& u = reduced_run().results["uncertain_vehicles"];
  EXPECT_EQ(u["size"], 24);
  EXPECT_EQ(u["seed"], 1);
  EXPECT_GE(u["parameters"].size(), 25u);
  std::vector<std::string> labels;
  std::map<std::string, double> heading_p50;
  for (const json& run : u["runs"]) {
    labels.push_back(run["controller"]);
    ASSERT_EQ(run["pass_rates"].size(), 7u);
    for (const json& p : run["pass_rates"]) {
      EXPECT_EQ(p["total"], 24);
      EXPECT_LE(p["interval"][0].get<double>(), p["rate"].get<double>());
      EXPECT_GE(p["interval"][1].get<double>(), p["rate"].get<double>());
    }
    for (const json& m : run["metrics"])
      if (m["metric"] == "scenario1.yaw_peak_rad") heading_p50[run["controller"]] = m["p50"].get<double>();
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"MPRL", "MPA", "MPA + feed-forward", "engineered MPA", "robust MPA"}));
  EXPECT_LT(heading_p50["MPA + feed-forward"], 0.8 * heading_p50["MPA"]);
  const std::string md = slurp(reduced_run().dir + "/report.md");
  EXPECT_NE(md.find("## 8. Uncertain vehicles"), std::string::npos);
  EXPECT_NE(md.find("fig_uncertain_steps"), std::string::npos);
}

TEST(ReproduceCli, FilesArePresentAndTheHtmlShowsEveryFigure) {
  const std::string& dir = reduced_run().dir;
  for (const char* f : {"results.json", "report.md", "report.html", "data/heave_train.csv", "data/heave_train.csv.json",
                        "data/yaw_valid.csv", "models/coupling_armax.json"})
    EXPECT_GT(fs::file_size(dir + "/" + f), 100u) << f;
  std::set<std::string> figures;
  for (const auto& e : fs::directory_iterator(dir + "/figures"))
    if (e.path().extension() == ".gp") figures.insert(e.path().stem().string());
  for (const char* f : {"fig05_experiments", "fig07_tf_fit", "fig08_tf_resid", "fig10_armax_fit", "fig11_armax_resid", "fig13_armax_validation",
                        "fig15_mprl_heave", "fig16_mprl_yaw", "fig18_bode_heave", "fig19_bode_yaw", "fig_convergence",
                        "fig_steps_identified", "fig_steps_paper", "fig20_scenario1", "fig21_scenario2", "fig_robust_sigma",
                        "fig_robust_disks"})
    EXPECT_TRUE(figures.count(f)) << f;
  const std::string md = slurp(dir + "/report.md");
  for (const std::string& f : figures) {
    for (const char* ext : {".svg", ".png", ".dat"}) EXPECT_GT(fs::file_size(dir + "/figures/" + f + ext), 200u) << f << ext;
    EXPECT_NE(md.find("figures/" + f + ".svg"), std::string::npos) << f;
  }
  for (const char* heading : {"Table 4, heave", "Table 5, yaw", "Scenario", "feed-forward", "## 7. Robustness"})
    EXPECT_NE(md.find(heading), std::string::npos) << heading;

  // Rendered by a browser: every embedded figure decodes (the report counts them on load).
  const std::string dom = dir + "/dom.html";
  const std::string cmd = "chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --virtual-time-budget=10000 --dump-dom file://" +
                          fs::absolute(dir + "/report.html").string() + " >" + dom + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "headless chromium failed (scripts/setup.sh installs it): " << cmd;
  const std::string page = slurp(dom), key = "data-figures-loaded=\"";
  const std::size_t at = page.find(key);
  ASSERT_NE(at, std::string::npos) << "no figure count in the DOM";
  const std::string count = page.substr(at + key.size(), page.find('"', at + key.size()) - at - key.size());  // "ok/total"
  const std::size_t slash = count.find('/');
  ASSERT_NE(slash, std::string::npos) << count;
  EXPECT_EQ(count.substr(0, slash), count.substr(slash + 1)) << "figures missing in the rendered report: " << count;
  EXPECT_EQ(std::stoul(count.substr(slash + 1)), figures.size());
}

// A number of results.json: infinities are "inf".
double value(const json& x) {
  if (x.is_string()) return x == "inf" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  return x.get<double>();
}

TEST(ReproduceCli, RobustnessOfTheCoupledLoopIsReportedForEveryModeAndController) {
  const json& r = reduced_run().results;
  ASSERT_TRUE(r.contains("robustness"));
  EXPECT_EQ(r["robustness"]["skew"].get<double>(), 0.0);
  const json& rows = r["robustness"]["rows"];
  for (const char* mode : {"identified", "paper"}) {
    for (const char* controller : {"MPRL", "MPA", "MPA + feed-forward"}) {
      const json* found = nullptr;
      for (const json& row : rows)
        if (row["mode"] == mode && row["controller"] == controller) found = &row;
      ASSERT_NE(found, nullptr) << mode << " " << controller;
      const json& row = *found;
      const std::string what = std::string(mode) + " " + controller;
      EXPECT_EQ(row["heave_to_yaw_ff"].get<double>(),
                std::string(controller) == "MPA + feed-forward" ? r["feed_forward"]["gain"].get<double>() : 0.0)
          << what;
      const json& c = row["coupled"];
      ASSERT_TRUE(c["stable"].get<bool>()) << what;
      const double heave = value(row["heave_loop"]["disk"]["alpha"]), yaw = value(row["yaw_loop"]["disk"]["alpha"]);
      ASSERT_GT(std::min(heave, yaw), 0.0) << what;
      for (const char* at : {"input", "output"}) {
        // Plant and controller are lower triangular: the multiloop margin is the worse loop's.
        const double multi = value(c[std::string(at) + "_multiloop"]["margin"]["alpha"]);
        EXPECT_NEAR(multi, std::min(heave, yaw), 1e-6) << what << " " << at;
        const json& lat = c[std::string(at) + "_loop_at_a_time"];
        ASSERT_EQ(lat.size(), 2u) << what << " " << at;
        for (const json& channel : lat) EXPECT_LE(multi, value(channel["alpha"]) + 1e-9) << what << " " << at;
      }
      EXPECT_GE(value(c["sensitivity_peak"]["value"]), 1.0) << what;
      EXPECT_TRUE(row["heave_loop"]["classical"]["phase_margin_deg"].is_number()) << what;
    }
  }
  // The paper's loops have an infinite classical gain margin; their disks bound the gain to a few dB.
  for (const json& row : rows)
    if (row["mode"] == "paper") {
      EXPECT_EQ(row["heave_loop"]["classical"]["gain_margin_db"], "inf") << row["controller"];
      EXPECT_LT(value(row["heave_loop"]["disk"]["gain_margin_db"][1]), 20.0) << row["controller"];
    }
  EXPECT_TRUE(r["timings_s"].contains("robustness"));
  const std::string md = slurp(reduced_run().dir + "/report.md");
  EXPECT_NE(md.find("## 7. Robustness"), std::string::npos);
  EXPECT_LT(md.find("## 6. Beyond the paper"), md.find("## 7. Robustness"));
  for (const char* f : {"fig_robust_sigma", "fig_robust_disks"})
    EXPECT_GT(fs::file_size(reduced_run().dir + "/figures/" + f + ".svg"), 200u) << f;
}

TEST(ReproduceCli, OneSeedGivesOneResultsJsonApartFromTimings) {
  const std::string dir = reduced_run().dir + "_again";
  fs::remove_all(dir);
  const auto res = run_cli("reproduce --out " + dir + kReduced + " --no-figures");
  ASSERT_EQ(res.exit_code, 0) << res.err;
  json a = reduced_run().results, b = json::parse(slurp(dir + "/results.json"));
  a.erase("timings_s");
  b.erase("timings_s");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a["settings"]["seed"], 1);
  fs::remove_all(dir);
}

TEST(ReproduceCli, PaperModeAndBadInput) {
  const std::string dir = reduced_run().dir + "_paper";
  const auto res = run_cli("reproduce --models paper --out " + dir + kReduced + " --no-figures --no-peers --json");
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const json j = json::parse(slurp(dir + "/results.json"));
  EXPECT_FALSE(j["design"].contains("identified"));
  EXPECT_TRUE(j["identification"].empty());
  EXPECT_EQ(j["design"]["paper"]["heave"]["campaigns"].size(), 1u);
  // The engineered design beside Table 3's ITAE: its own campaign, weights and terms.
  for (const char* axis : {"heave", "yaw"}) {
    const json& e = j["design"]["paper"][axis]["engineered"];
    EXPECT_EQ(e["cost"], "engineered") << axis;
    EXPECT_EQ(e["runs"].size(), 2u) << axis;
    EXPECT_EQ(e["bounds"][1], 2000.0) << axis;
    EXPECT_TRUE(e["terms"].contains("specs")) << axis;
    EXPECT_TRUE(e["weights"].contains("noise")) << axis;
  }
  EXPECT_EQ(j["robustness"]["rows"].size(), 5u);  // MPRL, MPA, MPA + feed-forward and the paper's two
  fs::remove_all(dir);
  const auto bad = run_cli("reproduce --models pool --out " + dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--models"), std::string::npos) << bad.err;
  EXPECT_EQ(run_cli("reproduce --runs 0 --out " + dir).exit_code, 2);
}

}  // namespace
