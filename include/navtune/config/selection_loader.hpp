#pragma once
#include "navtune/selection/selection.hpp"

#include <filesystem>

namespace navtune::config {

/// Loads a selection study (configs/selection/*.yaml; paths inside are relative to the file):
///   name: default
///   scenario: ../scenarios/paper.yaml    # the mission; its sensors, preset and resurfacing
///                                        # mode are dropped (each suite brings its own)
///   resurfacing: {ascent_rate: 0.5, descent_rate: 0.5, dwell: 10, period: 60}   # optional
///   filter: ../filters/selection-template.yaml   # inputs for every sensor the catalog offers
///   catalog: ../sensors/catalog.yaml
///   target: {horizontal_mse: 0.5}        # and/or {x: .., y: .., z: ..} in m^2; at least one
///   budget: 50000                        # optional, > 0, in the catalog's currency
///   required: [imu, depth]               # kinds whose none option is excluded
///   search: {prune: true, monotone_shortcut: false}
///   free, objective, optimizer, training_seeds, validation_seeds: as in a tuning study
///   period_search: {bounds: [10, 80], tolerance: 10, method: bisection, max_candidates: 6}
///                                        # or method: grid with candidates or step, refine
/// The period search's target is `target` (no target_horizontal_mse there): mode
/// LongestFeasible, target_horizontal_mse = target.horizontal_mse or +infinity, and the per-axis
/// bounds. Without period_search the mode is Fixed at resurfacing.period. `inputs` lists the
/// selection file, the scenario, the filter template and the catalog. Errors throw ConfigError
/// naming the file, line:column and key.
selection::SelectionSpec load_selection(const std::filesystem::path& file);

}  // namespace navtune::config
