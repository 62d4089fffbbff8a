#include "microrov/station/telemetry_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/core.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "microrov/io/atomic_file.hpp"
#include "microrov/station/station.hpp"
#include "microrov/vehicle/record.hpp"

namespace microrov::station {

namespace {
double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Opens path for writing only if it does not exist yet (O_EXCL): a log is never overwritten.
std::FILE* create_new(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return nullptr;
  return ::fdopen(fd, "wb");
}

const std::vector<std::string>& measured_columns() {
  static const std::vector<std::string> c = {"t", "depth_m", "yaw_rad", "depth_sp_m", "yaw_sp_rad",
                                             "u_heave", "u_yaw", "yaw_rate_rad_s"};
  return c;
}

const std::vector<std::string>& survey_columns() {
  static const std::vector<std::string> c = {"u_surge", "north_m", "east_m", "turbidity_ntu", "turbidity_status"};
  return c;
}

// An empty field for a value the vehicle did not give.
std::string field(std::optional<double> v) { return v && std::isfinite(*v) ? fmt::format(",{:.9g}", *v) : std::string(","); }
}  // namespace

TelemetryLog::TelemetryLog(const std::string& dir, bool with_truth, const std::string& prefix)
    : dir_(dir), prefix_(prefix), with_truth_(with_truth) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_ + ": cannot create the log directory: " + ec.message());
  open_set();
}

TelemetryLog::~TelemetryLog() {
  if (csv_) std::fclose(csv_);
  if (tlog_) std::fclose(tlog_);
}

void TelemetryLog::open_set() {
  if (csv_) std::fclose(csv_);
  if (tlog_) std::fclose(tlog_);
  csv_ = tlog_ = nullptr;
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  for (int n = 1; n < 1000 && !csv_; ++n) {
    stem_ = fmt::format("{}-{}{}", prefix_, stamp, n == 1 ? std::string() : fmt::format("-{}", n));
    const std::string c = dir_ + "/" + stem_ + ".csv", t = dir_ + "/" + stem_ + ".tlog";
    if (std::filesystem::exists(t)) continue;
    csv_ = create_new(c);
    if (!csv_) {
      if (errno == EEXIST) continue;
      throw std::runtime_error(c + ": cannot create: " + std::strerror(errno));
    }
    tlog_ = create_new(t);
    if (!tlog_) throw std::runtime_error(t + ": cannot create: " + std::strerror(errno));
    csv_path_ = c;
    tlog_path_ = t;
  }
  if (!csv_) throw std::runtime_error(dir_ + ": no free log name for " + prefix_ + "-" + stamp);
  files_.push_back(csv_path_);
  files_.push_back(tlog_path_);
  std::string header;
  const std::vector<std::string> cols = columns(with_truth_);
  for (const std::string& c : cols) header += (header.empty() ? "" : ",") + c;
  header += "\n";
  if (std::fputs(header.c_str(), csv_) < 0 || std::fflush(csv_) != 0)
    throw std::runtime_error(csv_path_ + ": write failed: " + std::strerror(errno));
  last_t_ = -1.0;
}

std::vector<std::string> TelemetryLog::columns(bool with_truth) {
  std::vector<std::string> cols = measured_columns();
  cols.insert(cols.end(), survey_columns().begin(), survey_columns().end());
  if (with_truth) {
    const std::vector<std::string>& all = vehicle::telemetry_columns();
    cols.insert(cols.end(), all.begin() + static_cast<std::ptrdiff_t>(measured_columns().size()), all.end());
    cols.insert(cols.end(), {"north_true_m", "east_true_m", "turbidity_true_ntu"});
  }
  return cols;
}

void TelemetryLog::sample(const VehicleState& v, const std::optional<vehicle::Truth>& truth,
                          std::optional<double> true_turbidity_ntu) {
  if (!csv_ || !v.position || !v.attitude) return;
  static const char* needed[] = {"depth_sp", "yaw_sp", "u_heave", "u_yaw"};
  for (const char* n : needed)
    if (!v.named.count(n)) return;
  const double t = v.position->time_boot_ms * 1e-3;
  if (t < last_t_) open_set();  // the vehicle restarted: a new log, the old one kept whole
  if (t == last_t_) return;
  last_t_ = t;
  std::string row = fmt::format("{:.3f},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", t, v.position->z,
                                v.attitude->yaw, v.named.at("depth_sp"), v.named.at("yaw_sp"), v.named.at("u_heave"),
                                v.named.at("u_yaw"), v.attitude->yawspeed);
  row += field(v.servo ? std::optional<double>((v.servo->servo_raw[1] + v.servo->servo_raw[2]) / 2.0 - 1500.0) : std::nullopt);
  row += field(v.track ? std::optional<double>(v.track->north_m) : std::nullopt);
  row += field(v.track ? std::optional<double>(v.track->east_m) : std::nullopt);
  row += field(v.turbidity_ntu ? std::optional<double>(*v.turbidity_ntu) : std::nullopt);
  row += fmt::format(",{}", static_cast<int>(v.turbidity_status));
  if (with_truth_ && truth) {
    row += fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", truth->depth_m, truth->yaw_rad,
                       truth->heave_velocity_m_s, truth->yaw_rate_rad_s, truth->thrust_vertical_n, truth->thrust_left_n,
                       truth->thrust_right_n, truth->north_m, truth->east_m);
    row += field(true_turbidity_ntu);
  } else if (with_truth_) {
    static const std::size_t truth_columns = columns(true).size() - columns(false).size();
    row += std::string(truth_columns, ',');  // the truth not known: empty fields
  }
  row += "\n";
  if (std::fputs(row.c_str(), csv_) < 0 || std::fflush(csv_) != 0)
    throw std::runtime_error(csv_path_ + ": write failed: " + std::strerror(errno));
  ++rows_;
}

void TelemetryLog::raw(const std::uint8_t* frame, std::size_t n) {
  if (!tlog_) return;
  const double now = wall_s();
  const auto us = static_cast<std::uint64_t>(std::llround(now * 1e6));
  std::uint8_t stamp[8];
  for (int i = 0; i < 8; ++i) stamp[i] = static_cast<std::uint8_t>(us >> (56 - 8 * i));
  if (std::fwrite(stamp, 1, 8, tlog_) != 8 || std::fwrite(frame, 1, n, tlog_) != n)
    throw std::runtime_error(tlog_path_ + ": write failed: " + std::strerror(errno));
  if (now - last_tlog_flush_ >= 0.1) flush_tlog();
}

void TelemetryLog::flush_tlog() {
  if (tlog_ && std::fflush(tlog_) != 0) throw std::runtime_error(tlog_path_ + ": write failed: " + std::strerror(errno));
  last_tlog_flush_ = wall_s();
}

void TelemetryLog::event(double t, const std::string& what) { events_.push_back({{"t", t}, {"event", what}}); }

nlohmann::json TelemetryLog::close(const nlohmann::json& metadata) {
  flush_tlog();
  nlohmann::json j = metadata;
  j["files"] = files_;
  j["csv_rows"] = rows_;
  j["events"] = events_;
  io::write_file_atomically(dir_ + "/" + stem_ + ".json", j.dump(2) + "\n");
  if (csv_) std::fclose(csv_);
  if (tlog_) std::fclose(tlog_);
  csv_ = tlog_ = nullptr;
  return j;
}

}  // namespace microrov::station
