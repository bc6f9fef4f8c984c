#pragma once
#include "navtune/tuning/study.hpp"

#include <filesystem>

namespace navtune::config {

/// Loads tuning/studies/*.yaml (paths inside are relative to the study file):
///   name: imu-dvl-usbl
///   scenario: ../../configs/scenarios/paper.yaml
///   preset: as-run                       # optional override
///   resurfacing_period: 5                # optional override (or the period search below)
///   filter: ../../configs/filters/paper-imu-dvl-usbl.yaml
///   free:
///     process_noise: {entries: all, bounds: [1e-8, 1e2]}
///     measurement_scale: {entries: all, bounds: [1e-3, 1e3]}
///     initial_covariance: {entries: [x, y], bounds: [1e-9, 1e2]}
///   objective: {kind: mse, weights: {x: 1, y: 1}, nees_weight: 0}
///   optimizer: {name: ipopt, max_iterations: 60, max_evaluations: 400, relative_tolerance: 1e-6, max_seconds: 0}
///   training_seeds: {first: 101, count: 4}
///   validation_seeds: {first: 1001, count: 20}
///   period_search: {target_horizontal_mse: 1.0, bounds: [5, 120], tolerance: 2, method: bisection}
/// Errors throw ConfigError naming the file, line:column and key.
tuning::StudySpec load_study(const std::filesystem::path& file);

}  // namespace navtune::config
