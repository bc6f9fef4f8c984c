#pragma once
// A selection study (configs/selection/*.yaml): the scenario, the catalog, the accuracy target and
// how each candidate suite is tuned; the search for the cheapest suite that meets the target.
#include "navtune/filter/filter_config.hpp"
#include "navtune/optim/optimizer.hpp"
#include "navtune/selection/catalog.hpp"
#include "navtune/sim/scenario_spec.hpp"
#include "navtune/tuning/replay_objective.hpp"
#include "navtune/tuning/study.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace navtune::selection {

/// Met on the validation seeds when the upper 95 % confidence bound (Student t) of the mean MSE is
/// at or below every MSE bound given, and the pooled horizontal statistic (if given) at or below
/// its bound.
struct AccuracyTarget {
  std::optional<double> horizontal_mse;       // m^2, on mse_x + mse_y
  std::optional<double> x_mse, y_mse, z_mse;  // m^2, per axis
  std::optional<eval::AccuracyBound> metric;  // {metric: cep95, max: 2.0} (m)
};

/// The sensitivity of the answer: the cheapest suite meeting each bound on the target's metric,
/// on the same survey flown for each duration. Each suite is tuned once, on the selection's own
/// mission; each duration re-validates the tuned filters on its own missions.
struct SensitivitySpec {
  std::vector<double> durations;   // s of survey
  std::vector<double> targets;     // m, bounds on the selection target's metric
  std::optional<double> max_cost;  // suites whose lower bound exceeds it are not tuned for the table
};

struct SelectionSpec {
  std::string name;
  std::filesystem::path file;
  std::vector<std::filesystem::path> inputs;  // every file read (for the input hash)
  // The mission, and the resurfacing manoeuvre's rates and dwell; its sensors are replaced by
  // each suite's options.
  sim::ScenarioSpec scenario;
  // Inputs for every sensor name the catalog can produce ("imu", "dvl", "depth", "usbl",
  // "surface_fix"); a suite's filter keeps the inputs whose sensor it has.
  filter::FilterConfig filter_template;
  Catalog catalog;
  AccuracyTarget target;
  std::optional<double> budget;       // total cost ceiling; dearer suites are not evaluated
  std::vector<SensorKind> required;   // kinds whose "none" option is excluded
  std::vector<std::string> excluded;  // catalog option ids this selection leaves out (e.g. no drone at depth)
  std::optional<SensitivitySpec> sensitivity;
  // How every suite is tuned (the tuning study's fields). The stagnation rule is off unless the
  // selection's optimizer block sets it: every suite gets the same fixed budget, so that where
  // each one's search happened to level off does not decide the comparison.
  std::vector<tuning::FreeGroup> free;
  tuning::ObjectiveOptions objective;
  optim::Settings optimizer;
  std::vector<std::uint64_t> training_seeds;
  std::vector<std::uint64_t> validation_seeds;
  // The resurfacing-period search for suites with a surface fix (its target is `target`).
  tuning::PeriodSearch period;
  // Search options. Pruning skips suites whose cost lower bound exceeds the cheapest feasible
  // total found: it cannot change the chosen suite, but the Pareto front is then complete only
  // up to that cost. The monotonicity shortcut infers "infeasible" for a suite whose options are
  // all graded at or below those of an evaluated infeasible suite (an assumption; off by default).
  bool prune = true;
  bool monotone_shortcut = false;
};

}  // namespace navtune::selection
