#pragma once
// The search for the cheapest sensor suite whose tuned filter meets the accuracy target, and the
// Pareto front of cost against accuracy. Every suite is one combination of catalog options (one
// per kind, "none" where allowed); each is tuned as a tuning study (with the longest feasible
// resurfacing period when it has a surface fix) and validated on held-out seeds.
#include "navtune/eval/statistics.hpp"
#include "navtune/parallel/cluster.hpp"
#include "navtune/selection/selection.hpp"
#include "navtune/tuning/tuner.hpp"

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace navtune::selection {

struct Suite {
  std::array<const SensorOption*, kKindCount> options{};  // one per kind, a `none` option where absent
  std::string id;              // e.g. "imu-mems.dvl-none.usbl-seatrac.depth-bar30.surface_fix-none"
  double hardware_cost = 0.0;  // sum of the options' prices
  const SensorOption& option(SensorKind k) const { return *options[static_cast<std::size_t>(k)]; }
  bool has(SensorKind k) const { return !option(k).none; }
};

enum class SuiteStatus {
  Feasible,    // tuned and validated: meets the target
  Infeasible,  // tuned and validated: misses it at every period searched, each period's tuning converged
  // Tuned and validated: misses the target, but the tuning of a period it was judged on did not
  // converge (first order), so the sensors may still meet it: not a proven "no".
  TuningLimited,
  InferredInfeasible,  // not tuned: dominated by an infeasible suite (monotonicity shortcut)
  Pruned,              // not tuned: its cost lower bound exceeds the chosen suite's cost
  OverBudget           // not tuned: its cost lower bound exceeds the budget
};
const char* status_name(SuiteStatus s);
/// Tuned and validated (Feasible, Infeasible, TuningLimited): the suite has a measured outcome.
bool is_tuned(SuiteStatus s);

struct SuiteOutcome {
  Suite suite;
  SuiteStatus status = SuiteStatus::Pruned;
  double cost_lower_bound = 0.0;  // hardware + operations at the longest period allowed
  // Tuned suites (Feasible, Infeasible, TuningLimited) only:
  double period = 0.0;                // resurfacing period (s) of the reported candidate; 0: no surface fix
  double operations_cost = 0.0;       // resurfacing cost at that period over the planned hours
  double total_cost = 0.0;            // hardware + operations
  std::array<eval::MeanCi, 3> mse{};  // validation MSE of the tuned filter, x y z (m^2)
  eval::MeanCi horizontal;            // of mse_x + mse_y per seed (m^2)
  double horizontal_upper = 0.0;      // horizontal.mean + horizontal.half_width
  // Pooled horizontal accuracy of the tuned filter on the validation seeds (tuned suites; the
  // outcome log records it when the target bounds one of its statistics).
  eval::HorizontalAccuracy accuracy;
  bool accuracy_known = false;
  std::string optimizer_status;  // how the reported candidate's tuning ended (why not, when it did not converge)
  // Whether the verdict rests on converged tunings: a first-order criterion held at the tuned
  // point of every candidate period judged (an "infeasible" is proven only then).
  bool converged = false;
  int unconverged = 0;              // candidates whose tuning did not converge
  std::string criterion;            // the reported candidate's criterion ("" when its tuning did not converge)
  double largest_elasticity = 0.0;  // largest remaining |d log J / d log theta| free to move, over the candidates
  int candidates = 0;               // periods tuned (1 without a surface fix)
  int evaluations = 0;              // objective evaluations over all candidates
  std::string directory;            // relative to the output directory: "suites/<id>"
  std::string inferred_from;        // InferredInfeasible: the id of the dominating infeasible suite
};

struct SelectionResult {
  std::string name;
  std::string input_hash;
  std::string currency;
  std::vector<SuiteOutcome> suites;  // every combination, ascending cost lower bound (ties: id)
  int chosen = -1;                   // index of the cheapest feasible suite; -1: none meets the target
  std::vector<int> pareto;           // Pareto-optimal tuned suites (total cost, horizontal MSE), ascending cost
  int tuned = 0, pruned = 0, inferred = 0, over_budget = 0;
  int converged = 0;       // of the tuned ones, those whose every candidate's tuning converged
  int tuning_limited = 0;  // of the tuned ones, TuningLimited
  int tuned_from_log = 0;  // of the tuned ones, read back from a previous run (--resume)
};

struct SearchProgress {
  int done = 0, total = 0;  // suites decided so far, of all
  std::string suite;        // the suite just decided
  SuiteStatus status = SuiteStatus::Pruned;
  double best_cost = 0.0;  // cheapest feasible total so far (infinity: none yet)
};

struct SearchOptions {
  std::filesystem::path out;                            // suites/<id>/ and outcomes.csv go here
  bool resume = false;                                  // reuse recorded outcomes and per-suite evaluation logs
  unsigned jobs = 1;                                    // suites tuned at once (threads; Ipopt solves stay serialised)
  unsigned threads = 0;                                 // per suite, for the seeds (0: hardware concurrency / jobs)
  std::function<void(const SearchProgress&)> progress;  // serialised
  tuning::ProgressCallback tuning_progress;             // per evaluation, serialised
  // Writes a tuned suite's files (tuned parameters, filter, robot_localization export, report)
  // into `dir` before its outcome is recorded; serialised. `shown` is the suite's directory as
  // the files name it (out/suites/<id>): `dir` itself when one process runs the search, a rank's
  // scratch directory in an MPI job (the root then writes the files into `shown`).
  std::function<void(const Suite&, const tuning::StudySpec&, const tuning::StudyResult&,
                     const std::filesystem::path& dir, const std::filesystem::path& shown)>
      write_suite;
  // The processes sharing the search. In an MPI job (`mpirun -np N`) every rank calls
  // run_selection with the same inputs: the ranks tune whole suites, and the root decides them in
  // the order one process would, writes every file and returns the result (the other ranks
  // return an empty one). Only the root's callbacks are called; `jobs` must be 1.
  const parallel::Cluster* cluster = &parallel::Cluster::single();
};

/// Every combination of options (one per kind), skipping the "none" option of required kinds,
/// in ascending hardware cost (ties: id).
std::vector<Suite> enumerate_suites(const SelectionSpec& spec);

/// The tuning study of one suite: the scenario with the suite's sensors (and resurfacing mode),
/// the filter template's inputs for those sensors, and the period search where a surface fix is.
tuning::StudySpec suite_study(const SelectionSpec& spec, const Suite& suite);

/// Mission time lost per surface fix (s), and the operations cost of resurfacing at `period` over
/// the catalog's planned hours: hours lost = planned_hours * time_lost / period, at cost_per_hour,
/// plus the surface option's own cost_per_hour over the planned hours.
double time_lost_per_fix(const SelectionSpec& spec, const Suite& suite);
double operations_cost(const SelectionSpec& spec, const Suite& suite, double period);

/// The candidate (resurfacing period) a tuned suite is reported at: the longest one meeting
/// `target` (then `feasible`), else the one with the lowest upper bound of the horizontal MSE.
int reported_candidate(const tuning::StudyResult& result, const tuning::PeriodSearch& target, bool& feasible);

/// The accuracy a selection ranks tuned suites by (the Pareto front, the plot): the pooled
/// statistic of a metric target (m), else the mean horizontal MSE (m^2).
double accuracy_measure(const SelectionSpec& spec, const SuiteOutcome& outcome);

/// Indices of the points (cost, error) that no other point dominates (no worse in both, better in
/// one), in ascending cost. Equal points are all kept.
std::vector<int> pareto_front(const std::vector<std::array<double, 2>>& points);

/// Runs the search. Deterministic: the outcome does not depend on jobs, threads or interruption,
/// and in an MPI job every file is byte for byte what one process with jobs = 1 writes, whatever
/// the number of ranks. A rank's failure is thrown on the root as an error of its type naming the
/// rank and the suite, after the outcomes decided so far have been recorded.
SelectionResult run_selection(const SelectionSpec& spec, const SearchOptions& options);

}  // namespace navtune::selection
