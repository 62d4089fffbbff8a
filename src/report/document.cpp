#include "microrov/report/document.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "microrov/io/atomic_file.hpp"

namespace microrov::report {
namespace {

namespace fs = std::filesystem;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool is_ascii_punct(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  return u > 32 && u < 127 && !((c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'));
}

// Links in reports point at local files or the web; anything else (javascript:, data:) stays text.
bool safe_url(const std::string& url) {
  if (url.empty()) return false;
  const std::size_t colon = url.find(':');
  const std::size_t slash = url.find_first_of("/?#");
  if (colon == std::string::npos || (slash != std::string::npos && slash < colon)) return true;  // relative
  std::string scheme = url.substr(0, colon);
  std::transform(scheme.begin(), scheme.end(), scheme.begin(), [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
  return scheme == "http" || scheme == "https" || scheme == "mailto";
}

// The inline subset: plain mode drops the markup and keeps the text (for alt text and the
// table of contents).
void convert_inline(const std::string& s, bool plain, std::string& out) {
  const std::size_t n = s.size();
  std::size_t i = 0;
  auto text = [&out](const std::string& t) { out += html_escape(t); };
  while (i < n) {
    const char c = s[i];
    if (c == '\\' && i + 1 < n && is_ascii_punct(s[i + 1])) {
      text(std::string(1, s[i + 1]));
      i += 2;
      continue;
    }
    if (c == '`') {
      const std::size_t j = s.find('`', i + 1);
      if (j != std::string::npos && j > i + 1) {
        if (!plain) out += "<code>";
        text(s.substr(i + 1, j - i - 1));
        if (!plain) out += "</code>";
        i = j + 1;
        continue;
      }
    }
    if (c == '*' && i + 1 < n && s[i + 1] == '*') {
      const std::size_t j = s.find("**", i + 2);
      if (j != std::string::npos && j > i + 2 && !is_space(s[i + 2]) && !is_space(s[j - 1])) {
        if (!plain) out += "<strong>";
        convert_inline(s.substr(i + 2, j - i - 2), plain, out);
        if (!plain) out += "</strong>";
        i = j + 2;
        continue;
      }
    } else if (c == '*' && i + 1 < n && !is_space(s[i + 1])) {
      // The closing '*' follows a non-space and is not half of a "**" pair.
      std::size_t j = i + 2;
      while (j < n) {
        if (s[j] == '*' && j + 1 < n && s[j + 1] == '*') {
          j += 2;
          continue;
        }
        if (s[j] == '*' && !is_space(s[j - 1]) && s[j - 1] != '\\') break;
        ++j;
      }
      if (j < n) {
        if (!plain) out += "<em>";
        convert_inline(s.substr(i + 1, j - i - 1), plain, out);
        if (!plain) out += "</em>";
        i = j + 1;
        continue;
      }
    }
    if (c == '[') {
      const std::size_t close = s.find(']', i + 1);
      if (close != std::string::npos && close + 1 < n && s[close + 1] == '(') {
        const std::size_t end = s.find(')', close + 2);
        if (end != std::string::npos) {
          const std::string label = s.substr(i + 1, close - i - 1);
          const std::string url = s.substr(close + 2, end - close - 2);
          if (!plain && safe_url(url)) {
            out += "<a href=\"";
            out += html_escape(url);
            out += "\">";
            convert_inline(label, plain, out);
            out += "</a>";
          } else {
            convert_inline(label, plain, out);
          }
          i = end + 1;
          continue;
        }
      }
    }
    text(std::string(1, c));
    ++i;
  }
}

std::string plain_text(const std::string& s) {
  std::string out;
  convert_inline(s, true, out);
  return out;
}

// An anchor id from a heading: lower-case ASCII words joined by '-', unique in the document.
std::string anchor(const std::string& text, std::set<std::string>& used) {
  std::string slug;
  for (const char c : text) {
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) {
      slug += c;
    } else if (c >= 'A' && c <= 'Z') {
      slug += static_cast<char>(c - 'A' + 'a');
    } else if ((is_space(c) || c == '-' || c == '_' || c == '.') && !slug.empty() && slug.back() != '-') {
      slug += '-';
    }
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  if (slug.empty()) slug = "section";
  std::string id = slug;
  for (int k = 2; !used.insert(id).second; ++k) id = slug + "-" + std::to_string(k);
  return id;
}

// The heading text with the inline markup removed, for the slug.
std::string heading_words(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c != '*' && c != '`' && c != '\\') out += c;
  }
  return out;
}

std::string percent_encode(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char c : path) {
    const unsigned char u = static_cast<unsigned char>(c);
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
        c == '.' || c == '~' || c == '/') {
      out += c;
    } else {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return out;
}

// A figure file as the report links to it: relative to the report's directory.
std::string link(const std::string& path, const std::string& link_dir) {
  if (link_dir.empty()) return percent_encode(fs::path(path).filename().string());
  const fs::path target = fs::absolute(path).lexically_normal();
  const fs::path rel = target.lexically_relative(fs::absolute(link_dir).lexically_normal());
  return percent_encode(rel.empty() ? target.generic_string() : rel.generic_string());
}

std::string base64(const std::string& in) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = static_cast<unsigned>(static_cast<unsigned char>(in[i])) << 16 |
                       static_cast<unsigned>(static_cast<unsigned char>(in[i + 1])) << 8 |
                       static_cast<unsigned>(static_cast<unsigned char>(in[i + 2]));
    out += table[v >> 18 & 63];
    out += table[v >> 12 & 63];
    out += table[v >> 6 & 63];
    out += table[v & 63];
  }
  if (i < in.size()) {
    const bool two = i + 1 < in.size();
    const unsigned v = static_cast<unsigned>(static_cast<unsigned char>(in[i])) << 16 |
                       (two ? static_cast<unsigned>(static_cast<unsigned char>(in[i + 1])) << 8 : 0u);
    out += table[v >> 18 & 63];
    out += table[v >> 12 & 63];
    out += two ? table[v >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string read_svg(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the figure's SVG");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": cannot read the figure's SVG");
  return s.str();
}

// The value of attribute name in an XML start tag, or "" when absent.
std::string attribute(const std::string& tag, const std::string& name) {
  for (std::size_t p = tag.find(name + "="); p != std::string::npos; p = tag.find(name + "=", p + 1)) {
    if (p == 0 || !is_space(tag[p - 1])) continue;
    const std::size_t q = p + name.size() + 1;
    if (q >= tag.size() || (tag[q] != '"' && tag[q] != '\'')) continue;
    const std::size_t end = tag.find(tag[q], q + 1);
    if (end == std::string::npos) return "";
    return tag.substr(q + 1, end - q - 1);
  }
  return "";
}

// gnuplot's `dynamic` SVG has a viewBox but no width/height, and some browsers then report a
// natural width of 0 and stretch the image to the page. Giving the embedded copy the viewBox size
// keeps the figure at its drawn size; returns that size (0, 0 when unknown).
std::pair<int, int> give_intrinsic_size(std::string& svg) {
  std::size_t start = svg.find("<svg");
  while (start != std::string::npos && start + 4 < svg.size() && !is_space(svg[start + 4]) && svg[start + 4] != '>') {
    start = svg.find("<svg", start + 4);
  }
  if (start == std::string::npos) return {0, 0};
  const std::size_t end = svg.find('>', start);
  if (end == std::string::npos) return {0, 0};
  const std::string tag = svg.substr(start, end - start);
  const std::string width = attribute(tag, "width"), height = attribute(tag, "height");
  if (!width.empty() && !height.empty()) {
    return {std::atoi(width.c_str()), std::atoi(height.c_str())};
  }
  std::istringstream box(attribute(tag, "viewBox"));
  double x = 0, y = 0, w = 0, h = 0;
  if (!(box >> x >> y >> w >> h) || w <= 0 || h <= 0) return {0, 0};
  const int wi = static_cast<int>(w + 0.5), hi = static_cast<int>(h + 0.5);
  std::string size = " width=\"";
  size += std::to_string(wi);
  size += "\" height=\"";
  size += std::to_string(hi);
  size += '"';
  svg.insert(start + 4, size);
  return {wi, hi};
}

// A fence longer than any run of backticks in the text.
std::string fence_for(const std::string& text) {
  std::size_t longest = 0, run = 0;
  for (const char c : text) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return std::string(std::max<std::size_t>(3, longest + 1), '`');
}

std::string without_trailing_newlines(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

constexpr const char* css = R"(
:root { color-scheme: light; }
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, "DejaVu Sans", sans-serif;
  line-height: 1.5; color: #1f2328; background: #fff; max-width: 1000px; margin: 0 auto; padding: 1.5rem 1.25rem 3rem; }
h1, h2, h3, h4 { line-height: 1.25; margin: 1.6em 0 0.6em; }
h1 { font-size: 1.9rem; border-bottom: 2px solid #d0d7de; padding-bottom: .3em; }
h2 { font-size: 1.45rem; border-bottom: 1px solid #d0d7de; padding-bottom: .25em; }
h3 { font-size: 1.2rem; }
h4 { font-size: 1.05rem; }
a { color: #0550ae; }
code, pre { font-family: ui-monospace, "SFMono-Regular", Menlo, Consolas, "DejaVu Sans Mono", monospace; font-size: .9em; }
code { background: #f3f4f6; padding: .1em .3em; border-radius: 3px; }
pre { background: #f6f8fa; border: 1px solid #d0d7de; border-radius: 4px; padding: .75em 1em; overflow-x: auto; line-height: 1.35; }
pre code { background: none; padding: 0; }
table { border-collapse: collapse; margin: 1em 0 1.5em; font-size: .95em; font-variant-numeric: tabular-nums; }
caption { caption-side: top; text-align: left; font-style: italic; padding-bottom: .4em; }
th, td { border: 1px solid #c8ced6; padding: .3em .65em; vertical-align: top; }
thead th { background: #eef1f4; }
tbody tr:nth-child(even) { background: #f6f8fa; }
.met { color: #116329; background: #dafbe1; font-weight: 600; }
.missed { color: #a40e26; background: #ffebe9; font-weight: 600; }
figure { margin: 1.5em 0; }
figure img { display: block; max-width: 100%; height: auto; margin: 0 auto; }
figcaption { font-size: .92em; color: #424a53; margin-top: .5em; }
figcaption .files { display: block; font-size: .85em; margin-top: .2em; }
.missing-figure { color: #b00020; font-weight: 600; border: 1px solid #b00020; background: #fff0f0; padding: .4em .6em; }
nav.toc { border: 1px solid #d0d7de; border-radius: 4px; background: #fafbfc; padding: .6em 1.2em; margin: 1em 0 2em; }
nav.toc .toc-title { font-weight: 600; margin: 0; }
nav.toc ul { margin: .3em 0; padding-left: 1.4em; list-style: none; }
@media print {
  body { max-width: none; padding: 0; font-size: 10.5pt; }
  a { color: inherit; text-decoration: none; }
  figcaption .files { display: none; }
  h1, h2, h3, h4 { break-after: avoid; }
  figure, table, pre { break-inside: avoid; }
  thead th, tbody tr:nth-child(even), .met, .missed { print-color-adjust: exact; -webkit-print-color-adjust: exact; }
}
)";

// Counts the figures the browser could decode and flags the others where they should be.
constexpr const char* script = R"(
window.addEventListener('load', function () {
  var images = document.querySelectorAll('img');
  var ok = 0;
  images.forEach(function (img) {
    if (img.naturalWidth > 0) { ok += 1; return; }
    var note = document.createElement('p');
    note.className = 'missing-figure';
    note.textContent = 'Figure not shown: ' + (img.dataset.source || img.alt || 'image') + ' could not be displayed.';
    img.insertAdjacentElement('afterend', note);
  });
  document.body.dataset.figuresLoaded = ok + '/' + images.length;
});
)";

}  // namespace

std::string inline_html(const std::string& text) {
  std::string out;
  convert_inline(text, false, out);
  return out;
}

Document::Document(std::string title) : title_(std::move(title)) {}

void Document::heading(int level, const std::string& text) {
  if (level < 1 || level > 4) throw std::invalid_argument("heading '" + text + "': level " + std::to_string(level) + " is not 1..4");
  Block b;
  b.kind = Kind::heading;
  b.level = level;
  b.text = text;
  blocks_.push_back(std::move(b));
}

void Document::paragraph(const std::string& text) {
  Block b;
  b.kind = Kind::paragraph;
  b.text = text;
  blocks_.push_back(std::move(b));
}

void Document::bullets(const std::vector<std::string>& items) {
  Block b;
  b.kind = Kind::bullets;
  b.items = items;
  blocks_.push_back(std::move(b));
}

void Document::table(const Table& t) {
  column_alignment(t);  // throws for a malformed table here rather than when the report is written
  Block b;
  b.kind = Kind::table;
  b.table = t;
  blocks_.push_back(std::move(b));
}

void Document::figure(const FigureFiles& f, const std::string& caption) {
  Block b;
  b.kind = Kind::figure;
  b.text = caption;
  b.files = f;
  blocks_.push_back(std::move(b));
}

void Document::code(const std::string& text) {
  Block b;
  b.kind = Kind::code;
  b.text = text;
  blocks_.push_back(std::move(b));
}

std::string Document::markdown() const { return markdown(std::string()); }
std::string Document::html() const { return html(std::string()); }

std::string Document::markdown(const std::string& link_dir) const {
  std::ostringstream md;
  md << "# " << title_ << "\n";
  for (const Block& b : blocks_) {
    md << "\n";
    switch (b.kind) {
      case Kind::heading: md << std::string(static_cast<std::size_t>(b.level), '#') << ' ' << b.text << "\n"; break;
      case Kind::paragraph: md << without_trailing_newlines(b.text) << "\n"; break;
      case Kind::bullets:
        for (const std::string& item : b.items) {
          std::string it = without_trailing_newlines(item);
          // Continuation lines stay inside the list item.
          for (std::size_t p = it.find('\n'); p != std::string::npos; p = it.find('\n', p + 3)) it.insert(p + 1, "  ");
          md << "- " << it << "\n";
        }
        break;
      case Kind::table: md << to_markdown(b.table); break;
      case Kind::figure: {
        std::string alt = b.text.empty() ? b.files.name : b.text;
        std::replace(alt.begin(), alt.end(), '\n', ' ');
        std::string escaped_alt;
        for (const char c : alt) {
          if (c == '[' || c == ']') escaped_alt += '\\';
          escaped_alt += c;
        }
        md << "![" << escaped_alt << "](" << link(b.files.svg, link_dir) << ")\n\n";
        if (!b.text.empty()) {
          // A caption that uses *italic* itself is wrapped in underscores, so the two do not clash.
          const char mark = b.text.find('*') == std::string::npos ? '*' : '_';
          md << mark << without_trailing_newlines(b.text) << mark << ' ';
        }
        md << "([PNG](" << link(b.files.png, link_dir) << "), [data](" << link(b.files.data, link_dir)
           << "), [gnuplot script](" << link(b.files.script, link_dir) << "))\n";
        break;
      }
      case Kind::code: {
        const std::string fence = fence_for(b.text);
        md << fence << "\n" << without_trailing_newlines(b.text) << "\n" << fence << "\n";
        break;
      }
    }
  }
  return md.str();
}

std::string Document::html(const std::string& link_dir) const {
  // Anchors first: the table of contents comes before the headings it points at.
  std::set<std::string> used;
  std::vector<std::string> ids(blocks_.size());
  std::ostringstream toc;
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = blocks_[i];
    if (b.kind != Kind::heading) continue;
    ids[i] = anchor(heading_words(b.text), used);
    if (b.level == 2) toc << "<li><a href=\"#" << ids[i] << "\">" << plain_text(b.text) << "</a></li>\n";
  }

  std::ostringstream body;
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = blocks_[i];
    switch (b.kind) {
      case Kind::heading:
        body << "<h" << b.level << " id=\"" << ids[i] << "\">" << inline_html(b.text) << "</h" << b.level << ">\n";
        break;
      case Kind::paragraph: body << "<p>" << inline_html(without_trailing_newlines(b.text)) << "</p>\n"; break;
      case Kind::bullets:
        body << "<ul>\n";
        for (const std::string& item : b.items) body << "<li>" << inline_html(item) << "</li>\n";
        body << "</ul>\n";
        break;
      case Kind::table: body << to_html(b.table); break;
      case Kind::figure: {
        std::string svg = read_svg(b.files.svg);
        const auto [w, h] = give_intrinsic_size(svg);
        std::string figure_id = "figure-";
        figure_id += b.files.name;
        if (!used.insert(figure_id).second) figure_id = anchor(figure_id, used);
        body << "<figure id=\"" << html_escape(figure_id) << "\">\n<img src=\"data:image/svg+xml;base64," << base64(svg) << "\"";
        if (w > 0 && h > 0) body << " width=\"" << w << "\" height=\"" << h << "\"";
        body << " alt=\"" << plain_text(b.text.empty() ? b.files.name : b.text) << "\" data-source=\""
             << html_escape(fs::path(b.files.svg).filename().string()) << "\">\n<figcaption>";
        if (!b.text.empty()) body << inline_html(without_trailing_newlines(b.text));
        body << "<span class=\"files\"><a href=\"" << html_escape(link(b.files.png, link_dir)) << "\">PNG</a> · <a href=\""
             << html_escape(link(b.files.data, link_dir)) << "\">data</a> · <a href=\""
             << html_escape(link(b.files.script, link_dir)) << "\">gnuplot script</a></span></figcaption>\n</figure>\n";
        break;
      }
      case Kind::code: body << "<pre><code>" << html_escape(without_trailing_newlines(b.text)) << "</code></pre>\n"; break;
    }
  }

  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      // Self-contained by construction: the browser refuses anything that is not inline.
      << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
         "style-src 'unsafe-inline'; script-src 'unsafe-inline'\">\n"
      << "<title>" << plain_text(title_) << "</title>\n<style>" << css << "</style>\n</head>\n<body>\n"
      << "<h1>" << inline_html(title_) << "</h1>\n";
  const std::string entries = toc.str();
  if (!entries.empty()) {
    out << "<nav class=\"toc\" aria-label=\"Contents\">\n<p class=\"toc-title\">Contents</p>\n<ul>\n" << entries
        << "</ul>\n</nav>\n";
  }
  out << "<main>\n" << body.str() << "</main>\n<script>" << script << "</script>\n</body>\n</html>\n";
  return out.str();
}

void write_report(const Document& d, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory: " + ec.message());
  // Build both before writing either, so a missing figure leaves no half-updated report.
  const std::string md = d.markdown(dir), html = d.html(dir);
  io::write_file_atomically((fs::path(dir) / "report.md").string(), md);
  io::write_file_atomically((fs::path(dir) / "report.html").string(), html);
}

}  // namespace microrov::report
