#pragma once
// The optimisation of a study's free parameters, shared by simulated and recording studies: a
// deterministic multi-start, each start run until a first-order criterion holds (or a limit),
// the best training objective chosen; and the screening report of the parameters the objective
// barely depends on.
#include "navtune/optim/optimizer.hpp"
#include "navtune/parallel/cluster.hpp"
#include "navtune/tuning/study.hpp"

#include <functional>
#include <string>
#include <vector>

namespace navtune::tuning {

struct FreeParameter;

struct ScreenedParameter {
  std::string name;
  // d log J / d log theta at the configured start and at the first start's optimum.
  double at_start = 0.0, at_first_optimum = 0.0;
  bool flat = false;  // both below the threshold (reported; no start holds it)
};

/// A constrained run's point is feasible when no constraint g(x) <= 0 exceeds this: Ipopt's
/// default constr_viol_tol (its own convergence test applies the same tolerance).
inline constexpr double kConstraintTolerance = 1e-4;

struct StartOutcome {
  std::string origin;         // "configured", "warm", or "perturbed"
  std::vector<double> start;  // optimiser coordinates, every free parameter
  optim::Result result;       // result.x in the same coordinates
  // The largest constraint value g(result.x) (0 without constraints, or when all are below 0;
  // NaN where one is undefined).
  double constraint_violation = 0.0;
  bool feasible() const { return constraint_violation <= kConstraintTolerance; }
};

struct SearchOutcome {
  // Empty when screening is off; otherwise every free parameter, in the optimiser's order.
  std::vector<ScreenedParameter> screening;
  std::string screening_note;  // why screening did not apply, when it did not ("" otherwise)
  std::vector<StartOutcome> starts;
  std::size_t chosen = 0;  // index into starts
  const StartOutcome& best() const { return starts[chosen]; }
  /// The chosen start's result with the iterations and evaluations of every start summed.
  optim::Result chosen_with_totals() const;
};

/// Elasticities d log J / d log theta from J(x) and its gradient in optimiser coordinates: the
/// gradient entry itself over J for a log-scaled parameter (x = log theta), theta dJ/dtheta / J
/// for a linear one. J must be non-zero.
std::vector<double> elasticities(const std::vector<FreeParameter>& parameters, const std::vector<double>& x,
                                 double value, const std::vector<double>& gradient);

/// Whether each parameter is searched in log scale (optim::Problem::log_scaled).
std::vector<bool> log_scales(const std::vector<FreeParameter>& parameters);

/// The perturbed starts (count - 1 of them) around `start`: every coordinate moved by spread x
/// N(0, 1) (a log-scaled parameter's unit is a factor e, a linear one's a tenth of its bound
/// range), clamped into the bounds. The draws depend on the seed alone.
std::vector<std::vector<double>> perturbed_starts(const optim::Problem& problem,
                                                  const std::vector<FreeParameter>& parameters,
                                                  const MultiStart& starts);

/// How search() spreads the starts over the ranks of a job: start i runs on rank i % size with
/// `begin(i)` before it and `finish(i)` after it (the caller's bytes for that start, e.g. its new
/// evaluations); then every rank gets every start's outcome and calls `merge(i, bytes)` in start
/// order. One process takes the same path, so its outcome and merges are those of any job.
/// The problem's objective must then be local to each rank (not a collective evaluation).
struct StartSpread {
  const parallel::Cluster* cluster = &parallel::Cluster::single();
  std::function<void(std::size_t)> begin;
  std::function<std::string(std::size_t)> finish;
  std::function<void(std::size_t, const std::string&)> merge;
};

/// Runs the optimiser from problem.start; then screens (when the optimiser uses gradients: the
/// elasticities at the start and at that first optimum, a parameter below the threshold at both
/// reported flat); then runs from each of `warm` and from the perturbed starts, in that order,
/// every parameter free, and chooses the lowest objective (the first of equals; NaN loses) among
/// the feasible starts when the problem has constraints (any start when none is feasible). The
/// problem's log_scaled comes from `parameters`. The observer sees every run on its rank.
/// Without `spread` the starts run one after another here.
SearchOutcome search(const optim::Problem& problem, const std::vector<FreeParameter>& parameters,
                     const std::vector<std::vector<double>>& warm, const Screening& screening, const MultiStart& starts,
                     const optim::Settings& settings, const optim::Observer& observer = {},
                     const StartSpread* spread = nullptr);

/// The outcome in words: converged or not, by which criterion, over how many starts.
std::string convergence_summary(const SearchOutcome& outcome);

}  // namespace navtune::tuning
