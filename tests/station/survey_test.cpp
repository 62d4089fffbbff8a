// Surveys: the shipped survey missions on the simulated vehicle and on the firmware in the
// emulator, the survey product, dead reckoning, the turbidity sensor at a rail end to end, and
// the survey steps' grammar.
#include "microrov/station/survey.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <cmath>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "microrov/fil/emulator.hpp"
#include "microrov/report/figure.hpp"
#include "microrov/station/dead_reckoning.hpp"
#include "microrov/station/fil_transport.hpp"
#include "microrov/station/mission.hpp"
#include "microrov/station/sim_transport.hpp"
#include "microrov/station/station.hpp"
#include "microrov/station/telemetry_log.hpp"
#include "microrov/sysid/id_data.hpp"
#include "microrov/vehicle/dynamics.hpp"
#include "microrov/vehicle/turbidity.hpp"
#include "test_files.hpp"

namespace microrov::station {
namespace {

namespace fs = std::filesystem;

// Built by appending: GCC 12 warns (-Warray-bounds, a false positive) on operator+ of a short
// literal path, so whether it builds would depend on where the tree is checked out.
std::string mission_path(const char* name) {
  std::string p = MICROROV_SOURCE_DIR;
  p += "/data/missions/";
  p += name;
  return p;
}

// A log's columns by name (empty fields: NaN).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& n) const {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) throw std::runtime_error("no column " + n);
    return static_cast<std::size_t>(it - header.begin());
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  Csv c;
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) c.header.push_back(h);
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i)
      if (i == line.size() || line[i] == ',') {
        r.push_back(i > start ? std::stod(line.substr(start, i - start)) : std::nan(""));
        start = i + 1;
      }
    c.rows.push_back(r);
  }
  return c;
}

// One reading's noise in NTU: the sensor's output noise through the calibration (4 mV at
// 25 NTU/V = 0.1 NTU), before the firmware's 16x oversampling.
double reading_noise_ntu() {
  const vehicle::TurbiditySensorParams p;
  return p.noise_v * p.ntu_per_volt;
}

// The start of a survey mission: the tuned controller, armed.
const std::string tuned_and_armed = tuned_gains + "[[step]]\naction = \"arm\"\n";

// Flies a mission file and closes the log; returns the log's CSV path.
std::string fly(Transport& t, const std::string& mission, const std::string& log_dir, MissionResult* result = nullptr) {
  Station st(t);
  TelemetryLog log(log_dir, true);
  st.set_log(&log);
  EXPECT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  const MissionResult r = run_mission(st, load_mission(mission));
  EXPECT_TRUE(r.completed) << r.failure;
  if (result) *result = r;
  log.close({{"seed", 1}});
  return log.csv_path();
}

TEST(SurveySim, ProfileMissionRecoversTheWatersVerticalProfileWithinTheSensorNoise) {
  const std::string dir = temp_dir("survey-profile");
  SimTransport t({});
  const std::string csv = fly(t, mission_path("survey-profile.toml"), dir + "/log");
  const SurveyResult r = make_survey(csv, dir + "/out");
  // 14 levels of 0.2 m from 0.3 to 2.9 m, each with its settled readings.
  ASSERT_EQ(r.profile.size(), 14u);
  const vehicle::TurbidityField water(vehicle::TurbidityFieldParams{}, 1);
  for (const ProfileBin& b : r.profile) {
    ASSERT_TRUE(b.true_mean_ntu);
    EXPECT_GE(b.n, 40u) << b.depth_m;
    // The binned mean against the water where the vehicle was: within one reading's noise.
    EXPECT_NEAR(b.mean_ntu, *b.true_mean_ntu, reading_noise_ntu()) << b.depth_m;
    // And the field's own profile at the level (plumes add to the layers, never take away).
    EXPECT_GE(b.mean_ntu, water.layered_ntu(b.depth_m) - 1.0) << b.depth_m;
  }
  // The layers show: clear at the top, the turbid band and the muddy bottom layer.
  EXPECT_NEAR(r.profile.front().mean_ntu, 4.0, 0.3);
  EXPECT_GT(r.profile.back().mean_ntu, 30.0);
  EXPECT_EQ(r.rail, 0u);
  EXPECT_LT(r.track_length_m, 0.5);  // a cast at one station
  for (const char* f : {"survey.csv", "profile.csv", "survey.json"}) EXPECT_TRUE(fs::exists(dir + "/out/" + f)) << f;
  if (report::gnuplot_available()) {
    for (const char* f : {"survey_profile.svg", "survey_profile.png", "survey_track.svg", "survey_track.png"})
      EXPECT_GT(fs::file_size(dir + "/out/" + f), 1000u) << f;
  }
  // survey.csv: the issue's columns, one row per log row.
  const Csv s = read_csv(dir + "/out/survey.csv");
  EXPECT_EQ(s.header, (std::vector<std::string>{"t", "x_m", "y_m", "depth_m", "turbidity_ntu", "turbidity_status"}));
  EXPECT_EQ(s.rows.size(), r.rows);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir + "/out/survey.json"));
  EXPECT_LE(j["truth"]["profile_error_max_ntu"].get<double>(), reading_noise_ntu());
  EXPECT_EQ(j["run"]["seed"], 1);
}

TEST(SurveySim, HeadingHeldWithinTheScenarioTwoToleranceWhileSurging) {
  const std::string dir = temp_dir("survey-legs");
  SimTransport t({});
  const std::string mission = write_file(dir + "/legs.toml", tuned_and_armed + R"(
[[step]]
action = "leg"
heading_deg = 0
depth = 1.0
surge = 0.5
duration_s = 30
[[step]]
action = "leg"
heading_deg = 90
surge = 0.5
duration_s = 30
)");
  const std::string csv = fly(t, mission, dir + "/log");
  const Csv c = read_csv(csv);
  const std::size_t t_col = c.col("t"), yaw = c.col("yaw_rad"), sp = c.col("yaw_sp_rad"), surge = c.col("u_surge");
  const std::size_t n_true = c.col("north_true_m"), e_true = c.col("east_true_m");
  // Scenario II's tolerance: the 2 % band of its 0.5 rad heading step, once settled (Ts 5 s).
  const double band = 0.02 * 0.5;
  double worst = 0.0, surging_since = -1.0;
  std::size_t checked = 0;
  for (const auto& r : c.rows) {
    if (!(r[surge] > 100.0)) {  // the legs run at half of the rear's 300 units
      surging_since = -1.0;
      continue;
    }
    if (surging_since < 0.0) surging_since = r[t_col];
    if (r[t_col] - surging_since < 5.0) continue;
    worst = std::max(worst, std::abs(std::remainder(r[yaw] - r[sp], 2.0 * std::numbers::pi)));
    ++checked;
  }
  EXPECT_GT(checked, 400u);  // 2 x 25 s at 10 Hz
  EXPECT_LE(worst, band) << "worst heading error while surging " << worst << " rad";
  // It went somewhere: 30 s north then 30 s east at about 0.25 m/s.
  const auto& last = c.rows.back();
  EXPECT_NEAR(last[n_true], 7.0, 2.0);
  EXPECT_NEAR(last[e_true], 7.0, 2.0);
  const SurveyResult r = make_survey(csv, dir + "/out", {.figures = false});
  // Dead reckoning against the truth: the same surge model and no current in the water.
  EXPECT_LT(r.summary["truth"]["dead_reckoning_error_max_m"].get<double>(), 0.5);
  EXPECT_NEAR(r.track_length_m, 14.0, 4.0);
}

TEST(SurveySim, TurbiditySensorAtARailIsFlaggedInTheLogAndNeverANumber) {
  const std::string dir = temp_dir("survey-rail");
  SimTransport t({});
  Station st(t);
  TelemetryLog log(dir + "/log", true);
  st.set_log(&log);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  st.run_for(5.0);
  ASSERT_EQ(st.vehicle().turbidity_status, TurbidityStatus::ok);
  const double stuck_at = st.now();
  t.force_turbidity_volts(5.0);  // stuck at the upper rail
  st.run_for(5.0);
  EXPECT_EQ(st.vehicle().turbidity_status, TurbidityStatus::rail);
  EXPECT_FALSE(st.vehicle().turbidity_ntu);
  const std::vector<std::string> events = st.take_events();
  EXPECT_NE(std::find(events.begin(), events.end(), "turbidity sensor at a rail"), events.end());
  const double freed_at = st.now();
  t.force_turbidity_volts(std::nullopt);
  st.run_for(4.0);
  EXPECT_EQ(st.vehicle().turbidity_status, TurbidityStatus::ok);
  t.force_turbidity_volts(0.0);  // and the lower rail (a broken wire)
  st.run_for(3.0);
  EXPECT_EQ(st.vehicle().turbidity_status, TurbidityStatus::rail);
  t.force_turbidity_volts(0.05);  // under the sensor's 0.1 V zero, off the rail: -1.25 NTU is no water
  st.run_for(3.0);
  EXPECT_EQ(st.vehicle().turbidity_status, TurbidityStatus::below_zero);
  EXPECT_FALSE(st.vehicle().turbidity_ntu);
  const nlohmann::json meta = log.close({});
  std::set<std::string> logged;
  for (const auto& e : meta["events"]) logged.insert(e["event"].get<std::string>());
  EXPECT_TRUE(logged.count("turbidity sensor at a rail"));
  EXPECT_TRUE(logged.count("turbidity sensor back"));
  EXPECT_TRUE(logged.count("turbidity sensor below its zero"));
  // The log: no number while stuck (the first rows without a reading, the rest flagged).
  const Csv c = read_csv(log.csv_path());
  const std::size_t tc = c.col("t"), ntu = c.col("turbidity_ntu"), status = c.col("turbidity_status");
  std::size_t stuck_rows = 0, flagged = 0;
  for (const auto& r : c.rows) {
    if (r[tc] > stuck_at + 0.25 && r[tc] < freed_at) {
      ++stuck_rows;
      EXPECT_TRUE(std::isnan(r[ntu])) << "a number at t = " << r[tc];
      EXPECT_NE(r[status], 0.0);
      if (r[status] == 1.0) ++flagged;
    }
  }
  EXPECT_GT(stuck_rows, 40u);
  EXPECT_GT(flagged, stuck_rows - 15);  // the vehicle's 1 Hz flags name the rail within a second
  const SurveyResult r = make_survey(log.csv_path(), dir + "/out", {.figures = false});
  EXPECT_GE(r.rail, flagged);
  EXPECT_EQ(r.readings + r.rail + r.below_zero + r.missing, r.rows);
  EXPECT_GT(r.below_zero, 10u);
}

TEST(SurveyFil, ProfileOnTheFirmwareInTheEmulator) {
  const std::string dir = temp_dir("survey-fil");
  if (fil::default_firmware_elf().empty()) GTEST_SKIP() << "this build has no firmware";
  FilTransport t({});
  const std::string mission = write_file(dir + "/cast.toml", tuned_and_armed + R"(
[[step]]
action = "profile"
from = 0.5
to = 2.5
step = 1.0
dwell_s = 12
)");
  const std::string csv = fly(t, mission, dir + "/log");
  const SurveyResult r = make_survey(csv, dir + "/out", {.figures = false});
  ASSERT_EQ(r.profile.size(), 3u);
  for (const ProfileBin& b : r.profile) {
    ASSERT_TRUE(b.true_mean_ntu);
    // The last level sits in the steepest layer while the depth loop still creeps towards it
    // (1 cm/s against about 60 NTU/m): the sensor's 0.5 s lag costs up to 0.3 NTU there.
    EXPECT_NEAR(b.mean_ntu, *b.true_mean_ntu, b.depth_m > 2.0 ? 0.35 : reading_noise_ntu()) << b.depth_m;
  }
  EXPECT_NEAR(r.profile.front().mean_ntu, 4.0, 0.2);
  EXPECT_GT(r.profile.back().mean_ntu, 20.0);
  EXPECT_LE(t.control_step_cycles().max, 4000u);
}

TEST(DeadReckoning, ReachesTheSteadySpeedOfTheSurgeModelAlongTheHeading) {
  vehicle::VehicleParams p = vehicle::default_params();
  p.tether_surge_drag_n_s2_per_m3 = 0.0;  // a closed form without the tether
  DeadReckoning dr(p);
  const double units = 150.0, heading = std::numbers::pi / 2.0;  // east
  for (int k = 0; k <= 600; ++k) dr.update(k * 0.1, units, units, heading, 1.0);
  const double thrust = 2.0 * vehicle::static_thrust(p.rear, units);
  const double d1 = p.surge_linear_drag_n_s_per_m, d2 = p.surge_quadratic_drag_n_s2_per_m2;
  const double u_ss = (-d1 + std::sqrt(d1 * d1 + 4.0 * d2 * thrust)) / (2.0 * d2);
  EXPECT_NEAR(dr.speed_m_s(), u_ss, 1e-4);
  EXPECT_NEAR(dr.north_m(), 0.0, 1e-9);
  EXPECT_GT(dr.east_m(), 0.9 * u_ss * 60.0 - 5.0);
  EXPECT_LT(dr.east_m(), u_ss * 60.0);
  // A clock that goes back (the vehicle rebooted) starts again at the origin.
  dr.update(1.0, 0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(dr.east_m(), 0.0);
  EXPECT_EQ(dr.speed_m_s(), 0.0);
}

TEST(Survey, BadLogsAreRefusedWithTheirLine) {
  const std::string dir = temp_dir("survey-badlog");
  const std::string header = "t,depth_m,depth_sp_m,north_m,east_m,turbidity_ntu,turbidity_status\n";
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"", "empty"},
      {"t,depth_m\n0,1\n", "bad.csv:1: no column 'depth_sp_m'"},
      {header, "no rows after the header"},
      {header + "0,1,1,0,0,5,0\n0.1,1,1,0,0,abc,0\n", "bad.csv:3: column 'turbidity_ntu' (field 6): 'abc' is not a number"},
      {header + "0,1,1,0,0,5,0\n0.1,1,1,0\n", "bad.csv:3: 4 fields, the header has 7"},
      {header + "0,1,1,0,0,nan,0\n", "bad.csv:2: column 'turbidity_ntu' (field 6): 'nan' is not a finite number"},
      // Comment lines before the header shift the lines the messages name.
      {"# pool test\n\n" + header + "0,1,1,0,0,5,0\n0.1,1,1,0,0,x,0\n", "bad.csv:5: column 'turbidity_ntu' (field 6): 'x' is not a number"},
      // A status is one of four: no double beyond an int's range is converted to one.
      {header + "0,1,1,0,0,5,1e308\n", "bad.csv:2: column 'turbidity_status' (field 7): '1e308' is not an integer from 0 to 3"},
      {header + "0,1,1,0,0,5,0\n0.1,1,1,0,0,5,2.5\n", "bad.csv:3: column 'turbidity_status' (field 7): '2.5' is not an integer from 0 to 3"},
      // A name twice is refused even when the survey does not use that column.
      {"t,depth_m,depth_sp_m,north_m,east_m,turbidity_ntu,turbidity_status,u_heave,u_heave\n0,1,1,0,0,5,0,1,2\n",
       "bad.csv:1: column 'u_heave' appears twice in the header (fields 8 and 9)"},
      {header + "0,1e300,1e300,0,0,5,0\n6,1e300,1e300,0,0,5,0\n", "bad.csv:3: column 'depth_m': 1e+300 m is beyond any depth"},
  };
  for (const Case& c : cases) {
    const std::string path = write_file(dir + "/bad.csv", c.text);
    try {
      make_survey(path, dir + "/out", {.figures = false});
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(make_survey(dir + "/none.csv", dir + "/out"), std::runtime_error);
  EXPECT_THROW(make_survey(write_file(dir + "/ok.csv", header + "0,1,1,0,0,5,0\n"), dir + "/out", {.bin_m = 0.0}),
               std::invalid_argument);
}

TEST(Survey, ReadsTheFilesIdentificationReads) {
  // A byte-order mark, CRLF, quoted fields and '+' signs: one reader (io::CsvTable) for both.
  const std::string dir = temp_dir("survey-tolerant");
  std::string text = "\xEF\xBB\xBF# a log passed through a spreadsheet\r\n"
                     "\"t\",depth_m,depth_sp_m,north_m,east_m,turbidity_ntu,turbidity_status,u_heave\r\n";
  for (int k = 0; k < 10; ++k)
    text += fmt::format("\"{:.1f}\",+{:.2f},1,+0,0,\"{}\",{},{}\r\n", 0.1 * k, 1.0 + 0.01 * k, 5 + k % 2, k == 4 ? "" : "+0", k % 3);
  const std::string log = write_file(dir + "/log.csv", text);
  const SurveyResult r = make_survey(log, dir + "/out", {.figures = false});
  EXPECT_EQ(r.rows, 10u);
  EXPECT_EQ(r.readings, 9u);
  EXPECT_EQ(r.missing, 1u);  // the empty status: no reading
  const sysid::IdData d = sysid::read_csv(log, {"u_heave"}, "depth_m");
  EXPECT_EQ(d.size(), 10u);
  EXPECT_DOUBLE_EQ(d.y[9], 1.09);
}

TEST(Mission, SurveyStepsAreCheckedWithTheirLine) {
  const std::string dir = temp_dir("survey-badsurvey");
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"[[step]]\naction = \"leg\"\nduration_s = 5\n", "mission.toml:1: 'leg' needs heading_deg"},
      {"[[step]]\naction = \"leg\"\nheading_deg = 90\n", "'leg' needs duration_s > 0"},
      {"[[step]]\naction = \"leg\"\nheading_deg = 90\nduration_s = 5\nsurge = 1.5\n", "surge must be within -1 .. 1"},
      {"[[step]]\naction = \"leg\"\nheading_deg = 90\nduration_s = 5\nspeed = 1\n", "mission.toml:5: 'speed' is not a key of action 'leg'"},
      {"[[step]]\naction = \"profile\"\nfrom = 1\n", "'profile' needs from and to"},
      {"[[step]]\naction = \"profile\"\nfrom = 0\nto = 40\n", "from and to must be within 0 .. 30 m"},
      {"[[step]]\naction = \"profile\"\nfrom = 0\nto = 3\nstep = 0\n", "step, tolerance and timeout_s must be > 0"},
      {"[[step]]\naction = \"surge\"\nsurge = -2\n", "'surge' needs surge within -1 .. 1"},
  };
  for (const Case& c : cases) {
    const std::string path = write_mission(dir, c.text);
    try {
      load_mission(path);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  for (const char* shipped : {"survey-profile.toml", "survey-transect.toml"}) EXPECT_NO_THROW(load_mission(mission_path(shipped))) << shipped;
}

}  // namespace
}  // namespace microrov::station
