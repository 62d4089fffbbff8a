#include "microrov/sysid/id_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "microrov/io/csv_table.hpp"

namespace microrov::sysid {

namespace {

std::string fmt_g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void check_finite(const std::vector<double>& v, const std::string& what, const std::string& where) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) throw DataError(where + what + " sample " + std::to_string(k) + " is not finite");
}

}  // namespace

IdData::IdData(std::vector<double> input, std::vector<double> output, double sample_time)
    : IdData(std::vector<std::vector<double>>{std::move(input)}, std::move(output), sample_time) {}

IdData::IdData(std::vector<std::vector<double>> inputs, std::vector<double> output, double sample_time)
    : u(std::move(inputs)), y(std::move(output)), ts(sample_time) {
  for (std::size_t i = 0; i < u.size(); ++i) {
    input_names.push_back(u.size() == 1 ? "u" : std::string("u").append(std::to_string(i + 1)));
    input_units.emplace_back();
  }
  validate();
}

std::vector<double> IdData::time() const {
  std::vector<double> t(size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = t0 + static_cast<double>(k) * ts;
  return t;
}

void IdData::validate() const {
  if (!(ts > 0.0) || !std::isfinite(ts)) throw DataError(where() + "sample time must be a positive number");
  if (input_names.size() != u.size()) throw DataError(where() + "one name per input is required");
  if (!input_units.empty() && input_units.size() != u.size()) throw DataError(where() + "one unit per input is required");
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (u[i].size() != y.size())
      throw DataError(where() + "input '" + input_names[i] + "' has " + std::to_string(u[i].size()) +
                      " samples, the output " + std::to_string(y.size()));
    check_finite(u[i], "input '" + input_names[i] + "'", where());
  }
  check_finite(y, "output '" + output_name + "'", where());
}

std::string unit_from_name(const std::string& column) {
  static const std::pair<const char*, const char*> suffixes[] = {
      {"_rad_s", "rad/s"}, {"_m_s", "m/s"}, {"_deg_s", "deg/s"}, {"_n_m", "N m"}, {"_rad", "rad"},
      {"_deg", "deg"},     {"_m", "m"},     {"_n", "N"},         {"_s", "s"}};
  for (const auto& [suffix, unit] : suffixes) {
    const std::string s(suffix);
    if (column.size() > s.size() && column.compare(column.size() - s.size(), s.size(), s) == 0) return unit;
  }
  return "";
}

TimeUnit parse_time_unit(const std::string& name) {
  if (name == "s") return TimeUnit::s;
  if (name == "ms") return TimeUnit::ms;
  if (name == "us") return TimeUnit::us;
  throw std::invalid_argument("unknown time unit '" + name + "' (use s, ms or us)");
}

const char* to_string(TimeUnit u) {
  switch (u) {
    case TimeUnit::s: return "s";
    case TimeUnit::ms: return "ms";
    case TimeUnit::us: return "us";
  }
  return "?";
}

double seconds_per(TimeUnit u) {
  switch (u) {
    case TimeUnit::s: return 1.0;
    case TimeUnit::ms: return 1e-3;
    case TimeUnit::us: return 1e-6;
  }
  return 1.0;
}

namespace {

double median(std::vector<double> v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  const double hi = v[m];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)));
}

// x sampled at the increasing times t, linearly interpolated at the grid's times (within t).
std::vector<double> interpolate(const std::vector<double>& t, const std::vector<double>& x, const std::vector<double>& grid) {
  std::vector<double> out(grid.size());
  std::size_t j = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double g = grid[k];
    while (j + 2 < t.size() && t[j + 1] < g) ++j;
    const double w = std::clamp((g - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0);
    out[k] = x[j] + w * (x[j + 1] - x[j]);
  }
  return out;
}

// The most samples a resampled record may have (80 MB a signal).
constexpr double max_resampled_samples = 1e7;

// "1 %", "0.5 %": a fraction for messages.
std::string pct(double fraction) { return fmt_g(100.0 * fraction) + " %"; }

// The hint for a time column whose interval is a thousand (a million) times too long.
std::string unit_hint(double interval_s, TimeUnit unit) {
  if (unit != TimeUnit::s || !(interval_s > 1.0)) return "";
  return interval_s > 1000.0 ? " (microseconds? give --time-unit us)" : " (milliseconds? give --time-unit ms)";
}

}  // namespace

IdData read_csv(const std::string& path, const std::vector<std::string>& inputs, const std::string& output,
                const CsvOptions& opt, CsvReport* report) {
  if (inputs.empty()) throw DataError(path + ": no input column given");
  if (!(opt.ts >= 0.0) || !std::isfinite(opt.ts)) throw DataError(path + ": the given sample time must be positive");
  if (!(opt.jitter_tolerance >= 0.0 && opt.jitter_tolerance < 1.0))
    throw DataError(path + ": the jitter tolerance must be a fraction in [0, 1)");
  CsvReport rep;
  IdData d;
  std::vector<double> t;
  try {
    io::CsvReadOptions ro;
    ro.delimiter = opt.delimiter;
    const io::CsvTable table = io::CsvTable::read(path, ro);
    std::vector<std::size_t> in_col;
    for (const std::string& name : inputs) in_col.push_back(table.require(name));
    const std::size_t out_col = table.require(output);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (in_col[i] == out_col) throw DataError(path + ": column '" + output + "' cannot be both input and output");
      for (std::size_t j = 0; j < i; ++j)
        if (in_col[j] == in_col[i]) throw DataError(path + ": input column '" + inputs[i] + "' is given twice");
    }
    const std::optional<std::size_t> t_col = opt.time_column.empty() ? std::nullopt : table.find(opt.time_column);
    if (!t_col && opt.ts <= 0.0)
      throw DataError(table.where_header() +
                      (opt.time_column.empty() ? std::string("no time column given")
                                               : "no time column '" + opt.time_column + "' (the header has: " + table.header_list() + ")") +
                      ": give the sample time (--ts SECONDS) or name the time column (--time COLUMN)");

    d.source = path;
    d.input_names = inputs;
    for (const std::size_t c : in_col) d.u.push_back(table.numbers(c));
    for (const std::string& n : inputs) d.input_units.push_back(unit_from_name(n));
    d.output_name = output;
    d.output_unit = unit_from_name(output);
    d.y = table.numbers(out_col);
    const std::size_t n = d.y.size();
    rep.rows = n;

    if (t_col) {
      rep.time_column = true;
      const std::string col = "column '" + opt.time_column + "'";
      t = table.numbers(*t_col);
      const double unit = seconds_per(opt.time_unit);
      for (std::size_t k = 0; k < n; ++k) {
        if (k > 0 && !(t[k] > t[k - 1]))
          throw DataError(table.where_row(k) + col + ": time " + fmt_g(t[k]) + " " + to_string(opt.time_unit) +
                          " does not increase (previous sample " + fmt_g(t[k - 1]) + " " + to_string(opt.time_unit) + ")");
      }
      for (double& v : t) v *= unit;
      if (n >= 2) {
        std::vector<double> steps(n - 1);
        for (std::size_t k = 1; k < n; ++k) steps[k - 1] = t[k] - t[k - 1];
        const double med = median(steps);
        rep.median_interval_s = med;
        // Printed times carry rounding: a tolerance below 1e-6 of the step means "exactly uniform".
        const double tol = std::max(opt.jitter_tolerance, 1e-6) * med;
        std::size_t first_bad = 0;
        for (std::size_t k = 1; k < n; ++k) {
          const double j = std::abs(steps[k - 1] - med);
          if (j > rep.max_jitter_s + 1e-9 * med) {  // the first of equal ones (to print rounding)
            rep.max_jitter_s = j;
            rep.max_jitter_line = table.line(k);
          }
          if (j > tol && first_bad == 0) first_bad = k;
        }
        if (med > 1.0 && opt.time_unit == TimeUnit::s)
          rep.warnings.push_back(path + ": " + col + ": the median sample interval is " + fmt_g(med) +
                                 " s, long for a vehicle log: if the times are in milliseconds, give --time-unit ms");
        if (first_bad != 0 && !opt.resample)
          throw DataError(table.where_row(first_bad) + col + ": sample interval " + fmt_g(steps[first_bad - 1]) +
                          " s differs from the median, " + fmt_g(med) + " s, by more than the jitter tolerance (" +
                          pct(opt.jitter_tolerance) + ", --jitter-tol)" + unit_hint(med, opt.time_unit) +
                          "; --resample puts the record on a uniform grid at the median interval (linear interpolation)");
        if (first_bad != 0) {
          const double h = opt.ts > 0.0 ? opt.ts : med;
          const double grid_steps = std::floor((t.back() - t.front()) / h * (1.0 + 1e-12));
          // Checked as a double before it becomes a count: a sample time far below the record's
          // would otherwise ask for more samples than memory (or a size_t) holds.
          if (!(grid_steps < max_resampled_samples))
            throw DataError(path + ": " + col + ": resampling " + fmt_g(t.back() - t.front()) + " s at " + fmt_g(h) +
                            " s gives more than " + fmt_g(max_resampled_samples) + " samples (--ts)");
          const auto steps_on_grid = static_cast<std::size_t>(grid_steps);
          std::vector<double> grid(steps_on_grid + 1);
          for (std::size_t k = 0; k < grid.size(); ++k) grid[k] = t.front() + static_cast<double>(k) * h;
          for (auto& u : d.u) u = interpolate(t, u, grid);
          d.y = interpolate(t, d.y, grid);
          rep.resampled = true;
          rep.resample_method = "linear interpolation";
          d.ts = h;
          d.t0 = t.front();
        } else {
          const double dt = (t.back() - t.front()) / static_cast<double>(n - 1);
          if (opt.ts > 0.0 && std::abs(opt.ts - dt) > 1e-3 * dt)
            throw DataError(path + ": " + col + " has a sample interval of " + fmt_g(dt) + " s, not the given " + fmt_g(opt.ts) +
                            " s" + unit_hint(dt, opt.time_unit));
          d.ts = opt.ts > 0.0 ? opt.ts : dt;
          d.t0 = t.front();
        }
      }
    } else {
      d.ts = opt.ts;
    }
    if (d.y.size() < 2) throw DataError(path + ": " + std::to_string(d.y.size()) + " data rows; at least 2 are needed");
  } catch (const io::CsvError& e) {
    throw DataError(e.what());
  }
  d.validate();
  if (report) *report = std::move(rep);
  return d;
}

void write_csv(const IdData& d, const std::string& path) {
  d.validate();
  std::string out = "t";
  for (const std::string& n : d.input_names) out += "," + n;
  out += "," + d.output_name + "\n";
  char buf[40];
  for (std::size_t k = 0; k < d.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.17g", d.t0 + static_cast<double>(k) * d.ts);
    out += buf;
    for (const auto& u : d.u) {
      std::snprintf(buf, sizeof buf, ",%.17g", u[k]);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, ",%.17g\n", d.y[k]);
    out += buf;
  }
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << out;
  f.flush();
  if (!f) throw std::runtime_error(path + ": write failed");
}

DetrendType parse_detrend(const std::string& name) {
  if (name == "none") return DetrendType::none;
  if (name == "mean" || name == "constant") return DetrendType::constant;
  if (name == "linear") return DetrendType::linear;
  throw std::invalid_argument("unknown detrend type '" + name + "' (use none, mean or linear)");
}

const char* to_string(DetrendType t) {
  switch (t) {
    case DetrendType::none: return "none";
    case DetrendType::constant: return "mean";
    case DetrendType::linear: return "linear";
  }
  return "?";
}

namespace {

// Removes offset + slope * (t - t0) fitted by least squares (slope 0 for a constant trend).
void remove_trend(std::vector<double>& x, double ts, DetrendType type, double& offset, double& slope) {
  const auto n = static_cast<double>(x.size());
  offset = slope = 0.0;
  if (type == DetrendType::none || x.empty()) return;
  if (std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); })) {
    // Exactly zero, so that a constant signal stays recognisably constant.
    offset = x.front();
    std::fill(x.begin(), x.end(), 0.0);
    return;
  }
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  if (type == DetrendType::linear && x.size() > 1) {
    // Centred time makes the two normal equations decouple.
    const double kc = (n - 1.0) / 2.0;
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double dk = static_cast<double>(k) - kc;
      sxy += dk * (x[k] - mean);
      sxx += dk * dk;
    }
    const double per_sample = sxy / sxx;
    slope = per_sample / ts;
    offset = mean - per_sample * kc;
  } else {
    offset = mean;
  }
  for (std::size_t k = 0; k < x.size(); ++k) x[k] -= offset + slope * ts * static_cast<double>(k);
}

}  // namespace

IdData detrend(const IdData& data, DetrendType type, Trend* removed) {
  IdData d = data;
  Trend tr;
  tr.type = type;
  tr.input_offset.resize(d.inputs());
  tr.input_slope.resize(d.inputs());
  for (std::size_t i = 0; i < d.inputs(); ++i) remove_trend(d.u[i], d.ts, type, tr.input_offset[i], tr.input_slope[i]);
  remove_trend(d.y, d.ts, type, tr.output_offset, tr.output_slope);
  if (removed) *removed = tr;
  return d;
}

IdData segment(const IdData& data, std::size_t first, std::size_t count) {
  if (first > data.size() || count > data.size() - first)
    throw DataError(data.where() + "segment [" + std::to_string(first) + ", " + std::to_string(first + count) +
                    ") is outside the " + std::to_string(data.size()) + " samples");
  IdData d = data;
  const auto b = static_cast<std::ptrdiff_t>(first), e = static_cast<std::ptrdiff_t>(first + count);
  for (std::size_t i = 0; i < d.inputs(); ++i) d.u[i] = std::vector<double>(data.u[i].begin() + b, data.u[i].begin() + e);
  d.y = std::vector<double>(data.y.begin() + b, data.y.begin() + e);
  d.t0 = data.t0 + static_cast<double>(first) * data.ts;
  return d;
}

IdData downsample(const IdData& data, std::size_t factor) {
  if (factor == 0) throw DataError(data.where() + "downsample: the factor must be >= 1");
  const std::size_t n = (data.size() + factor - 1) / factor;
  if (n < 2) throw DataError(data.where() + "downsample by " + std::to_string(factor) + " leaves fewer than two samples");
  IdData d = data;
  d.ts = data.ts * static_cast<double>(factor);
  d.y.resize(n);
  for (std::size_t k = 0; k < n; ++k) d.y[k] = data.y[k * factor];
  for (std::size_t i = 0; i < d.inputs(); ++i) {
    d.u[i].resize(n);
    for (std::size_t k = 0; k < n; ++k) d.u[i][k] = data.u[i][k * factor];
  }
  return d;
}

std::pair<IdData, IdData> split(const IdData& data, double fraction) {
  if (!(fraction > 0.0 && fraction < 1.0)) throw DataError("split: fraction must be in (0, 1)");
  const auto n1 = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(data.size())));
  if (n1 < 2 || data.size() - n1 < 2) throw DataError(data.where() + "too few samples to split");
  return {segment(data, 0, n1), segment(data, n1, data.size() - n1)};
}

void require_excitation(const IdData& data) {
  for (std::size_t i = 0; i < data.inputs(); ++i) {
    const auto [lo, hi] = std::minmax_element(data.u[i].begin(), data.u[i].end());
    if (lo == data.u[i].end() || *hi - *lo <= 1e-12 * std::max(std::abs(*lo), std::abs(*hi)))
      throw DataError(data.where() + "input '" + data.input_names[i] + "' is constant: not persistently exciting");
  }
  const auto [lo, hi] = std::minmax_element(data.y.begin(), data.y.end());
  if (lo == data.y.end() || *hi - *lo <= 1e-12 * std::max(std::abs(*lo), std::abs(*hi)))
    throw DataError(data.where() + "output '" + data.output_name + "' is constant: there is nothing to identify");
}

}  // namespace microrov::sysid
