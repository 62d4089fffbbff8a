// The station's logs: tlog records on disk whole as they are written and a torn tail skipped by
// the reader, non-finite values as empty CSV fields that survey and identify read as missing, and
// vehicle text that is not UTF-8 in the JSON sidecar.
#include "microrov/station/telemetry_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "microrov/station/station.hpp"
#include "microrov/station/survey.hpp"
#include "microrov/sysid/id_data.hpp"
#include "test_files.hpp"

namespace microrov::station {
namespace {

namespace fs = std::filesystem;

// A v2 frame of this payload length (the tlog keeps frames as they are: no CRC checked here).
std::vector<std::uint8_t> frame(std::uint8_t payload, std::uint8_t fill) {
  std::vector<std::uint8_t> f(12u + payload, fill);
  f[0] = 0xFD;
  f[1] = payload;
  f[2] = 0;  // not signed
  return f;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TelemetryLog, EveryTlogRecordIsOnDiskWholeAsSoonAsItIsWritten) {
  TelemetryLog log(temp_dir("tlog-whole"), false);
  std::size_t expected = 0;
  for (int i = 0; i < 400; ++i) {
    const std::vector<std::uint8_t> f = frame(static_cast<std::uint8_t>(i * 37 % 256), static_cast<std::uint8_t>(i));
    log.raw(f.data(), f.size(), 0.1 * i);
    expected += 8 + f.size();
    // What a SIGKILL now would leave: every record so far, none in pieces.
    ASSERT_EQ(fs::file_size(log.tlog_path()), expected) << "after record " << i;
  }
  const Tlog t = read_tlog(log.tlog_path());
  ASSERT_EQ(t.records.size(), 400u);
  EXPECT_EQ(t.torn_bytes, 0u);
  EXPECT_EQ(t.records[399].frame, frame(static_cast<std::uint8_t>(399 * 37 % 256), static_cast<std::uint8_t>(399)));
  EXPECT_GT(t.records[0].time_us, 1'600'000'000'000'000u);  // UNIX time in microseconds
  // Stamped on the link's clock from the first record: 0.1 s apart however fast they were written.
  for (int i = 1; i < 400; ++i) EXPECT_EQ(t.records[i].time_us - t.records[0].time_us, static_cast<std::uint64_t>(std::llround(1e5 * i))) << "record " << i;
}

TEST(TelemetryLog, ATornLastRecordIsSkippedAndCounted) {
  const std::string dir = temp_dir("tlog-torn");
  std::string whole;
  for (int i = 0; i < 3; ++i) {
    const std::vector<std::uint8_t> f = frame(9, 0x11);
    whole += std::string(8, '\0') + std::string(f.begin(), f.end());
  }
  // Cut in the time stamp, in the header, in the payload: 2 to 28 bytes of the fourth record.
  const std::vector<std::uint8_t> next = frame(9, 0x22);
  const std::string fourth = std::string(8, '\x01') + std::string(next.begin(), next.end());
  for (const std::size_t cut : {2u, 9u, 10u, 15u, 28u}) {
    const std::string p = write_file(dir + "/cut.tlog", whole + fourth.substr(0, cut));
    const Tlog t = read_tlog(p);
    EXPECT_EQ(t.records.size(), 3u) << cut;
    EXPECT_EQ(t.torn_bytes, cut);
  }
  EXPECT_EQ(read_tlog(write_file(dir + "/whole.tlog", whole + fourth)).records.size(), 4u);
  // Not a torn tail but a file that is not a tlog: refused where it goes wrong.
  try {
    read_tlog(write_file(dir + "/bad.tlog", whole + std::string(8, '\0') + "hello world"));
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/bad.tlog: byte 95: not the start of a MAVLink frame (a tlog record is an 8-byte time, then a frame)");
  }
}

TEST(TelemetryLog, NonFiniteValuesFromTheVehicleAreMissingNotNanInTheCsv) {
  const std::string dir = temp_dir("tlog-nonfinite");
  TelemetryLog log(dir, true);
  VehicleState v;
  v.position.emplace();
  v.attitude.emplace();
  v.named = {{"depth_sp", 1.0f}, {"yaw_sp", 0.0f}, {"u_heave", 0.5f}, {"u_yaw", 0.0f}};
  vehicle::Truth truth;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 20; ++k) {
    v.position->time_boot_ms = static_cast<std::uint32_t>(100 * k);
    v.position->z = k == 5 ? nan : 1.0f + 0.01f * static_cast<float>(k);
    v.attitude->yaw = k == 6 ? -inf : 0.1f;
    v.named["u_heave"] = k == 7 ? -nan : 0.5f * static_cast<float>(k % 3);
    truth.depth_m = k == 8 ? std::numeric_limits<double>::infinity() : 1.0;
    log.sample(v, truth);
  }
  log.close({});
  const std::string csv = text_of(log.csv_path());
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(csv.find(bad), std::string::npos) << csv;
  std::istringstream lines(csv);
  std::string line;
  for (int i = 0; i <= 6; ++i) std::getline(lines, line);  // the header and rows t = 0 to 0.5
  EXPECT_EQ(line.substr(0, 20), "0.500,,0.100000001,1");
  // Survey takes an empty field as missing; identification refuses it, naming line and column.
  const SurveyResult r = make_survey(log.csv_path(), dir + "/survey", {.figures = false});
  EXPECT_EQ(r.rows, 20u);
  try {
    sysid::read_csv(log.csv_path(), {"u_heave"}, "depth_m");  // the first gap it meets: u_heave at t = 0.7
    ADD_FAILURE() << "identification took a missing depth";
  } catch (const sysid::DataError& e) {
    EXPECT_EQ(std::string(e.what()), log.csv_path() + ":9: column 'u_heave' (field 6) is empty (a missing value)");
  }
}

TEST(TelemetryLog, VehicleTextThatIsNotUtf8NeverCostsTheSidecar) {
  const std::string dir = temp_dir("tlog-utf8");
  TelemetryLog log(dir, false);
  // A STATUSTEXT chunk of 50 bytes that ends inside a three-byte character, and a stray byte.
  const std::string cut = "vehicle: " + std::string(39, 'a') + "\xE2\x82";
  log.event(1.0, cut);
  log.event(2.0, "vehicle: \xFF ok");
  const nlohmann::json j = log.close({{"seed", 1}});
  const std::string sidecar = dir + "/" + fs::path(log.csv_path()).stem().string() + ".json";
  const nlohmann::json back = nlohmann::json::parse(text_of(sidecar));
  EXPECT_EQ(back["events"][0]["event"], "vehicle: " + std::string(39, 'a') + "\xEF\xBF\xBD");
  EXPECT_EQ(back["events"][1]["event"], "vehicle: \xEF\xBF\xBD ok");
  EXPECT_EQ(back["seed"], 1);
  EXPECT_EQ(j["events"].size(), 2u);
}

}  // namespace
}  // namespace microrov::station
