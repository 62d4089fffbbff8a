// The station's logs, one set per run under a directory, never overwriting: STEM.csv (a row per
// LOCAL_POSITION_NED with the columns `microrov simulate` writes, so a pool log feeds
// `microrov identify` unchanged, then the survey's: the rear pair's common mode u_surge, the
// dead-reckoned north_m and east_m, turbidity_ntu (empty unless a reading came) and
// turbidity_status (0 reading, 1 sensor at a rail, 2 no reading, 3 below the sensor's zero);
// the truth columns, the
// simulator's and north_true_m, east_true_m, turbidity_true_ntu, only when the vehicle is
// simulated), STEM.tlog
// (every MAVLink frame either way, each after its 64-bit big-endian UNIX time in microseconds:
// the tlog convention of MAVProxy and QGroundControl) and, when the run ends, STEM.json (what
// ran, the link statistics and the events; vehicle text that is not UTF-8 is stored with
// U+FFFD). A value the vehicle did not give, or gave as NaN or Inf, is an empty CSV field. The
// CSV is flushed after every row and each tlog record goes to the file whole, in one write(), so
// a killed station loses nothing it logged; read_tlog skips a torn last record of other writers.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "microrov/vehicle/plant.hpp"

namespace microrov::station {

struct VehicleState;

// The longest MAVLink frame: a v2 header, 255 bytes of payload, the CRC and a signature.
constexpr std::size_t tlog_max_frame = 10 + 255 + 2 + 13;

struct TlogRecord {
  std::uint64_t time_us = 0;  // UNIX time of the frame
  std::vector<std::uint8_t> frame;
};

struct Tlog {
  std::vector<TlogRecord> records;
  std::size_t torn_bytes = 0;  // a last record cut short (a writer killed mid-record), skipped
};

// Reads a tlog (ours or another tool's: v1 and v2 frames, signed or not). Throws
// std::runtime_error naming the file and byte offset for a record that does not start a frame.
Tlog read_tlog(const std::string& path);

class TelemetryLog {
 public:
  // Creates dir if needed; throws std::runtime_error naming the path when it cannot write.
  TelemetryLog(const std::string& dir, bool with_truth, const std::string& prefix = "station");
  ~TelemetryLog();
  TelemetryLog(const TelemetryLog&) = delete;
  TelemetryLog& operator=(const TelemetryLog&) = delete;

  // A CSV row from the latest telemetry (skipped until every measured column has a value). A
  // vehicle clock that goes back (a reboot) starts a new set of files.
  void sample(const VehicleState& v, const std::optional<vehicle::Truth>& truth,
              std::optional<double> true_turbidity_ntu = std::nullopt);
  // The CSV's columns, with or without the truth.
  static std::vector<std::string> columns(bool with_truth);
  // One MAVLink frame, sent or received, at link_s on the link's clock (the simulation's or the
  // emulator's for --sim and --fil): stamped with the UNIX time of the first record plus the
  // link time since, so that a replay of a simulated run sees the run's own time.
  void raw(const std::uint8_t* frame, std::size_t n, double link_s);
  void event(double t, const std::string& what);
  // Writes STEM.json (atomically) with this metadata plus the files and events; closes; returns
  // what it wrote.
  nlohmann::json close(const nlohmann::json& metadata);

  const std::string& csv_path() const { return csv_path_; }
  const std::string& tlog_path() const { return tlog_path_; }
  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& files() const { return files_; }

 private:
  void open_set();
  void close_files();

  std::string dir_, prefix_, csv_path_, tlog_path_, stem_;
  bool with_truth_;
  std::FILE* csv_ = nullptr;
  int tlog_ = -1;  // a file descriptor: records are written unbuffered
  std::optional<std::int64_t> epoch_us_;  // UNIX time (us) at link time 0, set by the first record
  std::size_t rows_ = 0;
  double last_t_ = -1.0;
  std::vector<std::string> files_;
  nlohmann::json events_ = nlohmann::json::array();
};

}  // namespace microrov::station
