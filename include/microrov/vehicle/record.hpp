// A telemetry record: named columns sampled at the control rate, written as CSV with the columns
// the ground station also writes, plus a JSON sidecar with what produced it (seed, config).
#pragma once

#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace microrov::vehicle {

// A value that is not finite where a column holds numbers: what a run that diverged leaves.
struct NonFiniteValue {
  std::size_t row = 0;
  std::string column;
  double value = 0.0;
};

class Record {
 public:
  explicit Record(std::vector<std::string> columns);

  // One row, in column order. A NaN marks "not applicable" (e.g. a setpoint in an open-loop
  // experiment) and is written as an empty field, as is any value that is not finite (the one
  // "missing" of every CSV the project writes).
  void add_row(std::span<const double> values);
  void add_row(std::initializer_list<double> values) { add_row(std::span<const double>(values.begin(), values.size())); }
  // Room for this many rows, so that a run of known length appends without reallocating.
  void reserve(std::size_t rows);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return data_.empty() ? 0 : data_.front().size(); }
  const std::vector<double>& column(const std::string& name) const;
  // The first NaN or Inf (by row, then column) in a column that is not NaN throughout (a column
  // NaN throughout is "not applicable"); nullopt when there is none.
  std::optional<NonFiniteValue> first_non_finite() const;

  nlohmann::json& metadata() { return meta_; }
  const nlohmann::json& metadata() const { return meta_; }

  // Writes path (CSV) and path + ".json" (metadata), each through a temporary file that is
  // flushed and renamed into place, so a reader never sees a half-written record.
  void write(const std::string& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> data_;
  std::map<std::string, std::size_t> index_;
  nlohmann::json meta_ = nlohmann::json::object();
};

// The telemetry columns in the order the station writes them.
const std::vector<std::string>& telemetry_columns();

}  // namespace microrov::vehicle
