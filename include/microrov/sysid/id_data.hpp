// Input-output data for identification (MATLAB's iddata): one output, one or more inputs, a
// uniform sample time, names and units; CSV in and out, detrending and splitting.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace microrov::sysid {

// Bad data or data that cannot support the requested estimate. The message names the file, line
// and column where there is one. Derives from std::invalid_argument, so the CLI exits 2.
struct DataError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct IdData {
  std::vector<std::vector<double>> u;  // u[i][k]: input i at sample k
  std::vector<double> y;               // output
  double ts = 1.0;                     // sample time, seconds
  double t0 = 0.0;                     // time of the first sample, seconds
  std::vector<std::string> input_names;
  std::vector<std::string> input_units;
  std::string output_name = "y";
  std::string output_unit;
  std::string source;  // where the data came from (a file name), used in messages

  IdData() = default;
  // Single-input data; names default to "u" and "y".
  IdData(std::vector<double> input, std::vector<double> output, double sample_time);
  // Several inputs.
  IdData(std::vector<std::vector<double>> inputs, std::vector<double> output, double sample_time);

  std::size_t size() const { return y.size(); }
  std::size_t inputs() const { return u.size(); }
  std::vector<double> time() const;  // t0, t0 + ts, ...

  // "file: " or "" for data built in memory; prefixes messages.
  std::string where() const { return source.empty() ? std::string() : source + ": "; }

  // Throws DataError unless ts > 0, all signals are finite and of one length, names match inputs.
  void validate() const;
};

// Reading a telemetry CSV (io::CsvTable): comment lines ('#') and blank lines before the header
// row of column names, then one row per sample. The time column fixes ts (the mean interval) and
// t0; give ts instead when the file has no time column.
enum class TimeUnit { s, ms, us };
TimeUnit parse_time_unit(const std::string& name);  // "s", "ms", "us"; throws std::invalid_argument
const char* to_string(TimeUnit u);
double seconds_per(TimeUnit u);  // 1, 1e-3, 1e-6

struct CsvOptions {
  std::string time_column = "t";
  double ts = 0.0;  // > 0: the sample time; checked against the time column when both exist
  char delimiter = ',';
  TimeUnit time_unit = TimeUnit::s;  // of the time column
  // Intervals may differ from the median interval by this fraction of it (logger jitter); the
  // record is then taken as uniform at the mean interval.
  double jitter_tolerance = 0.01;
  // Beyond the tolerance: put the record on a uniform grid at the median interval (or ts) by
  // linear interpolation of every selected column, instead of refusing it (at most 10 million
  // samples).
  bool resample = false;
};

// What reading found about the time base, for the report.
struct CsvReport {
  bool time_column = false;       // the record has one (else ts was given)
  std::size_t rows = 0;           // data rows read
  double median_interval_s = 0.0;
  double max_jitter_s = 0.0;      // the largest |interval - median interval|
  std::size_t max_jitter_line = 0;
  bool resampled = false;
  std::string resample_method;    // "linear interpolation" when resampled
  std::vector<std::string> warnings;  // e.g. an implausibly long interval (a time in ms?)
  double max_jitter_fraction() const { return median_interval_s > 0.0 ? max_jitter_s / median_interval_s : 0.0; }
};

// Selects the named columns. Fields of other columns are not parsed (they may be empty). Throws
// DataError naming file, line and column for: a missing column, a row with the wrong number of
// fields, an empty or non-numeric field, NaN/Inf, time that does not increase, an interval
// beyond the jitter tolerance (unless resample), fewer than two samples, a file that cannot be
// read. A median interval over 1 s in a time column read as seconds adds a warning (to report)
// suggesting milliseconds.
IdData read_csv(const std::string& path, const std::vector<std::string>& inputs, const std::string& output,
                const CsvOptions& opt = {}, CsvReport* report = nullptr);

// Writes t, the inputs and the output (17 significant digits, so a read gives the same numbers).
// Throws std::runtime_error if the file cannot be written.
void write_csv(const IdData& data, const std::string& path);

// Unit from a column name's SI suffix, as the telemetry names them: "depth_m" -> "m",
// "yaw_rate_rad_s" -> "rad/s"; "" when there is none.
std::string unit_from_name(const std::string& column);

// MATLAB's detrend: remove the mean (constant) or the least-squares straight line (linear) from
// every signal. The removed trend is returned so that results can be put back in raw units.
enum class DetrendType { none, constant, linear };
// The default is MATLAB's for iddata: detrend(data) subtracts each signal's mean.
inline constexpr DetrendType default_detrend = DetrendType::constant;
DetrendType parse_detrend(const std::string& name);  // "none", "mean"/"constant", "linear"
const char* to_string(DetrendType t);

struct Trend {
  DetrendType type = DetrendType::none;
  std::vector<double> input_offset, input_slope;  // value at t0 and slope per second
  double output_offset = 0.0, output_slope = 0.0;
};

IdData detrend(const IdData& data, DetrendType type, Trend* removed = nullptr);

// Samples [first, first + count) as a new data set (t0 moves accordingly).
IdData segment(const IdData& data, std::size_t first, std::size_t count);
// The first round(fraction * N) samples for estimation, the rest for validation.
std::pair<IdData, IdData> split(const IdData& data, double fraction);
// Every factor-th sample from the first, without a filter: what a logger at factor * ts records.
// Meant for records whose input is held on the coarse grid (MultistepOptions::step_grid_s), so
// the zero-order-hold input is exact; output noise above the new Nyquist frequency folds into
// the band, where a noise model (ARMAX's C) describes it. Throws DataError for factor 0 or fewer
// than two resulting samples.
IdData downsample(const IdData& data, std::size_t factor);

// Throws DataError "...input 'u' is constant: not persistently exciting" for an input without
// variation, and for a constant output (nothing to identify, fit undefined).
void require_excitation(const IdData& data);

}  // namespace microrov::sysid
