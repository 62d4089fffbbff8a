// Figures drawn by gnuplot. write_figure() leaves a data file and a readable script next to each
// other so a user can restyle a figure with `cd dir && gnuplot name.gp`; render() runs gnuplot once
// for a whole set of scripts and checks that every SVG and PNG came out.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace microrov::report {

struct Series {
  std::string label;           // legend entry ("" = no legend entry)
  std::vector<double> x, y;    // same length; a NaN in x or y breaks the line (contour polylines)
  std::string style = "lines"; // "lines", "dashed", "points", "dots", "linespoints", "steps", "impulses", "palette"
  std::vector<double> y_low, y_high;  // optional shaded band, same length as x, drawn under the line
  std::vector<double> color;   // optional per-point value mapped to colour (style "palette"): same length as x
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool log_x = false, log_y = false;
  std::optional<std::pair<double, double>> x_range, y_range;
  std::vector<double> hlines, vlines;  // thin grey dashed reference lines
  std::string cblabel;                 // colour-bar label, shown when the panel has a "palette" series
  std::optional<std::pair<double, double>> cb_range;  // colour scale; autoscaled when unset
  bool equal_axes = false;             // one unit is as long on x as on y (tracks in metres)
};

struct Figure {
  std::string name;           // file stem, [A-Za-z0-9_-]+
  std::string title;          // overall title (multiplot title)
  std::string caption;        // the report's caption text
  std::vector<Panel> panels;  // a grid of `columns` columns, filled row by row
  int columns = 1;
  int width_px = 900;
  int panel_height_px = 300;  // total height = rows * panel_height_px (+ title)
};

struct FigureFiles {
  std::string name, data, script, svg, png;  // paths joined onto the output directory
};

// The series styles write_figure() accepts.
const std::vector<std::string>& series_styles();

// Canvas size of the rendered figure in pixels: {width, height}.
std::pair<int, int> figure_size_px(const Figure& f);

// Writes <dir>/<name>.dat (one `index` block per non-empty series, columns x y [color]
// [y_low y_high]) and <dir>/<name>.gp, creating dir if needed. Throws std::invalid_argument for a
// bad name, mismatched lengths, an unknown style, color without style "palette" (or the reverse)
// or a non-finite value (naming figure, series and index).
FigureFiles write_figure(const Figure& f, const std::string& dir);

// Runs gnuplot once on all the scripts, in order, from dir, and checks every SVG and PNG exists
// and is non-empty. Throws std::runtime_error when gnuplot is missing or fails (with its output)
// or when a figure's output is missing (naming the figure).
void render(const std::vector<FigureFiles>& figures, const std::string& dir);

// True when a gnuplot executable is on PATH.
bool gnuplot_available();

}  // namespace microrov::report
