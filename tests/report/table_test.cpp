#include "microrov/report/table.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace microrov::report {
namespace {

Table two_by_two() {
  Table t;
  t.caption = "Heave loop";
  t.header = {"spec", "value"};
  t.rows = {{"overshoot | %", "4.3"}, {"settling time", "12.5"}};
  return t;
}

TEST(Table, MarkdownIsAPipeTableWithItalicCaptionAndEscapedPipes) {
  EXPECT_EQ(to_markdown(two_by_two()),
            "*Heave loop*\n"
            "\n"
            "| spec | value |\n"
            "|:---|---:|\n"
            "| overshoot \\| % | 4.3 |\n"
            "| settling time | 12.5 |\n");
}

TEST(Table, MarkdownHonoursAlignmentAndOmitsAnEmptyCaption) {
  Table t;
  t.header = {"a", "b", "c"};
  t.rows = {{"1", "2\nline", "3"}};
  t.align = "crl";
  EXPECT_EQ(to_markdown(t), "| a | b | c |\n|:---:|---:|:---|\n| 1 | 2 line | 3 |\n");
}

TEST(Table, HtmlEscapesEveryCellAndTheCaption) {
  Table t;
  t.caption = "K<sub> & \"gains\"";
  t.header = {"<b>", "x"};
  t.rows = {{"a&b", "\"q\" 'r' >"}};
  const std::string h = to_html(t);
  EXPECT_NE(h.find("<caption>K&lt;sub&gt; &amp; &quot;gains&quot;</caption>"), std::string::npos) << h;
  EXPECT_NE(h.find(">&lt;b&gt;</th>"), std::string::npos) << h;
  EXPECT_NE(h.find(">a&amp;b</td>"), std::string::npos) << h;
  EXPECT_NE(h.find(">&quot;q&quot; &#39;r&#39; &gt;</td>"), std::string::npos) << h;
  EXPECT_EQ(h.find("<b>"), std::string::npos) << h;
  EXPECT_EQ(html_escape("<&>\"'"), "&lt;&amp;&gt;&quot;&#39;");
}

TEST(Table, HtmlMarksMetAndMissedCellsAndAligns) {
  Table t;
  t.header = {"spec", "result"};
  t.rows = {{"overshoot", "met"}, {"settling", "missed"}, {"rise", "met (barely)"}};
  const std::string h = to_html(t);
  EXPECT_NE(h.find("<td style=\"text-align:right\" class=\"met\">met</td>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td style=\"text-align:right\" class=\"missed\">missed</td>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td style=\"text-align:right\">met (barely)</td>"), std::string::npos) << h;
  EXPECT_NE(h.find("<th style=\"text-align:left\">spec</th>"), std::string::npos) << h;
  EXPECT_NE(h.find("<thead>"), std::string::npos);
  EXPECT_NE(h.find("<tbody>"), std::string::npos);
}

TEST(Table, ARowOfTheWrongWidthThrowsNamingTheRow) {
  Table t = two_by_two();
  t.rows.push_back({"only one"});
  try {
    to_markdown(t);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Heave loop"), std::string::npos) << e.what();
  }
  EXPECT_THROW(to_html(t), std::invalid_argument);
}

Table aligned(std::string align) {
  Table t = two_by_two();
  t.align = std::move(align);
  return t;
}

TEST(Table, BadAlignmentAndNoColumnsThrow) {
  EXPECT_THROW(to_markdown(aligned("l")), std::invalid_argument);
  EXPECT_THROW(to_html(aligned("lx")), std::invalid_argument);
  EXPECT_NO_THROW(to_html(aligned("cc")));
  EXPECT_THROW(to_markdown(Table{}), std::invalid_argument);
}

}  // namespace
}  // namespace microrov::report
