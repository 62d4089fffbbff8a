// docs/architecture.md against the tree: the libraries and layers it names are those of
// cmake/layers.cmake, the subcommands it names are those the CLI has (each in its own file), and
// every repository path it quotes exists.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path source_dir = MICROROV_SOURCE_DIR;

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream f(p);
  EXPECT_TRUE(f.good()) << p;
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l);
  return out;
}

// The lines of the section whose heading is exactly `heading`, up to the next heading of its level.
std::vector<std::string> section(const std::vector<std::string>& doc, const std::string& heading) {
  std::vector<std::string> out;
  bool in = false;
  for (const std::string& l : doc) {
    if (l.rfind("## ", 0) == 0) {
      in = l == heading;
      continue;
    }
    if (in) out.push_back(l);
  }
  EXPECT_FALSE(out.empty()) << "docs/architecture.md has no section '" << heading << "'";
  return out;
}

// Every `quoted` name in a string, in order.
std::vector<std::string> quoted(const std::string& s) {
  std::vector<std::string> out;
  for (std::size_t a = s.find('`'); a != std::string::npos; a = s.find('`', a + 1)) {
    const std::size_t b = s.find('`', a + 1);
    if (b == std::string::npos) break;
    out.push_back(s.substr(a + 1, b - a - 1));
    a = b;
  }
  return out;
}

// The table cells of a Markdown row "| a | b |", trimmed; empty for other lines and the rule row.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  if (row.rfind("| ", 0) != 0 || row.rfind("|---", 0) == 0) return out;
  std::stringstream s(row.substr(1));
  for (std::string c; std::getline(s, c, '|');) {
    const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? std::string() : c.substr(a, b - a + 1));
  }
  return out;
}

// cmake/layers.cmake's layers, bottom up.
std::vector<std::vector<std::string>> layers() {
  std::vector<std::vector<std::string>> out;
  bool in = false;
  for (const std::string& l : lines_of(source_dir / "cmake/layers.cmake")) {
    if (l.rfind("set(MICROROV_LAYERS", 0) == 0) {
      in = true;
      continue;
    }
    if (!in) continue;
    const std::size_t a = l.find('"'), b = l.rfind('"');
    if (a != std::string::npos && b > a) {
      std::stringstream s(l.substr(a + 1, b - a - 1));
      std::vector<std::string> libs;
      for (std::string lib; s >> lib;) libs.push_back(lib);
      out.push_back(libs);
    }
    if (l.find(')') != std::string::npos) break;
  }
  return out;
}

const std::vector<std::string>& doc() {
  static const std::vector<std::string> d = lines_of(source_dir / "docs/architecture.md");
  return d;
}

TEST(ArchitectureDoc, NamesEveryLibraryOnceAndNoOther) {
  std::set<std::string> expected;
  for (const auto& layer : layers())
    for (const auto& lib : layer) expected.insert(lib);
  ASSERT_GE(expected.size(), 5u) << "cmake/layers.cmake was not read";
  std::multiset<std::string> named;
  for (const std::string& row : section(doc(), "## Libraries")) {
    const auto c = cells(row);
    if (c.size() >= 3 && c[0] != "lib") named.insert(quoted(c[0]).at(0));
  }
  EXPECT_EQ(std::set<std::string>(named.begin(), named.end()), expected);
  for (const auto& lib : expected) EXPECT_EQ(named.count(lib), 1u) << lib;
}

TEST(ArchitectureDoc, LayerTableIsTheBuildsLayers) {
  const auto build = layers();
  std::vector<std::vector<std::string>> table(build.size());
  for (const std::string& row : section(doc(), "## Dependencies point down")) {
    const auto c = cells(row);
    if (c.size() < 2 || c[0] == "layer") continue;
    const std::size_t k = std::stoul(c[0]);
    ASSERT_LT(k, table.size()) << row;
    table[k] = quoted(c[1]);
  }
  EXPECT_EQ(table, build);
}

std::set<std::string> cli_subcommands() {
  const std::string cmd = std::string(MICROROV_CLI) + " --help";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (p && std::fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  std::set<std::string> subs;
  std::stringstream s(out);
  bool in = false;
  for (std::string l; std::getline(s, l);) {
    std::string up = l;
    for (char& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    if (up.rfind("SUBCOMMANDS:", 0) == 0) {
      in = true;
      continue;
    }
    if (!in) continue;
    if (l.empty() || l[0] != ' ') break;
    std::stringstream w(l);
    std::string name;
    w >> name;
    subs.insert(name);
  }
  return subs;
}

TEST(ArchitectureDoc, NamesEverySubcommandWithItsFile) {
  const std::set<std::string> cli = cli_subcommands();
  ASSERT_GE(cli.size(), 5u) << "no subcommands in microrov --help";
  std::set<std::string> named;
  for (const std::string& row : section(doc(), "## The CLI")) {
    const auto c = cells(row);
    if (c.size() < 3 || c[0] == "subcommand") continue;
    const std::string sub = quoted(c[0]).at(0), file = quoted(c[1]).at(0);
    named.insert(sub);
    EXPECT_EQ(file, "apps/microrov/" + sub + ".cpp") << "one file per subcommand";
  }
  EXPECT_EQ(named, cli);
}

TEST(ArchitectureDoc, EveryQuotedPathExists) {
  const std::array<const char*, 11> roots{"src/", "include/", "apps/", "firmware/", "tests/", "docs/",
                                          "data/", "bench/", "scripts/", "cmake/", ".ci/"};
  int paths = 0;
  for (const std::string& l : doc())
    for (const std::string& q : quoted(l))
      for (const char* r : roots)
        if (q.rfind(r, 0) == 0 && q.find('<') == std::string::npos) {
          ++paths;
          EXPECT_TRUE(fs::exists(source_dir / q)) << "docs/architecture.md names " << q << ", which does not exist";
        }
  EXPECT_GE(paths, 10);
}

}  // namespace
