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

struct Panel {
  std::string title;
  std::string xlabel, ylabel;
  std::vector<Series> series;
  bool log_y = false;
};

struct Figure {
  std::string title;
  int columns = 1;             // panels are laid out in a grid with this many columns
  int width = 1200, height = 800;
  std::vector<Panel> panels;
};

/// Writes <stem>.svg and <stem>.png.
void render(const Figure& figure, const std::filesystem::path& stem);

}  // namespace navtune::report
