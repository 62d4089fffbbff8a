// Reading a CSV file with a header row: the one reader behind every CSV the tools take in (the
// identification data of `microrov identify`, the station log of `microrov survey`). Columns are
// picked by name and parsed only when asked for; every error names the file and its line, and
// the column where there is one.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace microrov::io {

// A file that cannot be read or a field that is not what was asked for. The message starts with
// "file:line: " (or "file: " for the file as a whole).
struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CsvReadOptions {
  char delimiter = ',';
  char comment = '#';  // lines starting with it (after blanks) before the header are skipped
};

// What an empty field means when a column is parsed.
enum class EmptyField { error, nan };

// The file's text split into a header and rows of fields. Accepted: a UTF-8 byte-order mark,
// CRLF line ends, comment lines and blank lines before the header, blank lines between rows,
// blanks around fields, double quotes around a whole field and a '+' before a number. Every
// column name appears once, and every row has as many fields as the header.
class CsvTable {
 public:
  // Throws CsvError for a file that cannot be read (or is a directory), has no header row, a
  // name twice in the header, or a row with the wrong number of fields.
  static CsvTable read(const std::string& path, const CsvReadOptions& opt = {});

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t header_line() const { return header_line_; }  // 1-based line of the header
  std::size_t rows() const { return rows_.size(); }
  std::size_t line(std::size_t row) const { return rows_[row].line; }  // 1-based line of a row
  std::string_view field(std::size_t row, std::size_t column) const { return rows_[row].fields[column]; }

  // "file:line: " of a row, of the header, or of the file ("file: ").
  std::string where_row(std::size_t row) const;
  std::string where_header() const;
  // "file:line: column 'x' (field n)" of one field.
  std::string where_field(std::size_t row, std::size_t column) const;

  // The column of that name; nullopt if there is none.
  std::optional<std::size_t> find(const std::string& name) const;
  // As find, but throws CsvError "file:line: no column 'x' (the header has: a, b)" plus hint
  // (e.g. "; give ..." ) when there is none.
  std::size_t require(const std::string& name, const std::string& hint = "") const;
  // "a, b, c": the header's names, for messages.
  std::string header_list() const;

  // Every row's field of a column as a number. Throws CsvError "file:line: column 'x' (field n):
  // 'abc' is not a number" (also for NaN and Inf: "is not a finite number"), and for an empty
  // field "... is empty (a missing value)" unless empty is EmptyField::nan.
  std::vector<double> numbers(std::size_t column, EmptyField empty = EmptyField::error) const;
  // As numbers, for a column of integers from lo to hi (a status, a count): throws CsvError
  // "...: '2.5' is not an integer from 0 to 3" otherwise, so that no caller converts a value
  // out of an int's range. An allowed empty field is NaN.
  std::vector<double> integers(std::size_t column, long lo, long hi, EmptyField empty = EmptyField::error) const;

 private:
  struct Row {
    std::size_t line = 0;
    std::vector<std::string_view> fields;  // into *text_, trimmed and unquoted
  };
  std::string path_;
  std::unique_ptr<std::string> text_;  // owns what the fields view (stable when the table moves)
  std::vector<std::string> header_;
  std::size_t header_line_ = 0;
  std::vector<Row> rows_;
};

}  // namespace microrov::io
