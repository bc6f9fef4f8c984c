#include "navtune/config/experiment_loader.hpp"

#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/core/limits.hpp"
#include "study_fields.hpp"
#include "yaml_reader.hpp"

namespace navtune::config {

void override_scenario(sim::ScenarioSpec& scenario, const std::string& preset, double resurfacing_period) {
  if (!preset.empty()) sim::apply_preset(scenario, preset);
  if (resurfacing_period > 0.0) scenario.resurfacing.period = resurfacing_period;
}

eval::ExperimentSpec load_experiment(const std::filesystem::path& file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    const YAML::Node& root = r.root();
    r.expect_map(root, "", {"name", "seeds", "runs"});
    eval::ExperimentSpec spec;
    spec.name = r.get_string(root, "", "name", file.stem().string());
    // The name is the default output directory's (out/<name>): a plain name, never a path.
    if (spec.name.empty() || spec.name == "." || spec.name == ".." ||
        spec.name.find_first_of("/\\") != std::string::npos)
      r.fail(root["name"], "name",
             "expected a plain name (it names the output directory out/<name>), found '" + spec.name + "'");
    spec.seeds = r.seed_list(root["seeds"], "seeds");
    const YAML::Node runs = root["runs"];
    if (!runs.IsDefined() || !runs.IsSequence() || runs.size() == 0)
      r.fail(runs.IsDefined() ? runs : root, "runs", "expected a list of runs");
    const std::filesystem::path base = file.parent_path();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string p = "runs[" + std::to_string(i) + "]";
      const YAML::Node n = runs[i];
      r.expect_map(n, p, {"label", "group", "scenario", "filter", "preset", "resurfacing_period"});
      eval::ExperimentRun run;
      run.label = r.get_string(n, p, "label", "run " + std::to_string(i + 1));
      run.group = r.get_string(n, p, "group", "");
      const std::string scenario = r.get_string(n, p, "scenario", "");
      const std::string filter = r.get_string(n, p, "filter", "");
      if (scenario.empty()) r.fail(n, p + ".scenario", "missing; expected a scenario YAML path");
      if (filter.empty()) r.fail(n, p + ".filter", "missing; expected a filter YAML path");
      run.scenario = load_scenario(base / scenario);
      run.filter = load_filter(base / filter);
      const std::string preset = r.get_string(n, p, "preset", "");
      if (!preset.empty() && preset != "as-intended" && preset != "as-run")
        r.fail(n["preset"], p + ".preset", "expected as-intended or as-run, found '" + preset + "'");
      const double period = r.get_double(n, p, "resurfacing_period", 0.0, Range::positive_up_to(limits::kMaxDuration));
      override_scenario(run.scenario, preset, period);
      check_run_fits(r, run.scenario, n["scenario"], p + ".scenario", n["resurfacing_period"],
                     p + ".resurfacing_period", base / filter, run.filter, 1, root["seeds"], "seeds");
      spec.runs.push_back(std::move(run));
    }
    return spec;
  });
}

}  // namespace navtune::config
