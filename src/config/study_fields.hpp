#pragma once
// The tuning-study fields shared by the study loader and the selection loader: free parameter
// groups, objective, optimiser, training and validation seeds, and the period search's method
// and bracket. Private to the library; errors are ConfigError through the YamlReader.
#include "navtune/optim/optimizer.hpp"
#include "navtune/tuning/replay_objective.hpp"
#include "navtune/tuning/study.hpp"
#include "yaml_reader.hpp"

#include <cstdint>
#include <vector>

namespace navtune::config {

/// `free: {process_noise: {...}, measurement_scale: {...}, initial_covariance: {...}}` read from
/// `root`; missing, or with no group, is an error.
std::vector<tuning::FreeGroup> read_free_groups(const YamlReader& r, const YAML::Node& root);

/// `objective: {kind, weights, nees_weight}` (a defined node) into `out`, whose values are the
/// defaults for keys left out.
void read_objective(const YamlReader& r, const YAML::Node& node, tuning::ObjectiveOptions& out);

/// `optimizer: {name, max_iterations, max_evaluations, relative_tolerance, max_seconds}` (a
/// defined node) into `out`.
void read_optimizer(const YamlReader& r, const YAML::Node& node, optim::Settings& out);

/// `training_seeds` and `validation_seeds` of `root` (both required, held-out seeds must differ).
void read_seed_lists(const YamlReader& r, const YAML::Node& root, std::vector<std::uint64_t>& training,
                     std::vector<std::uint64_t>& validation);

/// The period search's method and its parameters from `node` (whose keys the caller has checked)
/// into `out`: `method` (bisection, nlopt:LN_COBYLA, nlopt:GN_ISRES, or grid), `bounds`,
/// `tolerance`, `max_candidates`, and for grid `candidates` or `step`, and `refine`. The mode and
/// the target are the caller's.
void read_period_method(const YamlReader& r, const YAML::Node& node, tuning::PeriodSearch& out);

}  // namespace navtune::config
