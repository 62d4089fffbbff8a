// Gains files: the JSON of `microrov tune --json` and of `microrov design --json`, read by one
// reader for `microrov station --gains` and a mission's gains step; errors name the file and the
// key.
#include "microrov/station/gains_file.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "microrov/station/mission.hpp"
#include "test_files.hpp"

namespace microrov::station {
namespace {

// Trimmed copies of what the two commands print.
const std::string tune_json = R"({"best": {"kp": 401.5, "ki": 103.25, "cost": 1.2, "seed": 3, "on_bound": false},
  "runs": [], "settings": {"axis": "heave", "model": "paper:heave", "algorithm": "mpa"}, "stats": {"mean": 1.3}})";
const std::string design_json = R"({"method": "mprl", "axis": "yaw", "model": "paper:yaw", "gains": {"kp": 230.5, "ki": 90.25},
  "feasible": true, "grid": [], "contours": []})";

TEST(GainsFile, ReadsATuneResultAndADesignResult) {
  const std::string dir = temp_dir("gains");
  const GainsFile t = load_gains_file(write_file(dir + "/tune.json", tune_json));
  EXPECT_EQ(t.axis, "heave");
  EXPECT_EQ(t.kp, 401.5);
  EXPECT_EQ(t.ki, 103.25);
  EXPECT_EQ(t.source, "tune");
  EXPECT_TRUE(t.warnings.empty());
  const GainsFile d = load_gains_file(write_file(dir + "/design.json", design_json));
  EXPECT_EQ(d.axis, "yaw");
  EXPECT_EQ(d.kp, 230.5);
  EXPECT_EQ(d.ki, 90.25);
  EXPECT_EQ(d.source, "design");
  EXPECT_TRUE(d.warnings.empty());
  // Usable, with a word: a design that met no point of its specs, a best gain on a bound.
  const GainsFile infeasible = load_gains_file(write_file(dir + "/d2.json", R"({"axis": "yaw", "gains": {"kp": 1, "ki": 2}, "feasible": false})"));
  ASSERT_EQ(infeasible.warnings.size(), 1u);
  EXPECT_NE(infeasible.warnings[0].find("d2.json: the design met no grid point of its specs"), std::string::npos);
  const GainsFile on_bound =
      load_gains_file(write_file(dir + "/t2.json", R"({"settings": {"axis": "yaw"}, "best": {"kp": 300, "ki": 2, "on_bound": true}})"));
  ASSERT_EQ(on_bound.warnings.size(), 1u);
  EXPECT_NE(on_bound.warnings[0].find("best.on_bound"), std::string::npos);
}

TEST(GainsFile, ErrorsNameTheFileTheKeyAndTheKeysExpected) {
  const std::string dir = temp_dir("gains-bad");
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {R"({"best": {"kp": 1}})",
       "bad.json: keys 'settings.axis', 'best.ki' not found (a `microrov tune --json` result has settings.axis, best.kp and best.ki)"},
      {R"({"axis": "heave", "gains": {"ki": 1}})",
       "bad.json: key 'gains.kp' not found (a `microrov design --json` result has axis, gains.kp and gains.ki)"},
      {R"({"settings": {"axis": "heave"}, "best": {"kp": "400", "ki": 1}})", "bad.json: key 'best.kp' must be a finite number, not string \"400\""},
      {R"({"axis": "roll", "gains": {"kp": 1, "ki": 1}})", "bad.json: key 'axis' must be \"heave\" or \"yaw\", not string \"roll\""},
      {R"({"settings": [1], "best": {"kp": 1, "ki": 1}})", "bad.json: key 'settings' must be an object, not array [1]"},
      {R"({"settings": {"axis": "yaw"}, "algorithms": []})", "bad.json: a comparison of algorithms"},
      {R"({"kp": 1, "ki": 2})", "bad.json: expected a `microrov tune --json` result (settings.axis, best.kp and best.ki) or a `microrov design --json` one (axis, gains.kp and gains.ki)"},
      {"[400, 100]", "bad.json: expected a `microrov tune --json` result"},
      {"{\"best\": ", "bad.json: not JSON"},
      // Gains the vehicle would refuse (its HV_KP, ... ranges): refused when the file is read.
      {R"({"settings": {"axis": "heave"}, "best": {"kp": 5000, "ki": 1}})", "bad.json: key 'best.kp': HV_KP = 5000 is outside its range 0 .. 2000"},
      {R"({"axis": "yaw", "gains": {"kp": 200, "ki": -3}})", "bad.json: key 'gains.ki': YAW_KI = -3 is outside its range 0 .. 1000"},
  };
  for (const Case& c : cases) {
    const std::string path = write_file(dir + "/bad.json", c.text);
    try {
      load_gains_file(path);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  try {
    load_gains_file(dir + "/none.json");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), (dir + "/none.json: cannot open for reading").c_str());
  }
  try {
    load_gains_file(dir);
    ADD_FAILURE() << "a directory was read as gains";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a file");
  }
}

TEST(GainsFile, AMissionTakesEitherFormAndChecksTheAxis) {
  const std::string dir = temp_dir("gains-mission");
  write_file(dir + "/tune.json", tune_json);
  write_file(dir + "/design.json", design_json);
  const Mission m =
      load_mission(write_mission(dir, "[[step]]\naction = \"gains\"\nheave = \"tune.json\"\nyaw = \"design.json\"\n"));
  ASSERT_EQ(m.steps.size(), 1u);
  EXPECT_EQ(m.steps[0].heave_gains, (std::pair{401.5, 103.25}));
  EXPECT_EQ(m.steps[0].yaw_gains, (std::pair{230.5, 90.25}));
  try {
    load_mission(write_mission(dir, "[[step]]\naction = \"gains\"\n\nheave = \"design.json\"\n"));
    ADD_FAILURE() << "yaw gains accepted for heave";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mission.toml:4: 'heave': design.json holds gains for the yaw loop"), std::string::npos) << e.what();
  }
  write_file(dir + "/bad.json", R"({"axis": "heave", "gains": {"kp": 1}})");
  try {
    load_mission(write_mission(dir, "[[step]]\naction = \"gains\"\nheave = \"bad.json\"\n"));
    ADD_FAILURE() << "a bad gains file accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mission.toml:3: 'heave': "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.json: key 'gains.ki' not found"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace microrov::station
