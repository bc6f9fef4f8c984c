#pragma once
// Bound-constrained minimisation (optionally with inequality constraints) through Ipopt or
// NLopt. No Ipopt or NLopt type appears here: problems are plain callbacks.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace navtune::optim {

/// f(x) and, when `gradient` is non-null, its gradient (same length as x).
using Function = std::function<double(const std::vector<double>& x, std::vector<double>* gradient)>;

struct Problem {
  std::vector<double> lower, upper;  // finite bounds (global NLopt methods need them)
  std::vector<double> start;
  Function objective;
  std::vector<Function> constraints;  // each g(x) <= 0
  bool has_gradient = true;           // objective and constraints fill gradients
};

/// Stops a run whose best objective stalls: after step k >= K, when
/// best(k - K) - best(k) <= relative_improvement * |best(k)|. Ipopt's steps are its iterations
/// (K = iterations); NLopt reports every evaluation, so there K = iterations x (n + 1) evaluations
/// for n free parameters (about what a derivative-free method spends on one step's worth of
/// progress; BOBYQA alone spends 2n + 1 on its first model). A stop by this rule counts as converged.
struct Stagnation {
  int iterations = 0;  // 0: off
  double relative_improvement = 1e-4;
};

struct Settings {
  std::string optimizer = "ipopt";   // "ipopt" or "nlopt:<ALGORITHM>", e.g. nlopt:LD_LBFGS, nlopt:LN_BOBYQA
  int max_iterations = 100;          // Ipopt iterations (NLopt: not separate from evaluations)
  int max_evaluations = 500;         // objective evaluations (Ipopt: checked after each iteration,
                                     // so its line search may go a few past)
  double relative_tolerance = 1e-6;  // on the objective
  double max_seconds = 0.0;          // 0: no limit
  Stagnation stagnation;             // off by default
};

struct Result {
  std::vector<double> x;  // the best point found
  double value = 0.0;     // objective there
  bool success = false;   // the optimiser reports convergence (or an accepted stop)
  // Converged by a stated criterion: the optimiser's own (Ipopt's optimality, NLopt's tolerances)
  // or the stagnation rule; never a limit (iterations, evaluations, time).
  bool converged = false;
  std::string status;  // the optimiser's own status in words, or the stagnation rule's
  int iterations = 0;
  int evaluations = 0;
};

/// Called after each iteration (Ipopt) or evaluation (NLopt) with the iteration count, the
/// current objective and the best so far; returning false stops the run cleanly.
using Observer = std::function<bool(int iteration, double value, double best)>;

/// The optimisers navtune accepts, "ipopt" first.
const std::vector<std::string>& supported_optimizers();
/// Whether the optimiser uses gradients.
bool uses_gradient(const std::string& optimizer);
/// Whether minimise() runs one such solve at a time per process (Ipopt: see minimise()).
bool solves_serialised(const std::string& optimizer);
/// Whether the optimiser counts iterations apart from evaluations (Ipopt's max_iterations).
bool has_iteration_limit(const std::string& optimizer);

/// The stagnation rule, fed the best objective after every iteration.
class StagnationRule {
 public:
  /// `window` steps of `unit` ("iterations", "evaluations"), for the description.
  StagnationRule(int window, double relative_improvement, std::string unit = "iterations")
      : window_(window), relative_improvement_(relative_improvement), unit_(std::move(unit)) {}
  /// Records the best value after the next iteration; true when the rule says stop.
  bool stalled(double best);
  /// "converged: stagnation (...)", the criterion in words.
  std::string describe() const;

 private:
  int window_;
  double relative_improvement_;
  std::string unit_;
  std::vector<double> best_;  // after each step, in order
};

/// Runs the optimiser. Throws InvalidArgument for an unknown optimiser or inconsistent sizes;
/// an exception thrown by a callback stops the run and is rethrown. Failures of the optimiser
/// itself (no convergence, limits reached) come back in Result::status, never hidden.
/// Never call two Ipopt runs at once in one process (its linear solver MUMPS is not thread-safe):
/// minimise() serialises Ipopt runs with a process-wide lock.
Result minimise(const Problem& problem, const Settings& settings, const Observer& observer = {});

}  // namespace navtune::optim
