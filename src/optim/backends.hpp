#pragma once
// Private to the optim module: the two back-ends.
#include "navtune/optim/optimizer.hpp"

namespace navtune::optim::detail {

/// A number in the module's status texts: three significant digits.
std::string short_number(double v);

/// What a back-end reports after each iteration (Ipopt) or evaluation (NLopt): the Observer's
/// arguments and the best point so far (with constraints the best feasible one; empty where the
/// back-end tracks none, NLopt's constrained methods); false stops the run.
using Watch = std::function<bool(int iteration, double value, double best, const std::vector<double>& best_x)>;

/// Each sets Result::converged and criterion for its own first-order test only (Ipopt's
/// optimality at its final point; NLopt has none); minimise() adds navtune's.
Result minimise_ipopt(const Problem& problem, const Settings& settings, const Watch& watch);
Result minimise_nlopt(const Problem& problem, const Settings& settings, const Watch& watch,
                      const std::string& algorithm);
const std::vector<std::string>& nlopt_algorithms();

}  // namespace navtune::optim::detail
