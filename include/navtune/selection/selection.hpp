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
  std::optional<double> budget;      // total cost ceiling; dearer suites are not evaluated
  std::vector<SensorKind> required;  // kinds whose "none" option is excluded
  // How every suite is tuned (the tuning study's fields).
  std::vector<tuning::FreeGroup> free;
  tuning::ObjectiveOptions objective;
  optim::Settings optimizer = tuning::default_optimizer_settings();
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
