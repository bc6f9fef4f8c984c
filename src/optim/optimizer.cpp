#include "navtune/optim/optimizer.hpp"

#include "backends.hpp"
#include "navtune/core/error.hpp"

#include <algorithm>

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
  if (settings.optimizer == "ipopt") return detail::minimise_ipopt(problem, settings, observer);
  return detail::minimise_nlopt(problem, settings, observer, settings.optimizer.substr(6));
}

}  // namespace navtune::optim
