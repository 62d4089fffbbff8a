#include "microrov/sysid/id_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace microrov::sysid {

namespace {

std::string fmt_g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  if (b - a >= 2 && s[a] == '"' && s[b - 1] == '"') {
    ++a;
    --b;
  }
  return std::string(s.substr(a, b - a));
}

std::vector<std::string_view> split_fields(std::string_view line, char delim) {
  std::vector<std::string_view> f;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == delim) {
      f.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  return f;
}

bool blank(std::string_view line) {
  return std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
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

IdData read_csv(const std::string& path, const std::vector<std::string>& inputs, const std::string& output,
                const CsvOptions& opt) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw DataError(path + ": cannot open for reading");
  std::stringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw DataError(path + ": read failed");
  std::string text = ss.str();
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  if (inputs.empty()) throw DataError(path + ": no input column given");
  if (!(opt.ts >= 0.0) || !std::isfinite(opt.ts)) throw DataError(path + ": the given sample time must be positive");

  std::vector<std::string_view> lines;
  {
    std::string_view all(text);
    std::size_t start = 0;
    for (std::size_t i = 0; i <= all.size(); ++i)
      if (i == all.size() || all[i] == '\n') {
        lines.push_back(all.substr(start, i - start));
        start = i + 1;
      }
  }
  std::size_t header_line = 0;
  while (header_line < lines.size() && blank(lines[header_line])) ++header_line;
  if (header_line == lines.size()) throw DataError(path + ": file is empty (a header row is expected)");

  std::vector<std::string> header;
  for (std::string_view h : split_fields(lines[header_line], opt.delimiter)) header.push_back(trim(h));
  auto find_column = [&](const std::string& name, bool required) -> std::ptrdiff_t {
    std::ptrdiff_t found = -1;
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] != name) continue;
      if (found >= 0) throw DataError(path + ":" + std::to_string(header_line + 1) + ": column '" + name + "' appears twice in the header");
      found = static_cast<std::ptrdiff_t>(i);
    }
    if (found < 0 && required) {
      std::string names;
      for (const std::string& h : header) names += (names.empty() ? "" : ", ") + h;
      throw DataError(path + ": no column '" + name + "' (the header has: " + names + ")");
    }
    return found;
  };

  std::vector<std::size_t> in_col;
  for (const std::string& name : inputs) in_col.push_back(static_cast<std::size_t>(find_column(name, true)));
  const auto out_col = static_cast<std::size_t>(find_column(output, true));
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (in_col[i] == out_col) throw DataError(path + ": column '" + output + "' cannot be both input and output");
    for (std::size_t j = 0; j < i; ++j)
      if (in_col[j] == in_col[i]) throw DataError(path + ": input column '" + inputs[i] + "' is given twice");
  }
  const std::ptrdiff_t t_col = opt.time_column.empty() ? -1 : find_column(opt.time_column, false);
  if (t_col < 0 && opt.ts <= 0.0)
    throw DataError(path + ": no time column '" + opt.time_column + "'; give the sample time instead");

  IdData d;
  d.source = path;
  d.u.assign(inputs.size(), {});
  d.input_names = inputs;
  for (const std::string& n : inputs) d.input_units.push_back(unit_from_name(n));
  d.output_name = output;
  d.output_unit = unit_from_name(output);
  std::vector<double> t;

  auto parse = [&](std::string_view field, std::size_t line_no, std::size_t col) {
    const std::string s = trim(field);
    const std::string loc = path + ":" + std::to_string(line_no) + ": column '" + header[col] + "' (field " +
                            std::to_string(col + 1) + ")";
    if (s.empty()) throw DataError(loc + " is empty");
    double v = 0.0;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (*first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) throw DataError(loc + ": '" + s + "' is out of range");
    if (ec != std::errc() || ptr != last) throw DataError(loc + ": '" + s + "' is not a number");
    if (!std::isfinite(v)) throw DataError(loc + ": '" + s + "' is not a finite number");
    return v;
  };

  std::size_t first_data_line = 0;
  for (std::size_t li = header_line + 1; li < lines.size(); ++li) {
    if (blank(lines[li])) continue;
    const std::size_t line_no = li + 1;
    if (first_data_line == 0) first_data_line = line_no;
    const std::vector<std::string_view> fields = split_fields(lines[li], opt.delimiter);
    if (fields.size() != header.size())
      throw DataError(path + ":" + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                      " fields, the header has " + std::to_string(header.size()));
    for (std::size_t i = 0; i < inputs.size(); ++i) d.u[i].push_back(parse(fields[in_col[i]], line_no, in_col[i]));
    d.y.push_back(parse(fields[out_col], line_no, out_col));
    if (t_col >= 0) {
      const auto tc = static_cast<std::size_t>(t_col);
      const double tk = parse(fields[tc], line_no, tc);
      if (!t.empty() && !(tk > t.back()))
        throw DataError(path + ":" + std::to_string(line_no) + ": column '" + header[tc] + "': time " + fmt_g(tk) +
                        " s does not increase (previous sample " + fmt_g(t.back()) + " s)");
      t.push_back(tk);
    }
  }
  const std::size_t n = d.y.size();
  if (n < 2) throw DataError(path + ": " + std::to_string(n) + " data rows; at least 2 are needed");

  if (t_col >= 0) {
    const double first = t[1] - t[0];
    // Printed times carry rounding; a real gap or jitter is far larger than 0.1 % of the step.
    const double tol = 1e-3 * first;
    for (std::size_t k = 1; k < n; ++k) {
      const double step = t[k] - t[k - 1];
      if (std::abs(step - first) > tol) {
        // Report the line of the first offending sample.
        std::size_t seen = 0, line_no = 0;
        for (std::size_t li = header_line + 1; li < lines.size(); ++li) {
          if (blank(lines[li])) continue;
          if (seen++ == k) {
            line_no = li + 1;
            break;
          }
        }
        throw DataError(path + ":" + std::to_string(line_no) + ": column '" + opt.time_column + "': sample interval " +
                        fmt_g(step) + " s differs from the first, " + fmt_g(first) +
                        " s (the data must be uniformly sampled; resample it first)");
      }
    }
    const double dt = (t.back() - t.front()) / static_cast<double>(n - 1);
    if (opt.ts > 0.0 && std::abs(opt.ts - dt) > tol)
      throw DataError(path + ": column '" + opt.time_column + "' has a sample interval of " + fmt_g(dt) +
                      " s, not the given " + fmt_g(opt.ts) + " s");
    d.ts = opt.ts > 0.0 ? opt.ts : dt;
    d.t0 = t.front();
  } else {
    d.ts = opt.ts;
  }
  d.validate();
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
