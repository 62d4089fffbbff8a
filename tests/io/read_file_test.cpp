// read_file: the bytes of a file, or one message naming it (a directory is not a file).
#include "microrov/io/read_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace microrov::io {
namespace {

std::string error_of(const std::string& path) {
  try {
    read_file(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ReadFile, GivesEveryByte) {
  const std::string p = ::testing::TempDir() + "read_file_" + std::to_string(::getpid()) + ".bin";
  const std::string bytes("a\0\xff\r\nz", 6);
  std::ofstream(p, std::ios::binary) << bytes;
  EXPECT_EQ(read_file(p), bytes);
}

TEST(ReadFile, ADirectoryOrAMissingFileIsNamed) {
  const std::string dir = ::testing::TempDir() + "read_file_dir_" + std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  EXPECT_EQ(error_of(dir), dir + ": is a directory, not a file");
  EXPECT_EQ(error_of(dir + "/none.toml"), dir + "/none.toml: cannot open for reading");
}

TEST(ReadFile, AnUnreadableFileSaysWhy) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  const std::string p = ::testing::TempDir() + "read_file_locked_" + std::to_string(::getpid());
  std::ofstream(p) << "x";
  ::chmod(p.c_str(), 0);
  EXPECT_EQ(error_of(p), p + ": cannot open for reading: Permission denied");
}

}  // namespace
}  // namespace microrov::io
