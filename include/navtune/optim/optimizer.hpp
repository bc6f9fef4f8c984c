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
  // Which coordinates are the logarithm of a parameter theta (x = log theta), for elasticities
  // d log J / d log theta (see Stationarity). Empty: every coordinate is theta itself.
  std::vector<bool> log_scaled;
};

/// navtune's own first-order criterion, judged at the point a run returns: every coordinate that
/// could still move downhill (not held at a bound by a gradient pointing out of the box) has an
/// elasticity |d log J / d log theta| at most `elasticity_below`: a factor e on such a parameter
/// changes J by at most that fraction, to first order. Scale-free, so one threshold serves every
/// study's units.
///
/// With inequality constraints g_j(x) <= 0 the test is the Karush-Kuhn-Tucker one: the point is
/// feasible (every g_j at most `constraint_tolerance`), and the same elasticity bound holds for
/// the gradient of the Lagrangian, grad J + sum_j lambda_j grad g_j, with multipliers lambda >= 0
/// on the active constraints (g_j within `active_within` of 0) fitted by non-negative least
/// squares over the coordinates free to move.
struct FirstOrder {
  double elasticity_below = 1e-3;
  double constraint_tolerance = 1e-4;  // Ipopt's default constr_viol_tol
  double active_within = 1e-3;
};

/// Watches a run's best objective for a stall: after step k >= K, when
/// best(k - K) - best(k) <= relative_improvement * |best(k)|. Ipopt's steps are its iterations
/// (K = iterations); NLopt reports every evaluation, so there K = iterations x (n + 1) evaluations
/// for n free parameters (about what a derivative-free method spends on one step's worth of
/// progress; BOBYQA alone spends 2n + 1 on its first model). A stall is not convergence: when the
/// rule fires, the first-order criterion is checked at the best point; if it holds the run ends
/// converged by it, otherwise the stall is a plateau and the run goes on (the window restarts).
struct Stagnation {
  int iterations = 0;  // 0: off
  double relative_improvement = 1e-4;
};

/// Leaving a plateau: where a local run converged, the objective is often flat in some
/// coordinates over a long stretch before it falls (a sensor the filter barely uses, a variance
/// far from where it matters), and the local test cannot see past that. So the coordinates whose
/// |elasticity| is below `flat_below` there are probed far away: each alone at its lower and its
/// upper bound, then all of them together at their lower and at their upper bounds (value-only
/// evaluations). When the best probe lowers the objective by more than `min_improvement`
/// (relative), the local run starts again from it with the budget left. A local run that ended
/// without convergence and before a limit (Ipopt's best point is not its final one, a failed
/// restoration) starts again from where it ended. At most `rounds` such new runs.
struct PlateauEscape {
  int rounds = 0;  // 0: off
  double flat_below = 1e-4;
  double min_improvement = 1e-4;
};

struct Settings {
  std::string optimizer = "ipopt";   // "ipopt" or "nlopt:<ALGORITHM>", e.g. nlopt:LD_LBFGS, nlopt:LN_BOBYQA
  int max_iterations = 100;          // Ipopt iterations (NLopt: not separate from evaluations)
  int max_evaluations = 500;         // objective evaluations (Ipopt: checked after each iteration,
                                     // so its line search may go a few past)
  double relative_tolerance = 1e-6;  // on the objective
  double max_seconds = 0.0;          // 0: no limit
  Stagnation stagnation;             // off by default
  FirstOrder first_order;
  PlateauEscape plateau;  // off by default
};

/// The first-order picture at a point: each coordinate's elasticity and whether a bound holds it.
struct Stationarity {
  std::vector<double> elasticities;  // d log J / d log theta per coordinate (NaN where J = 0)
  std::vector<int> bound;            // -1 held at its lower bound, +1 at its upper, 0 free to move
  double largest = 0.0;              // largest |elasticity| of a coordinate free to move
  int largest_index = -1;            // which (-1: none free)
  bool from_differences = false;     // the problem has no gradient: central differences
  // With constraints: the elasticities are the Lagrangian's; the largest g_j (0 when all are
  // below it); each constraint's multiplier (0 where inactive).
  double constraint_violation = 0.0;
  std::vector<double> multipliers;
};

struct Result {
  std::vector<double> x;  // the best point found
  double value = 0.0;     // objective there
  bool success = false;   // the optimiser reports convergence (or an accepted stop)
  // A first-order criterion holds at x: Ipopt's optimality or acceptable level on its scaled
  // problem at its final point, or navtune's FirstOrder. Never a stall, never a limit.
  bool converged = false;
  std::string criterion;  // the criterion met, in words ("" when not converged)
  std::string status;     // how the run ended, in the optimiser's words or the rule's
  int iterations = 0;
  int evaluations = 0;
  int plateau_stalls = 0;     // stalls at which the criterion failed and the run went on
  int plateau_escapes = 0;    // local runs started again from a better far probe (PlateauEscape)
  Stationarity stationarity;  // at x
};

/// Called after each iteration (Ipopt) or evaluation (NLopt) with the iteration count, the
/// current objective and the best so far; returning false stops the run cleanly.
using Observer = std::function<bool(int iteration, double value, double best)>;

/// The optimisers navtune accepts, "ipopt" first.
const std::vector<std::string>& supported_optimizers();
/// Whether the optimiser uses gradients.
bool uses_gradient(const std::string& optimizer);
/// Whether the optimiser takes inequality constraints (Ipopt; NLopt's LD_MMA, LD_SLSQP, LN_COBYLA,
/// GN_ISRES).
bool handles_constraints(const std::string& optimizer);
/// Whether minimise() runs one such solve at a time per process (Ipopt: see minimise()).
bool solves_serialised(const std::string& optimizer);
/// Whether the optimiser counts iterations apart from evaluations (Ipopt's max_iterations).
bool has_iteration_limit(const std::string& optimizer);

/// Elasticities d log J / d log theta from J(x) and its gradient in optimiser coordinates: the
/// gradient entry over |J| for a log-scaled coordinate, x dJ/dx / |J| for a linear one. Throws
/// InvalidArgument when the sizes differ or J is zero.
std::vector<double> elasticities(const std::vector<bool>& log_scaled, const std::vector<double>& x, double value,
                                 const std::vector<double>& gradient);

/// The first-order picture of `problem` at x (its objective there is `value`): one gradient
/// evaluation, or 2n objective evaluations by central differences when the problem has no
/// gradient (`evaluations` counts them). A coordinate within 1e-3 of its bound range of a bound
/// whose gradient points out of the box is held there.
Stationarity stationarity_at(const Problem& problem, const std::vector<double>& x, double value,
                             int* evaluations = nullptr, const FirstOrder& criterion = {});

/// The stagnation rule, fed the best objective after every iteration.
class StagnationRule {
 public:
  /// `window` steps of `unit` ("iterations", "evaluations"), for the description.
  StagnationRule(int window, double relative_improvement, std::string unit = "iterations")
      : window_(window), relative_improvement_(relative_improvement), unit_(std::move(unit)) {}
  /// Records the best value after the next iteration; true when the window improved too little.
  bool stalled(double best);
  /// Starts a new window from the next iteration (after a stall found to be a plateau).
  void restart() { best_.clear(); }
  /// "best objective improved by less than ... over the last K iterations".
  std::string describe() const;

 private:
  int window_;
  double relative_improvement_;
  std::string unit_;
  std::vector<double> best_;  // after each step, in order
};

/// Runs the optimiser, then judges convergence at the returned point (Result::converged and
/// stationarity: one more gradient evaluation there, normally one the run already made).
/// Throws InvalidArgument for an unknown optimiser or inconsistent sizes; an exception thrown by
/// a callback stops the run and is rethrown. Failures of the optimiser itself (no convergence,
/// limits reached) come back in Result::status, never hidden.
/// Never call two Ipopt runs at once in one process (its linear solver MUMPS is not thread-safe):
/// minimise() serialises Ipopt runs with a process-wide lock.
Result minimise(const Problem& problem, const Settings& settings, const Observer& observer = {});

}  // namespace navtune::optim
