#pragma once
// Running a tuning study: the optimiser's view of the filter parameters (log-scaled, bounded),
// the objective averaged over training seeds (simulated once, replayed at every evaluation), an
// evaluation log that makes interrupted runs resumable, validation on held-out seeds, and the
// search for the longest resurfacing period that meets an accuracy target.
#include "navtune/eval/consistency.hpp"
#include "navtune/eval/experiment.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/optim/optimizer.hpp"
#include "navtune/parallel/cluster.hpp"
#include "navtune/tuning/multistart.hpp"
#include "navtune/tuning/parameters.hpp"
#include "navtune/tuning/replay_objective.hpp"
#include "navtune/tuning/study.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace navtune::tuning {

struct FreeParameter {
  std::string name;        // "Q.x", "P0.yaw", "R.pose1" (a scale), "Rvar.pose1" (a variance)
  std::size_t flat_index;  // index into to_vector(FilterParameters)
  double lower, upper;     // in natural units
  bool log_scale;
  double unit = 1.0;  // natural value = unit * flat value (a part's declared variance for Rvar)
  double value_in(const std::vector<double>& flat) const { return unit * flat[flat_index]; }
};

/// Maps optimiser vectors x (log of the value where log-scaled) to FilterParameters and back.
/// A start value for a name that is not a free parameter of the study.
class UnknownStartValue : public InvalidArgument {
 public:
  UnknownStartValue(std::string name, std::string problem)
      : InvalidArgument("start value for '" + name + "': " + problem),
        name_(std::move(name)),
        problem_(std::move(problem)) {}
  const std::string& name() const { return name_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string name_, problem_;
};

class ParameterSpace {
 public:
  /// Resolves the groups' names against the stream's parts; throws InvalidArgument on an unknown
  /// name, or UnknownStartValue on a start value for anything but a free parameter (naming it and
  /// listing the free ones). A start value outside its bounds is moved to the nearest bound.
  ParameterSpace(const FilterParameters& base, const std::vector<FreeGroup>& groups,
                 const filter::MeasurementStream& stream, const std::map<std::string, double>& start_values = {});
  std::size_t size() const { return free_.size(); }
  const std::vector<FreeParameter>& parameters() const { return free_; }
  std::vector<double> start() const { return to_x(base_); }
  std::vector<double> lower() const;
  std::vector<double> upper() const;
  std::vector<double> to_x(const FilterParameters& p) const;
  FilterParameters from_x(const std::vector<double>& x) const;
  /// Chain rule: d f / d x from d f / d parameter.
  std::vector<double> gradient_in_x(const std::vector<double>& x, const FilterParameters& gradient) const;

 private:
  FilterParameters base_;
  std::vector<FreeParameter> free_;
};

/// The objective over several seeds of one scenario: each seed is simulated once, its
/// measurements prepared once; an evaluation replays all of them (in parallel threads) and
/// averages in seed order, so the value does not depend on the thread count.
///
/// In an MPI job (`cluster` distributed) every rank holds the seeds i with i % size == rank and
/// replays only those; an evaluation is collective: every rank must call it with the same
/// parameters, the per-seed values (and gradients) are gathered to every rank and summed there in
/// seed order, exactly as one process sums them, so every rank gets the same bits whatever the
/// number of ranks. A failure on any rank is thrown on every rank, naming the rank.
class TrainingObjective {
 public:
  TrainingObjective(const sim::ScenarioSpec& scenario, const filter::FilterConfig& filter,
                    const std::vector<std::uint64_t>& seeds, const ObjectiveOptions& options, unsigned threads,
                    const parallel::Cluster& cluster = parallel::Cluster::single(), GradientOptions gradient = {});
  double value(const FilterParameters& p) const;
  double value_and_gradient(const FilterParameters& p, FilterParameters& gradient) const;
  /// The objective and the consistency measures (ObjectiveOptions::measures), each averaged over
  /// the seeds in seed order, with their gradients when `with_gradients`.
  ReplayOutputs evaluate(const FilterParameters& p, bool with_gradients) const;
  /// The first seed's measurement stream (every rank has it, whichever seeds it replays).
  const filter::MeasurementStream& stream() const { return first_stream_ ? *first_stream_ : streams_.front(); }
  /// The first seed's sensors (their declared noise gives the base R of each part).
  const std::vector<log::SensorSeries>& sensors() const { return sensors_; }
  FilterParameters base() const;
  /// The gradient's tape over all seeds (every rank's), as planned: the largest tape, segment
  /// count and checkpoints of any one seed (each seed runs its own gradient).
  GradientMemory planned_memory() const;

 private:
  // Per seed: the value, the measures, then with gradients the objective's flat gradient and each
  // measure's; this rank's seeds, or in an MPI job all seeds' in seed order.
  std::vector<std::vector<double>> gather(const FilterParameters& p, bool with_gradient) const;

  filter::FilterConfig filter_;
  const parallel::Cluster& cluster_;
  std::size_t seed_count_;
  std::vector<filter::MeasurementStream> streams_;  // this rank's seeds (all of them in one process)
  std::vector<ReplayObjective> objectives_;
  std::unique_ptr<filter::MeasurementStream> first_stream_;  // when the first seed is another rank's
  std::vector<log::SensorSeries> sensors_;
  unsigned threads_;
  std::size_t measure_count_;
  GradientMemory memory_;  // planned_memory()
};

/// One evaluation, as logged.
struct Evaluation {
  int candidate = 0;    // index of the period candidate (0 for a fixed period)
  double period = 0.0;  // resurfacing period it was evaluated at (0: none)
  std::vector<double> x;
  double value = 0.0;
  std::vector<double> gradient;  // empty when not computed
  // The consistency measures (the study's objective.subject_to order) and, with the gradient,
  // theirs (in optimiser coordinates, as `gradient`); empty in a study without constraints.
  std::vector<double> measures;
  std::vector<std::vector<double>> measure_gradients;
};

/// Every evaluation appended to <dir>/evaluations.csv as it happens (flushed), so an interrupted
/// run loses nothing; with resume, the recorded evaluations answer repeated requests, and as the
/// optimisers are deterministic a resumed run retraces its path at no cost and continues.
class EvaluationLog {
 public:
  /// Creates the log, or with `resume` reads an existing one. Throws IoError when the file
  /// exists without resume, and DataError when a resumed log belongs to other inputs (its
  /// parameter names or input hash differ).
  /// In an MPI job only the root rank reads and writes the file; it sends what it read to the
  /// others, which keep the same records in memory (so every rank answers the same requests from
  /// the log and the ranks stay in step).
  /// `measures` names the consistency measures each evaluation carries (columns m:NAME and, per
  /// parameter, gm:NAME:PARAMETER; none, and the columns are absent, without constraints).
  EvaluationLog(const std::filesystem::path& file, std::vector<std::string> names, std::string input_hash, bool resume,
                const parallel::Cluster& cluster = parallel::Cluster::single(), std::vector<std::string> measures = {});
  EvaluationLog(const EvaluationLog&) = delete;
  ~EvaluationLog();

  const Evaluation* find(int candidate, const std::vector<double>& x, bool need_gradient) const;
  void append(const Evaluation& e);
  std::size_t recorded() const { return records_.size(); }
  std::size_t replayed() const { return replayed_; }
  void count_replay() { ++replayed_; }

 private:
  std::filesystem::path file_;
  bool writes_ = true;  // false on the ranks of an MPI job other than the root
  std::vector<std::string> names_;
  std::vector<std::string> measures_;
  std::vector<Evaluation> records_;
  std::map<std::pair<int, std::vector<double>>, std::size_t> index_;
  std::FILE* out_ = nullptr;
  std::size_t replayed_ = 0;
};

struct ProgressReport {
  int candidate;
  double period;
  int evaluation;  // evaluations so far in this candidate
  int budget;      // max evaluations
  double value, best;
  double evaluations_per_second;
  double eta_seconds;  // to the first limit reached at the current pace: evaluations or iterations
  int iteration = 0;   // optimiser iterations completed in the current run (NLopt: evaluations)
  int max_iterations = 0;
};
using ProgressCallback = std::function<void(const ProgressReport&)>;

/// A consistency measure held inside its band while the objective is minimised
/// (objective.subject_to), and where the tuned filter left it on the training seeds.
struct ConsistencyConstraint {
  Measure measure;
  eval::Band band;
  double training = std::numeric_limits<double>::quiet_NaN();  // at the tuned point
  // Inside the band to the optimiser's tolerance (the constraints are on log M).
  bool satisfied() const {
    return std::log(training) >= std::log(band.lower) - kConstraintTolerance &&
           std::log(training) <= std::log(band.upper) + kConstraintTolerance;
  }
};

/// The band of each measure. A NEES block's mean per dof over `training_seeds` seeds: the
/// two-sided 95 % band of a mean of seeds x dof unit chi-square terms, i.e. as if each seed's
/// time-averaged NEES were one draw of chi2_dof / dof. The rows of one run are correlated, so they
/// add no degrees of freedom here: the band a consistent filter's per-time ensemble test has,
/// the widest (least demanding) reading of the time average. A part's NIS per dof over
/// `nis_dof_sums[k]` fused entries (its innovations are white for a consistent filter): the band
/// of a mean of that many unit chi-square terms.
/// `band` (objective.subject_to.band), when given, replaces both: a calibration target, not a test.
std::vector<ConsistencyConstraint> consistency_constraints(const std::vector<Measure>& measures,
                                                           std::size_t training_seeds,
                                                           const std::optional<std::array<double, 2>>& band = {},
                                                           const std::vector<double>& nis_dof_sums = {});

/// The log's record of an evaluation at optimiser point x: its outputs with every gradient taken
/// to optimiser coordinates (none when `out` has none).
Evaluation evaluation_record(int candidate, double period, const std::vector<double>& x, const ReplayOutputs& out,
                             const ParameterSpace& space, bool with_gradients);

/// Adds to `problem` the constraints that hold each measure in its band, in log (M spans decades
/// between an overconfident and a timid filter): log(lower) - log(M) <= 0 and log(M) - log(upper)
/// <= 0, measure k of `evaluation_at(x, with_gradient)` (an Evaluation whose measures and, when
/// asked, measure_gradients are in optimiser coordinates). The callback must outlive the problem.
void add_band_constraints(optim::Problem& problem, const std::vector<ConsistencyConstraint>& constraints,
                          std::function<Evaluation(const std::vector<double>&, bool)> evaluation_at);

struct TuneResult {
  double period = 0.0;  // 0 for a scenario without resurfacing
  // The chosen start's result, its iterations and evaluations summed over every start.
  optim::Result optimizer;
  SearchOutcome search;  // screening and every start
  FilterParameters initial, tuned;
  filter::FilterConfig tuned_filter;
  double training_before = 0.0, training_after = 0.0;
  std::vector<std::pair<int, double>> history;  // (evaluation, value) in order
  std::vector<bool> history_feasible;           // with constraints: whether each one's point was feasible
  eval::RunSummary validation_before, validation_after;
  double horizontal_upper = 0.0;  // upper 95 % bound of mse_x + mse_y, validation, tuned
  bool feasible = true;
  GradientMemory gradient_memory;                  // the last gradient's tape (the largest seed's)
  std::vector<ConsistencyConstraint> constraints;  // objective.subject_to (empty: none)
};

struct StudyResult {
  std::string name;
  std::string input_hash;
  std::vector<FreeParameter> parameters;  // the free parameters, in the optimiser's order
  std::vector<TuneResult> candidates;     // in the order they were tuned
  int chosen = 0;                         // the answer; -1 when no candidate met the target
  bool period_searched = false;
  std::string period_method;
  double target_horizontal_mse = 0.0;
};

struct RunOptions {
  std::filesystem::path out;  // evaluation log goes here
  bool resume = false;
  unsigned threads = 0;  // per rank (0: the machine's cores shared among the job's ranks on it)
  ProgressCallback progress;
  // The processes sharing the study: in an MPI job every rank calls run_study with the same
  // study; they split the training and validation seeds, and only the root writes files.
  const parallel::Cluster* cluster = &parallel::Cluster::single();
};

/// How far a validated filter is from the period search's targets, relative to each: the largest
/// (upper 95 % bound - target) / target over the horizontal target and every per-axis one.
/// At most 0: the targets are met.
double target_violation(const PeriodSearch& ps, const eval::RunSummary& validation);

/// FNV-1a hash (hex) of the contents of every file the study read.
std::string input_hash(const StudySpec& spec);

/// The filter configuration with the tuned Q and P0 diagonals and, per input, the tuned R as
/// explicit variances (covariance_source: variances): each part's scale times its base variance.
filter::FilterConfig tuned_filter(const filter::FilterConfig& base, const filter::MeasurementStream& stream,
                                  const std::vector<log::SensorSeries>& sensors, const FilterParameters& tuned);

/// Tunes (and validates) at the scenario's own period, or searches the period (see
/// PeriodSearch). Throws on configuration problems; optimiser failures are in the result.
StudyResult run_study(const StudySpec& spec, const RunOptions& options);

}  // namespace navtune::tuning
