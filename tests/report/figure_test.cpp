#include "microrov/report/figure.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace microrov::report {
namespace {

namespace fs = std::filesystem;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A gnuplot data file read back: blocks (two blank lines apart) of segments (one blank line
// apart) of rows of numbers; comment lines ignored.
using Rows = std::vector<std::vector<double>>;
std::vector<std::vector<Rows>> parse_dat(const std::string& path) {
  std::vector<std::vector<Rows>> blocks;
  std::istringstream in(read(path));
  std::string line;
  int blanks = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    if (line.empty()) {
      ++blanks;
      continue;
    }
    if (blocks.empty() || blanks >= 2) {
      blocks.emplace_back(1);
    } else if (blanks == 1) {
      blocks.back().emplace_back();
    }
    blanks = 0;
    std::istringstream fields(line);
    std::vector<double> row;
    for (double v; fields >> v;) row.push_back(v);
    blocks.back().back().push_back(row);
  }
  return blocks;
}

Series series(std::string label, std::vector<double> x, std::vector<double> y) {
  Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

// Two panels: a contour with NaN breaks (leading, doubled, trailing), a step with a band, an
// empty series and one that is all breaks.
Figure sample_figure() {
  Figure f;
  f.name = "fig07_tf_fit";
  f.title = "Fit of G(s)";
  f.caption = "The fit.";
  f.columns = 2;
  Panel a;
  a.title = "Contours";
  a.xlabel = "k_p";
  a.ylabel = "k_i";
  a.series.push_back(series("ITAE = 1", {nan, 0.1, 0.2, nan, nan, 1.5, 2.5, nan}, {nan, 1, 2, nan, 7, 3, 1e-12, nan}));
  a.series.push_back(series("empty", {}, {}));
  Panel b;
  b.title = "Step";
  Series step = series("y", {0, 1, 2}, {0, 0.5, 0.75});
  step.y_low = {-0.1, 0.4, 0.7};
  step.y_high = {0.1, 0.6, 0.8};
  step.style = "dashed";
  b.series.push_back(step);
  b.series.push_back(series("all breaks", {nan, nan}, {1, 2}));
  f.panels = {a, b};
  return f;
}

TEST(Figure, DataFileHasOneBlockPerNonEmptySeriesAndBlankLineBreaks) {
  TempDir dir;
  const FigureFiles files = write_figure(sample_figure(), dir.str());
  EXPECT_EQ(files.name, "fig07_tf_fit");
  EXPECT_EQ(files.data, (dir.path / "fig07_tf_fit.dat").string());
  EXPECT_EQ(files.script, (dir.path / "fig07_tf_fit.gp").string());
  EXPECT_EQ(files.svg, (dir.path / "fig07_tf_fit.svg").string());
  EXPECT_EQ(files.png, (dir.path / "fig07_tf_fit.png").string());

  const auto blocks = parse_dat(files.data);
  ASSERT_EQ(blocks.size(), 2u);
  // The contour: the leading and trailing NaNs vanish and the doubled one is a single break
  // (two blank lines would have started a new block).
  ASSERT_EQ(blocks[0].size(), 2u);
  EXPECT_EQ(blocks[0][0], (Rows{{0.1, 1}, {0.2, 2}}));
  EXPECT_EQ(blocks[0][1], (Rows{{1.5, 3}, {2.5, 1e-12}}));
  ASSERT_EQ(blocks[1].size(), 1u);
  EXPECT_EQ(blocks[1][0], (Rows{{0, 0, -0.1, 0.1}, {1, 0.5, 0.4, 0.6}, {2, 0.75, 0.7, 0.8}}));

  const std::string text = read(files.data);
  EXPECT_NE(text.find("# index 0: series 'ITAE = 1' (panel 1), columns x y\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# index 1: series 'y' (panel 2), columns x y y_low y_high\n"), std::string::npos) << text;
  EXPECT_NE(text.find("not written, no points) series 'empty'"), std::string::npos) << text;
  EXPECT_EQ(text.find("\n\n\n\n"), std::string::npos) << "no more than two blank lines in a row";
}

TEST(Figure, TheDataFileReaderFollowsGnuplotConventions) {
  TempDir dir;
  const std::string p = (dir.path / "x.dat").string();
  std::ofstream(p) << "# head\n1 2\n\n3 4\n\n\n# b\n5 6 7 8\n";
  const auto b = parse_dat(p);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].size(), 2u);
  EXPECT_EQ(b[1][0], (Rows{{5, 6, 7, 8}}));
}

TEST(Figure, NumbersAreWrittenWithTenSignificantDigits) {
  TempDir dir;
  Figure f;
  f.name = "digits";
  Panel p;
  p.series.push_back(series("", {1.0 / 3.0, 123456789012.0}, {-2.5e-7, 1}));
  f.panels = {p};
  const std::string text = read(write_figure(f, dir.str()).data);
  EXPECT_NE(text.find("0.3333333333 -2.5e-07\n1.23456789e+11 1\n"), std::string::npos) << text;
}

TEST(Figure, InvalidNamesThrow) {
  TempDir dir;
  Figure f = sample_figure();
  for (const std::string bad : {"", "fig 1", "../escape", "a/b", "fig.1", "é"}) {
    f.name = bad;
    EXPECT_THROW(write_figure(f, dir.str()), std::invalid_argument) << bad;
  }
  f.name = "Fig-01_ok";
  EXPECT_NO_THROW(write_figure(f, dir.str()));
}

TEST(Figure, NonFiniteValuesThrowNamingFigureSeriesAndIndex) {
  TempDir dir;
  Figure f = sample_figure();
  f.panels[1].series[0].y[2] = std::numeric_limits<double>::infinity();
  try {
    write_figure(f, dir.str());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("fig07_tf_fit"), std::string::npos) << m;
    EXPECT_NE(m.find("series 'y'"), std::string::npos) << m;
    EXPECT_NE(m.find("y[2]"), std::string::npos) << m;
  }
  // A NaN in the band where the line is drawn is not a break: it is an error too.
  f = sample_figure();
  f.panels[1].series[0].y_high[1] = nan;
  try {
    write_figure(f, dir.str());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("y_high[1]"), std::string::npos) << e.what();
  }
  f = sample_figure();
  f.panels[0].hlines = {-std::numeric_limits<double>::infinity()};
  EXPECT_THROW(write_figure(f, dir.str()), std::invalid_argument);
}

// write_figure() refuses f once changed, with a message holding every needle.
template <typename Change>
void expect_refused(Figure f, Change change, const std::string& dir, std::initializer_list<std::string> needles) {
  change(f);
  try {
    write_figure(f, dir);
    ADD_FAILURE() << "expected std::invalid_argument for " << *std::prev(needles.end());
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const std::string& needle : needles) EXPECT_NE(m.find(needle), std::string::npos) << m;
  }
}

TEST(Figure, MalformedSeriesAndLayoutThrow) {
  TempDir dir;
  auto expect_throw = [&](auto change, const std::string& needle) { expect_refused(sample_figure(), change, dir.str(), {needle}); };
  expect_throw([](Figure& f) { f.panels[1].series[0].y.pop_back(); }, "x has 3 values, y has 2");
  expect_throw([](Figure& f) { f.panels[1].series[0].y_low.pop_back(); }, "y_low and y_high");
  expect_throw([](Figure& f) { f.panels[1].series[0].y_high.clear(); }, "y_low and y_high");
  expect_throw([](Figure& f) { f.panels[1].series[0].style = "bars"; }, "unknown style 'bars'");
  expect_throw([](Figure& f) { f.panels.clear(); }, "no panels");
  expect_throw([](Figure& f) { f.columns = 0; }, "columns");
  expect_throw([](Figure& f) { f.panels[0].x_range = std::pair{1.0, 1.0}; }, "x_range");
  expect_throw([](Figure& f) {
    f.panels[0].log_y = true;
    f.panels[0].y_range = std::pair{0.0, 1.0};
  }, "log axis");
}

TEST(Figure, ScriptSetsBothTerminalsAndPlotsEverySeriesByIndex) {
  TempDir dir;
  Figure f = sample_figure();
  f.panels[0].log_x = true;
  f.panels[0].x_range = std::pair{0.01, 10.0};
  f.panels[0].hlines = {-0.5, 0.5};
  f.panels[0].vlines = {2};
  f.panels[0].title = "Say \"hi\" \\ u_heave^2 {x} @ & ~";
  const FigureFiles files = write_figure(f, dir.str());
  const std::string gp = read(files.script);
  const auto has = [&gp](const std::string& s) { return gp.find(s) != std::string::npos; };
  // Two panels side by side, 300 px high, plus the title.
  EXPECT_TRUE(has("set terminal svg size 900,330 dynamic enhanced font \"sans,11\" background \"white\"\n")) << gp;
  EXPECT_TRUE(has("set output \"fig07_tf_fit.svg\"\n")) << gp;
  EXPECT_TRUE(has("set terminal pngcairo size 900,330 ")) << gp;
  EXPECT_TRUE(has("set output \"fig07_tf_fit.png\"\n")) << gp;
  EXPECT_TRUE(has("set multiplot layout 1,2 rowsfirst title \"Fit of G(s)\" noenhanced\n")) << gp;
  EXPECT_TRUE(has("dat = \"fig07_tf_fit.dat\"\n")) << gp;
  EXPECT_FALSE(has(dir.str())) << "paths in the script are relative to its directory";
  EXPECT_TRUE(has("dat index 0 using 1:2 with lines lt 1 lw 3 title \"ITAE = 1\" noenhanced")) << gp;
  EXPECT_TRUE(has("dat index 1 using 1:3:4 with filledcurves lt 1 fs transparent solid 0.2 noborder notitle")) << gp;
  EXPECT_TRUE(has("dat index 1 using 1:2 with lines lt 1 dt 2 lw 3 title \"y\" noenhanced")) << gp;
  EXPECT_FALSE(has("index 2")) << "the empty and all-NaN series have no block";
  EXPECT_TRUE(has("# skipped, no points: series 'empty' (panel 1)")) << gp;
  // The band comes before its line, so the line is drawn on top.
  EXPECT_LT(gp.find("using 1:3:4"), gp.find("dat index 1 using 1:2"));
  // Labels are quoted with \" and \\ and shown verbatim (noenhanced), so '_' is no subscript.
  EXPECT_TRUE(has("set title \"Say \\\"hi\\\" \\\\ u_heave^2 {x} @ & ~\" noenhanced\n")) << gp;
  EXPECT_TRUE(has("set xlabel \"k_p\" noenhanced\n")) << gp;
  EXPECT_TRUE(has("set logscale x\n")) << gp;
  EXPECT_TRUE(has("set xrange [0.01:10]\n")) << gp;
  EXPECT_TRUE(has("set yrange [*:*]\n")) << gp;
  EXPECT_TRUE(has("set arrow from graph 0, first -0.5 to graph 1, first -0.5 nohead dt 2 lw 1 lc rgb \"gray50\"")) << gp;
  EXPECT_TRUE(has("set arrow from first 2, graph 0 to first 2, graph 1 nohead dt 2 lw 1 lc rgb \"gray50\"")) << gp;
  for (int lt = 1; lt <= 8; ++lt) EXPECT_TRUE(has("set linetype " + std::to_string(lt) + " lc rgb")) << lt;
  EXPECT_TRUE(has("set grid")) << gp;
  EXPECT_TRUE(has("set key outside")) << gp;  // beside the plot: it never covers a curve
  EXPECT_TRUE(has("using 1:2 with lines lt 1 lw 3")) << gp;  // later curves thinner: coincident ones both show
}

TEST(Figure, APanelWithNothingToDrawSaysNoData) {
  TempDir dir;
  Figure f;
  f.name = "empty";
  Panel p;
  p.title = "Nothing";
  p.series.push_back(series("none", {}, {}));
  Panel q;
  q.log_y = true;  // non-positive values cannot be drawn on a log axis
  q.series.push_back(series("negative", {1, 2}, {-1, 0}));
  f.panels = {p, q};
  const std::string gp = read(write_figure(f, dir.str()).script);
  std::size_t count = 0;
  for (std::size_t pos = gp.find("\"no data\""); pos != std::string::npos; pos = gp.find("\"no data\"", pos + 1)) ++count;
  EXPECT_EQ(count, 2u) << gp;
  EXPECT_NE(gp.find("plot NaN notitle"), std::string::npos) << gp;
  EXPECT_EQ(figure_size_px(f), (std::pair{900, 600}));
}

TEST(Figure, SinglePanelWithoutTitleIsAPlainPlot) {
  TempDir dir;
  Figure f;
  f.name = "single";
  Panel p;
  p.series.push_back(series("", {0, 1}, {0, 1}));
  p.series.back().style = "impulses";
  f.panels = {p};
  const std::string gp = read(write_figure(f, dir.str()).script);
  EXPECT_EQ(gp.find("multiplot"), std::string::npos) << gp;
  EXPECT_NE(gp.find("with impulses lt 1 notitle"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set key off"), std::string::npos) << "no labelled series, no empty key box";
  EXPECT_EQ(figure_size_px(f), (std::pair{900, 300}));
}

// A track coloured by turbidity next to a plain line panel.
Figure palette_figure() {
  Figure f;
  f.name = "fig09_track";
  f.columns = 2;
  Panel track;
  track.title = "Track";
  track.xlabel = "east [m]";
  track.ylabel = "north [m]";
  track.cblabel = "turbidity [NTU]";
  track.cb_range = std::pair{0.0, 5.0};
  track.equal_axes = true;
  Series s = series("track", {0, 1, nan, 2.5, 4}, {0, 0.5, nan, 1, -2});
  s.style = "palette";
  s.color = {0.25, 1.5, nan, 3, 4.75};  // the colour at a break is not written
  track.series.push_back(s);
  Panel depth;
  depth.title = "Depth";
  depth.series.push_back(series("depth", {0, 1, 2}, {0, -1, -1.5}));
  f.panels = {track, depth};
  return f;
}

TEST(Figure, PaletteSeriesWritesXYColorColumns) {
  TempDir dir;
  Figure f = palette_figure();
  const FigureFiles files = write_figure(f, dir.str());
  const auto blocks = parse_dat(files.data);
  ASSERT_EQ(blocks.size(), 2u);
  ASSERT_EQ(blocks[0].size(), 2u);
  EXPECT_EQ(blocks[0][0], (Rows{{0, 0, 0.25}, {1, 0.5, 1.5}}));
  EXPECT_EQ(blocks[0][1], (Rows{{2.5, 1, 3}, {4, -2, 4.75}}));
  EXPECT_EQ(blocks[1][0], (Rows{{0, 0}, {1, -1}, {2, -1.5}}));
  const std::string text = read(files.data);
  EXPECT_NE(text.find("# index 0: series 'track' (panel 1), columns x y color\n"), std::string::npos) << text;

  // With a band as well, the colour stays third and the band follows it.
  f.panels[0].series[0].y_low = {-1, -0.5, nan, 0, -3};
  f.panels[0].series[0].y_high = {1, 1.5, nan, 2, -1};
  const FigureFiles banded = write_figure(f, dir.str());
  EXPECT_EQ(parse_dat(banded.data)[0][0], (Rows{{0, 0, 0.25, -1, 1}, {1, 0.5, 1.5, -0.5, 1.5}}));
  const std::string gp = read(banded.script);
  EXPECT_NE(gp.find("dat index 0 using 1:4:5 with filledcurves lt 1"), std::string::npos) << gp;
  EXPECT_NE(read(banded.data).find("columns x y color y_low y_high\n"), std::string::npos);
}

TEST(Figure, MalformedColorThrowsNamingTheSeries) {
  TempDir dir;
  auto expect_throw = [&](auto change, const std::string& needle) {
    expect_refused(palette_figure(), change, dir.str(), {"figure 'fig09_track'", needle});
  };
  expect_throw([](Figure& f) { f.panels[0].series[0].color.pop_back(); }, "series 'track' (panel 1): color has 4 values, x has 5");
  expect_throw([](Figure& f) { f.panels[0].series[0].color[3] = std::numeric_limits<double>::infinity(); },
               "series 'track' (panel 1): color[3] = inf is not finite");
  expect_throw([](Figure& f) { f.panels[0].series[0].color[1] = nan; }, "series 'track' (panel 1): color[1] = nan is not finite");
  expect_throw([](Figure& f) { f.panels[1].series[0].color = {1, 2, 3}; },
               "series 'depth' (panel 2): color is only drawn with style 'palette', not 'lines'");
  expect_throw([](Figure& f) { f.panels[0].series[0].color.clear(); }, "series 'track' (panel 1): style 'palette' needs color values");
  expect_throw([](Figure& f) { f.panels[0].cb_range = std::pair{2.0, 2.0}; }, "panel 1: cb_range [2, 2] is empty");
  expect_throw([](Figure& f) { f.panels[0].cb_range = std::pair{0.0, nan}; }, "panel 1: cb_range [0, nan] is not finite");
  // A palette series without points needs no colours: it is skipped like any empty series.
  Figure f = palette_figure();
  f.panels[0].series.push_back(series("none", {}, {}));
  f.panels[0].series.back().style = "palette";
  EXPECT_NO_THROW(write_figure(f, dir.str()));
}

TEST(Figure, PalettePanelScriptSetsColourBoxAndLaterPanelsUnsetIt) {
  TempDir dir;
  Figure f = palette_figure();
  const std::string gp = read(write_figure(f, dir.str()).script);
  const std::size_t second = gp.find("# Panel 2");
  ASSERT_NE(second, std::string::npos) << gp;
  const std::string one = gp.substr(0, second), two = gp.substr(second);
  const auto has = [](const std::string& text, const std::string& s) { return text.find(s) != std::string::npos; };
  EXPECT_TRUE(has(one, "dat index 0 using 1:2:3 with points lt 1 pt 7 lc palette title \"track\" noenhanced")) << gp;
  EXPECT_TRUE(has(one, "  set palette defined (0 \"#440154\", ")) << gp;
  EXPECT_TRUE(has(one, ", 8 \"#FDE725\")\n")) << gp;
  EXPECT_TRUE(has(one, "  set cbrange [0:5]\n")) << gp;
  EXPECT_TRUE(has(one, "  set cblabel \"turbidity [NTU]\" noenhanced\n")) << gp;
  EXPECT_TRUE(has(one, "  set colorbox\n")) << gp;
  EXPECT_TRUE(has(one, "  set size ratio -1\n")) << gp;
  EXPECT_FALSE(has(one, "unset colorbox")) << gp;
  // The line panel must not inherit the colour box or the aspect ratio.
  EXPECT_TRUE(has(two, "  unset colorbox\n")) << gp;
  EXPECT_TRUE(has(two, "  set size noratio\n")) << gp;
  EXPECT_TRUE(has(two, "dat index 1 using 1:2 with lines lt 1 lw 3 title \"depth\" noenhanced")) << gp;
  EXPECT_FALSE(has(two, "palette")) << gp;
  EXPECT_FALSE(has(two, "  set colorbox\n")) << gp;

  // Without cb_range the colour scale follows the data.
  f.panels[0].cb_range.reset();
  EXPECT_TRUE(has(read(write_figure(f, dir.str()).script), "  set cbrange [*:*]\n"));
}

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> png_size(const std::string& png) {
  auto be32 = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  return png.size() >= 24 ? std::pair{be32(16), be32(20)} : std::pair{0, 0};
}

void expect_rendered(const FigureFiles& f) {
  const std::string svg = read(f.svg), png = read(f.png);
  ASSERT_FALSE(svg.empty()) << f.svg;
  ASSERT_GE(png.size(), 8u) << f.png;
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(Render, TwoFiguresProduceSvgAndPng) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  Figure a = sample_figure();
  a.panels[0].title = "Say \"hi\" \\ u_heave^2 {x} @ & ~ <tag>";
  a.panels[0].log_x = true;
  a.panels[0].hlines = {1.5};
  a.panels[0].vlines = {0.15};
  Figure b;
  b.name = "fig08-styles";
  Panel p;
  for (const std::string& style : series_styles()) {
    p.series.push_back(series("u_" + style, {0, 1, 2, 3}, {0, 1, 0.5, 2}));
    p.series.back().style = style;
    if (style == "palette") p.series.back().color = {1, 2, 3, 4};
  }
  Panel empty;
  empty.title = "nothing here";
  b.panels = {p, empty};
  const std::vector<FigureFiles> files{write_figure(a, dir.str()), write_figure(b, dir.str())};
  render(files, dir.str());
  for (const FigureFiles& f : files) expect_rendered(f);
  // Labels come out verbatim and XML-escaped.
  const std::string svg = read(files[0].svg);
  EXPECT_NE(svg.find("Say \"hi\" \\ u_heave^2 {x} @ &amp; ~ &lt;tag>"), std::string::npos);
  EXPECT_NE(read(files[1].svg).find("u_linespoints"), std::string::npos);
  EXPECT_NE(read(files[1].svg).find("no data"), std::string::npos);

  // A user can re-run a script by hand from the directory.
  fs::remove(files[1].png);
  const std::string cmd = "cd '" + dir.str() + "' && gnuplot fig08-styles.gp 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  expect_rendered(files[1]);
}

TEST(Render, PalettePanelAndLinesPanelProduceSvgAndPng) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  Figure f = palette_figure();
  f.title = "Dive 3";
  const FigureFiles files = write_figure(f, dir.str());
  render({files}, dir.str());
  expect_rendered(files);
  EXPECT_GT(fs::file_size(files.svg), 0u);
  EXPECT_GT(fs::file_size(files.png), 0u);
  EXPECT_EQ(png_size(read(files.png)), (std::pair{900, 330}));
  const std::string svg = read(files.svg);
  EXPECT_NE(svg.find("turbidity [NTU]"), std::string::npos) << "the colour bar is labelled";
  // The colour box is drawn from the dark end of the map (#440154) up.
  EXPECT_NE(svg.find("fill = 'rgb( 68,   1,  84)'"), std::string::npos) << "the colour box is drawn";
  EXPECT_NE(svg.find("Depth"), std::string::npos);
}

TEST(Render, GnuplotErrorsAreReportedWithItsMessage) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  Figure f = sample_figure();
  FigureFiles files = write_figure(f, dir.str());
  std::ofstream(files.script) << "set terminal nosuchterminal\n";
  try {
    render({files}, dir.str());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("gnuplot failed"), std::string::npos) << m;
    EXPECT_NE(m.find("nosuchterminal"), std::string::npos) << m;
  }
}

TEST(Render, AMissingOutputNamesTheFigure) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  Figure f = sample_figure();
  FigureFiles files = write_figure(f, dir.str());
  std::ofstream(files.svg) << "stale";  // removed before gnuplot runs, so it cannot pass the check
  std::ofstream(files.script) << "print 'drawing nothing'\n";
  try {
    render({files}, dir.str());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("figure 'fig07_tf_fit'"), std::string::npos) << m;
    EXPECT_NE(m.find("fig07_tf_fit.svg"), std::string::npos) << m;
  }
}

TEST(Render, ScriptsOutsideTheDirectoryAreRejected) {
  TempDir dir;
  const FigureFiles files = write_figure(sample_figure(), (dir.path / "sub").string());
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  EXPECT_THROW(render({files}, dir.str()), std::invalid_argument);
}

TEST(Render, WithoutGnuplotOnThePathSaysWhatToInstall) {
  TempDir dir;
  const FigureFiles files = write_figure(sample_figure(), dir.str());
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", dir.str().c_str(), 1);
  EXPECT_FALSE(gnuplot_available());
  try {
    render({files}, dir.str());
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "gnuplot not found: install gnuplot-nox");
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_NO_THROW(render({}, dir.str()));
}

}  // namespace
}  // namespace microrov::report
