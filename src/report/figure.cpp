#include "microrov/report/figure.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "microrov/io/atomic_file.hpp"

namespace microrov::report {
namespace {

namespace fs = std::filesystem;

// Room gnuplot takes for a multiplot title, added so the panels keep their height.
constexpr int title_height_px = 30;
constexpr int linetypes = 8;

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void validate_name(const std::string& name) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!ok) throw std::invalid_argument("figure name '" + name + "' must be non-empty and use only A-Z a-z 0-9 _ -");
}

// A double-quoted gnuplot string. Every text item is also marked noenhanced, so '_', '^', '{'
// and friends are shown as typed (enhanced-mode escapes are not XML-escaped by the SVG terminal).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '"': out += "\\\""; break;
      case '\n': out += "\\n"; break;  // gnuplot starts a new text line
      case '\r': break;
      case '\t': out += ' '; break;
      default: out += c;
    }
  }
  out += '"';
  return out;
}

// Text for a '#' comment line.
std::string comment(const std::string& s) {
  std::string out = s;
  std::replace(out.begin(), out.end(), '\n', ' ');
  std::replace(out.begin(), out.end(), '\r', ' ');
  return out;
}

std::string series_name(const Series& s, std::size_t panel, std::size_t index) {
  std::string out = "series ";
  if (s.label.empty()) {
    out += std::to_string(index + 1);
  } else {
    out += '\'';
    out += s.label;
    out += '\'';
  }
  out += " (panel ";
  out += std::to_string(panel + 1);
  out += ')';
  return out;
}

bool is_break(const Series& s, std::size_t i) { return std::isnan(s.x[i]) || std::isnan(s.y[i]); }

bool has_band(const Series& s) { return !s.y_low.empty(); }

bool has_color(const Series& s) { return !s.color.empty(); }

// Points gnuplot can draw: finite, and positive on a logarithmic axis.
bool plottable(const Series& s, const Panel& p) {
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (is_break(s, i)) continue;
    if ((!p.log_x || s.x[i] > 0) && (!p.log_y || s.y[i] > 0)) return true;
  }
  return false;
}

bool has_points(const Series& s) {
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!is_break(s, i)) return true;
  }
  return false;
}

void validate_range(const std::string& where, const char* axis, const std::optional<std::pair<double, double>>& r,
                    bool log) {
  if (!r) return;
  const std::string what = where + ": " + axis + "_range [" + number(r->first) + ", " + number(r->second) + "]";
  if (!std::isfinite(r->first) || !std::isfinite(r->second)) throw std::invalid_argument(what + " is not finite");
  if (r->first == r->second) throw std::invalid_argument(what + " is empty");
  if (log && (r->first <= 0 || r->second <= 0)) throw std::invalid_argument(what + " must be positive on a log axis");
}

void validate(const Figure& f) {
  validate_name(f.name);
  const std::string fig = "figure '" + f.name + "'";
  if (f.panels.empty()) throw std::invalid_argument(fig + ": no panels");
  if (f.columns < 1) throw std::invalid_argument(fig + ": columns must be at least 1");
  if (f.width_px < 1 || f.panel_height_px < 1) throw std::invalid_argument(fig + ": width_px and panel_height_px must be positive");
  const auto& styles = series_styles();
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const Panel& panel = f.panels[p];
    const std::string where = fig + ", panel " + std::to_string(p + 1);
    validate_range(where, "x", panel.x_range, panel.log_x);
    validate_range(where, "y", panel.y_range, panel.log_y);
    validate_range(where, "cb", panel.cb_range, false);
    for (const double v : panel.hlines) {
      if (!std::isfinite(v)) throw std::invalid_argument(where + ": hline " + number(v) + " is not finite");
    }
    for (const double v : panel.vlines) {
      if (!std::isfinite(v)) throw std::invalid_argument(where + ": vline " + number(v) + " is not finite");
    }
    for (std::size_t k = 0; k < panel.series.size(); ++k) {
      const Series& s = panel.series[k];
      const std::string at = fig + ", " + series_name(s, p, k);
      if (s.x.size() != s.y.size()) {
        throw std::invalid_argument(at + ": x has " + std::to_string(s.x.size()) + " values, y has " +
                                    std::to_string(s.y.size()));
      }
      if (s.y_low.size() != s.y_high.size() || (has_band(s) && s.y_low.size() != s.x.size())) {
        throw std::invalid_argument(at + ": y_low and y_high must both be empty or have " + std::to_string(s.x.size()) +
                                    " values (they have " + std::to_string(s.y_low.size()) + " and " +
                                    std::to_string(s.y_high.size()) + ")");
      }
      if (std::find(styles.begin(), styles.end(), s.style) == styles.end()) {
        throw std::invalid_argument(at + ": unknown style '" + s.style + "'");
      }
      if (has_color(s) && s.color.size() != s.x.size()) {
        throw std::invalid_argument(at + ": color has " + std::to_string(s.color.size()) + " values, x has " +
                                    std::to_string(s.x.size()));
      }
      // Checked both ways so a colour column is never silently dropped or missing.
      if (s.style == "palette" && !has_color(s) && !s.x.empty()) {
        throw std::invalid_argument(at + ": style 'palette' needs color values");
      }
      if (s.style != "palette" && has_color(s)) {
        throw std::invalid_argument(at + ": color is only drawn with style 'palette', not '" + s.style + "'");
      }
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (is_break(s, i)) continue;  // a NaN is a line break; the band is not drawn there either
        auto check = [&](const char* column, double v) {
          if (!std::isfinite(v)) {
            throw std::invalid_argument(at + ": " + column + "[" + std::to_string(i) + "] = " + number(v) + " is not finite");
          }
        };
        check("x", s.x[i]);
        check("y", s.y[i]);
        if (has_color(s)) check("color", s.color[i]);
        if (has_band(s)) {
          check("y_low", s.y_low[i]);
          check("y_high", s.y_high[i]);
        }
      }
    }
  }
}

std::string columns_of(const Series& s) {
  std::string out = "x y";
  if (has_color(s)) out += " color";
  if (has_band(s)) out += " y_low y_high";
  return out;
}

// One block per series that has points; returns each series' block index (-1: not written).
std::vector<std::vector<int>> write_data(const Figure& f, const std::string& path) {
  std::vector<std::vector<int>> block(f.panels.size());
  std::ostringstream head, body;
  head << "# " << f.name << ".dat: data of " << f.name << ".gp";
  if (!f.title.empty()) head << " (" << comment(f.title) << ")";
  head << "\n# One block per series, separated by two blank lines (gnuplot `index`); a single blank\n"
          "# line inside a block breaks the line. Columns: x y, then color for a colour-mapped series,\n"
          "# then y_low y_high for a shaded band.\n";
  int next = 0;
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const Panel& panel = f.panels[p];
    for (std::size_t k = 0; k < panel.series.size(); ++k) {
      const Series& s = panel.series[k];
      if (!has_points(s)) {
        block[p].push_back(-1);
        head << "# (not written, no points) " << comment(series_name(s, p, k)) << "\n";
        continue;
      }
      block[p].push_back(next);
      std::string label = "index ";
      label += std::to_string(next);
      label += ": ";
      label += comment(series_name(s, p, k));
      label += ", columns ";
      label += columns_of(s);
      head << "# " << label << "\n";
      if (next > 0) body << "\n\n";
      body << "# " << label << "\n";
      bool pending_break = false, any = false;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        // Consecutive, leading and trailing NaNs collapse: two blank lines would end the block.
        if (is_break(s, i)) {
          pending_break = any;
          continue;
        }
        if (pending_break) body << "\n";
        pending_break = false;
        any = true;
        body << number(s.x[i]) << ' ' << number(s.y[i]);
        if (has_color(s)) body << ' ' << number(s.color[i]);
        if (has_band(s)) body << ' ' << number(s.y_low[i]) << ' ' << number(s.y_high[i]);
        body << "\n";
      }
      ++next;
    }
  }
  io::write_file_atomically(path, head.str() + body.str());
  return block;
}

// Okabe-Ito colours in an order that alternates dark and light, with distinct point types, so
// neighbouring series stay apart in colour, in grayscale and for colour-blind readers.
constexpr const char* palette[linetypes][2] = {
    {"#0072B2", "7"}, {"#E69F00", "5"}, {"#009E73", "9"},  {"#D55E00", "11"},
    {"#56B4E9", "13"}, {"#CC79A7", "1"}, {"#000000", "2"}, {"#999999", "3"}};

// Viridis at nine stops: perceptually uniform, monotonic in lightness (so it survives grayscale
// printing) and readable with the common colour-vision deficiencies.
constexpr const char* colour_map =
    "set palette defined (0 \"#440154\", 1 \"#472D7B\", 2 \"#3B528B\", 3 \"#2C728E\", 4 \"#21918C\", "
    "5 \"#28AE80\", 6 \"#5EC962\", 7 \"#ADDC30\", 8 \"#FDE725\")";

bool is_palette(const Series& s) { return s.style == "palette"; }

std::string with_clause(const Series& s) {
  std::string w = "with ";
  if (s.style == "dashed") {
    w += "lines";
  } else if (is_palette(s)) {
    w += "points";
  } else if (s.style == "dots") {  // small filled points: a region, under the markers drawn on it
    w += "points pt 7 ps 0.35";
  } else {
    w += s.style;
  }
  return w;
}

std::string range(const std::optional<std::pair<double, double>>& r) {
  if (!r) return "[*:*]";
  std::string out = "[";
  out += number(r->first);
  out += ':';
  out += number(r->second);
  out += ']';
  return out;
}

void write_panel(std::ostringstream& gp, const Figure& f, std::size_t p, const std::vector<int>& block) {
  const Panel& panel = f.panels[p];
  const std::string in = "  ";
  gp << "\n" << in << "# Panel " << p + 1;
  if (!panel.title.empty()) gp << ": " << comment(panel.title);
  gp << "\n";
  gp << in << "set title " << quoted(panel.title) << " noenhanced\n";
  gp << in << "set xlabel " << quoted(panel.xlabel) << " noenhanced\n";
  gp << in << "set ylabel " << quoted(panel.ylabel) << " noenhanced\n";
  gp << in << "unset logscale; unset arrow; unset label\n";

  std::vector<std::size_t> drawn;
  for (std::size_t k = 0; k < panel.series.size(); ++k) {
    const Series& s = panel.series[k];
    if (block[k] >= 0 && plottable(s, panel)) {
      drawn.push_back(k);
    } else {
      gp << in << "# skipped, " << (block[k] < 0 ? "no points" : "no positive values for the log axes") << ": "
         << comment(series_name(s, p, k)) << "\n";
    }
  }

  // Every panel sets these, since a multiplot panel inherits whatever the one before it set.
  const bool colour_scale = std::any_of(drawn.begin(), drawn.end(), [&](std::size_t k) { return is_palette(panel.series[k]); });
  gp << in << (panel.equal_axes ? "set size ratio -1" : "set size noratio") << "\n";
  if (!colour_scale) gp << in << "unset colorbox\n";

  if (drawn.empty()) {
    // An empty plot is a gnuplot error; an empty frame with a note says what happened.
    gp << in << "set xrange " << (panel.x_range && !panel.log_x ? range(panel.x_range) : "[0:1]") << "\n";
    gp << in << "set yrange " << (panel.y_range && !panel.log_y ? range(panel.y_range) : "[0:1]") << "\n";
    gp << in << "set key off\n";
    gp << in << "set label 1 \"no data\" at graph 0.5, graph 0.5 center textcolor rgb \"gray40\" noenhanced\n";
    gp << in << "plot NaN notitle\n";
    return;
  }

  gp << in << "set xrange " << range(panel.x_range) << "\n";
  gp << in << "set yrange " << range(panel.y_range) << "\n";
  if (panel.log_x) gp << in << "set logscale x\n";
  if (panel.log_y) gp << in << "set logscale y\n";
  for (const double v : panel.hlines) {
    if (panel.log_y && v <= 0) continue;
    gp << in << "set arrow from graph 0, first " << number(v) << " to graph 1, first " << number(v)
       << " nohead dt 2 lw 1 lc rgb \"gray50\" back\n";
  }
  for (const double v : panel.vlines) {
    if (panel.log_x && v <= 0) continue;
    gp << in << "set arrow from first " << number(v) << ", graph 0 to first " << number(v)
       << ", graph 1 nohead dt 2 lw 1 lc rgb \"gray50\" back\n";
  }
  const bool any_label = std::any_of(drawn.begin(), drawn.end(), [&](std::size_t k) { return !panel.series[k].label.empty(); });
  gp << in << "set key " << (any_label ? "on" : "off") << "\n";
  if (colour_scale) {
    gp << in << colour_map << "\n";
    gp << in << "set cbrange " << range(panel.cb_range) << "\n";
    gp << in << "set cblabel " << quoted(panel.cblabel) << " noenhanced\n";
    gp << in << "set colorbox\n";
  }

  // Bands first, so every line is drawn over every band.
  std::vector<std::string> items;
  for (const std::size_t k : drawn) {
    const Series& s = panel.series[k];
    if (!has_band(s)) continue;
    std::string item = "dat index ";
    item += std::to_string(block[k]);
    item += has_color(s) ? " using 1:4:5" : " using 1:3:4";
    item += " with filledcurves lt ";
    item += std::to_string(k % linetypes + 1);
    item += " fs transparent solid 0.2 noborder notitle";
    items.push_back(item);
  }
  int line_rank = 0;
  for (const std::size_t k : drawn) {
    const Series& s = panel.series[k];
    std::string item = "dat index ";
    item += std::to_string(block[k]);
    item += is_palette(s) ? " using 1:2:3 " : " using 1:2 ";
    item += with_clause(s);
    item += " lt ";
    item += std::to_string(k % linetypes + 1);
    if (s.style == "dashed") item += " dt 2";
    // Each later curve a little thinner, so one drawn exactly over another leaves it showing as an
    // outline instead of hiding it.
    if (s.style == "lines" || s.style == "dashed" || s.style == "steps" || s.style == "linespoints") {
      item += " lw ";
      item += number(std::max(1.0, 3.0 - 0.5 * line_rank++));
    }
    if (is_palette(s)) item += " pt 7 lc palette";
    if (s.label.empty()) {
      item += " notitle";
    } else {
      item += " title ";
      item += quoted(s.label);
      item += " noenhanced";
    }
    items.push_back(item);
  }
  gp << in << "plot ";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) gp << ", \\\n" << in << "     ";
    gp << items[i];
  }
  gp << "\n";
}

void write_script(const Figure& f, const std::vector<std::vector<int>>& blocks, const std::string& path) {
  const auto [w, h] = figure_size_px(f);
  const std::size_t rows = (f.panels.size() + static_cast<std::size_t>(f.columns) - 1) / static_cast<std::size_t>(f.columns);
  const bool multiplot = f.panels.size() > 1 || !f.title.empty();
  std::ostringstream gp;
  gp << "# " << f.name << ".gp";
  if (!f.title.empty()) gp << ": " << comment(f.title);
  gp << "\n# Draws " << f.name << ".svg and " << f.name << ".png from " << f.name
     << ".dat. Run it from this directory:\n#   gnuplot " << f.name << ".gp\n"
     << "# Text items are noenhanced, so labels show exactly as written.\n\n"
     << "reset\nset encoding utf8\ndat = " << quoted(f.name + ".dat") << "\n\n"
     << "# Style: a colour cycle that also reads in grayscale (line and point types), grid, key.\n";
  for (int i = 0; i < linetypes; ++i) {
    gp << "set linetype " << i + 1 << " lc rgb \"" << palette[i][0] << "\" lw 2 dt solid pt " << palette[i][1] << " ps 0.8\n";
  }
  gp << "set linetype cycle " << linetypes << "\n"
     << "set grid xtics ytics back lc rgb \"#d4d4d4\" lw 1 dt solid\n"
     << "# The key goes beside each plot, where it can never cover a curve.\n"
     << "set key outside right top vertical box lc rgb \"#bbbbbb\" samplen 2\n"
     << "set border lc rgb \"#404040\"\n\n"
     << "# The same drawing twice: SVG for the HTML report, PNG for everything else.\n"
     << "do for [out in \"svg png\"] {\n"
     << "  if (out eq \"svg\") {\n"
     << "    set terminal svg size " << w << "," << h << " dynamic enhanced font \"sans,11\" background \"white\"\n"
     << "    set output " << quoted(f.name + ".svg") << "\n"
     << "  } else {\n"
     << "    set terminal pngcairo size " << w << "," << h << " enhanced font \"sans,11\" background \"white\"\n"
     << "    set output " << quoted(f.name + ".png") << "\n"
     << "  }\n";
  if (multiplot) {
    gp << "  set multiplot layout " << rows << "," << f.columns << " rowsfirst";
    if (!f.title.empty()) gp << " title " << quoted(f.title) << " noenhanced";
    gp << "\n";
  }
  for (std::size_t p = 0; p < f.panels.size(); ++p) write_panel(gp, f, p, blocks[p]);
  gp << "\n";
  if (multiplot) gp << "  unset multiplot\n";
  gp << "  set output\n}\n";
  io::write_file_atomically(path, gp.str());
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  out += '\'';
  return out;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool non_empty_file(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && fs::file_size(path, ec) > 0 && !ec;
}

}  // namespace

const std::vector<std::string>& series_styles() {
  static const std::vector<std::string> s{"lines", "dashed", "points", "dots", "linespoints", "steps", "impulses", "palette"};
  return s;
}

std::pair<int, int> figure_size_px(const Figure& f) {
  const int columns = std::max(f.columns, 1);
  const int rows = std::max(1, (static_cast<int>(f.panels.size()) + columns - 1) / columns);
  return {f.width_px, rows * f.panel_height_px + (f.title.empty() ? 0 : title_height_px)};
}

FigureFiles write_figure(const Figure& f, const std::string& dir) {
  validate(f);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory: " + ec.message());
  const fs::path d(dir);
  FigureFiles out{f.name, (d / (f.name + ".dat")).string(), (d / (f.name + ".gp")).string(),
                  (d / (f.name + ".svg")).string(), (d / (f.name + ".png")).string()};
  const auto blocks = write_data(f, out.data);
  write_script(f, blocks, out.script);
  return out;
}

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string entry = dirs.substr(start, end - start);
    const fs::path candidate = fs::path(entry.empty() ? "." : entry) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

void render(const std::vector<FigureFiles>& figures, const std::string& dir) {
  if (figures.empty()) return;
  if (!gnuplot_available()) throw std::runtime_error("gnuplot not found: install gnuplot-nox");
  std::error_code ec;
  std::string command = "cd ";
  command += shell_quote(dir);
  command += " && exec gnuplot";
  for (const FigureFiles& f : figures) {
    // The scripts name their outputs relative to their own directory.
    const fs::path script(f.script);
    if (!fs::equivalent(script.has_parent_path() ? script.parent_path() : fs::path("."), dir, ec)) {
      throw std::invalid_argument("figure '" + f.name + "': script " + f.script + " is not in " + dir);
    }
    command += ' ';
    command += shell_quote(script.filename().string());
    // A stale output from an earlier run must not pass the check below.
    fs::remove(f.svg, ec);
    fs::remove(f.png, ec);
  }

  // gnuplot's messages go to a private temporary file, quoted in the error if it fails.
  const std::string pattern = (fs::temp_directory_path() / "microrov-gnuplot-XXXXXX").string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw std::runtime_error("render: cannot create a temporary file for gnuplot's output");
  ::close(fd);
  const std::string log(name.data());
  command += " >";
  command += shell_quote(log);
  command += " 2>&1";

  const int status = std::system(command.c_str());
  std::string output = read_text(log);
  std::remove(log.c_str());
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string msg = "gnuplot failed in " + dir;
    if (status != -1 && WIFEXITED(status)) msg += " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    if (!output.empty()) {
      msg += ":\n";
      msg += output;
    }
    throw std::runtime_error(msg);
  }
  for (const FigureFiles& f : figures) {
    for (const std::string* out : {&f.svg, &f.png}) {
      if (!non_empty_file(*out)) {
        std::string msg = "figure '" + f.name + "': gnuplot did not produce " + *out;
        if (!output.empty()) {
          msg += ":\n";
          msg += output;
        }
        throw std::runtime_error(msg);
      }
    }
  }
}

}  // namespace microrov::report
