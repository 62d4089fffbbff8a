#include "microrov/report/table.hpp"

#include <stdexcept>

namespace microrov::report {
namespace {

std::string table_name(const Table& t) {
  std::string s = "table";
  if (!t.caption.empty()) {
    s += " '";
    s += t.caption;
    s += '\'';
  }
  return s;
}

// A Markdown cell: '|' would end the cell and a newline the row.
std::string markdown_cell(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string html_cell(const std::string& s) {
  std::string out = html_escape(s);
  for (std::size_t p = out.find('\n'); p != std::string::npos; p = out.find('\n', p + 4)) out.replace(p, 1, "<br>");
  return out;
}

const char* css_alignment(char a) {
  switch (a) {
    case 'l': return "left";
    case 'c': return "center";
    default: return "right";
  }
}

void html_row(std::string& out, const std::vector<std::string>& cells, const std::string& align, const char* tag) {
  out += "<tr>";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    out += '<';
    out += tag;
    out += " style=\"text-align:";
    out += css_alignment(align[i]);
    out += '"';
    // Pass/fail columns of the specification tables are coloured by the document CSS.
    if (cells[i] == "met") out += " class=\"met\"";
    if (cells[i] == "missed") out += " class=\"missed\"";
    out += '>';
    out += html_cell(cells[i]);
    out += "</";
    out += tag;
    out += '>';
  }
  out += "</tr>\n";
}

}  // namespace

std::string column_alignment(const Table& t) {
  const std::size_t n = t.header.size();
  if (n == 0) throw std::invalid_argument(table_name(t) + ": no columns");
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r].size() != n) {
      throw std::invalid_argument(table_name(t) + ": row " + std::to_string(r + 1) + " has " +
                                  std::to_string(t.rows[r].size()) + " cells, the header has " + std::to_string(n));
    }
  }
  if (t.align.empty()) {
    std::string a(n, 'r');
    a[0] = 'l';
    return a;
  }
  if (t.align.size() != n) {
    throw std::invalid_argument(table_name(t) + ": align '" + t.align + "' has " + std::to_string(t.align.size()) +
                                " letters for " + std::to_string(n) + " columns");
  }
  for (const char a : t.align) {
    if (a != 'l' && a != 'r' && a != 'c') {
      throw std::invalid_argument(table_name(t) + ": align '" + t.align + "' may only use l, r and c");
    }
  }
  return t.align;
}

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size() + s.size() / 8);
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string to_markdown(const Table& t) {
  const std::string align = column_alignment(t);
  std::string out;
  if (!t.caption.empty()) {
    out += '*';
    out += markdown_cell(t.caption);
    out += "*\n\n";
  }
  auto row = [&out](const std::vector<std::string>& cells) {
    out += '|';
    for (const std::string& c : cells) {
      out += ' ';
      out += markdown_cell(c);
      out += " |";
    }
    out += '\n';
  };
  row(t.header);
  out += '|';
  for (const char a : align) {
    switch (a) {
      case 'l': out += ":---|"; break;
      case 'c': out += ":---:|"; break;
      default: out += "---:|";
    }
  }
  out += '\n';
  for (const auto& r : t.rows) row(r);
  return out;
}

std::string to_html(const Table& t) {
  const std::string align = column_alignment(t);
  std::string out = "<table>\n";
  if (!t.caption.empty()) {
    out += "<caption>";
    out += html_cell(t.caption);
    out += "</caption>\n";
  }
  out += "<thead>\n";
  html_row(out, t.header, align, "th");
  out += "</thead>\n<tbody>\n";
  for (const auto& r : t.rows) html_row(out, r, align, "td");
  out += "</tbody>\n</table>\n";
  return out;
}

}  // namespace microrov::report
