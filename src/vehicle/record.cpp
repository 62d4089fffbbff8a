#include "microrov/vehicle/record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "microrov/io/atomic_file.hpp"
#include "microrov/io/json_text.hpp"

namespace microrov::vehicle {

Record::Record(std::vector<std::string> columns) : columns_(std::move(columns)), data_(columns_.size()) {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (!index_.emplace(columns_[i], i).second) throw std::invalid_argument("Record: duplicate column '" + columns_[i] + "'");
  }
}

void Record::add_row(std::span<const double> values) {
  if (values.size() != columns_.size()) throw std::invalid_argument("Record: row has the wrong number of values");
  for (std::size_t i = 0; i < values.size(); ++i) data_[i].push_back(values[i]);
}

void Record::reserve(std::size_t rows) {
  for (std::vector<double>& c : data_) c.reserve(rows);
}

const std::vector<double>& Record::column(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw std::invalid_argument("Record: no column '" + name + "'");
  return data_[it->second];
}

std::optional<NonFiniteValue> Record::first_non_finite() const {
  std::vector<bool> applicable(columns_.size());
  for (std::size_t i = 0; i < columns_.size(); ++i)
    applicable[i] = std::any_of(data_[i].begin(), data_[i].end(), [](double v) { return !std::isnan(v); });
  for (std::size_t r = 0; r < rows(); ++r)
    for (std::size_t i = 0; i < columns_.size(); ++i)
      if (applicable[i] && !std::isfinite(data_[i][r])) return NonFiniteValue{r, columns_[i], data_[i][r]};
  return std::nullopt;
}

const std::vector<std::string>& telemetry_columns() {
  static const std::vector<std::string> c{
      "t",          "depth_m",          "yaw_rad",          "depth_sp_m",      "yaw_sp_rad",
      "u_heave",    "u_yaw",            "yaw_rate_rad_s",   "depth_true_m",    "yaw_true_rad",
      "heave_velocity_true_m_s", "yaw_rate_true_rad_s", "thrust_vertical_n", "thrust_left_n", "thrust_right_n"};
  return c;
}

void Record::write(const std::string& path) const {
  std::string out;
  out.reserve(rows() * columns_.size() * 12 + 256);
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) out += ',';
    out += columns_[i];
  }
  out += '\n';
  char buf[32];
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      if (i) out += ',';
      const double v = data_[i][r];
      if (!std::isfinite(v)) continue;  // not applicable or not a number: an empty field
      std::snprintf(buf, sizeof buf, "%.9g", v);
      out += buf;
    }
    out += '\n';
  }
  io::write_file_atomically(path, out);
  io::write_file_atomically(path + ".json", io::json_text(meta_) + "\n");
}

}  // namespace microrov::vehicle
