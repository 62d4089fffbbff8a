// Missions against the ranges of what the station sends and the bounds of time: refused when
// read, naming the file, the line and the key; and headings compared as angles.
#include "microrov/station/mission.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "microrov/station/sim_transport.hpp"
#include "microrov/station/station.hpp"
#include "test_files.hpp"

namespace microrov::station {
namespace {

struct Case {
  std::string text;
  std::string message;  // the whole message after the mission's directory
};

void expect_refused(const std::string& dir, const Case& c) {
  const std::string path = write_mission(dir, c.text);
  try {
    load_mission(path);
    ADD_FAILURE() << "accepted: " << c.text;
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/" + c.message) << c.text;
  }
}

// A yaw of 90 (degrees by mistake), a depth of 1e30, a parameter no float32 holds: each is the
// vehicle's to refuse or clamp, so the station refuses it first.
TEST(MissionLimits, ValuesOutOfTheVehiclesRangesAreRefusedAtTheirKey) {
  const std::string dir = temp_dir("mission-limits");
  write_file(dir + "/stiff.json", R"({"axis": "heave", "gains": {"kp": 2500, "ki": 10}})");
  const Case cases[] = {
      {"[[step]]\naction = \"setpoint\"\nyaw = 90\n",
       "mission.toml:3: 'yaw': yaw 90 rad is outside -6.28319 .. 6.28319 rad (a heading in degrees? yaw is in radians)"},
      {"[[step]]\naction = \"setpoint\"\nyaw = 0.5\ndepth = 1e30\n", "mission.toml:4: 'depth': depth 1e+30 m is outside 0 .. 30 m"},
      {"[[step]]\naction = \"setpoint\"\ndepth = -inf\n", "mission.toml:3: 'depth' must be a finite number"},
      {"[[step]]\naction = \"wait_until\"\nyaw = -7.0\n", "mission.toml:3: 'yaw': yaw -7 rad is outside -6.28319 .. 6.28319 rad (a heading in degrees? yaw is in radians)"},
      {"[[step]]\naction = \"leg\"\nheading_deg = 90\nduration_s = 5\ndepth = 31\n", "mission.toml:5: 'depth': depth 31 m is outside 0 .. 30 m"},
      {"[[step]]\naction = \"leg\"\nheading_deg = 720\nduration_s = 5\n", "mission.toml:3: 'heading_deg': 720 deg is outside -360 .. 360 deg"},
      {"[[step]]\naction = \"param\"\nname = \"HV_KP\"\nvalue = 1e39\n", "mission.toml:4: 'value': HV_KP = 1e+39 is outside its range 0 .. 2000"},
      {"[[step]]\naction = \"param\"\nname = \"CTRL_RATE_HZ\"\nvalue = 50.5\n", "mission.toml:4: 'value': CTRL_RATE_HZ = 50.5 must be a whole number"},
      {"[[step]]\naction = \"gains\"\nyaw = [270, -1]\n", "mission.toml:3: 'yaw': YAW_KI = -1 is outside its range 0 .. 1000"},
      {"[[step]]\naction = \"gains\"\nff = 3\n", "mission.toml:3: 'ff': HV_FF = 3 is outside its range -2 .. 2"},
      {"[[step]]\naction = \"gains\"\nheave = \"stiff.json\"\n",
       "mission.toml:3: 'heave': " + dir + "/stiff.json: key 'gains.kp': HV_KP = 2500 is outside its range 0 .. 2000"},
      {"[[step]]\naction = \"experiment\"\namplitude = 600\n", "mission.toml:3: 'amplitude': EXP_AMP = 600 is outside its range 0 .. 500"},
      {"[[step]]\naction = \"experiment\"\nduration_s = 1000\n", "mission.toml:3: 'duration_s': EXP_DUR_S = 1000 is outside its range 1 .. 600"},
      {"[[step]]\naction = \"experiment\"\nstep_s = 0.001\n", "mission.toml:3: 'step_s': EXP_STEP_S = 0.001 is outside its range 0.02 .. 60"},
      {"[[step]]\naction = \"experiment\"\nseed = 2.5\n", "mission.toml:3: 'seed': EXP_SEED = 2.5 must be a whole number"},
  };
  for (const Case& c : cases) expect_refused(dir, c);
  // The name is at fault when the vehicle has no such parameter.
  const std::string path = write_mission(dir, "[[step]]\naction = \"param\"\nname = \"HV_KD\"\nvalue = 1\n");
  try {
    load_mission(path);
    ADD_FAILURE() << "an unknown parameter was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":3: 'name': 'HV_KD' is not a parameter of the vehicle (one of: HV_KP, ", 0), 0u) << e.what();
  }
  // The edges of each range are the vehicle's own, and taken.
  EXPECT_NO_THROW(load_mission(write_mission(dir, R"([[step]]
action = "setpoint"
depth = 30
yaw = -6.28
[[step]]
action = "param"
name = "HV_KP"
value = 2000
[[step]]
action = "gains"
heave = [0, 1000]
ff = -2
[[step]]
action = "experiment"
amplitude = 500
duration_s = 600
)")));
}

// `wait seconds = 1e9` and timeouts of 1e9 s would hold the station for 30 years.
TEST(MissionLimits, SpansOfTimeAreAtMostADay) {
  const std::string dir = temp_dir("mission-spans");
  const std::string day = " s is longer than a mission allows (86400 s, a day)";
  const Case cases[] = {
      {"[[step]]\naction = \"wait\"\nduration_s = 1e9\n", "mission.toml:3: 'duration_s' = 1e+09" + day},
      {"[[step]]\naction = \"wait\"\nseconds = 1e9\n", "mission.toml:3: 'seconds' = 1e+09" + day},
      {"[[step]]\naction = \"arm\"\nat = 1e9\n", "mission.toml:3: 'at' = 1e+09" + day},
      {"[[step]]\naction = \"wait_until\"\ndepth = 1\ntimeout_s = 1e9\n", "mission.toml:4: 'timeout_s' = 1e+09" + day},
      {"[[step]]\naction = \"wait_until\"\ndepth = 1\ntimeout = 86401\n", "mission.toml:4: 'timeout' = 86401" + day},
      {"[[step]]\naction = \"leg\"\nheading_deg = 0\nduration_s = 1e300\n", "mission.toml:4: 'duration_s' = 1e+300" + day},
      {"[[step]]\naction = \"leg\"\nheading_deg = 0\nduration_s = 5\nturn_timeout_s = 1e6\n", "mission.toml:5: 'turn_timeout_s' = 1e+06" + day},
      {"[[step]]\naction = \"leg\"\nheading_deg = 0\nduration_s = 5\nsettle_s = 1e6\n", "mission.toml:5: 'settle_s' = 1e+06" + day},
      {"[[step]]\naction = \"profile\"\nfrom = 0.5\nto = 1\ndwell_s = 1e6\n", "mission.toml:5: 'dwell_s' = 1e+06" + day},
      {"[[step]]\naction = \"profile\"\nfrom = 0.5\nto = 1\ntimeout_s = 1e6\n", "mission.toml:5: 'timeout_s' = 1e+06" + day},
      {"[[step]]\naction = \"wait\"\nduration_s = inf\n", "mission.toml:3: 'duration_s' must be a finite number"},
  };
  for (const Case& c : cases) expect_refused(dir, c);
  const Mission m = load_mission(write_mission(dir, "[[step]]\naction = \"wait\"\nat = 86400\nduration_s = 86400\n"));
  EXPECT_EQ(m.steps.at(0).duration_s, 86400.0);
}

// The vehicle reports its heading in [-pi, pi): held at pi it reads 3.13 one moment and -3.14
// the next, and a target of 3.13 (or of 3.13 - 2 pi) is met by both.
TEST(MissionLimits, WaitUntilYawComparesHeadingsAsAngles) {
  const std::string dir = temp_dir("mission-yaw");
  const Mission m = load_mission(write_mission(dir, R"([[step]]
action = "setpoint"
depth = 0.5
yaw = 3.13
[[step]]
action = "arm"
[[step]]
action = "mode"
mode = "depth_heading_hold"
[[step]]
action = "wait_until"
yaw = 3.13
tolerance = 0.05
timeout_s = 30
[[step]]
action = "wait_until"
yaw = -3.14
tolerance = 0.05
timeout_s = 2
[[step]]
action = "wait_until"
yaw = -3.1532
tolerance = 0.05
timeout_s = 2
)"));
  SimTransport t({});
  Station st(t);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  const MissionResult r = run_mission(st, m);
  EXPECT_TRUE(r.completed) << r.failure;
}

// A device would be read for ever (/dev/zero) or block (a pipe), a directory not at all: each is
// refused by name, as a mission and as a gains file it names.
TEST(MissionLimits, OnlyRegularFilesAreRead) {
  const std::string dir = temp_dir("mission-files");
  for (const auto& [p, why] : {std::pair<std::string, std::string>{"/dev/zero", "not a regular file"}, {dir, "is a directory, not a file"}}) {
    try {
      load_mission(p);
      ADD_FAILURE() << "read " << p;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), p + ": " + why);
    }
  }
  expect_refused(dir, {"[[step]]\naction = \"gains\"\nyaw = \"/dev/zero\"\n", "mission.toml:3: 'yaw': /dev/zero: not a regular file"});
}

}  // namespace
}  // namespace microrov::station
