#include "study_fields.hpp"

#include "navtune/config/filter_loader.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/core/state.hpp"
#include "navtune/sim/scenario_limits.hpp"
#include "navtune/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navtune::config {
namespace {

using tuning::FreeGroup;

void read_group(const YamlReader& r, const YAML::Node& n, const std::string& key, FreeGroup::Kind kind,
                std::vector<FreeGroup>& out) {
  r.expect_map(n, key, {"entries", "bounds", "log_scale"});
  FreeGroup g;
  g.kind = kind;
  const YAML::Node entries = n["entries"];
  if (!entries.IsDefined()) r.fail(n, key + ".entries", "missing; expected 'all' or a list of names");
  if (entries.IsScalar() && entries.Scalar() == "all") {
    g.names = {"all"};
  } else if (entries.IsSequence()) {
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (!entries[i].IsScalar()) r.fail(entries[i], key + ".entries[" + std::to_string(i) + "]", "expected a name");
      const std::string name = entries[i].Scalar();
      if ((kind == FreeGroup::Kind::ProcessNoise || kind == FreeGroup::Kind::InitialCovariance) &&
          std::find(kStateNames.begin(), kStateNames.end(), name) == kStateNames.end())
        r.fail(
            entries[i], key + ".entries[" + std::to_string(i) + "]",
            "expected a state name (x y z roll pitch yaw vx vy vz vroll vpitch vyaw ax ay az), found '" + name + "'");
      g.names.push_back(name);
    }
  } else {
    r.fail(entries, key + ".entries", "expected 'all' or a list of names");
  }
  if (const YAML::Node b = n["bounds"]; b.IsDefined()) {
    if (!b.IsSequence() || b.size() != 2) r.fail(b, key + ".bounds", "expected [lower, upper]");
    g.lower = r.as_double(b[0], key + ".bounds[0]", Range::positive());
    g.upper = r.as_double(b[1], key + ".bounds[1]", Range::positive());
    if (!(g.lower < g.upper)) r.fail(b, key + ".bounds", "the lower bound must be below the upper one");
  }
  g.log_scale = r.get_bool(n, key, "log_scale", true);
  out.push_back(g);
}

// free.ukf: {alpha: {bounds: [a, b]}, kappa: ..., beta: ...}, each searched on a linear scale by
// default (kappa may be zero or negative). alpha > 0, alpha^2 (15 + kappa) > 0 and beta >= 0 are
// checked for the start and every bound.
void read_sigma_point_groups(const YamlReader& r, const YAML::Node& n, std::vector<FreeGroup>& out) {
  r.expect_map(n, "free.ukf", {"alpha", "kappa", "beta"});
  for (const char* name : {"alpha", "kappa", "beta"}) {
    const YAML::Node p = n[name];
    if (!p.IsDefined()) continue;
    const std::string key = std::string("free.ukf.") + name;
    r.expect_map(p, key, {"bounds", "log_scale"});
    FreeGroup g;
    g.kind = FreeGroup::Kind::SigmaPoints;
    g.names = {name};
    const YAML::Node b = p["bounds"];
    if (!b.IsDefined() || !b.IsSequence() || b.size() != 2) r.fail(p, key + ".bounds", "expected [lower, upper]");
    const std::string which(name);
    const Range range = which == "alpha"   ? Range::positive()
                        : which == "kappa" ? Range{-15.0, 1e6, true, false}
                                           : Range::non_negative();
    g.lower = r.as_double(b[0], key + ".bounds[0]", range);
    g.upper = r.as_double(b[1], key + ".bounds[1]", range);
    if (!(g.lower < g.upper)) r.fail(b, key + ".bounds", "the lower bound must be below the upper one");
    g.log_scale = r.get_bool(p, key, "log_scale", false);
    if (g.log_scale && !(g.lower > 0.0)) r.fail(p, key + ".log_scale", "a log scale needs a positive lower bound");
    out.push_back(g);
  }
}

}  // namespace

std::vector<FreeGroup> read_free_groups(const YamlReader& r, const YAML::Node& root) {
  std::vector<FreeGroup> groups;
  const YAML::Node free = root["free"];
  if (!free.IsDefined())
    r.fail(root, "free",
           "missing; expected process_noise, measurement_scale, measurement_variance and/or initial_covariance");
  r.expect_map(free, "free",
               {"process_noise", "measurement_scale", "measurement_variance", "initial_covariance", "ukf"});
  if (free["process_noise"].IsDefined())
    read_group(r, free["process_noise"], "free.process_noise", FreeGroup::Kind::ProcessNoise, groups);
  if (free["measurement_scale"].IsDefined())
    read_group(r, free["measurement_scale"], "free.measurement_scale", FreeGroup::Kind::MeasurementScale, groups);
  if (free["measurement_variance"].IsDefined())
    read_group(r, free["measurement_variance"], "free.measurement_variance", FreeGroup::Kind::MeasurementVariance,
               groups);
  if (free["initial_covariance"].IsDefined())
    read_group(r, free["initial_covariance"], "free.initial_covariance", FreeGroup::Kind::InitialCovariance, groups);
  if (const YAML::Node ukf = free["ukf"]; ukf.IsDefined()) read_sigma_point_groups(r, ukf, groups);
  if (groups.empty()) r.fail(free, "free", "nothing is free");
  return groups;
}

// objective.subject_to: {nees: [horizontal, pose], nis: [parts] | all, band: [lower, upper]}: the
// mean NEES per degree of freedom of each block (simulation) or each part's NIS per dof (a
// recording) held inside its band while the objective is minimised.
void read_consistency_constraints(const YamlReader& r, const YAML::Node& c, tuning::ObjectiveOptions& objective) {
  std::vector<tuning::Measure>& out = objective.measures;
  r.expect_map(c, "objective.subject_to", {"nees", "nis", "band"});
  if (const YAML::Node b = c["band"]; b.IsDefined()) {
    if (!b.IsSequence() || b.size() != 2)
      r.fail(b, "objective.subject_to.band", "expected [lower, upper], the band of the mean NEES per dof");
    const double lower = r.as_double(b[0], "objective.subject_to.band[0]", Range::positive());
    const double upper = r.as_double(b[1], "objective.subject_to.band[1]", Range::positive());
    if (!(lower < 1.0 && upper > 1.0))
      r.fail(b, "objective.subject_to.band",
             "expected lower < 1 < upper (a consistent filter's mean NEES per dof is 1), found [" + shortest(lower) +
                 ", " + shortest(upper) + "]");
    objective.measure_band = std::array<double, 2>{lower, upper};
  }
  const YAML::Node nees = c["nees"], nis = c["nis"];
  if (!nees.IsDefined() && !nis.IsDefined())
    r.fail(c, "objective.subject_to", "expected nees: [horizontal, pose] or nis: [parts] (or nis: all)");
  const auto add = [&](const YAML::Node& at, const std::string& key, const tuning::Measure& m,
                       const std::string& what) {
    if (std::find(out.begin(), out.end(), m) != out.end()) r.fail(at, key, "'" + what + "' is listed twice");
    out.push_back(m);
  };
  if (nees.IsDefined()) {
    if (!nees.IsSequence() || nees.size() == 0)
      r.fail(nees, "objective.subject_to.nees", "expected a non-empty list of blocks: horizontal, pose");
    for (std::size_t i = 0; i < nees.size(); ++i) {
      const std::string key = "objective.subject_to.nees[" + std::to_string(i) + "]";
      if (!nees[i].IsScalar()) r.fail(nees[i], key, "expected horizontal or pose");
      const std::string block = nees[i].Scalar();
      if (block != "horizontal" && block != "pose")
        r.fail(nees[i], key, "expected horizontal or pose, found '" + block + "'");
      add(nees[i], key, block == "horizontal" ? tuning::Measure::nees_horizontal() : tuning::Measure::nees_pose(),
          block);
    }
  }
  if (!nis.IsDefined()) return;
  // A list of measurement parts (pose0, twist0, imu0.orientation, ...), or all of the filter's.
  if (nis.IsScalar() && nis.Scalar() == "all") {
    out.push_back(tuning::Measure::nis(tuning::kEveryPart));
    return;
  }
  if (!nis.IsSequence() || nis.size() == 0)
    r.fail(nis, "objective.subject_to.nis", "expected all, or a non-empty list of measurement parts (pose0, ...)");
  for (std::size_t i = 0; i < nis.size(); ++i) {
    const std::string key = "objective.subject_to.nis[" + std::to_string(i) + "]";
    if (!nis[i].IsScalar() || nis[i].Scalar().empty() || nis[i].Scalar() == tuning::kEveryPart)
      r.fail(nis[i], key, "expected a measurement part's name (pose0, twist0, imu0.orientation, ...)");
    add(nis[i], key, tuning::Measure::nis(nis[i].Scalar()), nis[i].Scalar());
  }
}

void read_objective(const YamlReader& r, const YAML::Node& o, tuning::ObjectiveOptions& out) {
  r.expect_map(o, "objective", {"kind", "weights", "nees_weight", "subject_to"});
  const std::string kind = r.get_string(o, "objective", "kind", "mse");
  if (kind == "mse")
    out.kind = tuning::ObjectiveOptions::Kind::Mse;
  else if (kind == "innovation_nll")
    out.kind = tuning::ObjectiveOptions::Kind::InnovationNll;
  else
    r.fail(o["kind"], "objective.kind", "expected mse or innovation_nll, found '" + kind + "'");
  if (const YAML::Node w = o["weights"]; w.IsDefined()) {
    r.expect_map(w, "objective.weights", {"x", "y", "z", "roll", "pitch", "yaw"});
    const char* axes[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (int k = 0; k < 6; ++k)
      out.axis_weights[k] = r.get_double(w, "objective.weights", axes[k], 0.0, Range::non_negative());
  }
  out.nees_weight = r.get_double(o, "objective", "nees_weight", 0.0, Range::non_negative());
  if (const YAML::Node c = o["subject_to"]; c.IsDefined()) read_consistency_constraints(r, c, out);
  // An MSE objective with every weight zero is constant: the optimiser would run to its limits
  // for nothing (and the convergence plot of a zero objective cannot be drawn on a log axis).
  if (out.kind == tuning::ObjectiveOptions::Kind::Mse &&
      std::all_of(out.axis_weights.begin(), out.axis_weights.end(), [](double w) { return w == 0.0; }))
    r.fail(o["weights"].IsDefined() ? o["weights"] : o, "objective.weights",
           "every weight is zero, so the MSE objective is constant; give at least one axis (x, y, z, roll, pitch, "
           "yaw) a positive weight");
}

void check_run_fits(const YamlReader& r, const sim::ScenarioSpec& scenario, const YAML::Node& scenario_at,
                    const std::string& scenario_key, const YAML::Node& period_at, const std::string& period_key,
                    const std::filesystem::path& filter_file, const filter::FilterConfig& filter, std::size_t logs_held,
                    const YAML::Node& seeds_at, const std::string& seeds_key) {
  if (const auto problem = sim::check_scenario_size(scenario)) {
    if (problem->key == "resurfacing.period" && period_at.IsDefined()) r.fail(period_at, period_key, problem->problem);
    r.fail(scenario_at, scenario_key, "scenario '" + scenario.name + "': " + problem->key + ": " + problem->problem);
  }
  double duration = 0.0;
  try {
    duration = sim::Trajectory(scenario.mission, scenario.resurfacing).duration();
  } catch (const InvalidArgument& e) {
    r.fail(period_at.IsDefined() ? period_at : scenario_at, period_at.IsDefined() ? period_key : scenario_key,
           e.what());
  }
  const double rows = sim::log_rows(scenario, duration);
  if (!(rows * static_cast<double>(logs_held) <= static_cast<double>(limits::kMaxRows)))
    r.fail(seeds_at, seeds_key,
           std::to_string(logs_held) + " logs of " + shortest(rows) + " rows are held at once; at most " +
               std::to_string(limits::kMaxRows) + " rows in all (4 GiB at 512 B a row)");
  check_filter_fits(filter_file, filter, sim::sensor_layout(scenario), duration,
                    "the scenario '" + scenario.name + "'");
}

void read_gradient(const YamlReader& r, const YAML::Node& o, tuning::GradientOptions& out) {
  r.expect_map(o, "gradient", {"tape_memory_mb"});
  const double mb =
      r.get_double(o, "gradient", "tape_memory_mb", static_cast<double>(out.tape_memory_bytes) / tuning::kMegabyte,
                   Range::positive_up_to(limits::kMaxTapeMemoryMb));
  // A bound below one step's records still works (segments of one step): at least one byte.
  out.tape_memory_bytes = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(mb * tuning::kMegabyte)));
}

namespace {

// `off`, or {iterations, relative_improvement} (each defaulting to `out`'s).
void read_stagnation(const YamlReader& r, const YAML::Node& n, optim::Stagnation& out) {
  const std::string key = "optimizer.stagnation";
  if (n.IsScalar() && n.Scalar() == "off") {
    out.iterations = 0;
    return;
  }
  if (!n.IsMap()) r.fail(n, key, "expected off or {iterations: K, relative_improvement: tol}");
  r.expect_map(n, key, {"iterations", "relative_improvement"});
  out.iterations = static_cast<int>(
      r.get_uint(n, key, "iterations", static_cast<std::uint64_t>(out.iterations), 1, limits::kMaxIterations));
  out.relative_improvement =
      r.get_double(n, key, "relative_improvement", out.relative_improvement, Range::positive_up_to(1.0));
}

// {elasticity_below}.
void read_first_order(const YamlReader& r, const YAML::Node& n, optim::FirstOrder& out) {
  const std::string key = "optimizer.first_order";
  if (!n.IsMap()) r.fail(n, key, "expected {elasticity_below: threshold}");
  r.expect_map(n, key, {"elasticity_below"});
  out.elasticity_below = r.get_double(n, key, "elasticity_below", out.elasticity_below, Range::positive_up_to(1.0));
}

// `off`, or {rounds, flat_below, min_improvement} (each defaulting to `out`'s).
void read_plateau(const YamlReader& r, const YAML::Node& n, optim::PlateauEscape& out) {
  const std::string key = "optimizer.plateau";
  if (n.IsScalar() && n.Scalar() == "off") {
    out.rounds = 0;
    return;
  }
  if (!n.IsMap()) r.fail(n, key, "expected off or {rounds: N, flat_below: e, min_improvement: tol}");
  r.expect_map(n, key, {"rounds", "flat_below", "min_improvement"});
  out.rounds = static_cast<int>(r.get_uint(n, key, "rounds", static_cast<std::uint64_t>(out.rounds), 1, 100));
  out.flat_below = r.get_double(n, key, "flat_below", out.flat_below, Range::positive_up_to(1.0));
  out.min_improvement = r.get_double(n, key, "min_improvement", out.min_improvement, Range::positive_up_to(1.0));
}

}  // namespace

void read_screening(const YamlReader& r, const YAML::Node& n, tuning::Screening& out) {
  if (n.IsScalar() && n.Scalar() == "off") {
    out.elasticity_below = 0.0;
    return;
  }
  if (!n.IsMap()) r.fail(n, "screening", "expected off or {elasticity_below: threshold}");
  r.expect_map(n, "screening", {"elasticity_below"});
  out.elasticity_below = r.get_double(n, "screening", "elasticity_below", out.elasticity_below, Range::positive());
}

void read_starts(const YamlReader& r, const YAML::Node& n, tuning::MultiStart& out) {
  if (!n.IsMap()) r.fail(n, "starts", "expected {count: N, spread: s, seed: k}");
  r.expect_map(n, "starts", {"count", "spread", "seed"});
  out.count =
      static_cast<int>(r.get_uint(n, "starts", "count", static_cast<std::uint64_t>(out.count), 1, limits::kMaxStarts));
  out.spread = r.get_double(n, "starts", "spread", out.spread, Range::positive_up_to(100.0));
  out.seed = r.get_uint(n, "starts", "seed", out.seed, 0, std::numeric_limits<std::uint64_t>::max());
}

void read_optimizer(const YamlReader& r, const YAML::Node& o, optim::Settings& out) {
  r.expect_map(o, "optimizer",
               {"name", "max_iterations", "max_evaluations", "relative_tolerance", "max_seconds", "stagnation",
                "first_order", "plateau"});
  out.optimizer = r.get_string(o, "optimizer", "name", "ipopt");
  const auto& names = optim::supported_optimizers();
  if (std::find(names.begin(), names.end(), out.optimizer) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    r.fail(o["name"], "optimizer.name", "expected one of " + list + ", found '" + out.optimizer + "'");
  }
  out.max_iterations = static_cast<int>(r.get_uint(o, "optimizer", "max_iterations", 60, 1, limits::kMaxIterations));
  out.max_evaluations =
      static_cast<int>(r.get_uint(o, "optimizer", "max_evaluations", 400, 1, limits::kMaxEvaluations));
  out.relative_tolerance = r.get_double(o, "optimizer", "relative_tolerance", 1e-6, Range::positive());
  out.max_seconds = r.get_double(o, "optimizer", "max_seconds", 0.0, Range::non_negative());
  if (const YAML::Node n = o["stagnation"]; n.IsDefined()) read_stagnation(r, n, out.stagnation);
  if (const YAML::Node n = o["first_order"]; n.IsDefined()) read_first_order(r, n, out.first_order);
  if (const YAML::Node n = o["plateau"]; n.IsDefined()) read_plateau(r, n, out.plateau);
}

void read_seed_lists(const YamlReader& r, const YAML::Node& root, std::vector<std::uint64_t>& training,
                     std::vector<std::uint64_t>& validation) {
  training = r.seed_list(root["training_seeds"], "training_seeds");
  validation = r.seed_list(root["validation_seeds"], "validation_seeds");
  for (auto v : validation)
    if (std::find(training.begin(), training.end(), v) != training.end())
      r.fail(root["validation_seeds"], "validation_seeds",
             "seed " + std::to_string(v) + " is also a training seed; held-out seeds must differ");
}

namespace {

void read_bounds_and_tolerance(const YamlReader& r, const YAML::Node& p, tuning::PeriodSearch& out) {
  if (const YAML::Node b = p["bounds"]; b.IsDefined()) {
    if (!b.IsSequence() || b.size() != 2) r.fail(b, "period_search.bounds", "expected [shortest, longest] in seconds");
    out.lower = r.as_double(b[0], "period_search.bounds[0]", Range::positive());
    out.upper = r.as_double(b[1], "period_search.bounds[1]", Range::positive());
    if (!(out.lower < out.upper)) r.fail(b, "period_search.bounds", "the shortest period must be below the longest");
  }
  out.tolerance = r.get_double(p, "period_search", "tolerance", 1.0, Range::positive());
}

// period_search with method: grid: the periods (`candidates`, or `step` over `bounds`), and
// whether to bisect between the longest feasible grid period and the next (`refine`).
void read_period_grid(const YamlReader& r, const YAML::Node& p, tuning::PeriodSearch& out) {
  out.method = "grid";
  read_bounds_and_tolerance(r, p, out);
  out.refine = r.get_bool(p, "period_search", "refine", false);
  const YAML::Node c = p["candidates"];
  if (c.IsDefined()) {
    if (!c.IsSequence() || c.size() == 0)
      r.fail(c, "period_search.candidates", "expected a list of periods in seconds");
    if (c.size() > limits::kMaxPeriodCandidates)
      r.fail(c, "period_search.candidates", "at most " + std::to_string(limits::kMaxPeriodCandidates) + " periods");
    for (std::size_t i = 0; i < c.size(); ++i) {
      const std::string key = "period_search.candidates[" + std::to_string(i) + "]";
      out.grid.push_back(r.as_double(c[i], key, Range::positive()));
      if (i > 0 && !(out.grid[i] > out.grid[i - 1])) r.fail(c[i], key, "the periods must increase");
    }
    if (p["step"].IsDefined())
      r.fail(p["step"], "period_search.step", "give either candidates or a step over the bounds");
    out.lower = out.grid.front();
    out.upper = out.grid.back();
  } else if (p["step"].IsDefined()) {
    if (!p["bounds"].IsDefined()) r.fail(p, "period_search.bounds", "missing; a grid step needs [shortest, longest]");
    out.step = r.get_double(p, "period_search", "step", 1.0, Range::positive());
    const double points = (out.upper - out.lower) / out.step + 2.0;
    if (!(points <= static_cast<double>(limits::kMaxPeriodCandidates)))
      r.fail(p["step"], "period_search.step",
             "a step of " + shortest(out.step) + " s over [" + shortest(out.lower) + ", " + shortest(out.upper) +
                 "] gives " + shortest(points) + " periods; at most " + std::to_string(limits::kMaxPeriodCandidates));
  } else {
    r.fail(p, "period_search.candidates",
           "missing; method grid needs candidates (a list of periods) or a step over the bounds");
  }
  const std::size_t points = tuning::grid_periods(out).size();
  out.max_candidates = static_cast<int>(r.get_uint(p, "period_search", "max_candidates", points + (out.refine ? 12 : 0),
                                                   1, limits::kMaxPeriodCandidates));
  if (points > static_cast<std::size_t>(out.max_candidates))
    r.fail(p, "period_search.max_candidates",
           "the grid has " + std::to_string(points) + " periods, more than max_candidates (" +
               std::to_string(out.max_candidates) + ")");
}

// bisection or an NLopt method over [lower, upper].
void read_period_bracket(const YamlReader& r, const YAML::Node& p, tuning::PeriodSearch& out) {
  read_bounds_and_tolerance(r, p, out);
  out.method = r.get_string(p, "period_search", "method", "bisection");
  if (out.method != "bisection" && out.method != "nlopt:LN_COBYLA" && out.method != "nlopt:GN_ISRES")
    r.fail(p["method"], "period_search.method", "expected bisection, grid, nlopt:LN_COBYLA or nlopt:GN_ISRES");
  out.max_candidates =
      static_cast<int>(r.get_uint(p, "period_search", "max_candidates", 12, 1, limits::kMaxPeriodCandidates));
}

}  // namespace

void read_period_method(const YamlReader& r, const YAML::Node& p, tuning::PeriodSearch& out) {
  if (r.get_string(p, "period_search", "method", "bisection") == "grid") {
    read_period_grid(r, p, out);
  } else {
    for (const char* key : {"candidates", "step", "refine"})
      if (p[key].IsDefined()) r.fail(p[key], std::string("period_search.") + key, "only with method: grid");
    read_period_bracket(r, p, out);
  }
}

}  // namespace navtune::config
