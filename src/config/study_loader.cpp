#include "navtune/config/study_loader.hpp"

#include "filter_fields.hpp"
#include "navtune/config/experiment_loader.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/config/tuned_loader.hpp"
#include "navtune/core/limits.hpp"
#include "study_fields.hpp"
#include "yaml_reader.hpp"

namespace navtune::config {

tuning::StudySpec load_study(const std::filesystem::path& file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    const YAML::Node& root = r.root();
    r.expect_map(root, "",
                 {"name", "scenario", "preset", "resurfacing_period", "filter", "node", "free", "objective",
                  "optimizer", "training_seeds", "validation_seeds", "period_search", "start_from", "start_values"});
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
    // The same configuration in the other robot_localization node (ekf_ or ukf_localization_node).
    s.filter.type = read_node_type(r, root, "", s.filter.type);
    s.inputs.push_back(base / scenario);
    s.inputs.push_back(base / filter);
    const std::string preset = r.get_string(root, "", "preset", "");
    if (!preset.empty() && preset != "as-intended" && preset != "as-run")
      r.fail(root["preset"], "preset", "expected as-intended or as-run, found '" + preset + "'");
    override_scenario(s.scenario, preset,
                      r.get_double(root, "", "resurfacing_period", 0.0, Range::positive_up_to(limits::kMaxDuration)));

    s.free = read_free_groups(r, root);
    for (const tuning::FreeGroup& g : s.free) {
      if (g.kind == tuning::FreeGroup::Kind::SigmaPoints && s.filter.type != filter::FilterType::Ukf)
        r.fail(root["free"]["ukf"], "free.ukf",
               "alpha, kappa and beta are the UKF's; this study's filter is the EKF (set node: ukf_localization_node)");
    }
    if (root["start_from"].IsDefined()) {
      const std::filesystem::path from = base / r.get_string(root, "", "start_from", "");
      s.start_values = load_tuned(from).values;
      s.inputs.push_back(from);
    }
    if (const YAML::Node v = root["start_values"]; v.IsDefined()) {
      if (!v.IsMap()) r.fail(v, "start_values", "expected a mapping of parameter names (Q.x, R.pose1, ...) to values");
      for (const auto& kv : v)
        s.start_values[kv.first.Scalar()] =
            r.as_double(kv.second, "start_values." + kv.first.Scalar(), Range::positive());
    }

    if (const YAML::Node o = root["objective"]; o.IsDefined()) read_objective(r, o, s.objective);
    if (const YAML::Node o = root["optimizer"]; o.IsDefined()) read_optimizer(r, o, s.optimizer);
    read_seed_lists(r, root, s.training_seeds, s.validation_seeds);
    // Tuning simulates every training seed and keeps their logs while it prepares them.
    check_run_fits(r, s.scenario, root["scenario"], "scenario", root["resurfacing_period"], "resurfacing_period",
                   base / filter, s.filter, s.training_seeds.size(), root["training_seeds"], "training_seeds");
    if (const YAML::Node p = root["period_search"]; p.IsDefined()) {
      r.expect_map(
          p, "period_search",
          {"target_horizontal_mse", "bounds", "tolerance", "method", "max_candidates", "candidates", "step", "refine"});
      if (s.scenario.resurfacing.mode == sim::ResurfacingMode::None)
        r.fail(p, "period_search",
               "the scenario has no resurfacing (resurfacing.mode none): there is no period to search");
      s.period.mode = tuning::PeriodSearch::Mode::LongestFeasible;
      s.period.target_horizontal_mse = r.require_double(p, "period_search", "target_horizontal_mse", Range::positive());
      read_period_method(r, p, s.period);
    }
    return s;
  });
}

}  // namespace navtune::config
