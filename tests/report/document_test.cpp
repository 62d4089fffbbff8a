#include "microrov/report/document.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace microrov::report {
namespace {

namespace fs = std::filesystem;

std::string decode_base64(const std::string& in) {
  const std::string table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned bits = 0;
  int count = 0;
  for (const char c : in) {
    if (c == '=') break;
    bits = bits << 6 | static_cast<unsigned>(table.find(c));
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>(bits >> count & 0xff);
    }
  }
  return out;
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

// Figure files whose SVG is a small hand-written one, as gnuplot's `dynamic` SVG (viewBox only).
FigureFiles fake_figure(const fs::path& dir, const std::string& name, const std::string& svg) {
  FigureFiles f{name, (dir / (name + ".dat")).string(), (dir / (name + ".gp")).string(), (dir / (name + ".svg")).string(),
                (dir / (name + ".png")).string()};
  std::ofstream(f.svg) << svg;
  return f;
}

const std::string small_svg =
    "<?xml version=\"1.0\"?>\n<svg \n viewBox=\"0 0 640 320\"\n xmlns=\"http://www.w3.org/2000/svg\"\n>\n"
    "<rect x=\"0\" y=\"0\" width=\"640\" height=\"320\" fill=\"#fff\"/>\n</svg>\n";

TEST(Inline, ConvertsTheSubsetAndEscapesEverythingElse) {
  EXPECT_EQ(inline_html("**bold** and *italic* and `a<b`"), "<strong>bold</strong> and <em>italic</em> and <code>a&lt;b</code>");
  EXPECT_EQ(inline_html("see [the paper](https://example.org/a?b=1&c=2)"),
            "see <a href=\"https://example.org/a?b=1&amp;c=2\">the paper</a>");
  EXPECT_EQ(inline_html("[**fig** 3](fig03.png)"), "<a href=\"fig03.png\"><strong>fig</strong> 3</a>");
  EXPECT_EQ(inline_html("<script> & \"q\""), "&lt;script&gt; &amp; &quot;q&quot;");
  EXPECT_EQ(inline_html("2 * 3 * 4"), "2 * 3 * 4");
  EXPECT_EQ(inline_html("\\*not italic\\*"), "*not italic*");
  EXPECT_EQ(inline_html("*a **b** c*"), "<em>a <strong>b</strong> c</em>");
  EXPECT_EQ(inline_html("`**raw**`"), "<code>**raw**</code>");
  EXPECT_EQ(inline_html("unclosed **bold and `code"), "unclosed **bold and `code");
  EXPECT_EQ(inline_html("[x](javascript:alert(1))"), "x)");
}

TEST(Document, MarkdownKeepsTheTextVerbatim) {
  Document d("Heave & yaw <report>");
  d.heading(2, "Results");
  d.paragraph("The **heave** loop meets `ts < 15 s`.");
  d.bullets({"first", "second\nline"});
  Table t;
  t.header = {"spec", "result"};
  t.rows = {{"overshoot", "met"}};
  d.table(t);
  d.code("a ``` b");
  EXPECT_EQ(d.markdown(),
            "# Heave & yaw <report>\n"
            "\n## Results\n"
            "\nThe **heave** loop meets `ts < 15 s`.\n"
            "\n- first\n- second\n  line\n"
            "\n| spec | result |\n|:---|---:|\n| overshoot | met |\n"
            "\n````\na ``` b\n````\n");
}

TEST(Document, MarkdownFigureLinksTheSvgAndItsFiles) {
  TempDir dir;
  Document d("R");
  d.figure(fake_figure(dir.path, "fig07_tf_fit", small_svg), "Fit of [G(s)]");
  EXPECT_EQ(d.markdown(),
            "# R\n\n![Fit of \\[G(s)\\]](fig07_tf_fit.svg)\n\n"
            "*Fit of [G(s)]* ([PNG](fig07_tf_fit.png), [data](fig07_tf_fit.dat), [gnuplot script](fig07_tf_fit.gp))\n");
  Document emphasis("R");
  emphasis.figure(fake_figure(dir.path, "b", small_svg), "The *measured* fit");
  EXPECT_NE(emphasis.markdown().find("\n_The *measured* fit_ ([PNG](b.png)"), std::string::npos) << emphasis.markdown();
  // Relative to the report's directory when the figures sit in a subdirectory.
  Document sub("R");
  fs::create_directories(dir.path / "figures");
  sub.figure(fake_figure(dir.path / "figures", "a", small_svg), "A");
  EXPECT_NE(sub.markdown(dir.str()).find("![A](figures/a.svg)"), std::string::npos) << sub.markdown(dir.str());
}

TEST(Document, HtmlIsSelfContainedWithOneDataUriPerFigure) {
  TempDir dir;
  Document d("Report");
  const FigureFiles a = fake_figure(dir.path, "fig01", small_svg);
  const FigureFiles b = fake_figure(dir.path, "fig02", small_svg);
  d.figure(a, "First **figure**");
  d.figure(b, "Second");
  const std::string h = d.html();
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(h, "<img src=\"data:image/svg+xml;base64,"), 2u);
  EXPECT_EQ(count(h, "<figure id="), 2u);
  EXPECT_NE(h.find("<figcaption>First <strong>figure</strong>"), std::string::npos);
  EXPECT_NE(h.find("<a href=\"fig01.png\">PNG</a>"), std::string::npos);
  EXPECT_NE(h.find("<a href=\"fig01.dat\">data</a>"), std::string::npos);
  EXPECT_NE(h.find("<a href=\"fig01.gp\">gnuplot script</a>"), std::string::npos);
  EXPECT_NE(h.find("width=\"640\" height=\"320\""), std::string::npos);

  // The embedded image is the file, given the viewBox size so browsers report a natural width.
  const std::size_t start = h.find("base64,") + 7;
  const std::string svg = decode_base64(h.substr(start, h.find('"', start) - start));
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg width=\"640\" height=\"320\" \n viewBox=\"0 0 640 320\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("</svg>"), std::string::npos);

  // Nothing is fetched: no external stylesheet, script, font or image.
  EXPECT_EQ(h.find("<link"), std::string::npos);
  EXPECT_EQ(h.find("src=\"http"), std::string::npos);
  EXPECT_EQ(h.find("@import"), std::string::npos);
  EXPECT_EQ(h.find("url("), std::string::npos);
  EXPECT_EQ(h.find("http://"), std::string::npos);
  EXPECT_EQ(h.find("https://"), std::string::npos);
  EXPECT_NE(h.find("<style>"), std::string::npos);
  EXPECT_NE(h.find("max-width: 1000px"), std::string::npos);
  EXPECT_NE(h.find(".met {"), std::string::npos);
  EXPECT_NE(h.find(".missed {"), std::string::npos);
  EXPECT_NE(h.find("nth-child(even)"), std::string::npos);
  EXPECT_NE(h.find("@media print"), std::string::npos);
  // The load check of the figures.
  EXPECT_NE(h.find("window.addEventListener('load'"), std::string::npos);
  EXPECT_NE(h.find("naturalWidth"), std::string::npos);
  EXPECT_NE(h.find("document.body.dataset.figuresLoaded = ok + '/' + images.length"), std::string::npos);
}

TEST(Document, HtmlHasATableOfContentsOfTheLevelTwoHeadings) {
  Document d("Report");
  d.heading(2, "Results");
  d.heading(3, "Heave details");
  d.heading(2, "**Tuning** & `MPA`");
  d.heading(2, "Results");
  const std::string h = d.html();
  EXPECT_NE(h.find("<nav class=\"toc\""), std::string::npos);
  EXPECT_NE(h.find("<li><a href=\"#results\">Results</a></li>"), std::string::npos) << h;
  EXPECT_NE(h.find("<li><a href=\"#tuning-mpa\">Tuning &amp; MPA</a></li>"), std::string::npos) << h;
  EXPECT_NE(h.find("<li><a href=\"#results-2\">Results</a></li>"), std::string::npos) << h;
  EXPECT_EQ(h.find("<li><a href=\"#heave-details\">"), std::string::npos) << "only level 2 in the contents";
  EXPECT_NE(h.find("<h2 id=\"results\">Results</h2>"), std::string::npos);
  EXPECT_NE(h.find("<h3 id=\"heave-details\">Heave details</h3>"), std::string::npos);
  EXPECT_NE(h.find("<h2 id=\"tuning-mpa\"><strong>Tuning</strong> &amp; <code>MPA</code></h2>"), std::string::npos);
  EXPECT_NE(h.find("<h2 id=\"results-2\">Results</h2>"), std::string::npos);
  EXPECT_LT(h.find("<nav"), h.find("<h2 id=\"results\">"));
  EXPECT_EQ(Document("No sections").html().find("<nav"), std::string::npos);
}

TEST(Document, HtmlEscapesTextAndConvertsTheInlineSubset) {
  Document d("A <b>&</b> title");
  d.paragraph("x < y && \"z\" with **bold**, `k_p > 0` and [docs](docs/tuning.md)");
  d.bullets({"*one*", "<two>"});
  d.code("if (a < b && c) {}\n");
  Table t;
  t.caption = "Specs";
  t.header = {"spec", "heave", "yaw"};
  t.rows = {{"overshoot", "met", "missed"}};
  d.table(t);
  const std::string h = d.html();
  EXPECT_NE(h.find("<title>A &lt;b&gt;&amp;&lt;/b&gt; title</title>"), std::string::npos);
  EXPECT_NE(h.find("<h1>A &lt;b&gt;&amp;&lt;/b&gt; title</h1>"), std::string::npos);
  EXPECT_NE(h.find("<p>x &lt; y &amp;&amp; &quot;z&quot; with <strong>bold</strong>, <code>k_p &gt; 0</code> and "
                   "<a href=\"docs/tuning.md\">docs</a></p>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<ul>\n<li><em>one</em></li>\n<li>&lt;two&gt;</li>\n</ul>"), std::string::npos);
  EXPECT_NE(h.find("<pre><code>if (a &lt; b &amp;&amp; c) {}</code></pre>"), std::string::npos);
  EXPECT_NE(h.find("<caption>Specs</caption>"), std::string::npos);
  EXPECT_NE(h.find("class=\"met\">met</td>"), std::string::npos);
  EXPECT_NE(h.find("class=\"missed\">missed</td>"), std::string::npos);
}

TEST(Document, AnUnreadableSvgThrowsNamingTheFile) {
  TempDir dir;
  Document d("R");
  FigureFiles f = fake_figure(dir.path, "gone", small_svg);
  fs::remove(f.svg);
  d.figure(f, "Missing");
  EXPECT_NO_THROW(d.markdown());
  try {
    d.html();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(f.svg), std::string::npos) << e.what();
  }
}

TEST(Document, MalformedInputThrowsWhereItIsAdded) {
  Document d("R");
  EXPECT_THROW(d.heading(0, "x"), std::invalid_argument);
  EXPECT_THROW(d.heading(5, "x"), std::invalid_argument);
  Table t;
  t.header = {"a", "b"};
  t.rows = {{"1"}};
  EXPECT_THROW(d.table(t), std::invalid_argument);
}

TEST(Document, WriteReportWritesMarkdownAndHtml) {
  TempDir dir;
  Document d("Reproduction");
  d.heading(2, "Figures");
  fs::create_directories(dir.path / "figures");
  d.figure(fake_figure(dir.path / "figures", "fig01", small_svg), "One");
  const fs::path out = dir.path / "out";
  write_report(d, out.string());
  const std::string md = read((out / "report.md").string()), html = read((out / "report.html").string());
  EXPECT_EQ(md, d.markdown(out.string()));
  EXPECT_EQ(html, d.html(out.string()));
  EXPECT_NE(md.find("![One](../figures/fig01.svg)"), std::string::npos) << md;
  EXPECT_NE(html.find("<a href=\"../figures/fig01.png\">PNG</a>"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "report.md.tmp"));
  EXPECT_FALSE(fs::exists(out / "report.html.tmp"));
}

TEST(Document, RenderedFiguresEmbedAsSvg) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  std::vector<FigureFiles> files;
  for (const char* name : {"fig01", "fig02"}) {
    Figure f;
    f.name = name;
    f.title = "Step of u_heave";
    Panel p;
    Series s;
    s.label = "depth_m";
    s.x = {0, 1, 2, 3};
    s.y = {0, 0.6, 0.9, 1};
    p.series = {s};
    p.hlines = {1};
    f.panels = {p};
    files.push_back(write_figure(f, dir.str()));
  }
  render(files, dir.str());
  Document d("Report");
  for (const FigureFiles& f : files) d.figure(f, f.name);
  write_report(d, dir.str());
  const std::string h = read((dir.path / "report.html").string());
  EXPECT_EQ(count(h, "data:image/svg+xml;base64,"), 2u);
  EXPECT_NE(h.find("width=\"900\" height=\"330\""), std::string::npos);
  const std::size_t start = h.find("base64,") + 7;
  const std::string svg = decode_base64(h.substr(start, h.find('"', start) - start));
  EXPECT_NE(svg.find("<svg width=\"900\" height=\"330\""), std::string::npos);
  EXPECT_NE(svg.find("depth_m"), std::string::npos);
}

}  // namespace
}  // namespace microrov::report
