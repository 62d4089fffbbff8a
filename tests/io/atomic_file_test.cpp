#include "microrov/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace microrov::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("microrov_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesTheWholeTextAndLeavesNoTemporary) {
  const fs::path p = dir_ / "a.json";
  const std::string text = std::string("{\"x\": 1}\n") + std::string(1 << 20, 'y') + '\0' + "tail";
  write_file_atomically(p.string(), text);
  EXPECT_EQ(slurp(p), text);
  EXPECT_FALSE(fs::exists(dir_ / "a.json.tmp"));
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  const fs::path p = dir_ / "b.csv";
  write_file_atomically(p.string(), "old, longer than the new one\n");
  write_file_atomically(p.string(), "new\n");
  EXPECT_EQ(slurp(p), "new\n");
}

TEST_F(AtomicFile, AFailureNamesThePathAndKeepsTheOldFile) {
  const fs::path p = dir_ / "c.txt";
  write_file_atomically(p.string(), "kept\n");
  // The temporary cannot be created where a directory of its name stands.
  fs::create_directory(dir_ / "c.txt.tmp");
  try {
    write_file_atomically(p.string(), "lost\n");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(p), "kept\n");
  // A destination in a folder that does not exist.
  EXPECT_THROW(write_file_atomically((dir_ / "none" / "d.txt").string(), "x"), std::runtime_error);
}

}  // namespace
}  // namespace microrov::io
