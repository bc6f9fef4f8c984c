#include "navtune/config/selection_loader.hpp"

#include "navtune/config/catalog_loader.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/sim/survey.hpp"
#include "study_fields.hpp"
#include "yaml_reader.hpp"

#include <algorithm>
#include <limits>

namespace navtune::config {
namespace {

using selection::SensorKind;

const Range kPositive = Range::positive();
const Range kNonNegative = Range::non_negative();

std::string all_kind_names() {
  std::string list;
  for (const char* k : selection::kKindNames) list += (list.empty() ? "" : ", ") + std::string(k);
  return list;
}

// The log sensor name a suite's option of `kind` produces (the Spec's default name).
std::string sensor_name(SensorKind kind) {
  switch (kind) {
    case SensorKind::Imu:
      return sim::ImuSpec{}.name;
    case SensorKind::Dvl:
      return sim::DvlSpec{}.name;
    case SensorKind::Usbl:
      return sim::UsblSpec{}.name;
    case SensorKind::Depth:
      return sim::DepthSpec{}.name;
    case SensorKind::SurfaceFix:
      return sim::SurfaceFixSpec{}.name;
  }
  return "";
}

void read_target(const YamlReader& r, const YAML::Node& root, selection::AccuracyTarget& t) {
  const YAML::Node n = root["target"];
  if (!n.IsDefined())
    r.fail(root, "target", "missing; expected {horizontal_mse: m^2} and/or per-axis {x, y, z} in m^2");
  r.expect_map(n, "target", {"horizontal_mse", "x", "y", "z", "metric", "max"});
  t.horizontal_mse = r.find_double(n, "target", "horizontal_mse", kPositive);
  t.x_mse = r.find_double(n, "target", "x", kPositive);
  t.y_mse = r.find_double(n, "target", "y", kPositive);
  t.z_mse = r.find_double(n, "target", "z", kPositive);
  if (n["metric"].IsDefined() != n["max"].IsDefined())
    r.fail(n, n["metric"].IsDefined() ? "target.max" : "target.metric",
           "a metric target needs both metric (2drms, cep50, cep95, max_error, final_error) and max (m)");
  if (n["metric"].IsDefined()) {
    const std::string name = r.get_string(n, "target", "metric", "");
    const auto metric = eval::metric_from_name(name);
    if (!metric)
      r.fail(n["metric"], "target.metric",
             "expected 2drms, cep50, cep95, max_error or final_error, found '" + name + "'");
    t.metric = eval::AccuracyBound{*metric, r.require_double(n, "target", "max", kPositive)};
  }
  if (!t.horizontal_mse && !t.x_mse && !t.y_mse && !t.z_mse && !t.metric)
    r.fail(n, "target", "no bound given; expected horizontal_mse and/or x, y, z (MSE in m^2), or metric and max");
}

std::vector<SensorKind> read_required(const YamlReader& r, const YAML::Node& root, const selection::Catalog& catalog) {
  std::vector<SensorKind> out;
  const YAML::Node n = root["required"];
  if (!n.IsDefined()) return out;
  if (!n.IsSequence()) r.fail(n, "required", "expected a list of sensor kinds (" + all_kind_names() + ")");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = "required[" + std::to_string(i) + "]";
    const std::string name = n[i].IsScalar() ? n[i].Scalar() : "";
    const auto it = std::find(selection::kKindNames.begin(), selection::kKindNames.end(), name);
    if (it == selection::kKindNames.end())
      r.fail(n[i], key,
             "expected a sensor kind (" + all_kind_names() + "), found " +
                 (n[i].IsScalar() ? "'" + name + "'" : "a non-scalar"));
    const auto kind = static_cast<SensorKind>(it - selection::kKindNames.begin());
    if (std::find(out.begin(), out.end(), kind) != out.end()) r.fail(n[i], key, "'" + name + "' is listed twice");
    const auto options = catalog.options_of(kind);
    if (std::none_of(options.begin(), options.end(), [](const selection::SensorOption* o) { return !o->none; }))
      r.fail(n[i], key, "the catalog has no " + name + " option besides none, so no suite could have one");
    out.push_back(kind);
  }
  return out;
}

// exclude: [option id, ...]; every id must be a catalog option other than a "none".
std::vector<std::string> read_excluded(const YamlReader& r, const YAML::Node& root, const selection::Catalog& catalog) {
  std::vector<std::string> out;
  const YAML::Node n = root["exclude"];
  if (!n.IsDefined()) return out;
  if (!n.IsSequence()) r.fail(n, "exclude", "expected a list of catalog option ids");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = "exclude[" + std::to_string(i) + "]";
    const std::string id = n[i].IsScalar() ? n[i].Scalar() : "";
    const auto it = std::find_if(catalog.options.begin(), catalog.options.end(),
                                 [&](const selection::SensorOption& o) { return o.id == id && !o.none; });
    if (it == catalog.options.end())
      r.fail(n[i], key,
             "expected the id of a catalog option (not none), found " + (id.empty() ? "nothing" : "'" + id + "'"));
    if (std::find(out.begin(), out.end(), id) != out.end()) r.fail(n[i], key, "'" + id + "' is listed twice");
    out.push_back(id);
  }
  return out;
}

// A list of numbers in `range`, strictly ascending, at least one.
std::vector<double> read_ascending(const YamlReader& r, const YAML::Node& map, const std::string& path, const char* key,
                                   Range range) {
  const YAML::Node n = map[key];
  const std::string p = path + "." + key;
  if (!n.IsDefined()) r.fail(map, p, "missing; expected a list of numbers");
  if (!n.IsSequence() || n.size() == 0) r.fail(n, p, "expected a non-empty list of numbers");
  if (n.size() > 100) r.fail(n, p, "at most 100 values");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = p + "[" + std::to_string(i) + "]";
    out.push_back(r.as_double(n[i], k, range));
    if (i > 0 && !(out[i] > out[i - 1])) r.fail(n[i], k, "expected values in ascending order, each once");
  }
  return out;
}

// sensitivity: {durations: [s, ...], targets: [m, ...], max_cost}: needs a survey mission (its
// duration is what varies) and a metric target (the bounds are on its statistic).
selection::SensitivitySpec read_sensitivity(const YamlReader& r, const YAML::Node& n,
                                            const selection::SelectionSpec& s) {
  r.expect_map(n, "sensitivity", {"durations", "targets", "max_cost"});
  if (!s.scenario.mission.survey)
    r.fail(n, "sensitivity", "needs a survey mission (mission.survey): its duration is what the table varies");
  if (!s.target.metric)
    r.fail(n, "sensitivity", "needs a metric target ({metric: cep95, max: m}): the table bounds that statistic");
  selection::SensitivitySpec out;
  out.durations = read_ascending(r, n, "sensitivity", "durations", Range::positive_up_to(1e6));
  for (std::size_t i = 0; i < out.durations.size(); ++i) {
    try {
      (void)sim::with_survey_duration(s.scenario.mission, out.durations[i]);
    } catch (const InvalidArgument& e) {
      r.fail(n["durations"][i], "sensitivity.durations[" + std::to_string(i) + "]",
             std::string("the survey cannot be flown for this long: ") + e.what());
    }
  }
  out.targets = read_ascending(r, n, "sensitivity", "targets", Range::positive_up_to(1e6));
  if (n["max_cost"].IsDefined()) out.max_cost = r.require_double(n, "sensitivity", "max_cost", kPositive);
  return out;
}

}  // namespace

selection::SelectionSpec load_selection(const std::filesystem::path& file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    const YAML::Node& root = r.root();
    r.expect_map(
        root, "",
        {"name", "scenario", "resurfacing", "filter", "catalog", "target", "budget", "required", "exclude", "search",
         "free", "objective", "optimizer", "training_seeds", "validation_seeds", "period_search", "sensitivity"});
    selection::SelectionSpec s;
    s.file = file;
    s.inputs.push_back(file);
    s.name = r.get_string(root, "", "name", file.stem().string());
    const std::filesystem::path base = file.parent_path();
    const auto path_of = [&](const char* key, const char* what) {
      const std::string p = r.get_string(root, "", key, "");
      if (p.empty()) r.fail(root, key, std::string("missing; expected a ") + what + " YAML path");
      return base / p;
    };
    const auto scenario = path_of("scenario", "scenario");
    const auto filter = path_of("filter", "filter template");
    const auto catalog = path_of("catalog", "sensor catalog");
    s.scenario = load_scenario(scenario);
    s.filter_template = load_filter(filter);
    s.catalog = load_catalog(catalog);
    s.inputs.push_back(scenario);
    s.inputs.push_back(filter);
    s.inputs.push_back(catalog);

    // The scenario gives the mission only: every suite brings its own sensors from the catalog
    // (physical values, amplitude 1), so the scenario's sensors, its preset (already applied to
    // those sensors by load_scenario, and only to them) and its resurfacing mode are dropped.
    s.scenario.preset.clear();
    s.scenario.imu.reset();
    s.scenario.dvl.reset();
    s.scenario.depth.reset();
    s.scenario.usbls.clear();
    s.scenario.surface_fix.reset();
    s.scenario.resurfacing.mode = sim::ResurfacingMode::None;
    if (const YAML::Node n = root["resurfacing"]; n.IsDefined()) {
      auto& m = s.scenario.resurfacing;
      r.expect_map(n, "resurfacing", {"period", "ascent_rate", "descent_rate", "dwell"});
      m.period = r.get_double(n, "resurfacing", "period", m.period, kPositive);
      m.ascent_rate = r.get_double(n, "resurfacing", "ascent_rate", m.ascent_rate, kPositive);
      m.descent_rate = r.get_double(n, "resurfacing", "descent_rate", m.descent_rate, kPositive);
      m.dwell = r.get_double(n, "resurfacing", "dwell", m.dwell, kNonNegative);
    }

    // Every sensor the catalog can put in a suite must have an input in the template.
    for (std::size_t k = 0; k < selection::kKindCount; ++k) {
      const auto kind = static_cast<SensorKind>(k);
      const auto options = s.catalog.options_of(kind);
      if (std::none_of(options.begin(), options.end(), [](const selection::SensorOption* o) { return !o->none; }))
        continue;
      const std::string name = sensor_name(kind);
      const auto& inputs = s.filter_template.inputs;
      if (std::none_of(inputs.begin(), inputs.end(), [&](const filter::InputConfig& in) { return in.sensor == name; }))
        r.fail(root["filter"], "filter",
               "the filter template has no input reading sensor '" + name + "', which the catalog's " +
                   selection::kind_name(kind) + " options produce");
    }

    read_target(r, root, s.target);
    if (root["budget"].IsDefined()) s.budget = r.require_double(root, "", "budget", kPositive);
    s.required = read_required(r, root, s.catalog);
    s.excluded = read_excluded(r, root, s.catalog);
    if (const YAML::Node n = root["sensitivity"]; n.IsDefined()) s.sensitivity = read_sensitivity(r, n, s);
    if (const YAML::Node n = root["search"]; n.IsDefined()) {
      r.expect_map(n, "search", {"prune", "monotone_shortcut"});
      s.prune = r.get_bool(n, "search", "prune", s.prune);
      s.monotone_shortcut = r.get_bool(n, "search", "monotone_shortcut", s.monotone_shortcut);
    }

    s.free = read_free_groups(r, root);
    if (const YAML::Node o = root["objective"]; o.IsDefined()) read_objective(r, o, s.objective);
    if (const YAML::Node o = root["optimizer"]; o.IsDefined()) read_optimizer(r, o, s.optimizer);
    read_seed_lists(r, root, s.training_seeds, s.validation_seeds);

    // The period search's target is the selection's: its upper 95 % bounds on the validation seeds.
    s.period.target_horizontal_mse = s.target.horizontal_mse.value_or(std::numeric_limits<double>::infinity());
    s.period.target_axis_mse = {s.target.x_mse, s.target.y_mse, s.target.z_mse};
    s.period.target_metric = s.target.metric;
    if (const YAML::Node p = root["period_search"]; p.IsDefined()) {
      if (p.IsMap() && p["target_horizontal_mse"].IsDefined())
        r.fail(p["target_horizontal_mse"], "period_search.target_horizontal_mse",
               "not used in a selection study: the period search meets the selection's target");
      r.expect_map(p, "period_search",
                   {"bounds", "tolerance", "method", "max_candidates", "candidates", "step", "refine"});
      s.period.mode = tuning::PeriodSearch::Mode::LongestFeasible;
      read_period_method(r, p, s.period);
    }
    return s;
  });
}

}  // namespace navtune::config
