#include "navtune/config/study_loader.hpp"

#include "navtune/config/experiment_loader.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/config/tuned_loader.hpp"
#include "yaml_reader.hpp"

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
      if (kind != FreeGroup::Kind::MeasurementScale &&
          std::find(kStateNames.begin(), kStateNames.end(), name) == kStateNames.end())
        r.fail(entries[i], key + ".entries[" + std::to_string(i) + "]",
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

// period_search with method: grid: the periods (`candidates`, or `step` over `bounds`), and
// whether to bisect between the longest feasible grid period and the next (`refine`).
void read_period_grid(const YamlReader& r, const YAML::Node& p, tuning::PeriodSearch& out) {
  out.method = "grid";
  if (const YAML::Node b = p["bounds"]; b.IsDefined()) {
    if (!b.IsSequence() || b.size() != 2) r.fail(b, "period_search.bounds", "expected [shortest, longest] in seconds");
    out.lower = r.as_double(b[0], "period_search.bounds[0]", Range::positive());
    out.upper = r.as_double(b[1], "period_search.bounds[1]", Range::positive());
    if (!(out.lower < out.upper)) r.fail(b, "period_search.bounds", "the shortest period must be below the longest");
  }
  out.tolerance = r.get_double(p, "period_search", "tolerance", 1.0, Range::positive());
  out.refine = r.get_bool(p, "period_search", "refine", false);
  const YAML::Node c = p["candidates"];
  if (c.IsDefined()) {
    if (!c.IsSequence() || c.size() == 0) r.fail(c, "period_search.candidates", "expected a list of periods in seconds");
    for (std::size_t i = 0; i < c.size(); ++i) {
      const std::string key = "period_search.candidates[" + std::to_string(i) + "]";
      out.grid.push_back(r.as_double(c[i], key, Range::positive()));
      if (i > 0 && !(out.grid[i] > out.grid[i - 1])) r.fail(c[i], key, "the periods must increase");
    }
    if (p["step"].IsDefined()) r.fail(p["step"], "period_search.step", "give either candidates or a step over the bounds");
    out.lower = out.grid.front();
    out.upper = out.grid.back();
  } else if (p["step"].IsDefined()) {
    if (!p["bounds"].IsDefined()) r.fail(p, "period_search.bounds", "missing; a grid step needs [shortest, longest]");
    out.step = r.get_double(p, "period_search", "step", 1.0, Range::positive());
  } else {
    r.fail(p, "period_search.candidates", "missing; method grid needs candidates (a list of periods) or a step over the bounds");
  }
  const std::size_t points = tuning::grid_periods(out).size();
  out.max_candidates = static_cast<int>(r.get_uint(p, "period_search", "max_candidates", points + (out.refine ? 12 : 0)));
  if (points > static_cast<std::size_t>(out.max_candidates))
    r.fail(p, "period_search.max_candidates",
           "the grid has " + std::to_string(points) + " periods, more than max_candidates (" + std::to_string(out.max_candidates) + ")");
}

}  // namespace

tuning::StudySpec load_study(const std::filesystem::path& file) {
  const YamlReader r(file);
  const YAML::Node& root = r.root();
  r.expect_map(root, "", {"name", "scenario", "preset", "resurfacing_period", "filter", "free", "objective", "optimizer",
                          "training_seeds", "validation_seeds", "period_search", "start_from", "start_values"});
  tuning::StudySpec s;
  s.file = file;
  s.inputs.push_back(file);
  s.name = r.get_string(root, "", "name", file.stem().string());
  const std::filesystem::path base = file.parent_path();
  const std::string scenario = r.get_string(root, "", "scenario", "");
  const std::string filter = r.get_string(root, "", "filter", "");
  if (scenario.empty()) r.fail(root, "scenario", "missing; expected a scenario YAML path");
  if (filter.empty()) r.fail(root, "filter", "missing; expected a filter YAML path");
  s.scenario = load_scenario(base / scenario);
  s.filter = load_filter(base / filter);
  s.inputs.push_back(base / scenario);
  s.inputs.push_back(base / filter);
  const std::string preset = r.get_string(root, "", "preset", "");
  if (!preset.empty() && preset != "as-intended" && preset != "as-run")
    r.fail(root["preset"], "preset", "expected as-intended or as-run, found '" + preset + "'");
  override_scenario(s.scenario, preset, r.get_double(root, "", "resurfacing_period", 0.0, Range::positive()));

  const YAML::Node free = root["free"];
  if (!free.IsDefined()) r.fail(root, "free", "missing; expected process_noise, measurement_scale and/or initial_covariance");
  r.expect_map(free, "free", {"process_noise", "measurement_scale", "initial_covariance"});
  if (free["process_noise"].IsDefined()) read_group(r, free["process_noise"], "free.process_noise", tuning::FreeGroup::Kind::ProcessNoise, s.free);
  if (free["measurement_scale"].IsDefined())
    read_group(r, free["measurement_scale"], "free.measurement_scale", tuning::FreeGroup::Kind::MeasurementScale, s.free);
  if (free["initial_covariance"].IsDefined())
    read_group(r, free["initial_covariance"], "free.initial_covariance", tuning::FreeGroup::Kind::InitialCovariance, s.free);
  if (s.free.empty()) r.fail(free, "free", "nothing is free");
  if (root["start_from"].IsDefined()) {
    const std::filesystem::path from = base / r.get_string(root, "", "start_from", "");
    s.start_values = load_tuned(from).values;
    s.inputs.push_back(from);
  }
  if (const YAML::Node v = root["start_values"]; v.IsDefined()) {
    if (!v.IsMap()) r.fail(v, "start_values", "expected a mapping of parameter names (Q.x, R.pose1, ...) to values");
    for (const auto& kv : v) s.start_values[kv.first.Scalar()] = r.as_double(kv.second, "start_values." + kv.first.Scalar(), Range::positive());
  }

  if (const YAML::Node o = root["objective"]; o.IsDefined()) {
    r.expect_map(o, "objective", {"kind", "weights", "nees_weight"});
    const std::string kind = r.get_string(o, "objective", "kind", "mse");
    if (kind == "mse") s.objective.kind = tuning::ObjectiveOptions::Kind::Mse;
    else if (kind == "innovation_nll") s.objective.kind = tuning::ObjectiveOptions::Kind::InnovationNll;
    else r.fail(o["kind"], "objective.kind", "expected mse or innovation_nll, found '" + kind + "'");
    if (const YAML::Node w = o["weights"]; w.IsDefined()) {
      r.expect_map(w, "objective.weights", {"x", "y", "z", "roll", "pitch", "yaw"});
      const char* axes[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
      for (int k = 0; k < 6; ++k) s.objective.axis_weights[k] = r.get_double(w, "objective.weights", axes[k], 0.0, Range::non_negative());
    }
    s.objective.nees_weight = r.get_double(o, "objective", "nees_weight", 0.0, Range::non_negative());
  }
  if (const YAML::Node o = root["optimizer"]; o.IsDefined()) {
    r.expect_map(o, "optimizer", {"name", "max_iterations", "max_evaluations", "relative_tolerance", "max_seconds"});
    s.optimizer.optimizer = r.get_string(o, "optimizer", "name", "ipopt");
    const auto& names = optim::supported_optimizers();
    if (std::find(names.begin(), names.end(), s.optimizer.optimizer) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      r.fail(o["name"], "optimizer.name", "expected one of " + list + ", found '" + s.optimizer.optimizer + "'");
    }
    s.optimizer.max_iterations = static_cast<int>(r.get_uint(o, "optimizer", "max_iterations", 60));
    s.optimizer.max_evaluations = static_cast<int>(r.get_uint(o, "optimizer", "max_evaluations", 400));
    s.optimizer.relative_tolerance = r.get_double(o, "optimizer", "relative_tolerance", 1e-6, Range::positive());
    s.optimizer.max_seconds = r.get_double(o, "optimizer", "max_seconds", 0.0, Range::non_negative());
  }
  s.training_seeds = r.seed_list(root["training_seeds"], "training_seeds");
  s.validation_seeds = r.seed_list(root["validation_seeds"], "validation_seeds");
  for (auto v : s.validation_seeds)
    if (std::find(s.training_seeds.begin(), s.training_seeds.end(), v) != s.training_seeds.end())
      r.fail(root["validation_seeds"], "validation_seeds", "seed " + std::to_string(v) + " is also a training seed; held-out seeds must differ");
  if (const YAML::Node p = root["period_search"]; p.IsDefined()) {
    r.expect_map(p, "period_search",
                 {"target_horizontal_mse", "bounds", "tolerance", "method", "max_candidates", "candidates", "step", "refine"});
    if (s.scenario.resurfacing.mode == sim::ResurfacingMode::None)
      r.fail(p, "period_search", "the scenario has no resurfacing (resurfacing.mode none): there is no period to search");
    s.period.mode = tuning::PeriodSearch::Mode::LongestFeasible;
    s.period.target_horizontal_mse = r.require_double(p, "period_search", "target_horizontal_mse", Range::positive());
    if (r.get_string(p, "period_search", "method", "bisection") == "grid") {
      read_period_grid(r, p, s.period);
    } else {
      for (const char* key : {"candidates", "step", "refine"})
        if (p[key].IsDefined()) r.fail(p[key], std::string("period_search.") + key, "only with method: grid");
      if (const YAML::Node b = p["bounds"]; b.IsDefined()) {
        if (!b.IsSequence() || b.size() != 2) r.fail(b, "period_search.bounds", "expected [shortest, longest] in seconds");
        s.period.lower = r.as_double(b[0], "period_search.bounds[0]", Range::positive());
        s.period.upper = r.as_double(b[1], "period_search.bounds[1]", Range::positive());
        if (!(s.period.lower < s.period.upper)) r.fail(b, "period_search.bounds", "the shortest period must be below the longest");
      }
      s.period.tolerance = r.get_double(p, "period_search", "tolerance", 1.0, Range::positive());
      s.period.method = r.get_string(p, "period_search", "method", "bisection");
      if (s.period.method != "bisection" && s.period.method != "nlopt:LN_COBYLA" && s.period.method != "nlopt:GN_ISRES")
        r.fail(p["method"], "period_search.method", "expected bisection, grid, nlopt:LN_COBYLA or nlopt:GN_ISRES");
      s.period.max_candidates = static_cast<int>(r.get_uint(p, "period_search", "max_candidates", 12));
    }
  }
  return s;
}

}  // namespace navtune::config
