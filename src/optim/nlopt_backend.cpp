#include "backends.hpp"
#include "navtune/core/error.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <exception>
#include <limits>
#include <map>

namespace navtune::optim::detail {
namespace {

const std::map<std::string, nlopt::algorithm>& algorithm_table() {
  static const std::map<std::string, nlopt::algorithm> table = {
      {"LD_LBFGS", nlopt::LD_LBFGS},       {"LD_MMA", nlopt::LD_MMA},         {"LD_SLSQP", nlopt::LD_SLSQP},
      {"LN_BOBYQA", nlopt::LN_BOBYQA},     {"LN_SBPLX", nlopt::LN_SBPLX},     {"LN_COBYLA", nlopt::LN_COBYLA},
      {"GN_DIRECT_L", nlopt::GN_DIRECT_L}, {"GN_CRS2_LM", nlopt::GN_CRS2_LM}, {"GN_ISRES", nlopt::GN_ISRES}};
  return table;
}

std::string describe(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "NLopt: success";
    case nlopt::STOPVAL_REACHED:
      return "NLopt: stop value reached";
    case nlopt::FTOL_REACHED:
      return "NLopt: stopped (the objective changed by less than its relative tolerance)";  // a step test
    case nlopt::XTOL_REACHED:
      return "NLopt: stopped (the step fell below the parameter tolerance)";
    case nlopt::MAXEVAL_REACHED:
      return "NLopt: stopped at the evaluation limit before converging";
    case nlopt::MAXTIME_REACHED:
      return "NLopt: stopped at the time limit before converging";
    case nlopt::FAILURE:
      return "NLopt: generic failure";
    case nlopt::INVALID_ARGS:
      return "NLopt: invalid arguments";
    case nlopt::OUT_OF_MEMORY:
      return "NLopt: out of memory";
    case nlopt::ROUNDOFF_LIMITED:
      return "NLopt: halted because roundoff errors limited progress";
    case nlopt::FORCED_STOP:
      return "NLopt: stopped on request";
    default:
      return "NLopt: result code " + std::to_string(static_cast<int>(r));
  }
}

struct Context {
  const Problem* problem;
  const Watch* observer;
  const Function* function;  // objective or one constraint
  bool is_objective;
  int* evaluations;
  double* best;
  std::vector<double>* best_x;
  std::exception_ptr* failure;
  nlopt::opt* opt;
};

double trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  try {
    std::vector<double> xv(x, x + n), g;
    const double v = (*c->function)(xv, grad ? &g : nullptr);
    if (grad) std::copy(g.begin(), g.end(), grad);
    if (c->is_objective) {
      ++*c->evaluations;
      // Track the best point ourselves: NLopt's own result is lost if it throws. With
      // constraints feasibility is NLopt's to judge, so its returned point is used instead.
      if (c->problem->constraints.empty() && v < *c->best) {
        *c->best = v;
        *c->best_x = xv;
      }
      if (*c->observer && !(*c->observer)(*c->evaluations, v, *c->best, *c->best_x)) c->opt->force_stop();
    }
    return v;
  } catch (...) {
    *c->failure = std::current_exception();
    c->opt->force_stop();
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

const std::vector<std::string>& nlopt_algorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [k, v] : algorithm_table()) n.push_back(k);
    return n;
  }();
  return names;
}

Result minimise_nlopt(const Problem& problem, const Settings& settings, const Watch& observer,
                      const std::string& algorithm) {
  const auto it = algorithm_table().find(algorithm);
  if (it == algorithm_table().end()) throw InvalidArgument("unknown NLopt algorithm '" + algorithm + "'");
  if (!problem.constraints.empty() && !handles_constraints("nlopt:" + algorithm))
    throw InvalidArgument("nlopt:" + algorithm +
                          " cannot handle constraints; use LN_COBYLA, GN_ISRES, LD_MMA or LD_SLSQP");
  const unsigned n = static_cast<unsigned>(problem.start.size());
  nlopt::opt opt(it->second, n);
  opt.set_lower_bounds(problem.lower);
  opt.set_upper_bounds(problem.upper);
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x = problem.start;
  std::exception_ptr failure;
  Context objective{&problem, &observer, &problem.objective, true, &evaluations, &best, &best_x, &failure, &opt};
  opt.set_min_objective(trampoline, &objective);
  std::vector<Context> constraint_contexts;
  constraint_contexts.reserve(problem.constraints.size());
  for (const Function& g : problem.constraints) {
    constraint_contexts.push_back({&problem, &observer, &g, false, &evaluations, &best, &best_x, &failure, &opt});
    opt.add_inequality_constraint(trampoline, &constraint_contexts.back(), 1e-8);
  }
  opt.set_maxeval(settings.max_evaluations);
  opt.set_ftol_rel(settings.relative_tolerance);
  if (settings.max_seconds > 0) opt.set_maxtime(settings.max_seconds);
  // ISRES and CRS2 draw random numbers: a fixed seed keeps runs reproducible.
  nlopt::srand(20221213);

  Result result;
  std::vector<double> x = problem.start;
  double value = 0.0;
  nlopt::result code = nlopt::FAILURE;
  try {
    code = opt.optimize(x, value);
  } catch (const nlopt::forced_stop&) {
    code = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    code = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::invalid_argument&) {
    code = nlopt::INVALID_ARGS;
  } catch (const std::bad_alloc&) {
    code = nlopt::OUT_OF_MEMORY;
  } catch (const std::runtime_error&) {
    code = nlopt::FAILURE;
  }
  if (failure) std::rethrow_exception(failure);
  if (problem.constraints.empty()) {
    result.x = best_x;
    result.value = best;
  } else {
    result.x = x;
    result.value = value;
  }
  result.evaluations = evaluations;
  result.iterations = evaluations;
  result.status = describe(code);
  // NLopt's tolerances are on steps, not on the gradient: convergence is minimise()'s to judge.
  result.success = code == nlopt::SUCCESS || code == nlopt::FTOL_REACHED || code == nlopt::XTOL_REACHED ||
                   code == nlopt::STOPVAL_REACHED || code == nlopt::MAXEVAL_REACHED || code == nlopt::MAXTIME_REACHED;
  return result;
}

}  // namespace navtune::optim::detail
