#include "navtune/optim/optimizer.hpp"
#include "navtune/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace navtune::optim {
namespace {

// A smooth bowl with its minimum (1, -2) inside the bounds: f = (x-1)^2 + 10 (y+2)^2 + 3.
Problem bowl() {
  Problem p;
  p.lower = {-5, -5};
  p.upper = {5, 5};
  p.start = {4, 4};
  p.objective = [](const std::vector<double>& x, std::vector<double>* g) {
    if (g) *g = {2 * (x[0] - 1), 20 * (x[1] + 2)};
    return (x[0] - 1) * (x[0] - 1) + 10 * (x[1] + 2) * (x[1] + 2) + 3;
  };
  return p;
}

class EveryOptimizer : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryOptimizer, FindsTheBowlMinimum) {
  Settings s;
  s.optimizer = GetParam();
  s.max_evaluations = 4000;
  s.relative_tolerance = 1e-10;
  const Result r = minimise(bowl(), s);
  // Local methods converge tightly; the global ones (DIRECT-L, CRS2, ISRES) within their budget.
  const bool global = s.optimizer.rfind("nlopt:GN_", 0) == 0;
  const double tol = global ? 2e-2 : 1e-4;
  ASSERT_EQ(r.x.size(), 2u);
  EXPECT_NEAR(r.x[0], 1.0, tol) << r.status;
  EXPECT_NEAR(r.x[1], -2.0, tol) << r.status;
  EXPECT_NEAR(r.value, 3.0, global ? 1e-3 : 1e-8) << r.status;
  EXPECT_GT(r.evaluations, 0);
  EXPECT_FALSE(r.status.empty());
}

INSTANTIATE_TEST_SUITE_P(All, EveryOptimizer, ::testing::ValuesIn(supported_optimizers()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == ':') c = '_';
                           return n;
                         });

TEST(Optimizer, BoundsAreRespected) {
  Problem p = bowl();
  p.upper = {0.5, 5};  // the unconstrained minimum x = 1 is outside
  p.start = {0.0, 4.0};
  for (const char* name : {"ipopt", "nlopt:LD_LBFGS", "nlopt:LN_BOBYQA"}) {
    Settings s;
    s.optimizer = name;
    const Result r = minimise(p, s);
    EXPECT_LE(r.x[0], 0.5 + 1e-9) << name;
    EXPECT_NEAR(r.x[0], 0.5, 1e-4) << name;
  }
}

TEST(Optimizer, InequalityConstraintIsHonoured) {
  // min x + y subject to x^2 + y^2 <= 1: x = y = -1/sqrt(2).
  Problem p;
  p.lower = {-2, -2};
  p.upper = {2, 2};
  p.start = {0.1, 0.2};
  p.objective = [](const std::vector<double>& x, std::vector<double>* g) {
    if (g) *g = {1.0, 1.0};
    return x[0] + x[1];
  };
  p.constraints.push_back([](const std::vector<double>& x, std::vector<double>* g) {
    if (g) *g = {2 * x[0], 2 * x[1]};
    return x[0] * x[0] + x[1] * x[1] - 1.0;
  });
  for (const char* name : {"ipopt", "nlopt:LN_COBYLA", "nlopt:LD_SLSQP"}) {
    Settings s;
    s.optimizer = name;
    s.max_evaluations = 2000;
    s.relative_tolerance = 1e-10;
    const Result r = minimise(p, s);
    EXPECT_NEAR(r.x[0], -std::sqrt(0.5), 1e-4) << name << ": " << r.status;
    EXPECT_NEAR(r.x[1], -std::sqrt(0.5), 1e-4) << name;
  }
  Settings bad;
  bad.optimizer = "nlopt:LN_BOBYQA";
  EXPECT_THROW(minimise(p, bad), InvalidArgument);  // BOBYQA has no constraints
}

TEST(Optimizer, LimitsAndFailuresAreReportedInWords) {
  Settings s;
  s.optimizer = "ipopt";
  s.max_iterations = 1;
  Result r = minimise(bowl(), s);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.status.find("iteration limit"), std::string::npos) << r.status;
  // Ipopt has no evaluation limit of its own; navtune stops it after the iteration that reaches it.
  s.max_iterations = 1000;
  s.max_evaluations = 3;
  r = minimise(bowl(), s);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.status.find("evaluation limit"), std::string::npos) << r.status;
  EXPECT_GE(r.evaluations, 3);
  EXPECT_LT(r.iterations, 3);  // every iteration evaluates at least once
  s.optimizer = "nlopt:LN_SBPLX";
  s.max_evaluations = 5;
  r = minimise(bowl(), s);
  EXPECT_NE(r.status.find("evaluation limit"), std::string::npos) << r.status;
  EXPECT_EQ(r.evaluations, 5);
}

TEST(Optimizer, BadRequestsAreRejected) {
  Settings s;
  s.optimizer = "nlopt:LD_NEWTON";
  EXPECT_THROW(minimise(bowl(), s), InvalidArgument);
  Problem p = bowl();
  p.has_gradient = false;
  s.optimizer = "ipopt";
  EXPECT_THROW(minimise(p, s), InvalidArgument);
  p = bowl();
  p.start = {9, 0};
  EXPECT_THROW(minimise(p, s), InvalidArgument);
}

TEST(Optimizer, AnExceptionInTheObjectiveStopsTheRunAndIsRethrown) {
  for (const char* name : {"ipopt", "nlopt:LD_LBFGS", "nlopt:LN_COBYLA"}) {
    Problem p = bowl();
    int calls = 0;
    p.objective = [&calls](const std::vector<double>&, std::vector<double>* g) -> double {
      if (++calls == 3) throw std::runtime_error("simulator exploded");
      if (g) *g = {1.0, 1.0};
      return 1.0;
    };
    Settings s;
    s.optimizer = name;
    EXPECT_THROW(minimise(p, s), std::runtime_error) << name;
  }
}

TEST(Optimizer, ObserverCanStopTheRun) {
  for (const char* name : {"ipopt", "nlopt:LN_BOBYQA"}) {
    Settings s;
    s.optimizer = name;
    int seen = 0;
    const Result r = minimise(bowl(), s, [&seen](int, double, double) { return ++seen < 3; });
    EXPECT_NE(r.status.find("on request"), std::string::npos) << name << ": " << r.status;
    EXPECT_LE(seen, 3);
  }
}

}  // namespace
}  // namespace navtune::optim

namespace navtune::optim {
namespace {

// Rosenbrock's valley from the usual start: L-BFGS creeps along it, so the best value keeps
// improving by ever smaller amounts, which is what the stagnation rule is for.
Problem valley() {
  Problem p;
  p.lower = {-5, -5};
  p.upper = {5, 5};
  p.start = {-1.2, 1.0};
  p.objective = [](const std::vector<double>& x, std::vector<double>* g) {
    const double a = 1 - x[0], b = x[1] - x[0] * x[0];
    if (g) *g = {-2 * a - 400 * x[0] * b, 200 * b};
    return a * a + 100 * b * b + 1.0;
  };
  return p;
}

TEST(StagnationRule, StallsAtTheFirstIterationWhoseWindowImprovedTooLittle) {
  StagnationRule rule(3, 1e-4);
  // Improvements over the last 3 iterations: 1.0002 (no), then 3e-4 < 1e-4 * 8.9997 (yes).
  const std::vector<double> best = {10, 9, 8.9999, 8.9998, 8.9997};
  std::vector<bool> stalled;
  for (double b : best) stalled.push_back(rule.stalled(b));
  EXPECT_EQ(stalled, (std::vector<bool>{false, false, false, false, true}));
  EXPECT_NE(rule.describe().find("less than 0.0001 relative over the last 3 iterations"), std::string::npos)
      << rule.describe();
}

TEST(StagnationRule, OffNeverStalls) {
  StagnationRule rule(0, 1e-4);
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(rule.stalled(1.0));
}

TEST(Stagnation, IpoptStopsAtTheIterationTheRuleNamesAndCallsItConverged) {
  Settings s;
  s.max_iterations = 500;
  s.max_evaluations = 5000;
  s.relative_tolerance = 1e-14;  // Ipopt's own test would not stop it first
  s.stagnation = {5, 1e-3};
  std::vector<double> seen;
  const Result r = minimise(valley(), s, [&](int, double, double best) {
    seen.push_back(best);
    return true;
  });
  ASSERT_NE(r.status.find("stagnation"), std::string::npos) << r.status;
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(r.success);
  // The rule replayed over what the observer saw fires at the last iteration and not before.
  StagnationRule replay(s.stagnation.iterations, s.stagnation.relative_improvement);
  for (std::size_t i = 0; i + 1 < seen.size(); ++i) EXPECT_FALSE(replay.stalled(seen[i])) << "iteration " << i;
  EXPECT_TRUE(replay.stalled(seen.back()));
  EXPECT_GT(seen.size(), 6u);
}

TEST(Stagnation, TheIterationLimitIsNotConvergence) {
  Settings s;
  s.max_iterations = 3;
  s.stagnation = {10, 1e-4};
  const Result r = minimise(valley(), s);
  EXPECT_FALSE(r.converged) << r.status;
  EXPECT_NE(r.status.find("iteration limit"), std::string::npos) << r.status;
}

TEST(Stagnation, IpoptsOwnOptimalityIsConvergence) {
  Settings s;
  s.stagnation = {10, 1e-12};
  const Result r = minimise(bowl(), s);
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_EQ(r.status, "Ipopt: optimal solution found");
}

TEST(Stagnation, NloptCountsIterationsTimesNPlusOneEvaluations) {
  Settings s;
  s.optimizer = "nlopt:LN_BOBYQA";
  s.max_evaluations = 5000;
  s.relative_tolerance = 1e-15;
  // The valley's floor is 1: once near it, 60 evaluations (20 x (2 + 1)) cannot halve the best.
  s.stagnation = {20, 0.5};
  std::vector<double> seen;
  const Result r = minimise(valley(), s, [&](int, double, double best) {
    seen.push_back(best);
    return true;
  });
  ASSERT_NE(r.status.find("NLopt: converged: stagnation"), std::string::npos) << r.status;
  EXPECT_NE(r.status.find("over the last 60 evaluations"), std::string::npos) << r.status;
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(static_cast<std::size_t>(r.evaluations), seen.size());
  StagnationRule replay(60, s.stagnation.relative_improvement);
  for (std::size_t i = 0; i + 1 < seen.size(); ++i) EXPECT_FALSE(replay.stalled(seen[i])) << "evaluation " << i;
  EXPECT_TRUE(replay.stalled(seen.back()));
}

TEST(Stagnation, NegativeSettingsAreRefused) {
  Settings s;
  s.stagnation = {-1, 1e-4};
  EXPECT_THROW(minimise(bowl(), s), InvalidArgument);
  s.stagnation = {5, -1.0};
  EXPECT_THROW(minimise(bowl(), s), InvalidArgument);
}

}  // namespace
}  // namespace navtune::optim
