// IdData: CSV in and out, and the messages bad data get (file, line, column).
#include "microrov/sysid/id_data.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "microrov/sysid/armax.hpp"
#include "microrov/sysid/arx.hpp"

namespace microrov::sysid {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "id_data_" + std::to_string(::getpid()) + "_" + name; }

std::string write(const std::string& name, const std::string& text) {
  const std::string p = tmp(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The message of the DataError that f throws ("" if none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadCsv, SelectsColumnsByNameAndTakesTheSampleTimeFromTime) {
  // The unused column has empty fields (as a record's setpoints in open loop): never parsed.
  const std::string p = write("ok.csv", "t,depth_m,spare,yaw_rad,u_heave\n1.0,0.5,,0.1,10\n1.02,0.6,,0.2,20\n1.04,0.7,,0.3,30\n\n");
  const IdData d = read_csv(p, {"u_heave"}, "yaw_rad");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d.u[0], (std::vector<double>{10, 20, 30}));
  EXPECT_EQ(d.y, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_NEAR(d.ts, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(d.t0, 1.0);
  EXPECT_EQ(d.output_unit, "rad");
  EXPECT_EQ(d.input_units[0], "");
  EXPECT_EQ(d.source, p);
  EXPECT_EQ(unit_from_name("yaw_rate_rad_s"), "rad/s");
  EXPECT_EQ(unit_from_name("depth_m"), "m");
}

TEST(ReadCsv, AcceptsCrLfByteOrderMarkQuotedNamesAndAGivenSampleTime) {
  const std::string p = write("crlf.csv", "\xEF\xBB\xBF\"u\",\"y\"\r\n1,2\r\n3,4\r\n5,6\r\n");
  CsvOptions o;
  o.ts = 0.1;
  const IdData d = read_csv(p, {"u"}, "y", o);
  EXPECT_EQ(d.y, (std::vector<double>{2, 4, 6}));
  EXPECT_DOUBLE_EQ(d.ts, 0.1);
}

TEST(WriteCsv, RoundTripsExactly) {
  IdData d({{0.1, -2.5e-7, 3.0}, {1.0 / 3.0, 2.0, -1.0}}, {1e-300, 0.7, 123456.789}, 0.02);
  d.input_names = {"u_heave", "u_yaw"};
  d.output_name = "yaw_rad";
  d.t0 = 5.0;
  const std::string p = tmp("rt.csv");
  write_csv(d, p);
  const IdData r = read_csv(p, {"u_heave", "u_yaw"}, "yaw_rad");
  EXPECT_EQ(r.u, d.u);
  EXPECT_EQ(r.y, d.y);
  EXPECT_NEAR(r.ts, 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(r.t0, 5.0);
  EXPECT_THROW(write_csv(d, "/nonexistent-dir/x.csv"), std::runtime_error);
}

TEST(ReadCsv, BadDataNamesFileLineAndColumn) {
  const std::string hdr = "t,u,y\n";
  std::string p = write("nonnum.csv", hdr + "0,1,2\n0.1,1,2\n0.2,abc,2\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ":4: column 'u' (field 2): 'abc' is not a number");

  p = write("empty.csv", hdr + "0,1,2\n0.1,1,\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ":3: column 'y' (field 3) is empty");

  p = write("nan.csv", hdr + "0,1,2\n0.1,nan,2\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ":3: column 'u' (field 2): 'nan' is not a finite number");
  p = write("inf.csv", hdr + "0,1,2\n0.1,1,-inf\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ":3: column 'y' (field 3): '-inf' is not a finite number");

  p = write("fields.csv", hdr + "0,1,2\n0.1,1,2\n0.2,1\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ":4: 2 fields, the header has 3");

  p = write("order.csv", hdr + "0,1,2\n0.04,1,2\n0.02,1,2\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }),
            p + ":4: column 't': time 0.02 s does not increase (previous sample 0.04 s)");

  p = write("gap.csv", hdr + "0,1,2\n0.02,1,2\n0.04,1,2\n0.10,1,2\n0.12,1,2\n");
  const std::string gap = error_of([&] { read_csv(p, {"u"}, "y"); });
  EXPECT_EQ(gap.rfind(p + ":5: column 't': sample interval 0.06 s differs from the first, 0.02 s", 0), 0u) << gap;
  EXPECT_NE(gap.find("resample"), std::string::npos);

  p = write("col.csv", hdr + "0,1,2\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u_yaw"}, "y"); }), p + ": no column 'u_yaw' (the header has: t, u, y)");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "u"); }), p + ": column 'u' cannot be both input and output");

  p = write("short.csv", hdr + "0,1,2\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ": 1 data rows; at least 2 are needed");

  p = write("notime.csv", "u,y\n1,2\n3,4\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ": no time column 't'; give the sample time instead");

  p = write("ts.csv", hdr + "0,1,2\n0.02,1,2\n0.04,1,2\n");
  CsvOptions o;
  o.ts = 0.05;
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y", o); }), p + ": column 't' has a sample interval of 0.02 s, not the given 0.05 s");

  EXPECT_EQ(error_of([&] { read_csv(tmp("missing.csv"), {"u"}, "y"); }), tmp("missing.csv") + ": cannot open for reading");
  EXPECT_EQ(error_of([&] { read_csv(write("blank.csv", "\n\n"), {"u"}, "y"); }),
            tmp("blank.csv") + ": file is empty (a header row is expected)");
}

TEST(Estimators, RefuseConstantInputAndTooFewSamples) {
  std::vector<double> u(200, 3.0), y(200);
  for (std::size_t k = 0; k < y.size(); ++k) y[k] = std::sin(0.1 * static_cast<double>(k));
  IdData d(u, y, 0.1);
  d.source = "pool.csv";
  d.input_names = {"u_heave"};
  EXPECT_EQ(error_of([&] { arx(d, ArxOrders(2, 2, 1)); }), "pool.csv: input 'u_heave' is constant: not persistently exciting");
  EXPECT_EQ(error_of([&] { armax(d, ArmaxOrders(2, 2, 1, 1)); }),
            "pool.csv: input 'u_heave' is constant: not persistently exciting");
  // Detrending a constant leaves exact zeros, still recognised.
  EXPECT_EQ(error_of([&] { arx(detrend(d, DetrendType::linear), ArxOrders(2, 2, 1)); }),
            "pool.csv: input 'u_heave' is constant: not persistently exciting");

  IdData s({1, -1, 1, 1, -1, -1, 1, -1}, {0, 1, 0, 1, 1, 0, 0, 1}, 0.1);
  s.source = "short.csv";
  EXPECT_EQ(error_of([&] { armax(s, ArmaxOrders(3, 2, 2, 1)); }),
            "short.csv: 8 samples are too few for armax [3 2 2 1]: 9 parameters need at least 14 samples "
            "(the first 3 serve as initial conditions)");
}

TEST(Detrend, RemovesMeanOrLineAndReturnsThem) {
  std::vector<double> u(11), y(11);
  for (std::size_t k = 0; k < 11; ++k) {
    u[k] = 5.0 + (k % 2 ? 1.0 : -1.0);
    y[k] = 2.0 + 0.5 * 0.1 * static_cast<double>(k);  // 2 + 0.5 t
  }
  const IdData d(u, y, 0.1);
  Trend tr;
  const IdData m = detrend(d, DetrendType::constant, &tr);
  EXPECT_NEAR(tr.input_offset[0], 5.0 - 1.0 / 11.0, 1e-12);
  EXPECT_NEAR(tr.output_offset, 2.25, 1e-12);
  double sum = 0.0;
  for (double v : m.y) sum += v;
  EXPECT_NEAR(sum, 0.0, 1e-12);
  const IdData l = detrend(d, DetrendType::linear, &tr);
  for (double v : l.y) EXPECT_NEAR(v, 0.0, 1e-12);
  EXPECT_NEAR(tr.output_offset, 2.0, 1e-12);
  EXPECT_NEAR(tr.output_slope, 0.5, 1e-12);
  EXPECT_EQ(parse_detrend("mean"), DetrendType::constant);
  EXPECT_THROW(parse_detrend("quadratic"), std::invalid_argument);
}

TEST(Split, EstimationAndValidationParts) {
  std::vector<double> u(100), y(100);
  for (std::size_t k = 0; k < 100; ++k) {
    u[k] = static_cast<double>(k);
    y[k] = -static_cast<double>(k);
  }
  IdData d(u, y, 0.5);
  const auto [e, v] = split(d, 0.7);
  EXPECT_EQ(e.size(), 70u);
  EXPECT_EQ(v.size(), 30u);
  EXPECT_DOUBLE_EQ(v.t0, 35.0);
  EXPECT_DOUBLE_EQ(v.u[0][0], 70.0);
  EXPECT_THROW(segment(d, 90, 20), DataError);
  EXPECT_THROW(split(d, 1.0), DataError);
}

TEST(Downsample, KeepsEveryFactorthSampleFromTheFirst) {
  std::vector<double> u(11), y(11);
  for (std::size_t k = 0; k < 11; ++k) {
    u[k] = static_cast<double>(k);
    y[k] = 10.0 * static_cast<double>(k);
  }
  IdData d(u, y, 0.02);
  d.t0 = 1.0;
  const IdData s = downsample(d, 5);
  ASSERT_EQ(s.size(), 3u);  // samples 0, 5, 10
  EXPECT_DOUBLE_EQ(s.ts, 0.1);
  EXPECT_DOUBLE_EQ(s.t0, 1.0);
  EXPECT_EQ(s.u[0], (std::vector<double>{0.0, 5.0, 10.0}));
  EXPECT_EQ(s.y, (std::vector<double>{0.0, 50.0, 100.0}));
  EXPECT_EQ(downsample(d, 1).y, d.y);
  EXPECT_THROW(downsample(d, 0), DataError);
  EXPECT_THROW(downsample(d, 11), DataError);  // one sample left
}

}  // namespace
}  // namespace microrov::sysid
