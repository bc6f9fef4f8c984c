#pragma once
// The tuning-study fields shared by the study loader and the selection loader: free parameter
// groups, objective, optimiser, training and validation seeds, and the period search's method
// and bracket. Private to the library; errors are ConfigError through the YamlReader.
#include "navtune/filter/filter_config.hpp"
#include "navtune/optim/optimizer.hpp"
#include "navtune/sim/scenario_spec.hpp"
#include "navtune/tuning/replay_objective.hpp"
#include "navtune/tuning/study.hpp"
#include "yaml_reader.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace navtune::config {

/// `free: {process_noise: {...}, measurement_scale: {...}, initial_covariance: {...}}` read from
/// `root`; missing, or with no group, is an error.
std::vector<tuning::FreeGroup> read_free_groups(const YamlReader& r, const YAML::Node& root);

/// `objective: {kind, weights, nees_weight}` (a defined node) into `out`, whose values are the
/// defaults for keys left out.
void read_objective(const YamlReader& r, const YAML::Node& node, tuning::ObjectiveOptions& out);

/// `optimizer: {name, max_iterations, max_evaluations, relative_tolerance, max_seconds,
/// stagnation, first_order, plateau}` (a defined node) into `out`; `stagnation` is `off` or
/// {iterations, relative_improvement}, `first_order` {elasticity_below}, `plateau` `off` or
/// {rounds, flat_below, min_improvement}; keys left out keep `out`'s values.
void read_optimizer(const YamlReader& r, const YAML::Node& node, optim::Settings& out);

/// `gradient: {tape_memory_mb}` (a defined node) into `out`: the tape bound per seed, in MB
/// (1e6 bytes), a positive number.
void read_gradient(const YamlReader& r, const YAML::Node& node, tuning::GradientOptions& out);

/// `screening: off` or `screening: {elasticity_below: t}` (a defined node) into `out`.
void read_screening(const YamlReader& r, const YAML::Node& node, tuning::Screening& out);

/// `starts: {count, spread, seed}` (a defined node) into `out`, whose values are the defaults.
void read_starts(const YamlReader& r, const YAML::Node& node, tuning::MultiStart& out);

/// `training_seeds` and `validation_seeds` of `root` (both required, held-out seeds must differ).
void read_seed_lists(const YamlReader& r, const YAML::Node& root, std::vector<std::uint64_t>& training,
                     std::vector<std::uint64_t>& validation);

/// The period search's method and its parameters from `node` (whose keys the caller has checked)
/// into `out`: `method` (bisection, nlopt:LN_COBYLA, nlopt:GN_ISRES, or grid), `bounds`,
/// `tolerance`, `max_candidates`, and for grid `candidates` or `step`, and `refine`. The mode and
/// the target are the caller's.
void read_period_method(const YamlReader& r, const YAML::Node& node, tuning::PeriodSearch& out);

/// Before a scenario (with a study's or experiment's overrides) is simulated and a filter run
/// over it: the scenario's size (sim::check_scenario_size, reported at `period_at` for the
/// resurfacing period, else at `scenario_at`), `logs_held` logs of it held at once within the
/// rows budget (reported at `seeds_at`, `seeds_key`), and the filter's fit with its sensors
/// (check_filter_fits, reported in the filter file).
void check_run_fits(const YamlReader& r, const sim::ScenarioSpec& scenario, const YAML::Node& scenario_at,
                    const std::string& scenario_key, const YAML::Node& period_at, const std::string& period_key,
                    const std::filesystem::path& filter_file, const filter::FilterConfig& filter, std::size_t logs_held,
                    const YAML::Node& seeds_at, const std::string& seeds_key);

}  // namespace navtune::config
