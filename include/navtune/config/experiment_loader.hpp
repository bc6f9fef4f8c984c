#pragma once
#include "navtune/eval/experiment.hpp"

#include <filesystem>

namespace navtune::config {

/// Loads an experiment YAML:
///   name: table2
///   seeds: {first: 1, count: 20}        # or an explicit list [1, 2, 3]
///   runs:
///     - label: IMU+DVL
///       group: Table II                  # optional
///       scenario: ../scenarios/paper.yaml   # relative to this file
///       filter: ../filters/paper-imu-dvl.yaml
///       preset: as-run                   # optional override of the scenario's preset
///       resurfacing_period: 5            # optional override (s)
/// Errors in this file or in the files it names throw ConfigError.
eval::ExperimentSpec load_experiment(const std::filesystem::path& file);

/// Applies the overrides an experiment (or the paper reproduction) may set on a scenario.
void override_scenario(sim::ScenarioSpec& scenario, const std::string& preset, double resurfacing_period);

}  // namespace navtune::config
