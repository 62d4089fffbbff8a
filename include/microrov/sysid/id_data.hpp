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

// Reading a telemetry CSV: a header row of column names, then one row per sample. The time
// column must increase uniformly (it fixes ts); give ts instead when the file has no time column.
struct CsvOptions {
  std::string time_column = "t";
  double ts = 0.0;  // > 0: the sample time; checked against the time column when both exist
  char delimiter = ',';
};

// Selects the named columns. Fields of other columns are not parsed (they may be empty). Throws
// DataError naming file, line and column for: a missing column, a row with the wrong number of
// fields, an empty or non-numeric field, NaN/Inf, time that does not increase or is not uniform,
// fewer than two samples, a file that cannot be read.
IdData read_csv(const std::string& path, const std::vector<std::string>& inputs, const std::string& output,
                const CsvOptions& opt = {});

// Writes t, the inputs and the output (17 significant digits, so a read gives the same numbers).
// Throws std::runtime_error if the file cannot be written.
void write_csv(const IdData& data, const std::string& path);

// Unit from a column name's SI suffix, as the telemetry names them: "depth_m" -> "m",
// "yaw_rate_rad_s" -> "rad/s"; "" when there is none.
std::string unit_from_name(const std::string& column);

// MATLAB's detrend: remove the mean (constant) or the least-squares straight line (linear) from
// every signal. The removed trend is returned so that results can be put back in raw units.
enum class DetrendType { none, constant, linear };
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
