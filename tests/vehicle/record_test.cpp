// Record: every value that is not finite is an empty CSV field (the one "missing" of the
// project's CSVs), a run that diverged is found, and a sidecar takes text that is not UTF-8.
#include "microrov/vehicle/record.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <limits>
#include <sstream>

namespace microrov::vehicle {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Record, NanAndInfAreEmptyFieldsNotWords) {
  Record r({"t", "depth_m", "depth_sp_m"});
  r.add_row({0.0, 1.5, nan});
  r.add_row({0.02, inf, nan});
  r.add_row({0.04, -inf, -nan});
  const std::string path = ::testing::TempDir() + "record_" + std::to_string(::getpid()) + ".csv";
  r.write(path);
  EXPECT_EQ(text_of(path), "t,depth_m,depth_sp_m\n0,1.5,\n0.02,,\n0.04,,\n");
}

TEST(Record, TheFirstNonFiniteValueOfAColumnThatHoldsNumbers) {
  Record r({"t", "depth_m", "depth_sp_m", "u_heave"});
  r.add_row({0.0, 1.0, nan, 0.0});
  r.add_row({0.02, 1.0, nan, 0.0});
  EXPECT_FALSE(r.first_non_finite());  // a setpoint NaN throughout is not applicable
  r.add_row({0.04, 1.0, nan, -inf});
  r.add_row({0.06, nan, nan, nan});
  const std::optional<NonFiniteValue> bad = r.first_non_finite();
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->row, 2u);
  EXPECT_EQ(bad->column, "u_heave");
  EXPECT_EQ(bad->value, -inf);
}

TEST(Record, TheSidecarTakesAFileNameThatIsNotUtf8) {
  Record r({"t"});
  r.add_row({0.0});
  r.metadata()["config"] = "pool-\xE9t\xE9.toml";  // Latin-1, as an old file system names it
  const std::string path = ::testing::TempDir() + "record_latin1_" + std::to_string(::getpid()) + ".csv";
  r.write(path);
  EXPECT_EQ(nlohmann::json::parse(text_of(path + ".json"))["config"], "pool-\xEF\xBF\xBDt\xEF\xBF\xBD.toml");
}

}  // namespace
}  // namespace microrov::vehicle
