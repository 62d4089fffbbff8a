#include "microrov/station/survey.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "finite_or_null.hpp"
#include "microrov/io/atomic_file.hpp"
#include "microrov/io/csv_table.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/io/read_file.hpp"
#include "microrov/report/figure.hpp"
#include "microrov/vehicle/record.hpp"

namespace microrov::station {

namespace {

constexpr double na = std::numeric_limits<double>::quiet_NaN();

// The log's columns by name (io::CsvTable: comment and blank lines before the header are
// skipped); only the columns the survey uses are parsed, an empty field is NaN (the log's "no
// value"). The table is kept for the messages that name a row's line.
struct LogTable {
  io::CsvTable table;
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows = 0;
  const std::vector<double>* find(const std::string& name) const {
    const auto it = columns.find(name);
    return it == columns.end() ? nullptr : &it->second;
  }
};

LogTable read_log(const std::string& path) {
  LogTable t{io::CsvTable::read(path), {}, 0};
  const io::CsvTable& table = t.table;
  static const char* required[] = {"t", "depth_m", "depth_sp_m", "north_m", "east_m", "turbidity_ntu"};
  static const char* optional[] = {"north_true_m", "east_true_m", "turbidity_true_ntu"};
  const std::string hint = " (a `microrov station` log is expected)";
  for (const char* r : required) t.columns[r] = table.numbers(table.require(r, hint), io::EmptyField::nan);
  // 0 reading, 1 rail, 2 no reading, 3 below zero; empty: no reading.
  t.columns["turbidity_status"] = table.integers(table.require("turbidity_status", hint), 0, 3, io::EmptyField::nan);
  for (const char* o : optional)
    if (const auto c = table.find(o)) t.columns[o] = table.numbers(*c, io::EmptyField::nan);
  t.rows = table.rows();
  if (t.rows == 0) throw std::runtime_error(path + ": no rows after the header");
  return t;
}

// The profile's bin of a depth; throws naming the row for a depth no bin can hold (a long has
// no room for it: the log is not of this world).
long depth_bin(const io::CsvTable& table, std::size_t row, double z, double bin_m) {
  const double k = std::round(z / bin_m);
  if (!(std::abs(k) < 1e15))
    throw std::runtime_error(table.where_row(row) + "column 'depth_m': " + fmt::format("{:g}", z) + " m is beyond any depth");
  return static_cast<long>(k);
}

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string(); }

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x * x;
  return v.empty() ? na : std::sqrt(s / static_cast<double>(v.size()));
}

report::Series series(std::string label, std::string style, std::vector<double> x = {}, std::vector<double> y = {}) {
  report::Series s;
  s.label = std::move(label);
  s.style = std::move(style);
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

}  // namespace

SurveyResult make_survey(const std::string& log_csv, const std::string& out_dir, const SurveyOptions& opt) {
  if (!(opt.bin_m > 0.0) || !(opt.settle_s >= 0.0) || !(opt.settle_tolerance_m > 0.0))
    throw std::invalid_argument("survey: bin_m and settle_tolerance_m must be > 0 and settle_s >= 0");
  const LogTable log = read_log(log_csv);
  const std::vector<double>& t = *log.find("t");
  const std::vector<double>& z = *log.find("depth_m");
  const std::vector<double>& z_sp = *log.find("depth_sp_m");
  const std::vector<double>& x = *log.find("north_m");
  const std::vector<double>& y = *log.find("east_m");
  const std::vector<double>& ntu = *log.find("turbidity_ntu");
  const std::vector<double>& status = *log.find("turbidity_status");
  const std::vector<double>* x_true = log.find("north_true_m");
  const std::vector<double>* y_true = log.find("east_true_m");
  const std::vector<double>* ntu_true = log.find("turbidity_true_ntu");
  const bool truth = x_true && y_true && ntu_true;
  const std::size_t n = log.rows;

  SurveyResult r;
  r.rows = n;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the survey directory: " + ec.message());

  // survey.csv, and the counts. A reading is a number with status 0; anything else is flagged.
  std::string csv = "t,x_m,y_m,depth_m,turbidity_ntu,turbidity_status\n";
  std::vector<double> distance(n, na);
  double run = 0.0, last_x = na, last_y = na;
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = status[i] == 0.0 && std::isfinite(ntu[i]);
    if (ok) ++r.readings;
    else if (status[i] == 1.0) ++r.rail;
    else if (status[i] == 3.0) ++r.below_zero;
    else ++r.missing;
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      if (std::isfinite(last_x)) run += std::hypot(x[i] - last_x, y[i] - last_y);
      last_x = x[i];
      last_y = y[i];
      distance[i] = run;
    }
    csv += fmt::format("{},{},{},{},{},{}\n", num(t[i]), num(x[i]), num(y[i]), num(z[i]), ok ? num(ntu[i]) : std::string(),
                       std::isnan(status[i]) ? 2 : static_cast<int>(status[i]));  // 0 to 3, checked by read_log
  }
  r.track_length_m = run;
  io::write_file_atomically(out_dir + "/survey.csv", csv);
  r.files.push_back("survey.csv");

  // The profile: settled readings binned by the measured depth.
  std::map<long, std::vector<std::size_t>> bins;
  double sp_since = na;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || !(z_sp[i] == z_sp[i - 1])) sp_since = t[i];
    const bool settled = std::isfinite(z_sp[i]) && t[i] - sp_since >= opt.settle_s && std::abs(z[i] - z_sp[i]) <= opt.settle_tolerance_m;
    if (settled && status[i] == 0.0 && std::isfinite(ntu[i]) && std::isfinite(z[i]))
      bins[depth_bin(log.table, i, z[i], opt.bin_m)].push_back(i);
  }
  std::vector<double> profile_errors;
  std::string pcsv = truth ? "depth_m,n,mean_ntu,std_ntu,true_mean_ntu\n" : "depth_m,n,mean_ntu,std_ntu\n";
  for (const auto& [k, idx] : bins) {
    if (idx.size() < std::max<std::size_t>(opt.min_bin_readings, 2)) continue;
    ProfileBin b;
    b.depth_m = static_cast<double>(k) * opt.bin_m;
    b.n = idx.size();
    double s = 0.0, s2 = 0.0, st = 0.0;
    for (const std::size_t i : idx) s += ntu[i];
    b.mean_ntu = s / static_cast<double>(b.n);
    for (const std::size_t i : idx) s2 += (ntu[i] - b.mean_ntu) * (ntu[i] - b.mean_ntu);
    b.std_ntu = std::sqrt(s2 / static_cast<double>(b.n - 1));
    if (truth) {
      std::size_t m = 0;
      for (const std::size_t i : idx)
        if (std::isfinite((*ntu_true)[i])) st += (*ntu_true)[i], ++m;
      if (m > 0) {
        b.true_mean_ntu = st / static_cast<double>(m);
        profile_errors.push_back(b.mean_ntu - *b.true_mean_ntu);
      }
    }
    pcsv += fmt::format("{},{},{},{}", num(b.depth_m), b.n, num(b.mean_ntu), num(b.std_ntu));
    if (truth) pcsv += "," + (b.true_mean_ntu ? num(*b.true_mean_ntu) : std::string());
    pcsv += "\n";
    r.profile.push_back(b);
  }
  io::write_file_atomically(out_dir + "/profile.csv", pcsv);
  r.files.push_back("profile.csv");

  nlohmann::json j;
  j["generator"] = "microrov survey 0.1.0";
  j["log"] = log_csv;
  const std::filesystem::path sidecar = std::filesystem::path(log_csv).replace_extension(".json");
  if (std::filesystem::is_regular_file(sidecar)) {
    // The run's seed, transport and mission, as the station recorded them.
    const nlohmann::json meta = nlohmann::json::parse(io::read_file(sidecar.string()), nullptr, false);
    if (meta.is_object())
      for (const char* k : {"seed", "transport", "mission", "completed"})
        if (meta.contains(k)) j["run"][k] = meta[k];
  }
  j["options"] = {{"bin_m", opt.bin_m}, {"settle_s", opt.settle_s}, {"settle_tolerance_m", opt.settle_tolerance_m},
                  {"min_bin_readings", opt.min_bin_readings}};
  j["rows"] = r.rows;
  j["readings"] = r.readings;
  j["flagged"] = {{"rail", r.rail}, {"below_zero", r.below_zero}, {"no_reading", r.missing}};
  j["track_length_m"] = r.track_length_m;
  j["track_end_m"] = {{"x", finite_or_null(last_x)}, {"y", finite_or_null(last_y)}};
  nlohmann::json prof = nlohmann::json::array();
  for (const ProfileBin& b : r.profile) {
    nlohmann::json e = {{"depth_m", b.depth_m}, {"n", b.n}, {"mean_ntu", b.mean_ntu}, {"std_ntu", b.std_ntu}};
    if (b.true_mean_ntu) e["true_mean_ntu"] = *b.true_mean_ntu;
    prof.push_back(e);
  }
  j["profile"] = prof;
  if (truth) {
    // The simulator knows where the vehicle was and what the water held there.
    double dr_max = 0.0, dr_end = na;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite((*x_true)[i])) continue;
      dr_end = std::hypot(x[i] - (*x_true)[i], y[i] - (*y_true)[i]);
      dr_max = std::max(dr_max, dr_end);
    }
    double worst = 0.0;
    for (const double e : profile_errors) worst = std::max(worst, std::abs(e));
    j["truth"] = {{"dead_reckoning_error_end_m", finite_or_null(dr_end)},
                  {"dead_reckoning_error_max_m", dr_max},
                  {"dead_reckoning_error_end_pct_of_track", r.track_length_m > 0.0 ? finite_or_null(100.0 * dr_end / r.track_length_m) : nullptr},
                  {"profile_error_rms_ntu", finite_or_null(rms(profile_errors))},
                  {"profile_error_max_ntu", profile_errors.empty() ? nlohmann::json(nullptr) : nlohmann::json(worst)}};
  }
  j["files"] = {"survey.csv", "profile.csv", "survey.json"};

  std::vector<report::FigureFiles> figures;
  if (opt.figures) {
    // Turbidity against depth, depth downwards.
    report::Panel pp;
    pp.title = "Turbidity profile";
    pp.xlabel = "turbidity (NTU)";
    pp.ylabel = "depth (m)";
    report::Series readings = series("readings", "points");
    double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
    for (std::size_t i = 0; i < n; ++i) {
      if (status[i] != 0.0 || !std::isfinite(ntu[i]) || !std::isfinite(z[i])) continue;
      readings.x.push_back(ntu[i]);
      readings.y.push_back(z[i]);
      zmin = std::min(zmin, z[i]);
      zmax = std::max(zmax, z[i]);
    }
    if (!readings.x.empty()) pp.series.push_back(readings);
    report::Series mean = series(fmt::format("settled mean per {:g} m", opt.bin_m), "linespoints");
    report::Series lo = series("mean +- 1 std", "dashed"), hi = series("", "dashed"), tru = series("the water at the vehicle", "lines");
    for (const ProfileBin& b : r.profile) {
      mean.x.push_back(b.mean_ntu);
      mean.y.push_back(b.depth_m);
      lo.x.push_back(b.mean_ntu - b.std_ntu);
      hi.x.push_back(b.mean_ntu + b.std_ntu);
      lo.y.push_back(b.depth_m);
      hi.y.push_back(b.depth_m);
      if (b.true_mean_ntu) {
        tru.x.push_back(*b.true_mean_ntu);
        tru.y.push_back(b.depth_m);
      }
    }
    for (report::Series* s : {&mean, &lo, &hi, &tru})
      if (!s->x.empty()) pp.series.push_back(*s);
    // Depth downwards, over the readings' depths.
    std::optional<std::pair<double, double>> depth_axis;
    if (std::isfinite(zmin)) depth_axis = std::pair{zmax + 0.1, std::max(0.0, zmin - 0.1)};
    pp.y_range = depth_axis;
    if (pp.series.empty()) pp.series.push_back(series("no readings", "points", {0.0}, {0.0}));
    report::Figure fp;
    fp.name = "survey_profile";
    fp.caption = "Turbidity against depth";
    fp.panels = {pp};
    fp.panel_height_px = 600;
    fp.width_px = 700;

    // The track coloured by turbidity, and the curtain along it.
    report::Panel plan;
    plan.title = "Track (dead reckoning), coloured by turbidity";
    plan.xlabel = "East (m)";
    plan.ylabel = "North (m)";
    plan.cblabel = "turbidity (NTU)";
    plan.equal_axes = true;
    report::Panel curtain;
    curtain.title = "Depth along the track";
    curtain.xlabel = "distance run (m)";
    curtain.ylabel = "depth (m)";
    curtain.cblabel = "turbidity (NTU)";
    report::Series track = series("", "palette"), cut = series("", "palette");
    report::Series path = series("dead reckoning", "lines"), real = series("true track", "dashed");
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
      path.x.push_back(y[i]);
      path.y.push_back(x[i]);
      if (truth && std::isfinite((*x_true)[i])) {
        real.x.push_back((*y_true)[i]);
        real.y.push_back((*x_true)[i]);
      }
      if (status[i] != 0.0 || !std::isfinite(ntu[i])) continue;
      track.x.push_back(y[i]);
      track.y.push_back(x[i]);
      track.color.push_back(ntu[i]);
      if (std::isfinite(z[i])) {
        cut.x.push_back(distance[i]);
        cut.y.push_back(z[i]);
        cut.color.push_back(ntu[i]);
      }
    }
    for (report::Series* s : {&path, &real, &track})
      if (!s->x.empty()) plan.series.push_back(*s);
    if (!cut.x.empty()) curtain.series.push_back(cut);
    curtain.y_range = depth_axis;
    if (plan.series.empty()) plan.series.push_back(series("no track", "points", {0.0}, {0.0}));
    if (curtain.series.empty()) curtain.series.push_back(series("no readings", "points", {0.0}, {0.0}));
    report::Figure ft;
    ft.name = "survey_track";
    ft.caption = "The survey's track coloured by turbidity";
    ft.panels = {plan, curtain};
    ft.panel_height_px = 450;
    ft.width_px = 800;

    figures = {report::write_figure(fp, out_dir), report::write_figure(ft, out_dir)};
  }
  std::vector<std::string> drawn;
  for (const report::FigureFiles& f : figures)
    for (const std::string& file : {f.svg, f.png}) drawn.push_back(std::filesystem::path(file).filename().string());
  if (!drawn.empty()) j["figures"] = drawn;
  // survey.json before the figures are drawn: the numbers are kept when they cannot be.
  io::write_file_atomically(out_dir + "/survey.json", io::json_text(j) + "\n");
  r.files.push_back("survey.json");
  if (!figures.empty()) report::render(figures, out_dir);
  r.files.insert(r.files.end(), drawn.begin(), drawn.end());
  r.summary = j;
  return r;
}

}  // namespace microrov::station
