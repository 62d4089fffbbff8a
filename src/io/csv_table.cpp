#include "microrov/io/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "microrov/io/read_file.hpp"

namespace microrov::io {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool blank_line(std::string_view line) { return std::all_of(line.begin(), line.end(), is_blank); }

// Without surrounding blanks (and a CR), and without double quotes around the whole field.
std::string_view trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && is_blank(s[a])) ++a;
  while (b > a && is_blank(s[b - 1])) --b;
  if (b - a >= 2 && s[a] == '"' && s[b - 1] == '"') {
    ++a;
    --b;
  }
  return s.substr(a, b - a);
}

std::vector<std::string_view> split_fields(std::string_view line, char delim) {
  std::vector<std::string_view> f;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == delim) {
      f.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  }
  return f;
}

bool comment_line(std::string_view line, char comment) {
  std::size_t a = 0;
  while (a < line.size() && is_blank(line[a])) ++a;
  return comment != '\0' && a < line.size() && line[a] == comment;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path, const CsvReadOptions& opt) {
  CsvTable t;
  t.path_ = path;
  try {
    t.text_ = std::make_unique<std::string>(read_file(path));
  } catch (const std::runtime_error& e) {
    throw CsvError(e.what());
  }
  std::string_view all(*t.text_);
  if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);  // UTF-8 byte-order mark

  std::size_t start = 0, line_no = 0;
  bool have_header = false;
  for (std::size_t i = 0; i <= all.size(); ++i) {
    if (i < all.size() && all[i] != '\n') continue;
    const std::string_view line = all.substr(start, i - start);
    start = i + 1;
    ++line_no;
    if (blank_line(line)) continue;
    if (!have_header) {
      if (comment_line(line, opt.comment)) continue;
      t.header_line_ = line_no;
      for (std::string_view h : split_fields(line, opt.delimiter)) {
        // A name twice would leave it to the reader which column is meant: the header is wrong.
        const auto same = std::find(t.header_.begin(), t.header_.end(), h);
        if (same != t.header_.end())
          throw CsvError(t.where_header() + "column '" + std::string(h) + "' appears twice in the header (fields " +
                         std::to_string(same - t.header_.begin() + 1) + " and " + std::to_string(t.header_.size() + 1) + ")");
        t.header_.emplace_back(h);
      }
      have_header = true;
      continue;
    }
    Row r{line_no, split_fields(line, opt.delimiter)};
    if (r.fields.size() != t.header_.size())
      throw CsvError(path + ":" + std::to_string(line_no) + ": " + std::to_string(r.fields.size()) + " fields, the header has " +
                     std::to_string(t.header_.size()));
    t.rows_.push_back(std::move(r));
  }
  if (!have_header) throw CsvError(path + ": file is empty (a header row is expected)");
  return t;
}

std::string CsvTable::where_row(std::size_t row) const { return path_ + ":" + std::to_string(line(row)) + ": "; }

std::string CsvTable::where_header() const { return path_ + ":" + std::to_string(header_line_) + ": "; }

std::string CsvTable::header_list() const {
  std::string names;
  for (const std::string& h : header_) names += (names.empty() ? "" : ", ") + h;
  return names;
}

std::optional<std::size_t> CsvTable::find(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header_.begin());
}

std::size_t CsvTable::require(const std::string& name, const std::string& hint) const {
  const std::optional<std::size_t> c = find(name);
  if (!c) throw CsvError(where_header() + "no column '" + name + "' (the header has: " + header_list() + ")" + hint);
  return *c;
}

std::string CsvTable::where_field(std::size_t row, std::size_t column) const {
  return where_row(row) + "column '" + header_[column] + "' (field " + std::to_string(column + 1) + ")";
}

std::vector<double> CsvTable::numbers(std::size_t column, EmptyField empty) const {
  std::vector<double> out;
  out.reserve(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const std::string_view s = rows_[r].fields[column];
    auto loc = [&] { return where_field(r, column); };
    if (s.empty()) {
      if (empty == EmptyField::nan) {
        out.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      throw CsvError(loc() + " is empty (a missing value)");
    }
    double v = 0.0;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (*first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) throw CsvError(loc() + ": '" + std::string(s) + "' is out of range");
    if (ec != std::errc() || ptr != last) throw CsvError(loc() + ": '" + std::string(s) + "' is not a number");
    if (!std::isfinite(v)) throw CsvError(loc() + ": '" + std::string(s) + "' is not a finite number");
    out.push_back(v);
  }
  return out;
}

std::vector<double> CsvTable::integers(std::size_t column, long lo, long hi, EmptyField empty) const {
  std::vector<double> v = numbers(column, empty);
  for (std::size_t r = 0; r < v.size(); ++r) {
    if (std::isnan(v[r])) continue;  // empty, and allowed
    // Range-checked before anyone converts it: a double beyond an int's range has no int.
    if (v[r] != std::floor(v[r]) || v[r] < static_cast<double>(lo) || v[r] > static_cast<double>(hi))
      throw CsvError(where_field(r, column) + ": '" + std::string(field(r, column)) + "' is not an integer from " +
                     std::to_string(lo) + " to " + std::to_string(hi));
  }
  return v;
}

}  // namespace microrov::io
