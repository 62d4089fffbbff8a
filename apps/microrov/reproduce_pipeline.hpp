// The paper's workflow end to end on the built-in vehicle (`microrov reproduce`): virtual pool,
// identification, design, analysis, the heave->yaw feed-forward, robustness of the coupled loop
// and verification. Each stage fills a part of Results; the report is written from Results alone.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "microrov/ensemble/ensemble.hpp"
#include "microrov/lti/loop_analysis.hpp"
#include "microrov/lti/robustness.hpp"
#include "microrov/sysid/estimate.hpp"
#include "microrov/tune/campaign.hpp"
#include "microrov/tune/cost.hpp"
#include "microrov/tune/mprl.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "microrov/vehicle/record.hpp"
#include "microrov/vehicle/scenario_metrics.hpp"

namespace microrov::cli {

struct ReproduceSettings {
  std::string out = "out";
  std::string models = "both";  // both, paper, identified
  std::uint64_t seed = 1;
  unsigned runs = 10, agents = 50, iterations = 50;  // Table 3
  bool peers = true;            // the pagmo algorithms beside MPA (on the primary models)
  double horizon_s = 30.0;      // ITAE horizon
  std::size_t decimate = 10;    // 50 Hz records -> 5 Hz identification data
  unsigned mprl_steps = 60;     // MPRL grid per axis
  bool figures = true;
  bool verify = true;           // fly Scenarios I and II (false: models, gains and feed-forward only)
  std::size_t ensemble = 200;   // uncertain vehicles per controller (0: no section 8)
};

// One identified model with its validation.
struct IdentifiedModel {
  std::string key, title, structure;  // e.g. "coupling_armax", "ARMAX [3 3 3 1]"
  std::string input, output;          // column names
  sysid::Identified model;
  lti::TransferFunction continuous{lti::Poly{0.0}, lti::Poly{1.0}};
  bool has_continuous = true;  // false: d2c has no answer (a pole at z = 0)
  double fit_train = 0.0, fit_valid = 0.0;
  sysid::ResidResult resid;
  std::vector<double> t_train, y_train, yhat_train, t_valid, y_valid, yhat_valid;
  std::vector<std::string> notes;
};

struct LoopRow {
  std::string controller;  // "MPRL", "MPA", "paper MPRL", ...
  double kp = 0.0, ki = 0.0;
  lti::LoopAnalysis analysis;
};

struct AxisDesign {
  std::string axis;  // heave, yaw
  lti::TransferFunction plant{lti::Poly{0.0}, lti::Poly{1.0}};
  tune::MprlResult mprl;
  std::vector<tune::CampaignResult> campaigns;  // MPA first, then the peers
  std::vector<LoopRow> loops;                   // MPRL, MPA (and the paper's gains in paper mode)
  // Beside Table 3: MPA on the engineered cost (docs/tuning.md) in wide bounds, and its terms at
  // the best gains. Table 3's rows above stay the paper's ITAE.
  std::optional<tune::CampaignResult> engineered;
  tune::EngineeredTerms engineered_terms;
};

struct ModeResults {
  std::string mode;  // paper, identified
  AxisDesign heave, yaw;
};

struct ScenarioRun {
  std::string label;  // "MPRL", "MPA", "MPA + feed-forward"
  int scenario = 1;
  double heave_to_yaw_ff = 0.0;
  vehicle::Record record{{"t"}};
  vehicle::ScenarioMetrics metrics;
};

// One SISO loop (PI times plant) on its own: the classical margins the paper reads and the disk
// margin (balanced, skew 0) that covers simultaneous gain and phase variations.
struct AxisRobustness {
  lti::Margins classical;
  lti::DiskMargin disk;
};

// One controller on one mode's models, analysed as the 2 x 2 heave-yaw loop of
// vehicle::coupled_plant (the coupling model included) and vehicle::decentralised_pi.
struct RobustnessRow {
  std::string mode;        // paper, identified
  std::string controller;  // "MPRL", "MPA", "MPA + feed-forward" (and the paper's gains in paper mode)
  std::string coupling;    // which model is psi / u_heave
  vehicle::PiGains heave{}, yaw{};
  double heave_to_yaw_ff = 0.0;
  AxisRobustness heave_loop, yaw_loop;  // each loop alone (the feed-forward does not enter them)
  lti::LoopRobustness coupled;          // lti::robustness(plant, controller, 0)
  std::vector<std::vector<lti::PeakGain>> sensitivity_entries;  // peak of |S_o(i, j)|, outputs [z, psi]
  std::optional<lti::FeedbackLoop> loop;  // the closed loop, for the report's figures
};

// One controller flown on the ensemble of uncertain vehicles (section 8).
struct EnsembleRun {
  std::string label;  // "MPRL", "MPA", "MPA + feed-forward", "robust MPA"
  ensemble::Gains gains;
  ensemble::SampleOutcome nominal;
  std::vector<ensemble::SampleOutcome> outcomes;
  ensemble::Summary summary;
};

struct UncertainVehicles {
  vehicle::Uncertainty uncertainty;
  std::uint64_t seed = 1;
  std::vector<std::vector<double>> values;  // each sample's parameter values
  std::vector<EnsembleRun> runs;
  std::string robust_tuning;                // how the robust MPA gains were found
};

struct Results {
  ReproduceSettings settings;
  std::map<std::string, vehicle::Record> experiments;  // heave_train, heave_valid, yaw_train, yaw_valid
  std::vector<IdentifiedModel> identified;             // coupling_tf, coupling_armax, coupling_armax_paper, heave, yaw
  std::vector<ModeResults> modes;
  std::string primary;  // the mode the verification flies
  std::vector<ScenarioRun> scenarios;
  double feed_forward = 0.0;
  std::string feed_forward_source;
  std::vector<RobustnessRow> robustness;  // by mode (as modes), then controller
  std::optional<UncertainVehicles> uncertain;
  std::map<std::string, double> timings_s;
};

// Progress callback: stage name, fraction of the whole run done.
using Progress = std::function<void(const std::string& stage, double done)>;

Results run_pipeline(const ReproduceSettings& s, const Progress& progress);

// Every number of the run (the report's tables are built from the same values). Timings are
// under "timings_s" only, so two runs with one seed give equal JSON apart from that key.
nlohmann::json results_json(const Results& r);

// report.md, report.html and the figures (SVG, PNG, data, script) in s.out.
void write_report(const Results& r, const nlohmann::json& results);

const IdentifiedModel* find_identified(const Results& r, const std::string& key);

// Where a scenario's telemetry goes, relative to the output directory (data/scenario1_mpa.csv).
std::string scenario_file(const ScenarioRun& run);

}  // namespace microrov::cli
