#pragma once
#include "navtune/sim/scenario_spec.hpp"

#include <filesystem>

namespace navtune::config {

/// Loads configs/scenarios/*.yaml into a ScenarioSpec. Every problem (missing file, YAML syntax,
/// unknown key, wrong type, out-of-range value, an unflyable mission) throws ConfigError naming
/// the file, line:column, the key and what was expected.
sim::ScenarioSpec load_scenario(const std::filesystem::path& file);

}  // namespace navtune::config
