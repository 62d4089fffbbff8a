// The `microrov analyze` CLI contract: keys and values of --json, exit codes and one-line errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace microrov {
namespace {

using nlohmann::json;
using testing::run_cli;

TEST(AnalyzeCli, PaperHeaveWithMpaGainsAsJson) {
  const auto r = run_cli("analyze --model paper:heave --pi 400,104 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["model"]["name"], "paper:heave");
  ASSERT_EQ(j["plant"]["poles"].size(), 2u);
  EXPECT_NEAR(j["plant"]["poles"][0][0].get<double>(), -0.2478, 1e-4);
  EXPECT_EQ(j["open_loop"]["gain_margin_db"], "inf");
  EXPECT_TRUE(j["open_loop"]["wcg"].is_null());
  EXPECT_NEAR(j["open_loop"]["phase_margin_deg"].get<double>(), 68.486, 1e-3);
  EXPECT_NEAR(j["open_loop"]["wcp"].get<double>(), 0.6744, 1e-4);
  EXPECT_EQ(j["closed_loop"]["poles"].size(), 3u);
  EXPECT_TRUE(j["closed_loop"]["stable"].get<bool>());
  const json& s = j["closed_loop"]["step"];
  EXPECT_EQ(s["status"], "ok");
  EXPECT_NEAR(s["rise_time"].get<double>(), 2.4700, 1e-3);
  EXPECT_NEAR(s["peak_time"].get<double>(), 4.6868, 1e-3);
  EXPECT_NEAR(s["settling_time"].get<double>(), 13.2192, 1e-3);
  EXPECT_NEAR(s["overshoot_pct"].get<double>(), 3.865, 1e-3);
  EXPECT_NEAR(s["steady_state"].get<double>(), 1.0, 1e-12);
  EXPECT_GT(j["closed_loop"]["itae"].get<double>(), 0.0);
}

TEST(AnalyzeCli, CustomModelWithoutController) {
  // Unity feedback around 4/(s+1)^3: GM = 2 (6.02 dB) at sqrt(3) rad/s.
  const auto r = run_cli("analyze --num 4 --den '1 3 3 1' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["open_loop"]["gain_margin_db"].get<double>(), 20 * std::log10(2.0), 1e-9);
  EXPECT_NEAR(j["open_loop"]["wcg"].get<double>(), std::sqrt(3.0), 1e-9);
  EXPECT_TRUE(j["controller"].is_null());
  EXPECT_NEAR(j["closed_loop"]["step"]["steady_state"].get<double>(), 0.8, 1e-12);
}

TEST(AnalyzeCli, UnstableLoopIsReportedNotNumbered) {
  const auto r = run_cli("analyze --num 10 --den 1,3,3,1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["closed_loop"]["stable"].get<bool>());
  EXPECT_EQ(j["closed_loop"]["step"]["status"], "unstable");
  EXPECT_TRUE(j["closed_loop"]["step"]["settling_time"].is_null());
  EXPECT_TRUE(j["closed_loop"]["itae"].is_null());
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

TEST(AnalyzeCli, HumanOutputNamesTheQuantities) {
  const auto r = run_cli("analyze --model paper:yaw --pi 270,68");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("phase margin 42.57 deg at 1.47 rad/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gain margin  inf dB"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("overshoot"), std::string::npos);
}

struct BadInput {
  const char* name;
  const char* args;
  const char* message;  // must appear in the one-line error
};

class AnalyzeCliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(AnalyzeCliBadInput, ExitsTwoWithOneLine) {
  const auto r = run_cli(GetParam().args);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, AnalyzeCliBadInput,
    ::testing::Values(BadInput{"empty_num", "analyze --num '' --den '1 2'", "--num: no coefficients"},
                      BadInput{"leading_zero_den", "analyze --num 1 --den '0 1 2'", "--den: leading coefficient is zero"},
                      BadInput{"non_numeric", "analyze --num 'x 1' --den '1 2'", "--num: 'x' is not a number"},
                      BadInput{"improper", "analyze --num '1 2 3' --den '1 2'", "improper"},
                      BadInput{"nan", "analyze --num 1 --den '1 nan'", "is not a finite number"},
                      BadInput{"overflow", "analyze --num 1e308 --den '1 1'", "--num/--den: the loop cannot be analysed: roots:"},
                      BadInput{"unknown_model", "analyze --model paper:nothing", "unknown model 'paper:nothing'"},
                      BadInput{"one_gain", "analyze --model paper:heave --pi 400", "--pi: expected two numbers"},
                      BadInput{"model_and_num", "analyze --model paper:heave --num 1 --den 1,2", "not both"},
                      BadInput{"no_model", "analyze", "give --model NAME"},
                      BadInput{"negative_horizon", "analyze --model paper:heave --horizon -1", "--horizon"},
                      BadInput{"unknown_subcommand", "frobnicate", "unknown subcommand 'frobnicate'"}),
    [](const ::testing::TestParamInfo<BadInput>& c) { return std::string(c.param.name); });

TEST(AnalyzeCli, AModelFileThatCannotBeAnalysedIsNamed) {
  const std::string dir = testing::scratch_dir("analyze_cli_model_");
  const auto model = [&](const std::string& num, const std::string& den) {
    return testing::write_text(dir, "m.json", R"({"model": {"continuous": {"num": )" + num + R"(, "den": )" + den + "}}}");
  };
  // Numbers whose analysis overflows, a number beyond a double, a directory: each names the file.
  std::string m = model("[1e308]", "[1, 1]");
  testing::expect_bad_input("analyze --model " + m, m + ": model.continuous.num[0] = 1e+308 is beyond 1e+100 times the leading");
  m = model("[1, 2]", "[1e-300, 1e300, 1]");
  testing::expect_bad_input("analyze --model " + m, m + ": model.continuous.num[0] = 1 is beyond 1e+100 times the leading");
  m = model("[1e90]", "[1, 1]");
  testing::expect_bad_input("analyze --model " + m + " --pi 400,104", m + ": the loop cannot be analysed: ");
  m = model("[1]", "[1, 1e999]");
  testing::expect_bad_input("analyze --model " + m, m + ": not JSON (");
  const std::string sub = dir + "sub.json";
  std::filesystem::create_directories(sub);
  testing::expect_bad_input("analyze --model " + sub, "--model: " + sub + ": is a directory, not a file");
}

TEST(AnalyzeCli, HelpExitsZero) {
  const auto r = run_cli("analyze --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--pi"), std::string::npos);
}

// main registers only the subcommand asked for (start-up): each one named in the list is found
// under its name with its options, and the list and --version need none of them.
TEST(AnalyzeCli, EverySubcommandOfTheListAnswersItsHelp) {
  const auto list = run_cli("--help");
  ASSERT_EQ(list.exit_code, 0);
  const std::pair<const char*, const char*> subcommands[] = {
      {"analyze", "--pi"},     {"simulate", "--scenario"}, {"identify", "--data"}, {"tune", "--axis"},   {"design", "--method"},
      {"reproduce", "--out"},  {"fil", "--scenario"},      {"station", "--sim"},   {"survey", "--bin"}, {"robust", "--plant"}};
  for (const auto& [name, option] : subcommands) {
    SCOPED_TRACE(name);
    EXPECT_NE(list.out.find(std::string("\n  ") + name + " "), std::string::npos) << list.out;
    const auto r = run_cli(std::string(name) + " --help");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(option), std::string::npos) << r.out;
  }
  const auto v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out, "microrov 0.1.0\n");
  EXPECT_EQ(run_cli("").exit_code, 2);  // a subcommand is required
}

}  // namespace
}  // namespace microrov
