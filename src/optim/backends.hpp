#pragma once
// Private to the optim module: the two back-ends.
#include "navtune/optim/optimizer.hpp"

namespace navtune::optim::detail {

Result minimise_ipopt(const Problem& problem, const Settings& settings, const Observer& observer);
Result minimise_nlopt(const Problem& problem, const Settings& settings, const Observer& observer,
                      const std::string& algorithm);
const std::vector<std::string>& nlopt_algorithms();

}  // namespace navtune::optim::detail
