// The mission parser's fuzz campaign in miniature, for every build (the libFuzzer target needs
// clang): shipped missions mutated from a fixed seed (bytes changed, the grammar's tokens and
// extreme numbers put in, lines cut, repeated and swapped). Each must load with every value in
// range (mission_invariants.hpp) or be refused with a std::runtime_error naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mission_invariants.hpp"

namespace microrov::station {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The fuzz target's dictionary: one "token" a line, with \\, \" and \xNN escapes.
std::vector<std::string> dictionary() {
  std::vector<std::string> out;
  std::ifstream in(MICROROV_SOURCE_DIR "/tests/station/mission_fuzz.dict");
  for (std::string line; std::getline(in, line);) {
    if (line.size() < 2 || line.front() != '"' || line.back() != '"') continue;
    std::string t;
    for (std::size_t i = 1; i + 1 < line.size(); ++i) {
      if (line[i] != '\\') t += line[i];
      else if (line[i + 1] == 'x') t += static_cast<char>(std::stoi(line.substr(i + 2, 2), nullptr, 16)), i += 3;
      else t += line[++i];
    }
    out.push_back(t);
  }
  return out;
}

TEST(MissionSoak, MutatedMissionsAreAcceptedInRangeOrRefusedNamingTheFile) {
  std::vector<std::string> seeds;
  for (const auto& e : fs::directory_iterator(MICROROV_SOURCE_DIR "/data/missions"))
    if (e.path().extension() == ".toml") seeds.push_back(slurp(e.path()));
  const std::vector<std::string> tokens = dictionary();
  ASSERT_FALSE(seeds.empty());
  ASSERT_GT(tokens.size(), 50u);
  const char* const numbers[] = {"nan", "-inf", "1e39", "-1e39", "1e9", "86400", "86401", "-1", "0", "1e-9", "90", "6.3", "-6.3",
                                 "2000", "65536", "0.5", "1e308", "-0.0"};
  std::mt19937 rng(1);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const std::string path = "soak/mission.toml";
  int accepted = 0, refused = 0;
  std::string text;
  for (int run = 0; run < 10000; ++run) {
    if (run % 4 == 0 || text.empty()) text = seeds[pick(seeds.size())];
    for (std::size_t m = 0, n = 1 + pick(4); m < n && !text.empty(); ++m) {
      const std::size_t at = pick(text.size());
      switch (pick(6)) {
        case 0: text[at] = static_cast<char>(pick(256)); break;
        case 1: text.insert(at, tokens[pick(tokens.size())]); break;
        case 2: text.erase(at, 1 + pick(16)); break;
        case 3: {  // a number replaced by an extreme one
          const std::size_t d = text.find_first_of("0123456789", at);
          if (d == std::string::npos) break;
          const std::size_t e = text.find_first_not_of("0123456789.e+-_", d);
          text.replace(d, (e == std::string::npos ? text.size() : e) - d, numbers[pick(std::size(numbers))]);
          break;
        }
        case 4: {  // a line repeated elsewhere
          const std::size_t b = text.rfind('\n', at), e = text.find('\n', at);
          const std::size_t from = b == std::string::npos ? 0 : b + 1;
          const std::string line = text.substr(from, (e == std::string::npos ? text.size() : e + 1) - from);
          text.insert(pick(text.size() + 1), line);
          break;
        }
        default: text.resize(at); break;
      }
    }
    try {
      const std::string why = mission_violation(parse_mission(text, path));
      EXPECT_EQ(why, "") << text;
      ++accepted;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what() << "\n" << text;
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a std::runtime_error: " << e.what() << "\n" << text;
    }
    if (testing::Test::HasFailure()) break;  // the first finding, not a thousand
  }
  // Both outcomes are exercised.
  EXPECT_GT(accepted, 100);
  EXPECT_GT(refused, 100);
}

}  // namespace
}  // namespace microrov::station
