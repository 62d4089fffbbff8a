// A telemetry record: named columns sampled at the control rate, written as CSV with the columns
// the ground station also writes, plus a JSON sidecar with what produced it (seed, config).
#pragma once

#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

namespace microrov::vehicle {

class Record {
 public:
  explicit Record(std::vector<std::string> columns);

  // One row, in column order. A NaN marks "not applicable" (e.g. a setpoint in an open-loop
  // experiment) and is written as an empty field.
  void add_row(std::span<const double> values);
  void add_row(std::initializer_list<double> values) { add_row(std::span<const double>(values.begin(), values.size())); }
  // Room for this many rows, so that a run of known length appends without reallocating.
  void reserve(std::size_t rows);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return data_.empty() ? 0 : data_.front().size(); }
  const std::vector<double>& column(const std::string& name) const;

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
