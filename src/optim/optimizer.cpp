#include "navtune/optim/optimizer.hpp"

#include "backends.hpp"
#include "navtune/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace navtune::optim {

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

bool solves_serialised(const std::string& optimizer) { return optimizer == "ipopt"; }
bool has_iteration_limit(const std::string& optimizer) { return optimizer == "ipopt"; }

bool StagnationRule::stalled(double best) {
  best_.push_back(best);
  const auto k = static_cast<std::size_t>(window_);
  if (k == 0 || best_.size() <= k) return false;
  const double before = best_[best_.size() - 1 - k];
  if (!std::isfinite(before) || !std::isfinite(best)) return false;
  return before - best <= relative_improvement_ * std::abs(best);
}

std::string StagnationRule::describe() const {
  char tol[32];
  std::snprintf(tol, sizeof tol, "%g", relative_improvement_);
  return "converged: stagnation (best objective improved by less than " + std::string(tol) +
         " relative over the last " + std::to_string(window_) + " " + unit_ + ")";
}

namespace {

Result run_backend(const Problem& problem, const Settings& settings, const Observer& observer) {
  if (settings.optimizer == "ipopt") return detail::minimise_ipopt(problem, settings, observer);
  return detail::minimise_nlopt(problem, settings, observer, settings.optimizer.substr(6));
}

}  // namespace

Result minimise(const Problem& problem, const Settings& settings, const Observer& observer) {
  const std::size_t n = problem.start.size();
  if (n == 0) throw InvalidArgument("nothing to optimise: no free parameters");
  if (problem.lower.size() != n || problem.upper.size() != n)
    throw InvalidArgument("bounds and start point differ in size");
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
  if (settings.stagnation.iterations == 0) return run_backend(problem, settings, observer);
  // The rule rides on the observer: a stop it asks for is told apart from the caller's.
  const bool ipopt = settings.optimizer == "ipopt";
  StagnationRule rule(ipopt ? settings.stagnation.iterations
                            : settings.stagnation.iterations * static_cast<int>(problem.start.size() + 1),
                      settings.stagnation.relative_improvement, ipopt ? "iterations" : "evaluations");
  bool stalled = false;
  const Observer watched = [&](int iteration, double value, double best) {
    if (observer && !observer(iteration, value, best)) return false;
    stalled = rule.stalled(best);
    return !stalled;
  };
  Result r = run_backend(problem, settings, watched);
  if (stalled) {
    r.status = (ipopt ? "Ipopt: " : "NLopt: ") + rule.describe();
    r.success = r.converged = true;
  }
  return r;
}

}  // namespace navtune::optim
