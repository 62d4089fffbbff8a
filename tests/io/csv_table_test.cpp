// CsvTable: the header, comment and blank lines, fields by column, and messages naming file,
// line and column.
#include "microrov/io/csv_table.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

namespace microrov::io {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + "csv_table_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const CsvError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, SkipsCommentAndBlankLinesBeforeTheHeaderAndKnowsEachRowsLine) {
  const std::string p = write("comments.csv", "\xEF\xBB\xBF# logged 2024-05-01\n\n  # pool, 1.2 m\r\n t , \"u\",y\r\n0,1,\n\n0.1,+2, 3 \n");
  const CsvTable t = CsvTable::read(p);
  EXPECT_EQ(t.header(), (std::vector<std::string>{"t", "u", "y"}));
  EXPECT_EQ(t.header_line(), 4u);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.line(0), 5u);
  EXPECT_EQ(t.line(1), 7u);
  EXPECT_EQ(t.numbers(*t.find("u")), (std::vector<double>{1.0, 2.0}));
  const std::vector<double> y = t.numbers(t.require("y"), EmptyField::nan);
  EXPECT_TRUE(std::isnan(y[0]));
  EXPECT_EQ(y[1], 3.0);
  EXPECT_FALSE(t.find("x"));
  EXPECT_EQ(error_of([&] { t.numbers(2); }), p + ":5: column 'y' (field 3) is empty (a missing value)");
  EXPECT_EQ(error_of([&] { t.require("x", "; hint"); }), p + ":4: no column 'x' (the header has: t, u, y); hint");
}

TEST(CsvTable, BadFilesNameTheirLine) {
  std::string p = write("fields.csv", "# c\na,b\n1,2\n3\n");
  EXPECT_EQ(error_of([&] { CsvTable::read(p); }), p + ":4: 1 fields, the header has 2");
  p = write("only_comments.csv", "# a\n\n# b\n");
  EXPECT_EQ(error_of([&] { CsvTable::read(p); }), p + ": file is empty (a header row is expected)");
  // Refused at once, even when the doubled column is not one a reader asks for.
  p = write("twice.csv", "# c\nt,b,a,b\n1,2,3,4\n");
  EXPECT_EQ(error_of([&] { CsvTable::read(p); }), p + ":2: column 'b' appears twice in the header (fields 2 and 4)");
  p = write("nonnum.csv", "a,b\n1,x\n2,inf\n");
  const CsvTable n = CsvTable::read(p);
  EXPECT_EQ(error_of([&] { n.numbers(1); }), p + ":2: column 'b' (field 2): 'x' is not a number");
  EXPECT_EQ(error_of([&] { CsvTable::read(p + ".absent"); }), p + ".absent: cannot open for reading");
  EXPECT_EQ(error_of([&] { CsvTable::read(::testing::TempDir()); }), ::testing::TempDir() + ": is a directory, not a file");
}

TEST(CsvTable, IntegersAreCheckedAgainstTheirRangeBeforeAnyoneConvertsThem) {
  const std::string p = write("status.csv", "s\n0\n+3\n\"2\"\n\n1.0\n");
  const std::vector<double> ok = CsvTable::read(p).integers(0, 0, 3, EmptyField::nan);
  EXPECT_EQ(ok, (std::vector<double>{0.0, 3.0, 2.0, 1.0}));
  for (const char* bad : {"1e308", "-2147483648", "2.5", "4", "-1"}) {
    const std::string q = write("status_bad.csv", std::string("s\n0\n") + bad + "\n");
    EXPECT_EQ(error_of([&] { CsvTable::read(q).integers(0, 0, 3); }),
              q + ":3: column 's' (field 1): '" + bad + "' is not an integer from 0 to 3");
  }
  const std::string e = write("status_empty.csv", "s,t\n,1\n");
  EXPECT_TRUE(std::isnan(CsvTable::read(e).integers(0, 0, 3, EmptyField::nan)[0]));
  EXPECT_EQ(error_of([&] { CsvTable::read(e).integers(0, 0, 3); }), e + ":2: column 's' (field 1) is empty (a missing value)");
}

}  // namespace
}  // namespace microrov::io
