// Runs the microrov binary in a shell and captures exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace microrov::testing {

struct CliResult {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// args is appended to the binary's path as shell words.
inline CliResult run_cli(const std::string& args) {
  const std::string base = ::testing::TempDir() + "microrov_cli_" + std::to_string(::getpid());
  const std::string cmd = std::string(MICROROV_BIN) + " " + args + " >" + base + ".out 2>" + base + ".err </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(base + ".out"), slurp(base + ".err")};
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

// A scratch directory of this test process, `prefix` + pid, created; with a trailing slash.
inline std::string scratch_dir(const std::string& prefix) {
  const std::string d = ::testing::TempDir() + prefix + std::to_string(::getpid()) + "/";
  std::filesystem::create_directories(d);
  return d;
}

// Writes text to dir + name; returns the path.
inline std::string write_text(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + name;
  std::ofstream(path) << text;
  return path;
}

// Bad input: the command exits 2 with one line on stderr that contains `message`.
inline void expect_bad_input(const std::string& args, const std::string& message) {
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace microrov::testing
