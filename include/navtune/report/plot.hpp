#pragma once
// Plots drawn with gnuplot into SVG and PNG. gnuplot runs as a child process on a script and
// data files navtune writes; its absence or failure throws IoError.
#include <filesystem>
#include <string>
#include <vector>

namespace navtune::report {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "lines";  // a gnuplot "with" clause: lines, points pt 7 ps 0.4, ...
};

/// A text placed at a data point, shifted by an offset in pixels of the figure (x right, y up),
/// so that labels can be laid out away from each other whatever the axes' scales.
struct Label {
  double x = 0.0, y = 0.0;
  std::string text;            // enhanced text; _ and ^ are escaped like every label
  double dx = 0.0, dy = 0.0;   // offset in pixels
  std::string align = "left";  // left, center or right (the text's anchor at the offset point)
  bool bold = false;
  std::string color = "black";  // a gnuplot colour name or "#rrggbb"
  int font_size = 9;
  bool screen = false;  // x, y are fractions of the figure instead of data coordinates
};

/// A horizontal line across the whole panel at y, listed in the key.
struct HorizontalLine {
  double y = 0.0;
  std::string label;
  std::string style = "lines dt 2 lw 2 lc rgb \"black\"";
};

/// A straight line between two points in data coordinates, drawn behind the data.
struct Segment {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  std::string style = "lw 1 lc rgb \"#808080\"";  // gnuplot arrow options (it is drawn without heads)
};

struct Panel {
  std::string title;
  std::string xlabel, ylabel;
  std::vector<Series> series;
  bool log_y = false;
  // Optional additions; their defaults draw exactly what a panel without them drew.
  bool log_x = false;
  std::vector<HorizontalLine> lines;  // drawn after the series
  std::vector<Label> labels;
  std::vector<Segment> segments;  // e.g. leader lines from labels to their points
  // Axis ranges; equal bounds (the default) autoscale.
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  // The plot area's borders as fractions of the figure (0 = left/bottom edge, 1 = right/top);
  // negative: gnuplot's automatic margins. Fixed borders make data-to-pixel positions exact.
  double margin_left = -1.0, margin_right = -1.0, margin_bottom = -1.0, margin_top = -1.0;
  std::string key = "top right box opaque";  // a gnuplot "set key" clause, e.g. "below box"
};

struct Figure {
  std::string title;
  int columns = 1;  // panels are laid out in a grid with this many columns
  int width = 1200, height = 800;
  std::vector<Panel> panels;
};

/// Writes <stem>.svg and <stem>.png.
void render(const Figure& figure, const std::filesystem::path& stem);

}  // namespace navtune::report
