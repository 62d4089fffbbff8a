// A results table, rendered as a GitHub pipe table for the Markdown report and as an HTML table
// for the self-contained HTML report.
#pragma once

#include <string>
#include <vector>

namespace microrov::report {

struct Table {
  std::string caption;                         // shown above the table
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each row has header.size() cells
  std::string align;                           // 'l', 'r' or 'c' per column; empty: first left, rest right
};

// Both throw std::invalid_argument for a table without columns, a row of the wrong width (naming
// the row) or an align string of the wrong length or with a letter other than l, r, c.
std::string to_markdown(const Table& t);  // caption as an italic line before the table; '|' escaped
std::string to_html(const Table& t);      // cells "met" / "missed" get class="met" / class="missed"

// Escapes & < > " ' for use in HTML text and attribute values.
std::string html_escape(const std::string& s);

// The alignment letter of each column after applying the default; throws as above.
std::string column_alignment(const Table& t);

}  // namespace microrov::report
