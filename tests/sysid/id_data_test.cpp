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
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ":3: column 'y' (field 3) is empty (a missing value)");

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
  EXPECT_EQ(gap.rfind(p + ":5: column 't': sample interval 0.06 s differs from the median, 0.02 s, by more than the jitter "
                      "tolerance (1 %, --jitter-tol)", 0), 0u) << gap;
  EXPECT_NE(gap.find("--resample"), std::string::npos);

  p = write("col.csv", hdr + "0,1,2\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u_yaw"}, "y"); }), p + ":1: no column 'u_yaw' (the header has: t, u, y)");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "u"); }), p + ": column 'u' cannot be both input and output");

  p = write("short.csv", hdr + "0,1,2\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ": 1 data rows; at least 2 are needed");

  p = write("notime.csv", "u,y\n1,2\n3,4\n");
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y"); }), p + ":1: no time column 't' (the header has: u, y): give the sample "
                                                        "time (--ts SECONDS) or name the time column (--time COLUMN)");

  p = write("ts.csv", hdr + "0,1,2\n0.02,1,2\n0.04,1,2\n");
  CsvOptions o;
  o.ts = 0.05;
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y", o); }), p + ": column 't' has a sample interval of 0.02 s, not the given 0.05 s");

  EXPECT_EQ(error_of([&] { read_csv(tmp("missing.csv"), {"u"}, "y"); }), tmp("missing.csv") + ": cannot open for reading");
  EXPECT_EQ(error_of([&] { read_csv(write("blank.csv", "\n\n"), {"u"}, "y"); }),
            tmp("blank.csv") + ": file is empty (a header row is expected)");
}

TEST(ReadCsv, SkipsCommentLinesBeforeTheHeaderAndCountsThemInMessages) {
  const std::string body = "t,u,y\n0,1,2\n0.1,-1,3\n\n0.2,1,4\n";
  const std::string p = write("comments.csv", "# pool test, 2024-05-01\n#   tether slack\n\n" + body);
  const IdData d = read_csv(p, {"u"}, "y");
  EXPECT_EQ(d.y, (std::vector<double>{2, 3, 4}));
  EXPECT_NEAR(d.ts, 0.1, 1e-12);
  const std::string bad = write("comments_bad.csv", "# header follows\n" + body + "0.3,x,5\n");
  EXPECT_EQ(error_of([&] { read_csv(bad, {"u"}, "y"); }), bad + ":7: column 'u' (field 2): 'x' is not a number");
}

// Times t_k = 0.02 k + jitter_k; the fields are what a logger prints.
std::string jittered(const std::vector<double>& jitter, double (*signal)(double)) {
  std::string s = "# jittered logger\nt,u,y\n";
  char buf[120];
  for (std::size_t k = 0; k < jitter.size(); ++k) {
    const double t = 0.02 * static_cast<double>(k) + jitter[k];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g\n", t, k % 3 == 0 ? 1.0 : -1.0, signal(t));
    s += buf;
  }
  return s;
}

double ramp(double t) { return 3.0 * t - 1.0; }
double wave(double t) { return std::sin(7.0 * t) + 0.5 * t * t; }

TEST(ReadCsv, AcceptsJitterWithinTheToleranceAndReportsIt) {
  // Intervals 20 ms + (5, -7, 10, -15, 7, 3, -3) us: median 20.03 ms, and the largest error,
  // 0.18 ms (the fourth interval), is 0.9 % of it.
  const std::string p = write("jitter.csv", jittered({0, 0.00005, -0.00002, 0.00008, -0.00007, 0, 0.00003, 0}, ramp));
  CsvReport rep;
  const IdData d = read_csv(p, {"u"}, "y", {}, &rep);
  EXPECT_EQ(d.size(), 8u);
  EXPECT_NEAR(d.ts, 0.02, 1e-12);  // the mean interval
  EXPECT_TRUE(rep.time_column);
  EXPECT_FALSE(rep.resampled);
  EXPECT_NEAR(rep.median_interval_s, 0.02003, 1e-12);
  EXPECT_NEAR(rep.max_jitter_s, 0.00018, 1e-12);
  EXPECT_EQ(rep.max_jitter_line, 7u);  // file line of the row that ends the worst interval
  EXPECT_NEAR(rep.max_jitter_fraction(), 0.00018 / 0.02003, 1e-9);
  EXPECT_TRUE(rep.warnings.empty());

  // A tighter tolerance refuses the same file, naming the row.
  CsvOptions tight;
  tight.jitter_tolerance = 0.005;
  const std::string e = error_of([&] { read_csv(p, {"u"}, "y", tight); });
  EXPECT_EQ(e.rfind(p + ":7: column 't': sample interval 0.01985 s differs from the median, 0.02003 s", 0), 0u) << e;
  EXPECT_NE(e.find("(0.5 %, --jitter-tol)"), std::string::npos) << e;
}

TEST(ReadCsv, JitterBeyondTheToleranceIsRefusedOrResampledByLinearInterpolation) {
  // The fourth sample is 6 ms late: intervals 26 and 14 ms against the median 20 ms.
  const std::vector<double> jitter = {0, 0, 0, 0.006, 0, 0, 0, 0, 0, 0};
  const std::string p = write("late.csv", jittered(jitter, wave));
  const std::string e = error_of([&] { read_csv(p, {"u"}, "y"); });
  EXPECT_EQ(e.rfind(p + ":6: column 't': sample interval 0.026 s differs from the median, 0.02 s", 0), 0u) << e;
  EXPECT_NE(e.find("--resample"), std::string::npos) << e;
  EXPECT_NE(e.find("linear interpolation"), std::string::npos) << e;

  CsvOptions o;
  o.resample = true;
  CsvReport rep;
  const IdData d = read_csv(p, {"u"}, "y", o, &rep);
  EXPECT_TRUE(rep.resampled);
  EXPECT_EQ(rep.resample_method, "linear interpolation");
  EXPECT_NEAR(rep.max_jitter_s, 0.006, 1e-12);
  ASSERT_EQ(d.size(), 10u);  // 0 .. 0.18 s on the 20 ms grid
  EXPECT_DOUBLE_EQ(d.ts, 0.02);
  EXPECT_DOUBLE_EQ(d.t0, 0.0);
  // Off the late sample the grid falls on the record's own samples; around it, on the straight
  // line between the two samples either side.
  std::vector<double> ts(jitter.size());
  for (std::size_t k = 0; k < ts.size(); ++k) ts[k] = 0.02 * static_cast<double>(k) + jitter[k];
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double g = 0.02 * static_cast<double>(k);
    std::size_t j = 0;
    while (j + 2 < ts.size() && ts[j + 1] < g) ++j;
    const double w = (g - ts[j]) / (ts[j + 1] - ts[j]);
    EXPECT_NEAR(d.y[k], wave(ts[j]) + w * (wave(ts[j + 1]) - wave(ts[j])), 1e-12) << k;
    if (k != 3) {
      EXPECT_NEAR(d.y[k], wave(g), 1e-12) << k;
    }
  }
  // Grid time 0.06 s lies between 0.04 s and the late 0.066 s, 0.02/0.026 of the way.
  EXPECT_NEAR(d.y[3], wave(0.04) + (0.02 / 0.026) * (wave(0.066) - wave(0.04)), 1e-12);
  EXPECT_GT(std::abs(d.y[3] - wave(0.06)), 1e-3);
  // The inputs are interpolated the same way (-1 at 0.04 s, +1 at 0.066 s).
  EXPECT_NEAR(d.u[0][3], -1.0 + (0.02 / 0.026) * 2.0, 1e-12);
  EXPECT_EQ(d.u[0][4], -1.0);
  // A sample time no memory holds the grid of is refused before it becomes a count.
  o.ts = 1e-300;
  EXPECT_EQ(error_of([&] { read_csv(p, {"u"}, "y", o); }),
            p + ": column 't': resampling 0.18 s at 1e-300 s gives more than 10000000 samples (--ts)");
}

TEST(ReadCsv, MillisecondsAreCaughtByAWarningAndReadWithTheirUnit) {
  const std::string sec = write("sec.csv", "t,u,y\n0,1,0\n0.02,-1,0.5\n0.04,1,0.2\n0.06,1,0.9\n");
  const std::string ms = write("ms.csv", "t,u,y\n0,1,0\n20,-1,0.5\n40,1,0.2\n60,1,0.9\n");
  CsvReport rep;
  const IdData wrong = read_csv(ms, {"u"}, "y", {}, &rep);
  EXPECT_DOUBLE_EQ(wrong.ts, 20.0);
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("--time-unit ms"), std::string::npos) << rep.warnings[0];
  EXPECT_NE(rep.warnings[0].find(ms + ": column 't': the median sample interval is 20 s"), std::string::npos) << rep.warnings[0];
  CsvOptions o;
  o.time_unit = parse_time_unit("ms");
  const IdData right = read_csv(ms, {"u"}, "y", o, &rep);
  EXPECT_TRUE(rep.warnings.empty());
  const IdData ref = read_csv(sec, {"u"}, "y");
  EXPECT_NEAR(right.ts, ref.ts, 1e-15);
  EXPECT_EQ(right.y, ref.y);
  o.time_unit = TimeUnit::us;
  EXPECT_NEAR(read_csv(write("us.csv", "t,u,y\n0,1,0\n20000,-1,0.5\n40000,1,0.2\n"), {"u"}, "y", o).ts, 0.02, 1e-15);
  EXPECT_THROW(parse_time_unit("min"), std::invalid_argument);
  // A given sample time that disagrees by a factor 1000 says which unit the times are in.
  CsvOptions given;
  given.ts = 0.02;
  EXPECT_NE(error_of([&] { read_csv(ms, {"u"}, "y", given); }).find("--time-unit ms"), std::string::npos);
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
  EXPECT_EQ(to_string(default_detrend), std::string("mean"));  // MATLAB's detrend(data) for iddata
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
