#include "survey.hpp"

#include <fmt/core.h>

#include <iostream>
#include <memory>

#include "cli_support.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/station/survey.hpp"

namespace microrov::cli {

namespace {

struct SurveyArgs {
  std::string log, out = "survey";
  std::vector<std::string> logs;  // as given: several when a pattern matched several logs
  station::SurveyOptions opt;
  bool no_figures = false, json = false;
};

void run(const SurveyArgs& a) {
  station::SurveyOptions o = a.opt;
  o.figures = !a.no_figures;
  if (!(o.bin_m > 0.0)) throw InputError("--bin: must be > 0 m");
  check_range(o.bin_m, 0.001, 30.0, "--bin", "m");  // a bin index per depth / bin: finer than 1 mm overflows it
  check_range(o.settle_s, 0.0, 86400.0, "--settle", "s");
  if (!(o.settle_tolerance_m > 0.0)) throw InputError("--settle-tolerance: must be > 0 m");
  station::SurveyResult r;
  try {
    r = station::make_survey(a.log, a.out, o);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  if (a.json) {
    std::cout << io::json_text(r.summary) << "\n";
    return;
  }
  fmt::print("{}: {} rows, {} turbidity readings, {} at a rail, {} below the sensor's zero, {} without a reading; track {:.1f} m\n",
             a.log, r.rows, r.readings, r.rail, r.below_zero, r.missing, r.track_length_m);
  fmt::print("{:>8} {:>6} {:>10} {:>9}{}\n", "depth_m", "n", "mean_NTU", "std_NTU", r.summary.contains("truth") ? "  true_NTU" : "");
  for (const station::ProfileBin& b : r.profile)
    fmt::print("{:8.2f} {:6} {:10.3f} {:9.3f}{}\n", b.depth_m, b.n, b.mean_ntu, b.std_ntu,
               b.true_mean_ntu ? fmt::format(" {:9.3f}", *b.true_mean_ntu) : "");
  if (r.summary.contains("truth")) {
    const nlohmann::json& tr = r.summary["truth"];
    if (tr["profile_error_rms_ntu"].is_number())
      fmt::print("profile error against the simulated water: {:.3f} NTU RMS, {:.3f} NTU max\n",
                 tr["profile_error_rms_ntu"].get<double>(), tr["profile_error_max_ntu"].get<double>());
    if (tr["dead_reckoning_error_end_m"].is_number())
      fmt::print("dead reckoning against the true track: {:.2f} m at the end, {:.2f} m at most\n",
                 tr["dead_reckoning_error_end_m"].get<double>(), tr["dead_reckoning_error_max_m"].get<double>());
  }
  std::string files;
  for (const std::string& f : r.files) files += (files.empty() ? "" : ", ") + f;
  fmt::print("wrote {}/: {}\n", a.out, files);
}

}  // namespace

void add_survey(CLI::App& app) {
  auto a = std::make_shared<SurveyArgs>();
  CLI::App* sub = app.add_subcommand("survey", "Survey product from a station log: track, turbidity profile, figures");
  sub->add_option("log", a->logs, "The station's CSV log (microrov station --log DIR; of several, the newest is used)")->required();
  sub->add_option("--out", a->out, "Output directory")->default_val("survey");
  sub->add_option("--bin", a->opt.bin_m, "Depth bin of the profile, m")->default_val(0.1);
  sub->add_option("--settle", a->opt.settle_s, "A reading counts once the depth setpoint has stood this long, s")->default_val(5.0);
  sub->add_option("--settle-tolerance", a->opt.settle_tolerance_m, "... and the depth is this near it, m")->default_val(0.05);
  sub->add_flag("--no-figures", a->no_figures, "Write the CSV and JSON only (no gnuplot)");
  sub->add_flag("--json", a->json, "Print survey.json");
  sub->callback([a] {
    a->log = newest_file(a->logs, "log");
    run(*a);
  });
}

}  // namespace microrov::cli
