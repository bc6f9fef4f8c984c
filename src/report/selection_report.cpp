#include "navtune/report/selection_report.hpp"

#include "navtune/core/number_text.hpp"
#include "navtune/report/plot.hpp"
#include "navtune/report/sensitivity_report.hpp"
#include "navtune/report/tables.hpp"
#include "navtune/report/tuning_report.hpp"
#include "navtune/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

namespace navtune::report {
namespace {

namespace fs = std::filesystem;
using selection::AccuracyTarget;
using selection::kKindCount;
using selection::SelectionResult;
using selection::SelectionSpec;
using selection::SensorKind;
using selection::SensorOption;
using selection::Suite;
using selection::SuiteOutcome;
using selection::SuiteStatus;

constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_tuned(const SuiteOutcome& o) { return selection::is_tuned(o.status); }

bool tuning_limited(const SuiteOutcome& o) { return o.status == SuiteStatus::TuningLimited; }

// "1 of 2 periods", or "" for a suite tuned at one period only.
std::string unconverged_periods(const SuiteOutcome& o) {
  return o.candidates > 1 ? std::to_string(o.unconverged) + " of " + std::to_string(o.candidates) + " periods" : "";
}

// Whether a suite meets the target, for the tables: a miss says whether it is proven.
std::string meets_text(const SuiteOutcome& o) {
  switch (o.status) {
    case SuiteStatus::Feasible:
      return "yes";
    case SuiteStatus::Infeasible:
      return "no";
    case SuiteStatus::TuningLimited:
      return "no (tuning-limited)";
    case SuiteStatus::InferredInfeasible:
      return "no (inferred)";
    default:
      return "—";
  }
}

// The sentence every report section that lists tuning-limited suites refers to.
const char* kTuningLimitedMeaning =
    "**Tuning-limited**: the suite missed the target, but the tuning of a period it was judged on did not converge "
    "(no first-order criterion held at the tuned point: the optimiser stopped at a limit), so the sensors may still "
    "meet it with a longer tuning. Only a suite whose every tuning converged is called infeasible.";

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Text for a Markdown table cell: '|' escaped, line breaks flattened.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string code(const std::string& s) { return "`" + s + "`"; }

// "verified: <source>", or "estimate" (bold for prices) with its source when it names one.
std::string source_text(bool verified, const std::string& source, bool bold) {
  if (verified) return "verified: " + cell(source);
  const std::string word = bold ? "**estimate**" : "estimate";
  // Catalog sources often start with the word themselves ("estimate: ..."): say it once.
  std::string rest = source;
  if (rest.rfind("estimate", 0) == 0) {
    rest.erase(0, 8);
    while (!rest.empty() && (rest.front() == ':' || rest.front() == ' ')) rest.erase(0, 1);
  }
  return rest.empty() ? word : word + " (" + cell(rest) + ")";
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

// The bounds of the target and a suite's upper 95 % bounds against them.
struct Check {
  std::string what;  // "horizontal", "x", ...
  double value;      // upper 95 % bound (MSE), or the pooled statistic (a metric bound)
  double bound;
  std::string unit = "m²";
};

std::vector<Check> checks(const AccuracyTarget& t, const SuiteOutcome& o) {
  std::vector<Check> out;
  if (t.horizontal_mse) out.push_back({"horizontal", o.horizontal_upper, *t.horizontal_mse});
  const std::optional<double>* axes[3] = {&t.x_mse, &t.y_mse, &t.z_mse};
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (*axes[k]) out.push_back({names[k], eval::upper_bound(o.mse[static_cast<std::size_t>(k)]), **axes[k]});
  if (t.metric && o.accuracy_known)
    out.push_back(
        {eval::metric_name(t.metric->metric), eval::metric_value(o.accuracy, t.metric->metric), t.metric->max, "m"});
  return out;
}

// How far a tuned suite is from the target: the largest ratio of upper bound to bound.
double worst_ratio(const AccuracyTarget& t, const SuiteOutcome& o) {
  double worst = -kInf;
  for (const Check& c : checks(t, o))
    worst = std::max(worst, c.bound > 0 ? c.value / c.bound : (c.value > 0 ? kInf : 0.0));
  if (worst == -kInf) worst = o.horizontal_upper;  // no bound at all: rank by the horizontal bound
  return std::isnan(worst) ? kInf : worst;
}

std::string missed_by(const AccuracyTarget& t, const SuiteOutcome& o) {
  std::string out;
  for (const Check& c : checks(t, o)) {
    if (c.value <= c.bound) continue;
    if (!out.empty()) out += "; ";
    out += c.what + " " + sig(c.value) + " " + c.unit + " > " + sig(c.bound) + " " + c.unit;
    if (c.bound > 0 && std::isfinite(c.value)) out += " (" + sig(c.value / c.bound, 2) + "×)";
  }
  return out.empty() ? "misses the target" : out;
}

std::string target_text(const AccuracyTarget& t) {
  std::vector<std::string> parts;
  if (t.horizontal_mse) parts.push_back("horizontal MSE (mse_x + mse_y) ≤ " + sig(*t.horizontal_mse) + " m²");
  if (t.x_mse) parts.push_back("mse_x ≤ " + sig(*t.x_mse) + " m²");
  if (t.y_mse) parts.push_back("mse_y ≤ " + sig(*t.y_mse) + " m²");
  if (t.z_mse) parts.push_back("mse_z ≤ " + sig(*t.z_mse) + " m²");
  if (t.metric)
    parts.push_back(std::string("horizontal ") + eval::metric_name(t.metric->metric) + " ≤ " + sig(t.metric->max) +
                    " m (pooled over the validation seeds' time samples)");
  if (parts.empty()) return "none (every tuned suite meets it)";
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return out;
}

// Seeds as ranges of consecutive values in their order: "1-20", "1, 3, 7-9".
std::string seed_list(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(seeds[i]);
    if (j > i) out += (j == i + 1 ? ", " : "-") + std::to_string(seeds[j]);
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

// A path for the report: as given when relative; an absolute one relative to the working
// directory when it lies below it, else its file name (no machine paths in reports).
std::string shown_path(const fs::path& p) {
  if (p.empty()) return "(none)";
  if (p.is_relative()) return p.lexically_normal().generic_string();
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    const fs::path rel = p.lexically_normal().lexically_relative(cwd.lexically_normal());
    if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  }
  return p.filename().generic_string();
}

std::string mission_summary(const sim::ScenarioSpec& sc) {
  const sim::MissionSpec& m = sc.mission;
  std::string s = std::to_string(m.waypoints.size()) + " waypoints";
  try {
    const sim::Trajectory trajectory(m, sim::ResurfacingSpec{});
    s += ", " + sig(trajectory.path_length()) + " m of path in " + sig(trajectory.nominal_duration()) +
         " s without resurfacing";
  } catch (const std::exception&) {
    // A mission that cannot be flown is the search's error to report, not the report's.
  }
  s += ", at " + sig(m.depth) + " m depth and " + sig(m.speed) + " m/s over a seabed " + sig(m.seabed_depth) +
       " m deep" + (m.start_at_surface ? ", diving from the surface first" : "");
  if (!sc.preset.empty()) s += "; sensor noise preset " + code(sc.preset);
  s += ". A resurfacing manoeuvre ascends at " + sig(sc.resurfacing.ascent_rate) + " m/s, dwells " +
       sig(sc.resurfacing.dwell) + " s at the surface and descends at " + sig(sc.resurfacing.descent_rate) + " m/s";
  return s;
}

std::string free_groups(const std::vector<tuning::FreeGroup>& groups) {
  if (groups.empty()) return "none";
  std::string out;
  for (const auto& g : groups) {
    if (!out.empty()) out += "; ";
    out += g.kind == tuning::FreeGroup::Kind::ProcessNoise        ? "Q diagonal ("
           : g.kind == tuning::FreeGroup::Kind::InitialCovariance ? "P0 diagonal ("
           : g.kind == tuning::FreeGroup::Kind::MeasurementScale  ? "R scales ("
                                                                  : "R variances (";
    for (std::size_t i = 0; i < g.names.size(); ++i) out += (i ? ", " : "") + g.names[i];
    out +=
        ") in [" + shortest(g.lower) + ", " + shortest(g.upper) + "]" + (g.log_scale ? ", searched in log scale" : "");
  }
  return out;
}

std::string objective_text(const tuning::ObjectiveOptions& o) {
  if (o.kind == tuning::ObjectiveOptions::Kind::InnovationNll)
    return "negative log-likelihood of the innovations (no truth)";
  std::string w;
  for (std::size_t k = 0; k < o.axis_weights.size(); ++k)
    if (o.axis_weights[k] != 0.0) w += (w.empty() ? "" : ", ") + sig(o.axis_weights[k]) + " × " + eval::kPoseAxes[k];
  std::string out =
      "weighted MSE against truth on the training seeds (" + (w.empty() ? std::string("no weights") : w) + ")";
  if (o.nees_weight != 0.0) out += " plus " + sig(o.nees_weight) + " × a NEES-consistency penalty";
  return out;
}

// What every suite is called and what tells the varying kinds apart.
class Names {
 public:
  explicit Names(const SelectionResult& r) {
    for (std::size_t k = 0; k < kKindCount; ++k) {
      std::set<std::string> ids;
      for (const auto& o : r.suites)
        if (o.suite.options[k]) ids.insert(o.suite.options[k]->id);
      varying_[k] = ids.size() > 1;
    }
    for (std::size_t i = 0; i < r.suites.size(); ++i) by_id_[r.suites[i].suite.id] = static_cast<int>(i);
  }
  std::string name(const Suite& s) const {
    std::string out;
    for (int pass = 0; pass < 2 && out.empty(); ++pass)
      for (std::size_t k = 0; k < kKindCount; ++k) {
        const SensorOption* o = s.options[k];
        if (!o || o->none || (pass == 0 && !varying_[k])) continue;
        out += (out.empty() ? "" : "+") + o->id;
      }
    return out.empty() ? "none" : out;
  }
  int index_of(const std::string& id) const {
    const auto it = by_id_.find(id);
    return it == by_id_.end() ? -1 : it->second;
  }

 private:
  std::array<bool, kKindCount> varying_{};
  std::map<std::string, int> by_id_;
};

std::string option_id(const Suite& s, std::size_t k) { return s.options[k] ? s.options[k]->id : ""; }

std::string period_text(const SuiteOutcome& o) { return o.period > 0 ? sig(o.period) : "—"; }

std::string currency_of(const SelectionSpec& spec, const SelectionResult& r) {
  return r.currency.empty() ? spec.catalog.currency : r.currency;
}

// The status of a suite in words, for the table of every suite.
std::string status_words(const SelectionSpec& spec, const SelectionResult& r, const Names& names, int i) {
  const SuiteOutcome& o = r.suites[static_cast<std::size_t>(i)];
  const std::string cur = currency_of(spec, r);
  switch (o.status) {
    case SuiteStatus::Feasible:
      return std::string(i == r.chosen ? "tuned, **chosen**" : "tuned") +
             (o.converged ? "" : "; its tuning did not converge");
    case SuiteStatus::Infeasible:
      return "tuned, infeasible (its tuning converged)";
    case SuiteStatus::TuningLimited: {
      const std::string periods = unconverged_periods(o);
      return "tuned, **tuning-limited**: its tuning did not converge" + (periods.empty() ? "" : " at " + periods) +
             " (largest elasticity " + sig(o.largest_elasticity, 2) + "), so it may still meet the target";
    }
    case SuiteStatus::InferredInfeasible: {
      const int from = names.index_of(o.inferred_from);
      return "not tuned: inferred infeasible (every option at or below those of " +
             (from >= 0 ? names.name(r.suites[static_cast<std::size_t>(from)].suite) : o.inferred_from) +
             ", which misses the target)";
    }
    case SuiteStatus::Pruned:
      return "pruned: costs at least " + money(o.cost_lower_bound) + " " + cur +
             (r.chosen >= 0
                  ? ", more than the chosen suite's " + money(r.suites[static_cast<std::size_t>(r.chosen)].total_cost)
                  : std::string());
    case SuiteStatus::OverBudget:
      return "over budget: costs at least " + money(o.cost_lower_bound) + " " + cur +
             (spec.budget ? " > " + money(*spec.budget) : std::string());
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Label layout for the plot. The plot area's borders are fixed, so data positions map exactly to
// pixels of the figure; each label takes the best of candidate positions around its point, ever
// farther out (with a leader line), avoiding the labels already placed, the plot's border and,
// where it can, the points.

struct Box {
  double x0, x1, y0, y1;
  bool overlaps(const Box& b) const { return x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1; }
  bool contains(double x, double y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
};

struct Layout {
  int width = 1200, height = 800;
  double left = 0.075, right = 0.98, bottom = 0.15, top = 0.94;  // plot area, fractions of the figure
  bool log_x = false;
  double x0 = 0, x1 = 1, ly0 = 0, ly1 = 1;  // axis ranges (x in log10 when log_x; y in log10)
  double px(double x) const {
    const double f = log_x ? std::log10(x) : x;
    return width * (left + (f - x0) / (x1 - x0) * (right - left));
  }
  double py(double y) const { return height * (bottom + (std::log10(y) - ly0) / (ly1 - ly0) * (top - bottom)); }
  double data_x(double px) const {
    const double f = x0 + (px / width - left) / (right - left) * (x1 - x0);
    return log_x ? std::pow(10.0, f) : f;
  }
  double data_y(double py) const { return std::pow(10.0, ly0 + (py / height - bottom) / (top - bottom) * (ly1 - ly0)); }
  Box area() const { return {width * left, width * right, height * bottom, height * top}; }
};

// Whether the segment from (ax, ay) to (bx, by) passes through the box (sampled).
bool crosses(const Box& b, double ax, double ay, double bx, double by) {
  for (int i = 1; i < 24; ++i) {
    const double t = i / 24.0;
    if (b.contains(ax + t * (bx - ax), ay + t * (by - ay))) return true;
  }
  return false;
}

// Returns whether every label found a place clear of the other labels and inside the plot.
bool place_labels(const Layout& layout, const std::vector<std::array<double, 2>>& points,
                  const std::vector<Label>& wanted, Panel& panel, const std::optional<std::array<double, 2>>& circled) {
  bool clean = true;
  struct Direction {
    double dx, dy, step_x, step_y;
    const char* align;
  };
  // Below-left first: no point lies below and left of a point of the front (it would dominate it).
  static const Direction directions[] = {
      {-8, -10, -6, -13, "right"}, {8, -10, 6, -13, "left"}, {0, -16, 0, -13, "center"}, {-10, 0, -22, 0, "right"},
      {-8, 10, -6, 13, "right"},   {8, 10, 6, 13, "left"},   {0, 16, 0, 13, "center"},   {10, 0, 22, 0, "left"}};
  constexpr int kLevels = 9;
  const Box area = layout.area();
  std::vector<Box> markers;
  for (const auto& p : points) {
    const double x = layout.px(p[0]), y = layout.py(p[1]);
    markers.push_back({x - 5, x + 5, y - 5, y + 5});
  }
  if (circled) {
    const double x = layout.px((*circled)[0]), y = layout.py((*circled)[1]);
    markers.push_back({x - 13, x + 13, y - 13, y + 13});
  }
  std::vector<Box> placed;
  std::vector<std::array<double, 4>> leaders;  // pixels
  for (Label l : wanted) {
    const double x = layout.px(l.x), y = layout.py(l.y);
    const double w = static_cast<double>(l.text.size()) * (l.bold ? 7.9 : 7.2) * l.font_size / 9.0;
    const double h = 14.0 * l.font_size / 9.0;
    double best = kInf, best_ax = x, best_ay = y;
    Box best_box{};
    Direction best_dir = directions[0];
    for (int level = 0; level < kLevels; ++level) {
      for (const Direction& d : directions) {
        const double ax = x + d.dx + level * d.step_x, ay = y + d.dy + level * d.step_y;
        const std::string align = d.align;
        const Box b{align == "right"    ? ax - w
                    : align == "center" ? ax - w / 2
                                        : ax,
                    align == "right"    ? ax
                    : align == "center" ? ax + w / 2
                                        : ax + w,
                    ay - h / 2, ay + h / 2};
        double score = 0.05 * std::hypot(ax - x, ay - y);
        if (b.x0 < area.x0 + 2 || b.x1 > area.x1 - 2 || b.y0 < area.y0 + 2 || b.y1 > area.y1 - 2) score += 1000;
        for (const Box& p : placed)
          if (p.overlaps(b)) score += 1000;
        for (const auto& s : leaders)
          if (crosses(b, s[0], s[1], s[2], s[3])) score += 20;
        for (const Box& m : markers)
          if (m.overlaps(b)) score += 6;
        if (level > 0) {
          for (const Box& p : placed)
            if (crosses(p, x, y, ax, ay)) score += 20;
        }
        if (score < best) {
          best = score;
          best_box = b;
          best_dir = d;
          best_ax = ax;
          best_ay = ay;
        }
      }
    }
    if (best >= 1000) clean = false;
    placed.push_back(best_box);
    l.dx = best_ax - x;
    l.dy = best_ay - y;
    l.align = best_dir.align;
    if (std::hypot(l.dx, l.dy) > 24) {
      // A leader from the point to the label's near edge.
      const double ex = std::clamp(x, best_box.x0, best_box.x1), ey = std::clamp(y, best_box.y0, best_box.y1);
      leaders.push_back({x, y, ex, ey});
      Segment g;
      g.x0 = l.x;
      g.y0 = l.y;
      g.x1 = layout.data_x(ex);
      g.y1 = layout.data_y(ey);
      g.style = "lw 1 lc rgb \"#a0a0a0\"";
      panel.segments.push_back(g);
    }
    panel.labels.push_back(l);
  }
  return clean;
}

}  // namespace

std::string suite_short_name(const SelectionResult& result, const Suite& suite) { return Names(result).name(suite); }

std::string selection_csv(const SelectionSpec& spec, const SelectionResult& result) {
  const bool metrics = spec.target.metric.has_value();
  std::string out = "id";
  for (const char* k : selection::kKindNames) out += std::string(",") + k;
  out +=
      ",hardware_cost,operations_cost,total_cost,cost_lower_bound,period,mse_x,ci95_x,mse_y,ci95_y,mse_z,ci95_z,"
      "horizontal_mse,ci95_horizontal,horizontal_upper95,";
  if (metrics) out += "drms2,cep50,cep95,max_error,final_error,";
  out +=
      "status,meets_target,pareto,chosen,optimizer_status,converged,unconverged,largest_elasticity,criterion,"
      "candidates,evaluations,directory\n";
  const std::set<int> pareto(result.pareto.begin(), result.pareto.end());
  for (std::size_t i = 0; i < result.suites.size(); ++i) {
    const SuiteOutcome& o = result.suites[i];
    const bool tuned = is_tuned(o);
    out += csv_field(o.suite.id);
    for (std::size_t k = 0; k < kKindCount; ++k) out += "," + csv_field(option_id(o.suite, k));
    out += "," + shortest(o.suite.hardware_cost);
    out += "," + (tuned ? shortest(o.operations_cost) : "");
    out += "," + (tuned ? shortest(o.total_cost) : "");
    out += "," + shortest(o.cost_lower_bound);
    out += "," + (tuned && o.period > 0 ? shortest(o.period) : "");
    for (const auto& m : o.mse) out += "," + (tuned ? shortest(m.mean) + "," + shortest(m.half_width) : ",");
    out += "," + (tuned ? shortest(o.horizontal.mean) + "," + shortest(o.horizontal.half_width) + "," +
                              shortest(o.horizontal_upper)
                        : std::string(",,"));
    if (metrics) {
      const eval::HorizontalAccuracy& a = o.accuracy;
      for (double v : {a.drms2, a.cep50, a.cep95, a.max, a.final})
        out += "," + (tuned && o.accuracy_known ? shortest(v) : std::string());
    }
    out += "," + csv_field(selection::status_name(o.status));
    out += "," + (tuned ? yes_no(o.status == SuiteStatus::Feasible) : "");
    out += "," + yes_no(pareto.count(static_cast<int>(i)) > 0);
    out += "," + yes_no(static_cast<int>(i) == result.chosen);
    out += "," + (tuned ? csv_field(o.optimizer_status) : "");
    out += "," + (tuned ? yes_no(o.converged) : "");
    out += "," + (tuned ? std::to_string(o.unconverged) : "");
    out += "," + (tuned ? shortest(o.largest_elasticity) : "");
    out += "," + (tuned ? csv_field(o.criterion) : "");
    out += "," + (tuned ? std::to_string(o.candidates) : "");
    out += "," + (tuned ? std::to_string(o.evaluations) : "");
    out += "," + (tuned ? csv_field(o.directory) : "");
    out += "\n";
  }
  return out;
}

namespace {

// The Pareto plot: every tuned suite at its total cost and horizontal MSE (log axis), the front's
// staircase, the chosen suite circled, the target line, and labels on the front (names where they
// fit, else numbers listed beside the plot).
class ParetoPlot {
 public:
  ParetoPlot(const SelectionSpec& spec, const SelectionResult& result)
      : spec_(spec),
        result_(result),
        names_(result),
        metric_(spec.target.metric),
        has_target_(metric_ || (spec.target.horizontal_mse && *spec.target.horizontal_mse > 0 &&
                                std::isfinite(*spec.target.horizontal_mse))),
        target_(metric_       ? metric_->max
                : has_target_ ? *spec.target.horizontal_mse
                              : 1.0) {
    for (int i = 0; i < static_cast<int>(result.suites.size()); ++i)
      if (plottable(i)) shown_.push_back(i);
    for (std::size_t j = 0; j < result.pareto.size(); ++j)
      if (plottable(result.pareto[j])) front_.push_back({result.pareto[j], static_cast<int>(j) + 1});
  }

  void write(const fs::path& stem) {
    Figure fig;
    fig.title = "Sensor suites: cost versus accuracy (" + result_.name + ")";
    fig.width = 1200;
    fig.height = 800;
    layout_.width = fig.width;
    layout_.height = fig.height;
    Panel base = base_panel();
    if (shown_.empty()) {
      fig.panels = {empty_panel(base)};
      render(fig, stem);
      return;
    }
    fit_axes(base);
    std::vector<std::array<double, 2>> points = add_series(base);
    std::optional<std::array<double, 2>> circled;
    if (plottable(result_.chosen))
      circled = std::array<double, 2>{at(result_.chosen).total_cost, y(at(result_.chosen))};
    Panel p = base;
    if (!place_labels(layout_, points, labels(false), p, circled)) {
      p = base;
      layout_.right = 0.72;
      p.margin_right = layout_.right;
      place_labels(layout_, points, labels(true), p, circled);
      add_numbered_list(p, fig.height);
    }
    fig.panels = {p};
    render(fig, stem);
  }

 private:
  struct FrontPoint {
    int index;
    int number;  // 1-based position in result.pareto
  };

  const SuiteOutcome& at(int i) const { return result_.suites[static_cast<std::size_t>(i)]; }
  double y(const SuiteOutcome& o) const { return selection::accuracy_measure(spec_, o); }

  bool plottable(int i) const {
    if (i < 0 || i >= static_cast<int>(result_.suites.size())) return false;
    const SuiteOutcome& o = at(i);
    return is_tuned(o) && std::isfinite(o.total_cost) && std::isfinite(y(o)) && y(o) > 0;
  }

  // Axis titles, the key, the target line and the margins.
  Panel base_panel() const {
    Panel base;
    base.xlabel = "total cost, hardware + operations (" + currency_of(spec_, result_) + ")";
    base.ylabel =
        metric_ ? std::string("horizontal ") + eval::metric_name(metric_->metric) + ", pooled over validation seeds (m)"
                : "horizontal MSE mse_x + mse_y, mean over validation seeds (m²)";
    base.log_y = true;
    base.key = "below center horizontal box";
    if (has_target_)
      base.lines.push_back(
          {target_,
           metric_ ? "target: " + std::string(eval::metric_name(metric_->metric)) + " ≤ " + sig(target_) + " m"
                   : "target: upper 95 % bound ≤ " + sig(target_) + " m²",
           "lines dt 2 lw 2 lc rgb \"black\""});
    base.margin_left = layout_.left;
    base.margin_right = layout_.right;
    base.margin_bottom = layout_.bottom;
    base.margin_top = layout_.top;
    return base;
  }

  Panel empty_panel(Panel base) const {
    base.x_min = 0;
    base.x_max = 1;
    base.y_min = target_ / 10;
    base.y_max = target_ * 10;
    Label none;
    none.x = 0.5;
    none.y = target_ * 3;
    none.text = "no tuned suite to show";
    none.align = "center";
    none.font_size = 12;
    base.labels.push_back(none);
    return base;
  }

  // Axis ranges over the suites shown (and the target), with room on the left for the labels of
  // the cheapest suites; a log cost axis when the costs span more than a factor of 50.
  void fit_axes(Panel& base) {
    double cmin = kInf, cmax = -kInf, ymin = kInf, ymax = -kInf;
    for (int i : shown_) {
      cmin = std::min(cmin, at(i).total_cost);
      cmax = std::max(cmax, at(i).total_cost);
      ymin = std::min(ymin, y(at(i)));
      ymax = std::max(ymax, y(at(i)));
    }
    if (has_target_) {
      ymin = std::min(ymin, target_);
      ymax = std::max(ymax, target_);
    }
    layout_.log_x = cmin > 0 && cmax / cmin > 50;
    double f0 = layout_.log_x ? std::log10(cmin) : cmin, f1 = layout_.log_x ? std::log10(cmax) : cmax;
    if (f1 - f0 <= 0) {
      const double pad = layout_.log_x ? 0.5 : std::max(1.0, std::abs(f0) * 0.5);
      f0 -= pad;
      f1 += pad;
    }
    const double span = f1 - f0;
    f0 -= 0.12 * span;
    f1 += 0.06 * span;
    if (!layout_.log_x && cmin >= 0) f0 = std::max(f0, 0.0);
    double l0 = std::log10(ymin), l1 = std::log10(ymax);
    if (l1 - l0 <= 0) {
      l0 -= 0.5;
      l1 += 0.5;
    }
    const double lspan = l1 - l0;
    l0 -= 0.08 * lspan;
    l1 += 0.08 * lspan;
    layout_.x0 = f0;
    layout_.x1 = f1;
    layout_.ly0 = l0;
    layout_.ly1 = l1;
    base.log_x = layout_.log_x;
    base.x_min = layout_.log_x ? std::pow(10.0, f0) : f0;
    base.x_max = layout_.log_x ? std::pow(10.0, f1) : f1;
    base.y_min = std::pow(10.0, l0);
    base.y_max = std::pow(10.0, l1);
  }

  // The points: feasible, infeasible, tuning-limited, the front's staircase and the chosen suite
  // circled; returns every point's position (the labels avoid them).
  std::vector<std::array<double, 2>> add_series(Panel& base) const {
    Series feasible{"tuned, meets the target", {}, {}, "points pt 7 ps 1.1 lc rgb \"#1f77b4\""};
    Series infeasible{"tuned, misses the target", {}, {}, "points pt 6 ps 1.1 lc rgb \"#7f7f7f\""};
    Series limited{"tuned, misses it, tuning-limited", {}, {}, "points pt 8 ps 1.3 lc rgb \"#ff7f0e\""};
    std::vector<std::array<double, 2>> points;
    for (int i : shown_) {
      Series& s = at(i).status == SuiteStatus::Feasible ? feasible : tuning_limited(at(i)) ? limited : infeasible;
      s.x.push_back(at(i).total_cost);
      s.y.push_back(y(at(i)));
      points.push_back({at(i).total_cost, y(at(i))});
    }
    Series line{"Pareto front", {}, {}, "steps lw 2 lc rgb \"#2ca02c\""};
    for (const FrontPoint& fp : front_) {
      line.x.push_back(at(fp.index).total_cost);
      line.y.push_back(y(at(fp.index)));
    }
    if (!feasible.x.empty()) base.series.push_back(feasible);
    if (!infeasible.x.empty()) base.series.push_back(infeasible);
    if (!limited.x.empty()) base.series.push_back(limited);
    if (!line.x.empty()) base.series.push_back(line);
    if (plottable(result_.chosen))
      base.series.push_back({"chosen: " + names_.name(at(result_.chosen).suite),
                             {at(result_.chosen).total_cost},
                             {y(at(result_.chosen))},
                             "points pt 6 ps 2.8 lw 2 lc rgb \"#d62728\""});
    return points;
  }

  // Labels on the front (and on the chosen suite), the chosen one first so that it gets its
  // preferred place: the suites' names, or their numbers in the front.
  std::vector<Label> labels(bool numbers) const {
    std::vector<Label> out;
    auto add = [&](int index, int number) {
      Label l;
      l.x = at(index).total_cost;
      l.y = y(at(index));
      l.text = numbers ? std::to_string(number) : names_.name(at(index).suite);
      l.bold = index == result_.chosen;
      l.color = l.bold ? "#d62728" : "black";
      if (l.bold)
        out.insert(out.begin(), l);
      else
        out.push_back(l);
    };
    bool chosen_on_front = false;
    for (const FrontPoint& fp : front_) {
      add(fp.index, fp.number);
      chosen_on_front = chosen_on_front || fp.index == result_.chosen;
    }
    const bool chosen_shown = plottable(result_.chosen);
    if (chosen_shown && !chosen_on_front) add(result_.chosen, 0);
    if (numbers && chosen_shown && !chosen_on_front) out.front().text = "*";
    return out;
  }

  // The numbered suites of the front, listed beside the plot.
  void add_numbered_list(Panel& p, int height) const {
    const int font = front_.size() > 44 ? 7 : 9;
    const double step = (font == 7 ? 11.0 : 14.0) / height;
    double y = layout_.top;
    Label head;
    head.screen = true;
    head.x = layout_.right + 0.015;
    head.y = y;
    head.text = "Pareto front (cost ascending):";
    head.bold = true;
    head.font_size = font;
    p.labels.push_back(head);
    for (const FrontPoint& fp : front_) {
      y -= step;
      if (y < layout_.bottom) break;
      Label l = head;
      l.y = y;
      l.bold = fp.index == result_.chosen;
      l.color = l.bold ? "#d62728" : "black";
      l.text = std::to_string(fp.number) + "  " + names_.name(at(fp.index).suite) + (l.bold ? " (chosen)" : "");
      p.labels.push_back(l);
    }
  }

  const SelectionSpec& spec_;
  const SelectionResult& result_;
  const Names names_;
  const std::optional<eval::AccuracyBound> metric_;
  const bool has_target_;
  const double target_;
  Layout layout_;
  std::vector<int> shown_;
  std::vector<FrontPoint> front_;
};

}  // namespace

void write_pareto_plot(const SelectionSpec& spec, const SelectionResult& result, const fs::path& stem) {
  ParetoPlot(spec, result).write(stem);
}

namespace {

// The selection report, one member function per section.
class SelectionReport {
 public:
  SelectionReport(const SelectionSpec& spec, const SelectionResult& result, const eval::Consistency* chosen_consistency)
      : spec(spec),
        result(result),
        chosen_consistency(chosen_consistency),
        names(result),
        cur(currency_of(spec, result)),
        count(static_cast<int>(result.suites.size())),
        horizontal_line(spec.target.horizontal_mse && std::isfinite(*spec.target.horizontal_mse) &&
                        *spec.target.horizontal_mse > 0),
        validation(spec.validation_seeds.size()) {}

  std::string markdown(const fs::path& out_dir, const selection::SensitivityResult* sensitivity) const {
    std::string md = "# Sensor-suite selection: " + result.name + "\n\n";
    md +=
        "The cheapest combination of sensors from the catalog whose tuned filter meets the accuracy target, and the "
        "trade-off between cost and accuracy over every suite. Inputs hash " +
        code(result.input_hash) + ".\n";
    return md + searched() + answer() + plot(out_dir) + pareto_front() +
           (sensitivity ? sensitivity_section(spec, result, *sensitivity, out_dir) : std::string()) + every_suite() +
           counts() + catalog() + files();
  }

 private:
  const SuiteOutcome& at(int i) const { return result.suites[static_cast<std::size_t>(i)]; }

  // What was searched: the study, scenario, catalog, target, budget, cost model, tuning and search.
  std::string searched() const {
    std::string md;
    md += "\n## What was searched\n\n";
    md += "- **Selection study:** " + code(shown_path(spec.file)) + ".\n";
    md += "- **Scenario:** " + code(spec.scenario.name) + ": " + mission_summary(spec.scenario) + ".\n";
    md += "- **Catalog:** " + code(shown_path(spec.catalog.file)) + ", " + std::to_string(spec.catalog.options.size()) +
          " options (see [the catalog](#catalog) below); prices in " + cur + ".\n";
    const bool mse_bound = spec.target.horizontal_mse || spec.target.x_mse || spec.target.y_mse || spec.target.z_mse;
    md += "- **Target:** " + target_text(spec.target) + ", met when " +
          (mse_bound ? "the upper bound of the 95 % confidence interval of the mean (Student t) over the " +
                           std::to_string(validation) + " held-out validation seeds is at or below every MSE bound" +
                           (spec.target.metric ? std::string(" and ") : std::string())
                     : std::string()) +
          (spec.target.metric
               ? "the " + std::string(eval::metric_name(spec.target.metric->metric)) +
                     " of the horizontal error, pooled over every time sample of the " + std::to_string(validation) +
                     " held-out validation seeds (no confidence interval), is at or below its bound"
               : std::string()) +
          ".\n";
    if (!spec.excluded.empty()) {
      std::string ids;
      for (const std::string& id : spec.excluded) ids += (ids.empty() ? "" : ", ") + code(id);
      md += "- **Left out of this selection:** " + ids + " (see the selection study for why).\n";
    }
    md += "- **Budget:** " +
          (spec.budget ? money(*spec.budget) + " " + cur + " total cost; dearer suites are not evaluated"
                       : std::string("none")) +
          ".\n";
    std::string required;
    for (SensorKind k : spec.required)
      required += (required.empty() ? "" : ", ") + std::string(selection::kind_name(k));
    md += "- **Required kinds:** " + (required.empty() ? std::string("none") : required) +
          " (every other kind may also be left out).\n";
    md += "- **Cost:** hardware (the options' prices) plus operations: the mission time each surface fix costs, " +
          std::string("at ") + money(spec.catalog.operations.cost_per_hour) + " " + cur + " per hour" +
          (spec.catalog.operations.source.empty() ? "" : " (" + spec.catalog.operations.source + ")") + " over " +
          sig(spec.catalog.operations.planned_hours) +
          " planned mission hours, plus a surface option's own hourly cost over those hours. A shorter resurfacing "
          "period is therefore dearer.\n";
    md +=
        "- **Tuning of every suite:** free parameters " + free_groups(spec.free) +
        "; objective: " + objective_text(spec.objective) + "; optimiser " + code(spec.optimizer.optimizer) +
        " (at most " + std::to_string(spec.optimizer.max_iterations) + " iterations and " +
        std::to_string(spec.optimizer.max_evaluations) + " evaluations, relative tolerance " +
        shortest(spec.optimizer.relative_tolerance) +
        (spec.optimizer.max_seconds > 0 ? ", at most " + shortest(spec.optimizer.max_seconds) + " s" : std::string()) +
        "); " + std::to_string(spec.training_seeds.size()) + " training seeds (" + seed_list(spec.training_seeds) +
        "), " + std::to_string(validation) + " validation seeds (" + seed_list(spec.validation_seeds) + ").\n";
    md += "- **Resurfacing period** (suites with a surface fix): the longest period in [" +
          shortest(spec.period.lower) + ", " + shortest(spec.period.upper) +
          "] s whose tuned filter meets the target (method " + code(spec.period.method) + ", tolerance " +
          shortest(spec.period.tolerance) + " s, at most " + std::to_string(spec.period.max_candidates) +
          " periods tuned, each tuned on its own).\n";
    md +=
        "- **Search:** " + std::to_string(count) + " suites (one option per kind). " +
        (spec.prune ? "Suites whose cost lower bound exceeds the cheapest feasible total found are pruned: they cannot "
                      "be the answer."
                    : "No pruning: every suite within the budget is tuned.") +
        (spec.monotone_shortcut ? " Monotonicity shortcut on: a suite whose options are all graded at or below those "
                                  "of a tuned infeasible suite is inferred infeasible without tuning (an assumption)."
                                : "") +
        "\n";
    md +=
        "- **Verdicts:** a tuned suite is feasible when it meets the target on the held-out seeds; one that misses "
        "it is infeasible only when the tuning of every period it was judged on converged (a first-order criterion "
        "held at the tuned point), and tuning-limited otherwise (the sensors may still meet it).\n";
    return md;
  }

  // The chosen suite and why it wins, or, with no feasible suite, the most accurate ones.
  std::string answer() const {
    if (result.chosen < 0) return "\n## The answer\n\n" + no_feasible_suite();
    return "\n## The answer\n\n" + chosen_suite(at(result.chosen)) + cheaper_suites(at(result.chosen));
  }

  // The chosen suite: its parts and prices, its validation MSE, the optimiser, its files.
  std::string chosen_suite(const SuiteOutcome& c) const {
    std::string md;
    md += "**" + names.name(c.suite) + "** (" + code(c.suite.id) + ") is the cheapest suite " +
          (cheaper_limited(c) > 0 ? "found to meet" : "that meets") + " the target: " + money(c.total_cost) + " " +
          cur + " in total, " + money(c.suite.hardware_cost) + " " + cur + " of hardware and " +
          money(c.operations_cost) + " " + cur + " of operations" +
          (c.period > 0 ? " (resurfacing every " + sig(c.period) + " s)" : std::string()) + ".\n\n";
    md += "| kind | option | device | price (" + cur + ") | price source |\n|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < kKindCount; ++k) {
      const SensorOption* o = c.suite.options[k];
      if (!o) continue;
      md += "| " + std::string(selection::kKindNames[k]) + " | " + cell(o->id) + " | " +
            (o->none ? std::string("—") : cell(o->label)) + " | " + money(o->price.amount) + " | " +
            (o->none ? std::string("—") : source_text(o->price.verified, o->price.source, true)) + " |\n";
    }
    md += "\nValidation MSE of its tuned filter (mean ± 95 % CI half-width over " + std::to_string(validation) +
          " seeds):\n\n| quantity | mean ± CI (m²) | upper 95 % bound (m²) | target (m²) |\n|---|---|---|---|\n";
    const std::optional<double> axis_targets[3] = {spec.target.x_mse, spec.target.y_mse, spec.target.z_mse};
    for (std::size_t k = 0; k < 3; ++k)
      md += "| mse_" + std::string(eval::kPoseAxes[k]) + " | " + mean_pm(c.mse[k]) + " | " +
            sig(eval::upper_bound(c.mse[k])) + " | " +
            (axis_targets[k] ? "≤ " + sig(*axis_targets[k]) : std::string("—")) + " |\n";
    md += "| horizontal (mse_x + mse_y) | " + mean_pm(c.horizontal) + " | " + sig(c.horizontal_upper) + " | " +
          (spec.target.horizontal_mse ? "≤ " + sig(*spec.target.horizontal_mse) : std::string("—")) + " |\n";
    if (spec.target.metric && c.accuracy_known) md += accuracy_table(c);  // recorded only then (outcomes.csv)
    md += "\nOptimiser: " + c.optimizer_status + "; " + std::to_string(c.candidates) +
          (c.candidates == 1 ? " period" : " periods") + " tuned, " + std::to_string(c.evaluations) +
          " objective evaluations. Files: [tuned parameters](" +
          (c.directory.empty() ? "suites/" + c.suite.id : c.directory) + "/tuned.yaml), [robot_localization export](" +
          (c.directory.empty() ? "suites/" + c.suite.id : c.directory) + "/ekf.yaml), [tuning report](" +
          (c.directory.empty() ? "suites/" + c.suite.id : c.directory) + "/report.md).\n\n";
    return md + convergence_text(c) + consistency_text();
  }

  // How consistent the chosen suite's tuned filter is (from its tuned.yaml), when known.
  std::string consistency_text() const {
    if (!chosen_consistency)
      return "\nIts consistency was not recorded (a tuned.yaml written before navtune recorded it).\n";
    return consistency_section(*chosen_consistency, "the validation seeds, the chosen suite's tuned filter");
  }

  // Whether the chosen suite's tuning converged, by which criterion, and what follows if not.
  std::string convergence_text(const SuiteOutcome& c) const {
    const std::string elasticity = "; largest remaining elasticity |d log J / d log θ| of a parameter free to move: " +
                                   sig(c.largest_elasticity, 3);
    if (c.converged)
      return "Its tuning **converged**" + std::string(c.candidates > 1 ? " at every period tuned" : "") + ", by " +
             c.criterion + elasticity + ".\n";
    const std::string periods = unconverged_periods(c);
    return "Its tuning **did not converge**" + (periods.empty() ? "" : " at " + periods) +
           (c.criterion.empty()
                ? std::string(" (no first-order criterion held at the tuned point; the run's end is the "
                              "optimiser's status above)")
                : " (the reported period's converged, by " + c.criterion + ")") +
           elasticity +
           ". It met the target on the held-out seeds all the same, so the verdict stands; a longer tuning might make "
           "it more accurate" +
           (c.candidates > 1 ? " or let it resurface less often" : "") + ".\n";
  }

  // Tuned suites cheaper than `c` whose miss is not proven (their tuning did not converge).
  int cheaper_limited(const SuiteOutcome& c) const {
    int n = 0;
    for (const SuiteOutcome& o : result.suites) n += tuning_limited(o) && o.total_cost < c.total_cost ? 1 : 0;
    return n;
  }

  // The horizontal error statistics of a tuned suite, pooled over the validation seeds.
  std::string accuracy_table(const SuiteOutcome& c) const {
    std::string md = "\nHorizontal error of its tuned filter, pooled over every time sample of the " +
                     std::to_string(validation) +
                     " validation seeds:\n\n| statistic | value (m) | target (m) |\n|---|---|---|\n";
    for (const eval::AccuracyMetric m :
         {eval::AccuracyMetric::Drms2, eval::AccuracyMetric::Cep50, eval::AccuracyMetric::Cep95,
          eval::AccuracyMetric::Max, eval::AccuracyMetric::Final}) {
      const bool bound = spec.target.metric && spec.target.metric->metric == m;
      md += "| " + std::string(eval::metric_name(m)) + " | " + sig(eval::metric_value(c.accuracy, m)) + " | " +
            (bound ? "≤ " + sig(spec.target.metric->max) : std::string("—")) + " |\n";
    }
    return md;
  }

  // Why it wins: every cheaper suite misses the target, and by how much.
  std::string cheaper_suites(const SuiteOutcome& c) const {
    std::string md;
    std::vector<int> cheaper;
    for (int i = 0; i < count; ++i) {
      if (i == result.chosen) continue;
      const SuiteOutcome& o = at(i);
      const double cost = is_tuned(o) ? o.total_cost : o.cost_lower_bound;
      if ((is_tuned(o) || o.status == SuiteStatus::InferredInfeasible) && cost < c.total_cost) cheaper.push_back(i);
    }
    std::stable_sort(cheaper.begin(), cheaper.end(), [&](int a, int b) {
      const double ca = is_tuned(at(a)) ? at(a).total_cost : at(a).cost_lower_bound;
      const double cb = is_tuned(at(b)) ? at(b).total_cost : at(b).cost_lower_bound;
      return ca > cb;
    });
    int tuned_cheaper = 0, inferred_cheaper = 0;
    for (int i : cheaper) (is_tuned(at(i)) ? tuned_cheaper : inferred_cheaper)++;
    const int limited = cheaper_limited(c);
    md += "\n**Why:** it meets the target, and every cheaper suite misses it: " + std::to_string(cheaper.size()) +
          (cheaper.size() == 1 ? " suite costs" : " suites cost") + " less (" + std::to_string(tuned_cheaper) +
          " tuned and missing the target" +
          (limited > 0 ? ", " + std::to_string(limited) + " of them tuning-limited" : std::string()) + ", " +
          std::to_string(inferred_cheaper) + " inferred infeasible)";
    if (result.pruned > 0)
      md += "; the " + std::to_string(result.pruned) +
            (result.pruned == 1 ? " pruned suite costs" : " pruned suites cost") + " more than it at any period, so " +
            (result.pruned == 1 ? "it was" : "they were") + " not tuned";
    md += ".";
    if (limited > 0)
      md += " **" +
            (limited == 1 ? std::string("One cheaper suite is tuning-limited**: its tuning did not converge, so it may")
                          : std::to_string(limited) +
                                " cheaper suites are tuning-limited**: their tuning did not converge, so they may") +
            " still meet the target for less (a longer tuning would tell); the answer is the cheapest suite found, not "
            "proven the cheapest.";
    if (!cheaper.empty()) {
      const bool metrics = spec.target.metric.has_value();
      md += std::string(" The cheaper ones") + (cheaper.size() > 8 ? ", nearest first" : "") +
            (metrics ? " (horizontal error statistics pooled over the validation seeds, m)" : "") +
            ":\n\n| suite | total cost (" + cur + ") |" + (metrics ? " 2DRMS | CEP50 | CEP95 | max | final |" : "") +
            " what it missed by |\n|---|---|" + (metrics ? "---|---|---|---|---|" : "") + "---|\n";
      for (std::size_t j = 0; j < cheaper.size() && j < 8; ++j) {
        const SuiteOutcome& o = at(cheaper[j]);
        md += "| " + cell(names.name(o.suite)) + " | " +
              (is_tuned(o) ? money(o.total_cost) : "≥ " + money(o.cost_lower_bound)) + " |";
        if (metrics) {
          const eval::HorizontalAccuracy& a = o.accuracy;
          for (double v : {a.drms2, a.cep50, a.cep95, a.max, a.final})
            md += " " + (is_tuned(o) && o.accuracy_known ? sig(v) : std::string("—")) + " |";
        }
        md += " " + (is_tuned(o) ? missed_by(spec.target, o) : std::string("inferred infeasible, not tuned")) +
              (tuning_limited(o) ? ", tuning-limited" : "") + " |\n";
      }
    } else {
      md += "\n";
    }
    return md;
  }

  // No suite meets the target: the most accurate tuned ones and what they missed by.
  std::string no_feasible_suite() const {
    std::string md;
    md += "**No suite meets the target.** ";
    int tuned = 0;
    for (const auto& o : result.suites) tuned += is_tuned(o) ? 1 : 0;
    md += "Of " + std::to_string(count) + " suites, " + std::to_string(tuned) +
          (tuned == 1 ? " was tuned and misses it" : " were tuned and all miss it");
    if (result.tuning_limited > 0)
      md += " (" + std::to_string(result.tuning_limited) +
            " of them tuning-limited: their tuning did not converge, "
            "so these sensors may still meet it)";
    if (result.inferred > 0)
      md += ", " + std::to_string(result.inferred) + (result.inferred == 1 ? " was" : " were") + " inferred infeasible";
    if (result.over_budget > 0)
      md += ", and " + std::to_string(result.over_budget) +
            (result.over_budget == 1 ? " suite is over the budget and was not evaluated"
                                     : " suites are over the budget and were not evaluated") +
            " (a larger budget may admit a feasible suite)";
    md += ".";
    std::vector<int> best;
    for (int i = 0; i < count; ++i)
      if (is_tuned(at(i))) best.push_back(i);
    std::stable_sort(best.begin(), best.end(), [&](int a, int b) {
      const double ra = worst_ratio(spec.target, at(a)), rb = worst_ratio(spec.target, at(b));
      return ra != rb ? ra < rb : at(a).total_cost < at(b).total_cost;
    });
    if (!best.empty()) {
      md += " The most accurate tuned suites:\n\n| suite | total cost (" + cur +
            ") | mse_x (m²) | mse_y (m²) | horizontal upper 95 % (m²) | period (s) | what it missed by |\n"
            "|---|---|---|---|---|---|---|\n";
      for (std::size_t j = 0; j < best.size() && j < 5; ++j) {
        const SuiteOutcome& o = at(best[j]);
        md += "| " + cell(names.name(o.suite)) + " | " + money(o.total_cost) + " | " + mean_pm(o.mse[0]) + " | " +
              mean_pm(o.mse[1]) + " | " + sig(o.horizontal_upper) + " | " + period_text(o) + " | " +
              missed_by(spec.target, o) + (tuning_limited(o) ? ", tuning-limited" : "") + " |\n";
      }
      if (result.tuning_limited > 0) md += "\n" + std::string(kTuningLimitedMeaning) + "\n";
    } else {
      md += "\n";
    }
    return md;
  }

  // The Pareto plot (written beside the report) and how to read it.
  std::string plot(const fs::path& out_dir) const {
    std::string md;
    write_pareto_plot(spec, result, out_dir / "pareto");
    const std::string measure = spec.target.metric
                                    ? "horizontal " + std::string(eval::metric_name(spec.target.metric->metric))
                                    : std::string("horizontal MSE");
    md += "\n## Cost versus accuracy\n\n![Total cost versus " + measure + " of every tuned suite](pareto.png)\n\n";
    md += "[SVG](pareto.svg). Each point is a tuned suite at its total cost and the " +
          (spec.target.metric ? measure + " of its tuned filter, pooled over the validation seeds (log axis)"
                              : "mean horizontal MSE of its tuned filter on the validation seeds (log axis)") +
          "; filled points meet the target" +
          (spec.target.horizontal_mse || spec.target.x_mse || spec.target.y_mse || spec.target.z_mse
               ? " (an MSE bound is judged on the upper 95 % bound, so a mean below the line can still miss it)"
               : "") +
          ", open circles miss it with converged tunings (infeasible)" +
          (result.tuning_limited > 0
               ? std::string(", orange triangles miss it with a tuning that did not converge (tuning-limited: the "
                             "sensors may still meet it)")
               : std::string()) +
          ". The staircase joins the Pareto front (no other tuned suite is both cheaper and more accurate), whose "
          "points are labelled";
    md += result.chosen >= 0 ? "; the chosen suite is circled in red." : ".";
    md += spec.target.metric ? " The dashed line is the target's bound."
          : horizontal_line  ? " The dashed line is the horizontal target."
                            : " The target has no horizontal bound (per-axis bounds only), so no target line is drawn.";
    if (spec.prune && result.pruned > 0)
      md += " Pruned suites were not tuned, so the front is complete only up to the chosen suite's cost.";
    md += "\n";
    return md;
  }

  // The Pareto front as a table.
  std::string pareto_front() const {
    std::string md;
    md += "\n## Pareto front\n\n";
    if (result.pareto.empty()) {
      md += "No suite was tuned.\n";
    } else {
      md +=
          "In ascending cost; # is the number of the point in the plot where names do not fit there.\n\n"
          "| # | suite | hardware (" +
          cur + ") | operations (" + cur + ") | total (" + cur + ") | horizontal MSE (m²) | upper 95 % (m²) |" +
          (spec.target.metric ? " " + std::string(eval::metric_name(spec.target.metric->metric)) + " (m) |"
                              : std::string()) +
          " period (s) | meets target |\n|---|---|---|---|---|---|---|" + (spec.target.metric ? "---|" : "") +
          "---|---|\n";
      for (std::size_t j = 0; j < result.pareto.size(); ++j) {
        const int i = result.pareto[j];
        if (i < 0 || i >= count) continue;
        const SuiteOutcome& o = at(i);
        const std::string name = cell(names.name(o.suite));
        md += "| " + std::to_string(j + 1) + " | " + (i == result.chosen ? "**" + name + "** (chosen)" : name) + " | " +
              money(o.suite.hardware_cost) + " | " + money(o.operations_cost) + " | " + money(o.total_cost) + " | " +
              mean_pm(o.horizontal) + " | " + sig(o.horizontal_upper) + " | " +
              (spec.target.metric ? sig(selection::accuracy_measure(spec, o)) + " | " : std::string()) +
              period_text(o) + " | " + meets_text(o) + " |\n";
      }
    }
    return md;
  }

  // Every suite: options, cost, MSE, period, status.
  std::string every_suite() const {
    std::string md;
    const bool z_column = spec.target.z_mse.has_value();
    md +=
        "\n## Every suite\n\nIn ascending cost lower bound (the total cost at the longest period allowed). Costs in " +
        cur +
        "; MSE as mean ± 95 % CI half-width over the validation seeds, in m²; \"≥\" marks the lower bound of a "
        "suite that was not tuned.\n\n| # | suite |";
    for (const char* k : selection::kKindNames) md += std::string(" ") + k + " |";
    md += " total cost | mse_x | mse_y |" + std::string(z_column ? " mse_z |" : "") +
          " horizontal upper 95 % | period (s) | meets target | status |\n|";
    for (std::size_t k = 0; k < kKindCount + 9 + (z_column ? 1 : 0); ++k) md += "---|";
    md += "\n";
    for (int i = 0; i < count; ++i) {
      const SuiteOutcome& o = at(i);
      const bool tuned = is_tuned(o);
      md += "| " + std::to_string(i + 1) + " | " + cell(names.name(o.suite)) + " |";
      for (std::size_t k = 0; k < kKindCount; ++k) md += " " + cell(option_id(o.suite, k)) + " |";
      md += " " + (tuned ? money(o.total_cost) : "≥ " + money(o.cost_lower_bound)) + " |";
      md += " " + (tuned ? mean_pm(o.mse[0]) : "—") + " | " + (tuned ? mean_pm(o.mse[1]) : "—") + " |";
      if (z_column) md += " " + (tuned ? mean_pm(o.mse[2]) : "—") + " |";
      md += " " + (tuned ? sig(o.horizontal_upper) : "—") + " | " + (tuned ? period_text(o) : "—") + " | ";
      md += meets_text(o) + " | " + status_words(spec, result, names, i) + " |\n";
    }
    if (result.tuning_limited > 0) md += "\n" + std::string(kTuningLimitedMeaning) + "\n";
    return md;
  }

  // How many suites were tuned, pruned, inferred, over budget.
  std::string counts() const {
    std::string md;
    int evaluations = 0, candidates = 0;
    for (const auto& o : result.suites)
      if (is_tuned(o)) {
        evaluations += o.evaluations;
        candidates += o.candidates;
      }
    md +=
        "\n## Counts\n\n| suites | tuned | of them from a previous run | tuning converged | tuning-limited | pruned "
        "| inferred infeasible | over budget | periods tuned | objective evaluations |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
    md += "| " + std::to_string(count) + " | " + std::to_string(result.tuned) + " | " +
          std::to_string(result.tuned_from_log) + " | " + std::to_string(result.converged) + " | " +
          std::to_string(result.tuning_limited) + " | " + std::to_string(result.pruned) + " | " +
          std::to_string(result.inferred) + " | " + std::to_string(result.over_budget) + " | " +
          std::to_string(candidates) + " | " + std::to_string(evaluations) + " |\n";
    md +=
        "\n\"Tuning converged\": a first-order criterion held at the tuned point of every period a suite was judged "
        "on; a feasible suite whose tuning did not converge still met the target on the held-out seeds.\n";
    return md;
  }

  // The catalog, with each price's source and whether it is verified.
  std::string catalog() const {
    std::string md;
    md += "\n## Catalog\n\n| kind | option | device | price (" + cur +
          ") | price source | accuracy source |\n|---|---|---|---|---|---|\n";
    bool estimates = false;
    for (const SensorOption& o : spec.catalog.options) {
      if (!o.none && !o.price.verified) estimates = true;
      std::string price_source = o.none ? "—" : source_text(o.price.verified, o.price.source, true);
      std::string accuracy = o.none ? "—" : source_text(o.accuracy_verified, o.accuracy_source, false);
      if (o.kind == SensorKind::SurfaceFix && !o.none) {
        price_source += o.cost_per_hour > 0 ? "; plus " + money(o.cost_per_hour) + " " + cur + " per mission hour" : "";
        price_source += o.time_lost_per_fix >= 0 ? "; " + sig(o.time_lost_per_fix) + " s of mission time per fix"
                                                 : "; mission time per fix from the resurfacing manoeuvre";
        accuracy += o.surface_method == selection::SurfaceFixMethod::VehicleGps
                        ? "; vehicle GPS after a resurfacing manoeuvre"
                        : "; a drone's camera, no manoeuvre";
      }
      md += "| " + std::string(selection::kind_name(o.kind)) + " | " + cell(o.id) + " | " +
            (o.none ? std::string("no sensor") : cell(o.label)) + " | " + money(o.price.amount) + " | " + price_source +
            " | " + accuracy + " |\n";
    }
    md += estimates
              ? "\n**Prices marked estimate were not read in a public source: check them before relying on the "
                "answer** (a different price can change the chosen suite; the costs of every suite are in the CSV).\n\n"
              : "\nEvery price was read in a public source.\n";
    if (spec.catalog.operations.source == "estimate" || spec.catalog.operations.source.empty())
      md += "The operations cost per hour (" + money(spec.catalog.operations.cost_per_hour) + " " + cur +
            ") is an estimate as well.\n";
    return md;
  }

  // Links to every tuned suite's files.
  std::string files() const {
    std::string md;
    md +=
        "\n## Files\n\nEvery suite with its costs, MSE and status: [suites.csv](suites.csv). Per tuned suite: the "
        "tuned "
        "parameters, the filter as a robot_localization configuration, and its tuning report.\n\n";
    bool any = false;
    for (int i = 0; i < count; ++i) {
      const SuiteOutcome& o = at(i);
      if (!is_tuned(o)) continue;
      any = true;
      const std::string dir = o.directory.empty() ? "suites/" + o.suite.id : o.directory;
      md += "- " + names.name(o.suite) + (i == result.chosen ? " (chosen)" : "") + ": [tuned.yaml](" + dir +
            "/tuned.yaml) · [ekf.yaml](" + dir + "/ekf.yaml) · [report.md](" + dir + "/report.md)\n";
    }
    if (!any) md += "No suite was tuned.\n";
    return md;
  }

  const SelectionSpec& spec;
  const SelectionResult& result;
  const eval::Consistency* chosen_consistency;  // the chosen suite's tuned filter on the validation seeds
  const Names names;
  const std::string cur;
  const int count;
  const bool horizontal_line;
  const std::size_t validation;
};

}  // namespace

std::string selection_report(const SelectionSpec& spec, const SelectionResult& result, const fs::path& out_dir,
                             const selection::SensitivityResult* sensitivity,
                             const eval::Consistency* chosen_consistency) {
  return SelectionReport(spec, result, chosen_consistency).markdown(out_dir, sensitivity);
}

}  // namespace navtune::report
