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
#include "microrov/io/json_text.hpp"
#include "microrov/io/read_file.hpp"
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

// An empty field for a value the vehicle did not give, or gave as NaN or Inf: the CSV's one
// "missing" (the readers take it as such; `nan` or `inf` in a field they refuse).
std::string field(std::optional<double> v) { return v && std::isfinite(*v) ? fmt::format(",{:.9g}", *v) : std::string(","); }

// The tlog's 64-bit big-endian time.
std::uint64_t big_endian_u64(const std::uint8_t* b) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = v << 8 | b[i];
  return v;
}
}  // namespace

TelemetryLog::TelemetryLog(const std::string& dir, bool with_truth, const std::string& prefix)
    : dir_(dir), prefix_(prefix), with_truth_(with_truth) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_ + ": cannot create the log directory: " + ec.message());
  open_set();
}

TelemetryLog::~TelemetryLog() { close_files(); }

void TelemetryLog::close_files() {
  if (csv_) std::fclose(csv_);
  if (tlog_ >= 0) ::close(tlog_);
  csv_ = nullptr;
  tlog_ = -1;
}

void TelemetryLog::open_set() {
  close_files();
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
    tlog_ = ::open(t.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_APPEND, 0644);
    if (tlog_ < 0) throw std::runtime_error(t + ": cannot create: " + std::strerror(errno));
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
  std::string row = fmt::format("{:.3f}", t);
  for (const float x : {v.position->z, v.attitude->yaw, v.named.at("depth_sp"), v.named.at("yaw_sp"), v.named.at("u_heave"),
                        v.named.at("u_yaw"), v.attitude->yawspeed})
    row += field(static_cast<double>(x));
  row += field(v.servo ? std::optional<double>((v.servo->servo_raw[1] + v.servo->servo_raw[2]) / 2.0 - 1500.0) : std::nullopt);
  row += field(v.track ? std::optional<double>(v.track->north_m) : std::nullopt);
  row += field(v.track ? std::optional<double>(v.track->east_m) : std::nullopt);
  row += field(v.turbidity_ntu ? std::optional<double>(*v.turbidity_ntu) : std::nullopt);
  row += fmt::format(",{}", static_cast<int>(v.turbidity_status));
  if (with_truth_ && truth) {
    for (const double x : {truth->depth_m, truth->yaw_rad, truth->heave_velocity_m_s, truth->yaw_rate_rad_s, truth->thrust_vertical_n,
                           truth->thrust_left_n, truth->thrust_right_n, truth->north_m, truth->east_m})
      row += field(x);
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

void TelemetryLog::raw(const std::uint8_t* frame, std::size_t n, double link_s) {
  if (tlog_ < 0) return;
  if (n > tlog_max_frame) throw std::invalid_argument(tlog_path_ + ": a frame of " + std::to_string(n) + " bytes is not MAVLink");
  // The time and the frame in one buffer and one write(): a station killed at any instant leaves
  // whole records (a buffered stream would hand the file a record in two pieces).
  std::uint8_t record[8 + tlog_max_frame];
  const std::int64_t link_us = std::llround(link_s * 1e6);
  if (!epoch_us_) epoch_us_ = std::llround(wall_s() * 1e6) - link_us;
  const auto us = static_cast<std::uint64_t>(*epoch_us_ + link_us);
  for (int i = 0; i < 8; ++i) record[i] = static_cast<std::uint8_t>(us >> (56 - 8 * i));
  std::memcpy(record + 8, frame, n);
  std::size_t done = 0;
  while (done < 8 + n) {
    const ssize_t w = ::write(tlog_, record + done, 8 + n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error(tlog_path_ + ": write failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(w);
  }
}

Tlog read_tlog(const std::string& path) {
  const std::string bytes = io::read_file(path);
  const auto* b = reinterpret_cast<const std::uint8_t*>(bytes.data());
  Tlog log;
  std::size_t at = 0;
  while (at < bytes.size()) {
    const std::size_t left = bytes.size() - at;
    // The frame's length from its header: v2 (0xFD, 12 bytes incl. CRC, 13 more if signed) or v1.
    std::size_t frame = 0;
    if (left > 10 && b[at + 8] == 0xFD) frame = 12 + b[at + 9] + ((b[at + 10] & 0x01) ? 13 : 0);
    else if (left > 9 && b[at + 8] == 0xFE) frame = 8 + b[at + 9];
    else if (left > 8 && b[at + 8] != 0xFD && b[at + 8] != 0xFE)
      throw std::runtime_error(path + ": byte " + std::to_string(at + 8) + ": not the start of a MAVLink frame (a tlog record is an 8-byte time, then a frame)");
    if (frame == 0 || left < 8 + frame) {
      log.torn_bytes = left;  // the last record, cut by a kill: skipped
      break;
    }
    log.records.push_back({big_endian_u64(b + at), std::vector<std::uint8_t>(b + at + 8, b + at + 8 + frame)});
    at += 8 + frame;
  }
  return log;
}

void TelemetryLog::event(double t, const std::string& what) { events_.push_back({{"t", t}, {"event", what}}); }

nlohmann::json TelemetryLog::close(const nlohmann::json& metadata) {
  nlohmann::json j = metadata;
  j["files"] = files_;
  j["csv_rows"] = rows_;
  j["events"] = events_;
  io::write_file_atomically(dir_ + "/" + stem_ + ".json", io::json_text(j) + "\n");
  close_files();
  return j;
}

}  // namespace microrov::station
