// A report assembled block by block and written twice: as Markdown (readable in a repository
// browser, figures linked) and as one self-contained HTML file (CSS, script and figures inline).
//
// Paragraphs, bullets and captions accept a small inline Markdown subset: **bold**, *italic*,
// `code`, [text](url) and backslash escapes. Markdown output keeps the text verbatim; HTML output
// converts that subset and escapes everything else.
#pragma once

#include <string>
#include <vector>

#include "microrov/report/figure.hpp"
#include "microrov/report/table.hpp"

namespace microrov::report {

class Document {
 public:
  explicit Document(std::string title);

  const std::string& title() const { return title_; }

  void heading(int level, const std::string& text);  // level 1..4, else std::invalid_argument
  void paragraph(const std::string& text);
  void bullets(const std::vector<std::string>& items);
  void table(const Table& t);  // validated here, so a malformed table fails where it is added
  void figure(const FigureFiles& f, const std::string& caption);
  void code(const std::string& text);  // preformatted block

  // Figure links are the bare file names, i.e. the figures sit next to the report.
  std::string markdown() const;
  // Reads every figure's SVG to embed it; throws std::runtime_error naming a file it cannot read.
  std::string html() const;

  // As above with figure links relative to link_dir, the directory the report is written to
  // (write_report uses these, so figures may live in a subdirectory).
  std::string markdown(const std::string& link_dir) const;
  std::string html(const std::string& link_dir) const;

 private:
  enum class Kind { heading, paragraph, bullets, table, figure, code };
  struct Block {
    Kind kind = Kind::paragraph;
    int level = 0;
    std::string text;  // heading, paragraph, code text; figure caption
    std::vector<std::string> items;
    Table table;
    FigureFiles files;
  };
  std::string title_;
  std::vector<Block> blocks_;
};

// Writes <dir>/report.md and <dir>/report.html, creating dir if needed.
void write_report(const Document& d, const std::string& dir);

// The inline subset converted to HTML (escaped otherwise).
std::string inline_html(const std::string& text);

}  // namespace microrov::report
