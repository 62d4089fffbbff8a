// `microrov flash` without a board: avrdude replaced by a script that records its arguments and
// answers with a chosen exit code and message (our side: the avrdude command line, the budget
// refused before avrdude runs, the port checked, avrdude's failure passed on); and, where avrdude
// is installed, the real avrdude against a pseudo-terminal that answers as Optiboot does.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"
#include "stk500_stub.hpp"

namespace {

using microrov::testing::run_cli;
using microrov::testing::slurp;

// An Intel HEX image of `bytes` bytes of data (16 to a record) and its end-of-file record.
std::string hex_image(long bytes) {
  std::string text;
  char line[64];
  for (long address = 0; address < bytes; address += 16) {
    const unsigned n = static_cast<unsigned>(std::min<long>(16, bytes - address));
    unsigned sum = n + static_cast<unsigned>(((address >> 8) & 0xff) + (address & 0xff));
    std::snprintf(line, sizeof line, ":%02X%04lX00", n, address & 0xffff);
    text += line;
    for (unsigned i = 0; i < n; ++i) {
      const unsigned b = (static_cast<unsigned>(address) + i) & 0xff;
      std::snprintf(line, sizeof line, "%02X", b);
      text += line;
      sum += b;
    }
    std::snprintf(line, sizeof line, "%02X\n", (256 - sum % 256) % 256);
    text += line;
  }
  return text + ":00000001FF\n";
}

class FlashCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = microrov::testing::scratch_dir("microrov_flash_cli_");
    argv_file = dir + "avrdude.argv";
    std::filesystem::remove(argv_file);
    // One argument a line (printf: echo would take -n); exit code and message from the environment of the test.
    stub = microrov::testing::write_text(dir, "avrdude",
                                         "#!/bin/sh\nprintf '%s\\n' \"$@\" > " + argv_file +
                                             "\n[ -n \"$STUB_MESSAGE\" ] && echo \"$STUB_MESSAGE\" >&2\nexit ${STUB_EXIT:-0}\n");
    ::chmod(stub.c_str(), 0755);
    port = microrov::testing::write_text(dir, "ttyACM0", "");  // stands for the serial device
    small_hex = microrov::testing::write_text(dir, "small.hex", hex_image(1000));
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::vector<std::string> recorded_argv() const {
    std::vector<std::string> words;
    std::istringstream in(slurp(argv_file));
    for (std::string w; std::getline(in, w);) words.push_back(w);
    return words;
  }
  std::string dir, argv_file, stub, port, small_hex;
};

TEST_F(FlashCli, DryRunCallsAvrdudeWithOptibootSettingsVerifyOnAndNoWrite) {
  const auto r = run_cli("flash --hex " + small_hex + " --port " + port + " --avrdude " + stub + " --dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> expected = {"-c", "arduino", "-p", "m328p", "-P", port, "-b", "115200", "-D", "-n",
                                             "-U", "flash:w:" + small_hex + ":i"};
  EXPECT_EQ(recorded_argv(), expected);  // no -V: avrdude reads the flash back and compares
  EXPECT_NE(r.out.find("1000 / 28672 bytes of flash"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(stub + " -c arduino -p m328p -P " + port), std::string::npos) << r.out;
}

TEST_F(FlashCli, JsonGivesTheCommandLineAndTheImageSize) {
  const auto r = run_cli("flash --hex " + small_hex + " --port " + port + " --avrdude " + stub + " --baud 57600 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["flash_bytes"], 1000);
  EXPECT_EQ(j["flash_budget_bytes"], 28672);
  EXPECT_EQ(j["dry_run"], false);
  EXPECT_EQ(j["verified"], true);
  EXPECT_EQ(j["baud"], 57600);
  std::vector<std::string> argv = j["avrdude"];
  ASSERT_FALSE(argv.empty());
  EXPECT_EQ(argv.front(), stub);
  argv.erase(argv.begin());
  EXPECT_EQ(argv, recorded_argv());
  EXPECT_EQ(std::count(argv.begin(), argv.end(), "-n"), 0);
}

TEST_F(FlashCli, IspProgrammersEraseTheChipAndUsbaspNeedsNoPort) {
  auto r = run_cli("flash --hex " + small_hex + " --programmer usbasp --avrdude " + stub);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(recorded_argv(), (std::vector<std::string>{"-c", "usbasp", "-p", "m328p", "-U", "flash:w:" + small_hex + ":i"}));
  r = run_cli("flash --hex " + small_hex + " --programmer avrisp --port " + port + " --avrdude " + stub);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(recorded_argv(),
            (std::vector<std::string>{"-c", "avrisp", "-p", "m328p", "-P", port, "-b", "19200", "-U", "flash:w:" + small_hex + ":i"}));
  r = run_cli("flash --hex " + small_hex + " --programmer usbtiny --avrdude " + stub);  // one the table does not know
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(recorded_argv(), (std::vector<std::string>{"-c", "usbtiny", "-p", "m328p", "-U", "flash:w:" + small_hex + ":i"}));
}

TEST_F(FlashCli, ImageOverTheBudgetIsRefusedBeforeAvrdudeRuns) {
  const std::string at = microrov::testing::write_text(dir, "at.hex", hex_image(28672));
  ASSERT_EQ(run_cli("flash --hex " + at + " --port " + port + " --avrdude " + stub).exit_code, 0);
  std::filesystem::remove(argv_file);
  const std::string over = microrov::testing::write_text(dir, "over.hex", hex_image(28673));
  microrov::testing::expect_bad_input("flash --hex " + over + " --port " + port + " --avrdude " + stub,
                                      over + ": 28673 bytes of flash, over the budget of 28672");
  EXPECT_FALSE(std::filesystem::exists(argv_file));
}

TEST_F(FlashCli, MissingPortIsNamedBeforeAvrdudeRuns) {
  microrov::testing::expect_bad_input("flash --hex " + small_hex + " --port " + dir + "ttyUSB7 --avrdude " + stub,
                                      "--port: " + dir + "ttyUSB7: no such device");
  EXPECT_FALSE(std::filesystem::exists(argv_file));
}

TEST_F(FlashCli, AvrdudeFailureExitsOneWithItsMessageAndOurs) {
  ::setenv("STUB_EXIT", "1", 1);
  ::setenv("STUB_MESSAGE", "avrdude: stk500_recv(): programmer is not responding", 1);
  const auto r = run_cli("flash --hex " + small_hex + " --port " + port + " --avrdude " + stub);
  ::unsetenv("STUB_EXIT");
  ::unsetenv("STUB_MESSAGE");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("avrdude: stk500_recv(): programmer is not responding"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("microrov: avrdude failed (exit 1) writing " + small_hex + " through " + port), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("written and verified"), std::string::npos) << r.out;
}

TEST_F(FlashCli, MissingAvrdudeAndBadImagesAreNamed) {
  const auto r = run_cli("flash --hex " + small_hex + " --port " + port + " --avrdude " + dir + "no-avrdude");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--avrdude: cannot run " + dir + "no-avrdude"), std::string::npos) << r.err;
  std::string text = hex_image(32);
  text[10] = text[10] == '0' ? '1' : '0';  // a data byte of the first record: its checksum no longer holds
  const std::string bad = microrov::testing::write_text(dir, "bad.hex", text);
  microrov::testing::expect_bad_input("flash --hex " + bad + " --port " + port + " --avrdude " + stub, bad + ":1: bad checksum");
  const std::string cut = microrov::testing::write_text(dir, "cut.hex", hex_image(32).substr(0, 44));
  microrov::testing::expect_bad_input("flash --hex " + cut + " --port " + port + " --avrdude " + stub, cut + ": no end-of-file record");
  microrov::testing::expect_bad_input("flash --hex " + dir + "none.hex --port " + port + " --avrdude " + stub, "--hex: " + dir + "none.hex: no such file");
  EXPECT_FALSE(std::filesystem::exists(argv_file));
}

TEST_F(FlashCli, DefaultImageIsTheBuiltFirmwareConvertedToHex) {
  const auto r = run_cli("flash --port " + port + " --avrdude " + stub + " --dry-run --json");
  if (r.err.find("this build has no firmware") != std::string::npos) GTEST_SKIP() << "this build has no firmware";
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const std::string image = j["image"];
  EXPECT_NE(image.find("microrov_fw.elf"), std::string::npos) << image;
  const long bytes = j["flash_bytes"];
  EXPECT_GT(bytes, 4096);  // the firmware, not an empty conversion
  EXPECT_LE(bytes, 28672);
  const std::vector<std::string> argv = recorded_argv();
  ASSERT_FALSE(argv.empty());
  EXPECT_EQ(argv.back().rfind("flash:w:", 0), 0u);
  EXPECT_EQ(argv.back().substr(argv.back().size() - 6), ".hex:i");
}

bool avrdude_installed() { return std::system("command -v avrdude >/dev/null 2>&1") == 0; }

TEST_F(FlashCli, AvrdudeWritesAndVerifiesThroughAStandInOptiboot) {
  if (!avrdude_installed()) GTEST_SKIP() << "avrdude is not installed";
  microrov::testing::Stk500Stub chip;
  ASSERT_FALSE(chip.port().empty());
  const auto r = run_cli("flash --hex " + small_hex + " --port " + chip.port() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(chip.pages_written(), 8);  // 1000 bytes in pages of 128
  EXPECT_GE(chip.pages_read(), 8);     // read back: avrdude's verification
  for (std::size_t i = 0; i < 1000; ++i) ASSERT_EQ(chip.flash(i), i & 0xff) << "byte " << i;
  EXPECT_EQ(chip.flash(1000), 0xff);
  EXPECT_NE(r.err.find("1000 bytes of flash verified"), std::string::npos) << r.err;
}

TEST_F(FlashCli, AvrdudeDryRunReachesTheChipAndWritesNothing) {
  if (!avrdude_installed()) GTEST_SKIP() << "avrdude is not installed";
  microrov::testing::Stk500Stub chip;
  const auto r = run_cli("flash --hex " + small_hex + " --port " + chip.port() + " --dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(chip.pages_written(), 0);
  EXPECT_EQ(chip.flash(0), 0xff);
  EXPECT_NE(r.err.find("device signature = 0x1e950f"), std::string::npos) << r.err;
}

TEST_F(FlashCli, AvrdudeVerificationFailureFailsTheCommand) {
  if (!avrdude_installed()) GTEST_SKIP() << "avrdude is not installed";
  microrov::testing::Stk500Stub chip(/*corrupt_reads=*/true);
  const auto r = run_cli("flash --hex " + small_hex + " --port " + chip.port());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("verification mismatch"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("microrov: avrdude failed (exit 1) writing " + small_hex + " through " + chip.port()), std::string::npos) << r.err;
}

}  // namespace
