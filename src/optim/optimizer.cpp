#include "navtune/optim/optimizer.hpp"

#include "backends.hpp"
#include "navtune/core/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>

namespace navtune::optim {

std::string detail::short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

using detail::short_number;

const std::vector<std::string>& supported_optimizers() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"ipopt"};
    for (const auto& a : detail::nlopt_algorithms()) n.push_back("nlopt:" + a);
    return n;
  }();
  return names;
}

bool uses_gradient(const std::string& optimizer) {
  if (optimizer == "ipopt") return true;
  return optimizer.rfind("nlopt:LD_", 0) == 0 || optimizer.rfind("nlopt:GD_", 0) == 0;
}

bool handles_constraints(const std::string& optimizer) {
  return optimizer == "ipopt" || optimizer == "nlopt:LD_MMA" || optimizer == "nlopt:LD_SLSQP" ||
         optimizer == "nlopt:LN_COBYLA" || optimizer == "nlopt:GN_ISRES";
}

bool solves_serialised(const std::string& optimizer) { return optimizer == "ipopt"; }
bool has_iteration_limit(const std::string& optimizer) { return optimizer == "ipopt"; }

std::vector<double> elasticities(const std::vector<bool>& log_scaled, const std::vector<double>& x, double value,
                                 const std::vector<double>& gradient) {
  if (gradient.size() != x.size() || (!log_scaled.empty() && log_scaled.size() != x.size()))
    throw InvalidArgument("elasticities: the gradient, point and scales differ in size");
  if (value == 0.0) throw InvalidArgument("elasticities: the objective is zero");
  std::vector<double> e(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool log = !log_scaled.empty() && log_scaled[i];
    e[i] = (log ? gradient[i] : gradient[i] * x[i]) / std::abs(value);
  }
  return e;
}

namespace {

// The gradient by central differences in x, stepping inside the bounds (one-sided at a bound).
std::vector<double> difference_gradient(const Problem& problem, const std::vector<double>& x, int& evaluations) {
  std::vector<double> g(x.size(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double range = problem.upper[i] - problem.lower[i];
    if (!(range > 0.0)) continue;
    // A factor of 1.001 on a log-scaled parameter; a thousandth of the range on a linear one.
    const bool log = !problem.log_scaled.empty() && problem.log_scaled[i];
    const double h = std::min(log ? 1e-3 : 1e-3 * std::max(std::abs(x[i]), 1e-3 * range), 0.5 * range);
    std::vector<double> up = x, down = x;
    up[i] = std::min(x[i] + h, problem.upper[i]);
    down[i] = std::max(x[i] - h, problem.lower[i]);
    const double fu = problem.objective(up, nullptr), fd = problem.objective(down, nullptr);
    evaluations += 2;
    g[i] = (fu - fd) / (up[i] - down[i]);
  }
  return g;
}

// Solves the m x m system a y = b (row-major) by Gaussian elimination with partial pivoting;
// false when a pivot vanishes (relative to the largest entry).
bool solve_small(std::vector<double> a, std::vector<double> b, std::size_t m, std::vector<double>& y) {
  double scale = 0.0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  if (!(scale > 0.0)) return false;
  for (std::size_t c = 0; c < m; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < m; ++r)
      if (std::abs(a[r * m + c]) > std::abs(a[pivot * m + c])) pivot = r;
    if (!(std::abs(a[pivot * m + c]) > 1e-12 * scale)) return false;
    for (std::size_t k = 0; k < m; ++k) std::swap(a[c * m + k], a[pivot * m + k]);
    std::swap(b[c], b[pivot]);
    for (std::size_t r = c + 1; r < m; ++r) {
      const double f = a[r * m + c] / a[c * m + c];
      for (std::size_t k = c; k < m; ++k) a[r * m + k] -= f * a[c * m + k];
      b[r] -= f * b[c];
    }
  }
  y.assign(m, 0.0);
  for (std::size_t c = m; c-- > 0;) {
    double v = b[c];
    for (std::size_t k = c + 1; k < m; ++k) v -= a[c * m + k] * y[k];
    y[c] = v / a[c * m + c];
  }
  return true;
}

// Multipliers lambda >= 0 for the constraints in `active` minimising |gf + sum lambda_j gg_j| over
// the coordinates in `use`: the least-squares fit on every subset of the active set (a handful of
// constraints: at most 2^m small solves), the best whose multipliers are all non-negative.
std::vector<double> kkt_multipliers(const std::vector<double>& gf, const std::vector<std::vector<double>>& gg,
                                    const std::vector<std::size_t>& active, const std::vector<bool>& use) {
  std::vector<double> best(gg.size(), 0.0);
  const auto residual = [&](const std::vector<double>& lambda) {
    double r2 = 0.0;
    for (std::size_t i = 0; i < gf.size(); ++i) {
      if (!use[i]) continue;
      double r = gf[i];
      for (std::size_t j = 0; j < gg.size(); ++j) r += lambda[j] * gg[j][i];
      r2 += r * r;
    }
    return r2;
  };
  double best_r2 = residual(best);
  const std::size_t m = std::min<std::size_t>(active.size(), 12);
  for (std::size_t mask = 1; mask < (std::size_t{1} << m); ++mask) {
    std::vector<std::size_t> subset;
    for (std::size_t k = 0; k < m; ++k)
      if (mask & (std::size_t{1} << k)) subset.push_back(active[k]);
    const std::size_t q = subset.size();
    std::vector<double> ata(q * q, 0.0), atb(q, 0.0), y;
    for (std::size_t i = 0; i < gf.size(); ++i) {
      if (!use[i]) continue;
      for (std::size_t a = 0; a < q; ++a) {
        atb[a] -= gg[subset[a]][i] * gf[i];
        for (std::size_t b = 0; b < q; ++b) ata[a * q + b] += gg[subset[a]][i] * gg[subset[b]][i];
      }
    }
    if (!solve_small(ata, atb, q, y)) continue;
    if (std::any_of(y.begin(), y.end(), [](double v) { return !(v >= 0.0); })) continue;
    std::vector<double> lambda(gg.size(), 0.0);
    for (std::size_t a = 0; a < q; ++a) lambda[subset[a]] = y[a];
    const double r2 = residual(lambda);
    if (r2 < best_r2) {
      best_r2 = r2;
      best = lambda;
    }
  }
  return best;
}

}  // namespace

Stationarity stationarity_at(const Problem& problem, const std::vector<double>& x, double value, int* evaluations,
                             const FirstOrder& criterion) {
  Stationarity s;
  int count = 0;
  std::vector<double> g;
  if (problem.has_gradient) {
    problem.objective(x, &g);
    ++count;
  } else {
    g = difference_gradient(problem, x, count);
    s.from_differences = true;
  }
  const std::size_t n = x.size();
  if (!problem.constraints.empty()) {
    // The Lagrangian's gradient in place of J's: multipliers on the constraints active at x,
    // fitted over the coordinates away from their bounds.
    std::vector<std::vector<double>> gg(problem.constraints.size());
    std::vector<std::size_t> active;
    for (std::size_t j = 0; j < problem.constraints.size(); ++j) {
      const double v = problem.constraints[j](x, problem.has_gradient ? &gg[j] : nullptr);
      ++count;
      if (!problem.has_gradient) gg[j].assign(n, 0.0);  // derivative-free: feasibility only
      s.constraint_violation = std::isnan(v) ? v : std::max(s.constraint_violation, v);
      if (v >= -criterion.active_within && problem.has_gradient) active.push_back(j);
    }
    std::vector<bool> use(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double near = 1e-3 * (problem.upper[i] - problem.lower[i]);
      use[i] = x[i] - problem.lower[i] > near && problem.upper[i] - x[i] > near;
    }
    s.multipliers = kkt_multipliers(g, gg, active, use);
    for (std::size_t j = 0; j < gg.size(); ++j)
      for (std::size_t i = 0; i < n; ++i) g[i] += s.multipliers[j] * gg[j][i];
  }
  if (evaluations) *evaluations += count;
  s.bound.assign(n, 0);
  if (value != 0.0 && std::isfinite(value)) {
    s.elasticities = elasticities(problem.log_scaled, x, value, g);
  } else {
    // J = 0 (or not finite): no relative change is defined; a zero gradient is still stationary.
    s.elasticities.assign(n, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < n; ++i)
      if (g[i] == 0.0) s.elasticities[i] = 0.0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    // Interior-point iterates stop a little inside a bound: within a thousandth of the range.
    const double near = 1e-3 * (problem.upper[i] - problem.lower[i]);
    if (x[i] - problem.lower[i] <= near && g[i] >= 0.0) s.bound[i] = -1;
    if (problem.upper[i] - x[i] <= near && g[i] <= 0.0) s.bound[i] = 1;
    if (s.bound[i] != 0) continue;
    const double e =
        std::isnan(s.elasticities[i]) ? std::numeric_limits<double>::infinity() : std::abs(s.elasticities[i]);
    if (e > s.largest || (s.largest_index < 0 && e == s.largest)) {
      s.largest = e;
      s.largest_index = static_cast<int>(i);
    }
  }
  return s;
}

bool StagnationRule::stalled(double best) {
  best_.push_back(best);
  const auto k = static_cast<std::size_t>(window_);
  if (k == 0 || best_.size() <= k) return false;
  const double before = best_[best_.size() - 1 - k];
  if (!std::isfinite(before) || !std::isfinite(best)) return false;
  return before - best <= relative_improvement_ * std::abs(best);
}

std::string StagnationRule::describe() const {
  return "best objective improved by less than " + short_number(relative_improvement_) + " relative over the last " +
         std::to_string(window_) + " " + unit_;
}

namespace {

Result run_backend(const Problem& problem, const Settings& settings, const detail::Watch& watch) {
  if (settings.optimizer == "ipopt") return detail::minimise_ipopt(problem, settings, watch);
  return detail::minimise_nlopt(problem, settings, watch, settings.optimizer.substr(6));
}

Result local_run(const Problem& problem, const Settings& settings, const Observer& observer);

bool first_order_holds(const Stationarity& s, const FirstOrder& criterion) {
  return s.largest <= criterion.elasticity_below && s.constraint_violation <= criterion.constraint_tolerance;
}

std::string navtune_criterion(const Stationarity& s, const FirstOrder& criterion) {
  if (!s.multipliers.empty()) {
    std::size_t active = 0;
    for (double l : s.multipliers) active += l > 0.0 ? 1 : 0;
    return "navtune's first-order (KKT) test (feasible to " + short_number(criterion.constraint_tolerance) +
           "; largest elasticity of the Lagrangian's gradient in a parameter free to move " + short_number(s.largest) +
           " <= " + short_number(criterion.elasticity_below) + ", " + std::to_string(active) + " of " +
           std::to_string(s.multipliers.size()) + " constraints active)";
  }
  return "navtune's first-order test (largest elasticity of a parameter free to move " + short_number(s.largest) +
         " <= " + short_number(criterion.elasticity_below) + (s.from_differences ? ", by central differences" : "") +
         ")";
}

}  // namespace

namespace {

// The far probes of PlateauEscape around a converged x (value f), in a fixed order; the best
// that beats f by the required margin, or none.
std::optional<std::pair<std::vector<double>, double>> probe_plateau(const Problem& problem,
                                                                    const std::vector<double>& x, double f,
                                                                    const Stationarity& s, const PlateauEscape& rule,
                                                                    int& evaluations) {
  std::vector<std::size_t> flat;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (problem.upper[i] > problem.lower[i] && std::abs(s.elasticities[i]) < rule.flat_below) flat.push_back(i);
  if (flat.empty()) return std::nullopt;
  std::vector<std::vector<double>> probes;
  for (std::size_t i : flat)
    for (const auto* bound : {&problem.lower, &problem.upper})
      if (x[i] != (*bound)[i]) {
        probes.push_back(x);
        probes.back()[i] = (*bound)[i];
      }
  if (flat.size() > 1)
    for (const auto* bound : {&problem.lower, &problem.upper}) {
      probes.push_back(x);
      for (std::size_t i : flat) probes.back()[i] = (*bound)[i];
    }
  std::optional<std::pair<std::vector<double>, double>> best;
  double threshold = f - rule.min_improvement * std::abs(f);
  for (auto& p : probes) {
    const double v = problem.objective(p, nullptr);
    ++evaluations;
    if (v < threshold) {  // a NaN or infinite (diverged) probe never wins
      threshold = v;
      best.emplace(std::move(p), v);
    }
  }
  return best;
}

}  // namespace

Result minimise(const Problem& problem, const Settings& settings, const Observer& observer) {
  const std::size_t n = problem.start.size();
  if (n == 0) throw InvalidArgument("nothing to optimise: no free parameters");
  if (problem.lower.size() != n || problem.upper.size() != n)
    throw InvalidArgument("bounds and start point differ in size");
  if (!problem.log_scaled.empty() && problem.log_scaled.size() != n)
    throw InvalidArgument("log_scaled and start point differ in size");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(problem.lower[i] <= problem.upper[i]))
      throw InvalidArgument("parameter " + std::to_string(i) + ": lower bound above upper bound");
    if (problem.start[i] < problem.lower[i] || problem.start[i] > problem.upper[i])
      throw InvalidArgument("parameter " + std::to_string(i) + ": start point outside its bounds");
  }
  const auto& names = supported_optimizers();
  if (std::find(names.begin(), names.end(), settings.optimizer) == names.end()) {
    std::string list;
    for (const auto& s : names) list += (list.empty() ? "" : ", ") + s;
    throw InvalidArgument("unknown optimizer '" + settings.optimizer + "'; expected one of: " + list);
  }
  if (uses_gradient(settings.optimizer) && !problem.has_gradient)
    throw InvalidArgument(settings.optimizer + " needs gradients, which this problem does not provide");
  if (settings.stagnation.iterations < 0 || !(settings.stagnation.relative_improvement >= 0.0))
    throw InvalidArgument("stagnation: iterations and relative_improvement must not be negative");
  if (!(settings.first_order.elasticity_below > 0.0))
    throw InvalidArgument("first_order: elasticity_below must be positive");

  if (settings.plateau.rounds < 0 || !(settings.plateau.flat_below > 0.0) || !(settings.plateau.min_improvement >= 0.0))
    throw InvalidArgument("plateau: rounds, flat_below and min_improvement must not be negative");
  // Searching on where a local run ended, within the budget left: from a better far probe where
  // it converged (a plateau), from its own point where it did not converge and no limit stopped
  // it (Ipopt's best point not its final one, a failed restoration, a step too small).
  const auto started = std::chrono::steady_clock::now();
  Result r = local_run(problem, settings, observer);
  int escapes = 0;
  for (int round = 0; round < settings.plateau.rounds && problem.constraints.empty() && std::isfinite(r.value);
       ++round) {
    std::vector<double> from;
    std::string why;
    const bool escape = r.converged;
    if (escape) {
      int probes = 0;
      const auto better = probe_plateau(problem, r.x, r.value, r.stationarity, settings.plateau, probes);
      r.evaluations += probes;
      if (!better) break;
      from = better->first;
      why = "a plateau escape from " + short_number(r.value) + " by a far probe at " + short_number(better->second);
    } else {
      from = r.x;
      why = "a restart from " + short_number(r.value) + ", where the first-order test failed";
    }
    Settings rest = settings;
    rest.max_evaluations = settings.max_evaluations - r.evaluations;
    // NLopt counts no iterations apart from its evaluations (max_iterations does not bind it).
    if (has_iteration_limit(settings.optimizer)) rest.max_iterations = settings.max_iterations - r.iterations;
    if (settings.max_seconds > 0)
      rest.max_seconds =
          settings.max_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (rest.max_evaluations < 1 || rest.max_iterations < 1 || (settings.max_seconds > 0 && rest.max_seconds <= 0)) {
      if (r.converged) {
        r.converged = false;
        r.criterion.clear();
        r.status += "; " + why + " found no budget left to search from it";
      }
      break;
    }
    Problem next = problem;
    next.start = from;
    const int evaluations = r.evaluations, iterations = r.iterations, stalls = r.plateau_stalls;
    r = local_run(next, rest, observer);
    r.evaluations += evaluations;
    r.iterations += iterations;
    r.plateau_stalls += stalls;
    if (escape) ++escapes;
    r.plateau_escapes = escapes;
    r.status += " (after " + why + ")";
  }
  return r;
}

namespace {

// One local run from problem.start, judged at its returned point.
Result local_run(const Problem& problem, const Settings& settings, const Observer& observer) {
  const std::size_t n = problem.start.size();
  const bool ipopt = settings.optimizer == "ipopt";
  const std::string who = ipopt ? "Ipopt: " : "NLopt: ";
  // The rule rides on the watch: at a stall the first-order test runs at the best point; the run
  // stops only where it holds (a plateau stall restarts the window and the run goes on).
  StagnationRule rule(ipopt ? settings.stagnation.iterations : settings.stagnation.iterations * static_cast<int>(n + 1),
                      settings.stagnation.relative_improvement, ipopt ? "iterations" : "evaluations");
  int plateau_stalls = 0, checks = 0;
  bool stopped_at_stall = false;
  // Under constraints Ipopt reports the best feasible point; none after ten stall windows is a
  // start that is not finding the feasible set (seen: 500 iterations at one infeasible objective).
  const int infeasible_limit = 10 * settings.stagnation.iterations;
  bool stopped_infeasible = false;
  const detail::Watch watch = [&](int iteration, double value, double best, const std::vector<double>& best_x) {
    if (observer && !observer(iteration, value, best)) return false;
    if (ipopt && !problem.constraints.empty() && infeasible_limit > 0 && best_x.empty() &&
        iteration >= infeasible_limit) {
      stopped_infeasible = true;
      return false;
    }
    if (settings.stagnation.iterations == 0 || !rule.stalled(best)) return true;
    if (best_x.empty()) {
      stopped_at_stall = true;  // no best point to judge (a back-end that tracks none): a stall just stops
      return false;
    }
    if (first_order_holds(stationarity_at(problem, best_x, best, &checks, settings.first_order),
                          settings.first_order)) {
      stopped_at_stall = true;
      return false;
    }
    ++plateau_stalls;
    rule.restart();
    return true;
  };
  Result r = run_backend(problem, settings, watch);
  r.evaluations += checks;
  r.plateau_stalls = plateau_stalls;
  if (std::isfinite(r.value)) {
    r.stationarity = stationarity_at(problem, r.x, r.value, &r.evaluations, settings.first_order);
    if (!r.converged && first_order_holds(r.stationarity, settings.first_order)) {
      r.converged = true;
      r.criterion = navtune_criterion(r.stationarity, settings.first_order);
    }
  }
  if (stopped_infeasible) {
    r.success = false;
    r.status = who + "stalled: no feasible point in " + std::to_string(infeasible_limit) +
               " iterations (ten stagnation windows)";
  }
  if (stopped_at_stall) {
    r.success = r.converged;
    r.status = who + (r.converged ? "stopped at a stall (" + rule.describe() + ") where the first-order test holds"
                                  : "stalled (" + rule.describe() + ")");
  }
  if (plateau_stalls > 0)
    r.status += " after " + std::to_string(plateau_stalls) + " stall" + (plateau_stalls > 1 ? "s" : "") +
                " on a plateau (the first-order test failed there; the search went on)";
  return r;
}

}  // namespace
}  // namespace navtune::optim
