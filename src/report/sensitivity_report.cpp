#include "navtune/report/sensitivity_report.hpp"

#include "navtune/core/number_text.hpp"
#include "navtune/report/plot.hpp"
#include "navtune/report/selection_report.hpp"
#include "navtune/report/tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace navtune::report {

namespace fs = std::filesystem;
using selection::SensitivityCell;
using selection::SensitivityPoint;
using selection::SensitivityResult;

namespace {

// 600 -> "10 min", 3600 -> "1 h", 5400 -> "90 min", 45 -> "45 s".
std::string duration_text(double s) {
  if (s >= 3600 && std::fmod(s, 3600) == 0) return shortest(s / 3600) + " h";
  if (s >= 60 && std::fmod(s, 60) == 0) return shortest(s / 60) + " min";
  return shortest(s) + " s";
}

std::string metric_label(eval::AccuracyMetric m) {
  switch (m) {
    case eval::AccuracyMetric::Drms2:
      return "2DRMS";
    case eval::AccuracyMetric::Cep50:
      return "CEP50";
    case eval::AccuracyMetric::Cep95:
      return "CEP95";
    case eval::AccuracyMetric::Max:
      return "maximum error";
    case eval::AccuracyMetric::Final:
      return "final error";
  }
  return "?";
}

const selection::Suite& suite_of(const selection::SelectionResult& r, const SensitivityPoint& p) {
  return r.suites[static_cast<std::size_t>(p.suite)].suite;
}

std::string point_name(const selection::SelectionResult& r, const SensitivityPoint& p) {
  std::string name = suite_short_name(r, suite_of(r, p));
  if (p.period > 0) name += " every " + shortest(p.period) + " s";
  return name;
}

// Why a cell has no answer: what was and was not considered.
std::string no_answer_text(const SensitivityResult& s, const std::string& currency) {
  if (s.stop_reason == "max_cost") return "none up to " + money(s.max_cost) + " " + currency;
  return "none";
}

// A cell's text in the table: its answer, or none; "known" where a cheaper miss is not proven.
std::string cell_text(const selection::SelectionResult& selection, const SensitivityResult& s, const SensitivityCell& c,
                      const std::string& currency) {
  const std::string unproven = c.unproven_by < 0 ? "" : "cheapest known: ";
  if (c.point < 0) return c.unproven_by < 0 ? no_answer_text(s, currency) : "none known";
  const SensitivityPoint& p = s.points[static_cast<std::size_t>(c.point)];
  return unproven + "**" + point_name(selection, p) + "**, " + money(p.total_cost) + " " + currency + " (" +
         sig(p.value) + " m)";
}

// The points that keep cells from being proven, and why.
std::string unproven_note(const selection::SelectionResult& selection, const SensitivityResult& s,
                          const std::string& currency) {
  std::set<int> by;
  for (const SensitivityCell& c : s.cells)
    if (c.unproven_by >= 0) by.insert(c.unproven_by);
  if (by.empty()) return "";
  std::string md =
      "\n\"Cheapest known\" (or \"none known\"): a cheaper candidate missed the bound with a tuning that did not "
      "converge (tuning-limited: no first-order criterion held at its tuned point), so better tuned it might meet "
      "it for less. The cheapest such candidate of each cell: ";
  std::string list;
  for (int i : by) {
    const SensitivityPoint& p = s.points[static_cast<std::size_t>(i)];
    list += (list.empty() ? "" : "; ") + point_name(selection, p) + " at " + duration_text(p.duration) + ", " +
            money(p.total_cost) + " " + currency + " (" + sig(p.value) + " m)";
  }
  return md + list + ".\n";
}

}  // namespace

std::string sensitivity_csv(const selection::SelectionResult& selection, const SensitivityResult& sens) {
  std::string out = "id,period,total_cost,duration,samples,drms2,cep50,cep95,max_error,final_error,converged\n";
  for (const SensitivityPoint& p : sens.points) {
    out += suite_of(selection, p).id;
    for (double v : {p.period, p.total_cost, p.duration}) out += "," + shortest(v);
    out += "," + std::to_string(p.accuracy.samples);
    for (double v : {p.accuracy.drms2, p.accuracy.cep50, p.accuracy.cep95, p.accuracy.max, p.accuracy.final})
      out += "," + shortest(v);
    out += p.converged ? ",yes\n" : ",no\n";
  }
  return out;
}

void write_sensitivity_plot(const selection::SelectionSpec& spec, const selection::SelectionResult& selection,
                            const SensitivityResult& sens, const fs::path& stem) {
  Figure fig;
  fig.title = "Cheapest suite meeting each " + metric_label(sens.metric) + " bound, by survey duration (" +
              selection.name + ")";
  fig.width = 1200;
  fig.height = 800;
  Panel panel;
  panel.xlabel = "survey duration (min)";
  panel.ylabel = "total cost of the cheapest suite (" + spec.catalog.currency + ")";
  panel.log_x = true;
  panel.key = "top left box opaque";
  const char* styles[] = {"linespoints pt 7 ps 1.4 lw 2", "linespoints pt 5 ps 1.4 lw 2 dt 2",
                          "linespoints pt 9 ps 1.6 lw 2 dt 3", "linespoints pt 11 ps 1.6 lw 2 dt 4"};
  // A suite is named where a line reaches it (not again while the line stays on it).
  std::map<std::pair<double, double>, std::set<std::string>> labels;  // (minutes, cost) -> suite names
  std::string unmet;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (std::size_t t = 0; t < sens.targets.size(); ++t) {
    Series s;
    s.label = metric_label(sens.metric) + " ≤ " + shortest(sens.targets[t]) + " m";
    s.style = styles[t % 4];
    int previous = -1;
    for (std::size_t d = 0; d < sens.durations.size(); ++d) {
      const SensitivityCell& c = sens.cell(d, t);
      if (c.point < 0) {
        previous = -1;
        continue;
      }
      const SensitivityPoint& p = sens.points[static_cast<std::size_t>(c.point)];
      s.x.push_back(c.duration / 60.0);
      s.y.push_back(p.total_cost);
      lo = std::min(lo, p.total_cost);
      hi = std::max(hi, p.total_cost);
      if (p.suite != previous) labels[{c.duration / 60.0, p.total_cost}].insert(point_name(selection, p));
      previous = p.suite;
    }
    if (!s.x.empty())
      panel.series.push_back(std::move(s));
    else
      unmet += (unmet.empty() ? "" : ", ") + ("≤ " + shortest(sens.targets[t]) + " m");
  }
  panel.log_y = hi > 10.0 * lo;
  for (const auto& [at, names] : labels) {
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
    Label l;
    l.x = at.first;
    l.y = at.second;
    l.text = text;
    l.dx = 10;
    l.dy = -14;
    l.font_size = 9;
    panel.labels.push_back(l);
  }
  if (!unmet.empty()) {
    Label l;
    l.x = 0.97;
    l.y = 0.14;  // inside the plot area, above the axis
    l.screen = true;
    l.align = "right";
    l.text = metric_label(sens.metric) + " " + unmet + ": " + no_answer_text(sens, spec.catalog.currency) +
             " at any duration";
    panel.labels.push_back(l);
  }
  panel.x_min = sens.durations.front() / 60.0 / 1.5;
  panel.x_max = sens.durations.back() / 60.0 * 2.5;  // room for the labels on the right
  if (hi > 0) {
    panel.y_min = panel.log_y ? lo / 1.6 : 0.0;
    panel.y_max = panel.log_y ? hi * 1.6 : hi * 1.25;
  }
  fig.panels.push_back(std::move(panel));
  render(fig, stem);
}

std::string sensitivity_section(const selection::SelectionSpec& spec, const selection::SelectionResult& selection,
                                const SensitivityResult& sens, const fs::path& out_dir) {
  const std::string cur = spec.catalog.currency, metric = metric_label(sens.metric);
  std::string md = "\n## Sensitivity of the answer\n\n";
  md += "The cheapest suite whose tuned filter keeps the " + metric +
        " of the horizontal error (pooled over the validation seeds) within each bound, on the same survey flown for "
        "each duration. Every suite is tuned once, on the selection's own mission, and re-validated on each "
        "duration's missions (every resurfacing period tuned for it, with its own operations cost), so the table "
        "says what the tuned filters do when the survey is shorter or longer; it does not re-tune per duration. "
        "Suites were taken in ascending cost lower bound";
  if (sens.stop_reason == "bound")
    md +=
        std::string(
            " until the next one could not be cheaper than any cell's answer: every cell is exact for these "
            "tuned filters") +
        (std::any_of(sens.cells.begin(), sens.cells.end(), [](const SensitivityCell& c) { return c.unproven_by >= 0; })
             ? " except those marked cheapest known (below the table)"
             : "");
  else if (sens.stop_reason == "max_cost")
    md += " up to the table's cost limit of " + money(sens.max_cost) + " " + cur +
          ": a cell that says none has no suite up to that cost meeting its bound";
  else
    md += ", all of them";
  md += ". " + std::to_string(sens.considered.size()) + " suites were considered, " + std::to_string(sens.tuned_here) +
        " of them tuned for the table alone (into `sensitivity/suites/`).\n\n";

  md += "| survey |";
  for (double t : sens.targets) md += " " + metric + " ≤ " + shortest(t) + " m |";
  md += "\n|---|";
  for (std::size_t t = 0; t < sens.targets.size(); ++t) md += "---|";
  md += "\n";
  for (std::size_t d = 0; d < sens.durations.size(); ++d) {
    md += "| " + duration_text(sens.durations[d]) + " |";
    for (std::size_t t = 0; t < sens.targets.size(); ++t) {
      md += " " + cell_text(selection, sens, sens.cell(d, t), cur) + " |";
    }
    md += "\n";
  }
  md += unproven_note(selection, sens, cur);

  write_sensitivity_plot(spec, selection, sens, out_dir / "sensitivity");
  md +=
      "\n![Cheapest suite per bound against the survey duration](sensitivity.png)\n\n[SVG](sensitivity.svg). "
      "Each line is one bound; a missing point is a duration at which no suite considered meets it.\n\n";

  md += "What every suite considered reaches (" + metric +
        " in m at each duration; the bold ones meet the selection's "
        "target of " +
        shortest(spec.target.metric->max) +
        " m). All points are in [sensitivity.csv](sensitivity.csv) "
        "with the other statistics.\n\n| suite | total cost (" +
        cur + ") |";
  for (double d : sens.durations) md += " " + duration_text(d) + " |";
  md += "\n|---|---|";
  for (std::size_t d = 0; d < sens.durations.size(); ++d) md += "---|";
  md += "\n";
  for (std::size_t i = 0; i < sens.points.size(); i += sens.durations.size()) {
    const SensitivityPoint& first = sens.points[i];
    md += "| " + point_name(selection, first) + (first.converged ? "" : " (tuning did not converge)") + " | " +
          money(first.total_cost) + " |";
    for (std::size_t d = 0; d < sens.durations.size() && i + d < sens.points.size(); ++d) {
      const double v = sens.points[i + d].value;
      const std::string text = sig(v);
      md += " " + (v <= spec.target.metric->max ? "**" + text + "**" : text) + " |";
    }
    md += "\n";
  }
  return md;
}

}  // namespace navtune::report
