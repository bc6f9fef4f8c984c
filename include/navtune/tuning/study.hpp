#pragma once
// A tuning study (tuning/studies/*.yaml): what is tuned within which bounds, the objective, the
// optimiser, training and held-out validation seeds, and what to do with the resurfacing period.
#include "navtune/eval/accuracy.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/optim/optimizer.hpp"
#include "navtune/sim/scenario_spec.hpp"
#include "navtune/tuning/replay_objective.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace navtune::tuning {

/// One family of free parameters: Q diagonal entries (by state name), P0 diagonal entries,
/// measurement-part scales on the declared R (by part name, e.g. "pose1", "imu0.orientation"),
/// measurement-part variances themselves (same names; in the sensor's units squared, for parts
/// whose fused entries share one declared variance), or the UKF's sigma-point parameters (alpha,
/// kappa, beta).
struct FreeGroup {
  enum class Kind {
    ProcessNoise,
    InitialCovariance,
    MeasurementScale,
    MeasurementVariance,
    SigmaPoints
  } kind = Kind::ProcessNoise;
  std::vector<std::string> names;  // "all" expands to every entry
  double lower = 1e-8, upper = 1e3;
  bool log_scale = true;  // search log(value): variances span decades
};

struct PeriodSearch {
  enum class Mode { Fixed, LongestFeasible } mode = Mode::Fixed;
  // LongestFeasible: the longest resurfacing period whose tuned filter keeps the upper 95 %
  // confidence bound of the horizontal position MSE (mse_x + mse_y) on the validation seeds at or
  // below the target.
  double target_horizontal_mse = 1.0;  // m^2 (infinity: per-axis targets only)
  // Optional per-axis bounds on the upper 95 % bound of mse_x, mse_y, mse_z, met as well.
  std::array<std::optional<double>, 3> target_axis_mse;
  // Optional bound on a horizontal accuracy statistic (2DRMS, CEP50, CEP95, max or final error)
  // of the tuned filter, pooled over the validation seeds and their time samples (no interval).
  std::optional<eval::AccuracyBound> target_metric;
  double lower = 1.0, upper = 120.0;  // s
  double tolerance = 1.0;             // s, bracket width at which the search stops
  // bisection, grid, or nlopt:LN_COBYLA / nlopt:GN_ISRES. The tuned MSE is neither smooth nor
  // monotone in the period (see the README), so `grid` is the robust choice: it tunes every grid
  // period, shortest first, and answers the longest feasible one.
  std::string method = "bisection";
  std::vector<double> grid;  // grid: the periods (s), ascending; empty: lower, lower + step, ..., upper
  double step = 0.0;         // grid: spacing over [lower, upper] when `grid` is empty
  bool refine = false;       // grid: then bisect between the longest feasible grid period and the next
  int max_candidates = 12;   // periods tuned at most
};

/// The grid periods of a grid search (the explicit list, or the bounds stepped; always ascending).
std::vector<double> grid_periods(const PeriodSearch& search);

/// One imported recording of a study.
struct RecordingLog {
  std::string name;  // the recording's file as the study gives it
  log::MeasurementLog log;
};

struct RecordingData {
  std::string mapping;  // the mapping file as the study gives it
  std::vector<RecordingLog> train, validate;
  /// A time split of the single training recording: the training part ends at this fraction of
  /// the recording's span (its first to last sample stamp), the held-out part is the rest. 0: no
  /// split (validation recordings instead).
  double train_until = 0.0;
  /// The sensor whose positions are the reference of the error objective; "" = none (the
  /// innovation likelihood).
  std::string reference;
  /// Each log sensor's topic in the recordings (from the mapping), for the exported parameter file.
  std::map<std::string, std::string> topics;
};

/// The optimiser settings a study starts from: the stagnation rule on (the best objective improved
/// by less than 1e-5, relative, over 10 iterations), which ends a run only where navtune's
/// first-order test holds (largest elasticity 1e-3), and three rounds of plateau escape.
inline optim::Settings default_optimizer_settings() {
  optim::Settings s;
  s.stagnation = {10, 1e-5};
  s.plateau.rounds = 3;
  return s;
}

/// Screening: the elasticities |d log J / d log theta| of every parameter at the configured start
/// and at the optimum reached from it, those below the threshold at both reported as flat (a
/// parameter the data barely constrain); 0 turns it off.
struct Screening {
  double elasticity_below = 1e-6;
};

/// Multi-start: the configured start plus count - 1 perturbations of it drawn from `seed`, each
/// run to the stopping rule; the lowest training objective wins.
struct MultiStart {
  int count = 1;
  double spread = 1.0;  // standard deviation of the perturbation (see perturbed_starts)
  std::uint64_t seed = 1;
};

struct StudySpec {
  std::string name;
  std::filesystem::path file;                 // the study file (for the input hash)
  std::vector<std::filesystem::path> inputs;  // every file the study read (hash)
  sim::ScenarioSpec scenario;
  filter::FilterConfig filter;
  std::vector<FreeGroup> free;
  // Start values by parameter name ("Q.x", "R.pose1", ...), overriding the filter's own: from a
  // tuned.yaml (start_from) and then explicit ones (start_values). Unnamed parameters start at
  // the filter's values; a name that is not a free parameter of the study is an error.
  std::map<std::string, double> start_values;
  // Where each start value was given (its start_values entry, or the start_from key), so that
  // a name that is no free parameter is reported at that file, line and column.
  struct Mark {
    std::string file;
    int line = 0, column = 0;
  };
  std::map<std::string, Mark> start_value_marks;
  ObjectiveOptions objective;
  optim::Settings optimizer = default_optimizer_settings();
  GradientOptions gradient;     // `gradient: {tape_memory_mb}`
  bool gradient_given = false;  // the study set it (then the report states it)
  Screening screening;
  MultiStart starts;
  std::vector<std::uint64_t> training_seeds;
  std::vector<std::uint64_t> validation_seeds;
  PeriodSearch period;
  // A study on recordings (tuning/recording_study.hpp): no scenario, seeds or period search.
  std::optional<RecordingData> recordings;
};

}  // namespace navtune::tuning
