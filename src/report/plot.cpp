#include "navtune/report/plot.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/log/table_file.hpp"

#include <sys/wait.h>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <utility>
#include <vector>

namespace navtune::report {
namespace {

namespace fs = std::filesystem;

// A double-quoted gnuplot string.
std::string escape_path(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// Label text: also keep enhanced-text mode from turning _ and ^ into sub/superscripts.
std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '_' || c == '^') out += "\\\\";
    out += c;
  }
  return out;
}

void write_series(const fs::path& path, const Series& s) {
  std::string out;
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    append_shortest(out, s.x[i]);
    out.push_back(' ');
    append_shortest(out, s.y[i]);
    out.push_back('\n');
  }
  std::ofstream f(path, std::ios::binary);
  f << out;
  f.close();
  if (!f) throw IoError("cannot write plot data " + path.string());
}

// Whether gnuplot finished the file: a full disk leaves it empty or cut short, with gnuplot
// possibly still exiting 0. A PNG ends with its IEND chunk, an SVG with its closing tag.
bool complete_figure(const fs::path& file, const std::string& ext) {
  std::ifstream in(file, std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (ext == ".png") {
    static const std::string iend("IEND\xAE\x42\x60\x82", 8);
    return content.size() > 16 && content.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
           content.compare(content.size() - 8, 8, iend) == 0;
  }
  return content.find("</svg>") != std::string::npos;
}

std::string script_for(const Figure& fig, const std::vector<std::vector<fs::path>>& data, const std::string& terminal,
                       const fs::path& output) {
  const int rows = (static_cast<int>(fig.panels.size()) + fig.columns - 1) / fig.columns;
  std::string s = "set terminal " + terminal + " size " + std::to_string(fig.width) + "," + std::to_string(fig.height) +
                  " font \"Sans,11\"\n";
  s += "set output \"" + escape_path(output.string()) + "\"\n";
  s += "set grid\nset key top right box opaque\n";
  s += "set multiplot layout " + std::to_string(rows) + "," + std::to_string(fig.columns) + " title \"" +
       escape(fig.title) + "\"\n";
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    const Panel& panel = fig.panels[p];
    s += "set title \"" + escape(panel.title) + "\"\n";
    s += "set xlabel \"" + escape(panel.xlabel) + "\"\nset ylabel \"" + escape(panel.ylabel) + "\"\n";
    // %g on a log axis: decades read 0.001 ... 1e+05 instead of fixed-point columns that overflow.
    s += panel.log_y ? "set logscale y\nset format y \"%g\"\n" : "unset logscale y\nset format y\n";
    s += panel.log_x ? "set logscale x\n" : "unset logscale x\n";
    s += panel.x_min < panel.x_max ? "set xrange [" + shortest(panel.x_min) + ":" + shortest(panel.x_max) + "]\n"
                                   : std::string("set autoscale x\n");
    s += panel.y_min < panel.y_max ? "set yrange [" + shortest(panel.y_min) + ":" + shortest(panel.y_max) + "]\n"
                                   : std::string("set autoscale y\n");
    s += "set key " + panel.key + "\n";
    const std::pair<const char*, double> margins[] = {{"lmargin", panel.margin_left},
                                                      {"rmargin", panel.margin_right},
                                                      {"bmargin", panel.margin_bottom},
                                                      {"tmargin", panel.margin_top}};
    for (const auto& [name, at] : margins)
      s += std::string("set ") + name + (at >= 0 ? " at screen " + shortest(at) : std::string(" -1")) + "\n";
    s += "unset arrow\n";
    for (const Segment& g : panel.segments)
      s += "set arrow from first " + shortest(g.x0) + ", first " + shortest(g.y0) + " to first " + shortest(g.x1) +
           ", first " + shortest(g.y1) + " nohead back " + g.style + "\n";
    s += "unset label\n";
    for (const Label& l : panel.labels) {
      const std::string text = l.bold ? "{/:Bold " + escape(l.text) + "}" : escape(l.text);
      s += "set label \"" + text + "\" at " + (l.screen ? "screen " : "first ") + shortest(l.x) + ", " +
           (l.screen ? "screen " : "first ") + shortest(l.y) + " " + l.align + " offset screen " +
           shortest(l.dx / fig.width) + ", screen " + shortest(l.dy / fig.height) + " textcolor rgb \"" +
           escape_path(l.color) + "\" font \"Sans," + std::to_string(l.font_size) + "\" front\n";
    }
    s += "plot ";
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const Series& se = panel.series[i];
      s += (i ? ", " : "") + std::string("\"") + escape_path(data[p][i].string()) + "\" using 1:2 with " + se.style +
           " title \"" + escape(se.label) + "\"";
    }
    for (std::size_t i = 0; i < panel.lines.size(); ++i) {
      const HorizontalLine& line = panel.lines[i];
      s += (i || !panel.series.empty() ? ", " : "") + shortest(line.y) + " with " + line.style + " title \"" +
           escape(line.label) + "\"";
    }
    s += "\n";
  }
  s += "unset multiplot\nset output\n";
  return s;
}

}  // namespace

void render(const Figure& figure, const fs::path& stem) {
  std::error_code ec;
  if (stem.has_parent_path()) fs::create_directories(stem.parent_path(), ec);
  const fs::path work = fs::temp_directory_path() / ("navtune-plot-" + std::to_string(std::random_device{}()));
  fs::create_directories(work);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(dir, e);
    }
  } cleanup{work};
  std::vector<std::vector<fs::path>> data(figure.panels.size());
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    for (std::size_t i = 0; i < figure.panels[p].series.size(); ++i) {
      data[p].push_back(work / ("p" + std::to_string(p) + "s" + std::to_string(i) + ".dat"));
      write_series(data[p].back(), figure.panels[p].series[i]);
    }
  }
  const struct {
    const char* terminal;
    const char* ext;
  } outputs[] = {{"svg dynamic enhanced", ".svg"}, {"pngcairo enhanced", ".png"}};
  // Both files are drawn to temporary siblings and renamed into place only when both are
  // complete, so a failure (gnuplot missing, a full disk) leaves neither a 0-byte figure nor an
  // SVG out of step with its PNG.
  struct Partial {
    fs::path partial, target;
  };
  std::vector<Partial> drawn;
  struct RemovePartials {
    std::vector<Partial>& files;
    ~RemovePartials() {
      std::error_code e;
      for (const auto& f : files) fs::remove(f.partial, e);
    }
  } remove_partials{drawn};
  for (const auto& o : outputs) {
    const fs::path target = stem.string() + o.ext;
    log::remove_stale_partials(target);
    const fs::path partial = log::partial_sibling(target);
    drawn.push_back({partial, target});
    const fs::path script = work / (std::string("plot") + o.ext + ".gp");
    std::ofstream(script) << script_for(figure, data, o.terminal, partial);
    const std::string cmd = "gnuplot \"" + script.string() + "\" 2>\"" + (work / "gnuplot.err").string() + "\"";
    const int status = std::system(cmd.c_str());
    if (status != 0 || !fs::exists(partial) || !complete_figure(partial, o.ext)) {
      std::ifstream err(work / "gnuplot.err");
      std::string why((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
      if (why.empty())
        why = status != 0 ? " (is gnuplot installed?)" : ": the file is incomplete (is the disk full?)";
      else
        why = ": " + why;
      throw IoError("gnuplot failed drawing " + target.string() + why);
    }
  }
  for (const auto& f : drawn) {
    fs::rename(f.partial, f.target, ec);
    if (ec) throw IoError("cannot write " + f.target.string() + ": " + ec.message());
  }
  drawn.clear();
}

}  // namespace navtune::report
