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

// min offset + x + y subject to x^2 + y^2 <= 1 in [-2, 2]^2, from (0.1, 0.2): x = y = -1/sqrt(2).
Problem unit_disc_problem(double offset) {
  Problem p;
  p.lower = {-2, -2};
  p.upper = {2, 2};
  p.start = {0.1, 0.2};
  p.objective = [offset](const std::vector<double>& x, std::vector<double>* g) {
    if (g) *g = {1.0, 1.0};
    return offset + x[0] + x[1];
  };
  p.constraints.push_back([](const std::vector<double>& x, std::vector<double>* g) {
    if (g) *g = {2 * x[0], 2 * x[1]};
    return x[0] * x[0] + x[1] * x[1] - 1.0;
  });
  return p;
}

TEST(Optimizer, InequalityConstraintIsHonoured) {
  const Problem p = unit_disc_problem(0.0);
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

// The first-order test under constraints is the KKT one: min x + y on the unit disc has its optimum
// at x = y = -1/sqrt(2) with multiplier 1/sqrt(2) (grad f = (1, 1) = -lambda grad g, grad g = 2x).
// There the Lagrangian's gradient vanishes (the objective's does not); inside the disc, at a
// point that is not optimal, the objective's own gradient counts; outside it, nothing converges.
TEST(Optimizer, TheFirstOrderTestUnderConstraintsIsKarushKuhnTucker) {
  Problem p = unit_disc_problem(3.0);  // positive at the optimum, so elasticities are defined
  p.constraints.push_back([](const std::vector<double>& x, std::vector<double>* g) {  // x <= 1.5, never active
    if (g) *g = {1.0, 0.0};
    return x[0] - 1.5;
  });
  const double c = -std::sqrt(0.5);
  const FirstOrder criterion;
  const Stationarity at_optimum = stationarity_at(p, {c, c}, 3.0 + 2 * c, nullptr, criterion);
  ASSERT_EQ(at_optimum.multipliers.size(), 2u);
  EXPECT_NEAR(at_optimum.multipliers[0], std::sqrt(0.5), 1e-12);
  EXPECT_EQ(at_optimum.multipliers[1], 0.0);
  EXPECT_LT(at_optimum.largest, 1e-12);
  EXPECT_NEAR(at_optimum.constraint_violation, 0.0, 1e-15);

  const Stationarity inside = stationarity_at(p, {0.1, 0.2}, 3.3, nullptr, criterion);
  EXPECT_EQ(inside.multipliers, (std::vector<double>{0.0, 0.0}));  // no constraint active there
  EXPECT_NEAR(inside.largest, 0.2 / 3.3, 1e-12);                   // the objective's own elasticity, x dJ/dx / J

  // Outside the disc a negative multiplier would cancel the gradient; it is not allowed, and the
  // violation alone fails the test.
  const Stationarity outside = stationarity_at(p, {1.0, 1.0}, 5.0, nullptr, criterion);
  EXPECT_NEAR(outside.constraint_violation, 1.0, 1e-15);
  EXPECT_GT(outside.largest, criterion.elasticity_below);

  // Ipopt stopped by a stall reaches the optimum converged by the KKT test or its own optimality,
  // and the criterion names which.
  Settings s;
  s.optimizer = "ipopt";
  s.stagnation = {5, 1e-6};
  const Result r = minimise(p, s);
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_NEAR(r.x[0], c, 1e-3) << r.status;
  EXPECT_TRUE(r.criterion.rfind("Ipopt's", 0) == 0 || r.criterion.find("(KKT)") != std::string::npos) << r.criterion;
}

// A constrained Ipopt run that finds no feasible point stops after ten stagnation windows (or
// earlier, by Ipopt's own infeasibility test), never converged.
TEST(Optimizer, AConstrainedRunThatFindsNoFeasiblePointStopsAndSaysSo) {
  Problem p;
  p.lower = {-2, -2};
  p.upper = {2, 2};
  p.start = {0.5, 0.5};
  p.objective = [](const std::vector<double>& x, std::vector<double>* g) {
    if (g) *g = {2 * x[0], 2 * x[1]};
    return 1.0 + x[0] * x[0] + x[1] * x[1];
  };
  p.constraints.push_back([](const std::vector<double>& x, std::vector<double>* g) {  // never <= 0 in the box
    if (g) *g = {-1.0, 0.0};
    return 3.0 - x[0];
  });
  Settings s;
  s.optimizer = "ipopt";
  s.stagnation = {3, 1e-6};
  s.max_iterations = 500;
  const Result r = minimise(p, s);
  EXPECT_FALSE(r.converged) << r.status;
  EXPECT_FALSE(r.success) << r.status;
  EXPECT_LE(r.iterations, 30) << r.status;
  std::printf("  %s after %d iterations\n", r.status.c_str(), r.iterations);
  EXPECT_TRUE(r.status.find("no feasible point in 30 iterations") != std::string::npos ||
              r.status.find("infeasible") != std::string::npos)
      << r.status;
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
  EXPECT_EQ(r.evaluations, 6);  // 5 by NLopt, then the first-order test's gradient at its point
  EXPECT_FALSE(r.converged);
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
  rule.restart();  // a new window: three more values before it can fire again
  for (double b : {8.9997, 8.9997, 8.9997}) EXPECT_FALSE(rule.stalled(b));
  EXPECT_TRUE(rule.stalled(8.9997));
}

TEST(StagnationRule, OffNeverStalls) {
  StagnationRule rule(0, 1e-4);
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(rule.stalled(1.0));
}

// A plateau: J = 2 + (x0 - 1)^2 - 0.5 s(x1), s the logistic step 1 / (1 + e^(-8 (x1 - 3))), on
// [-5, 5]^2 from x1 = -4. There J's slope in x1 is 4 e^(-56) ~ 2e-24 (nothing an optimiser can
// follow) and x0's elasticity 2|x0 - 1| x0 / J (linear coordinates) falls below 1e-3 only
// within about 1e-3 of x0 = 1. Past x1 ~ 2 it falls by 0.5.
Problem plateau() {
  Problem p;
  p.lower = {-5, -5};
  p.upper = {5, 5};
  p.start = {4, -4};
  p.objective = [](const std::vector<double>& x, std::vector<double>* g) {
    const double s = 1.0 / (1.0 + std::exp(-8.0 * (x[1] - 3.0)));
    if (g) *g = {2 * (x[0] - 1), -0.5 * 8.0 * s * (1 - s)};
    return 2.0 + (x[0] - 1) * (x[0] - 1) - 0.5 * s;
  };
  return p;
}

TEST(Stagnation, AStallWhereTheFirstOrderTestFailsIsAPlateauAndTheSearchGoesOn) {
  // Rosenbrock's valley: L-BFGS creeps, the window improves by less than 1e-3 long before the
  // gradient is small; each such stall is a plateau and the run goes on to a converged end.
  Settings s;
  s.max_iterations = 500;
  s.max_evaluations = 5000;
  s.relative_tolerance = 1e-10;
  s.stagnation = {3, 1e-2};
  const Result r = minimise(valley(), s);
  EXPECT_GE(r.plateau_stalls, 1) << r.status;
  EXPECT_NE(r.status.find("on a plateau"), std::string::npos) << r.status;
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_NEAR(r.x[0], 1.0, 1e-3) << r.status;
  EXPECT_NEAR(r.x[1], 1.0, 2e-3) << r.status;
}

TEST(Stagnation, APlateauStallAtALimitIsReportedStalledNotConverged) {
  // Ipopt on the valley with too few iterations to finish: the rule fires on the way, the test
  // fails there, and the run then ends at the limit: stalled on a plateau, never converged.
  Settings s;
  s.max_iterations = 12;
  s.relative_tolerance = 1e-14;
  s.stagnation = {2, 0.5};
  const Result r = minimise(valley(), s);
  EXPECT_FALSE(r.converged) << r.status;
  EXPECT_TRUE(r.criterion.empty());
  EXPECT_GE(r.plateau_stalls, 1) << r.status;
  EXPECT_NE(r.status.find("iteration limit"), std::string::npos) << r.status;
  EXPECT_NE(r.status.find("stall"), std::string::npos) << r.status;
  EXPECT_GT(r.stationarity.largest, s.first_order.elasticity_below);
}

TEST(Stagnation, AStallWhereTheFirstOrderTestHoldsEndsTheRunConvergedByIt) {
  // The bowl at a tolerance Ipopt cannot reach: near the minimum the window stops improving and
  // every elasticity there is far below 1e-3, so the run ends converged by navtune's test.
  Settings s;
  s.max_iterations = 1000;
  s.relative_tolerance = 1e-30;
  s.stagnation = {3, 1e-6};
  const Result r = minimise(bowl(), s);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_NE(r.status.find("stopped at a stall"), std::string::npos) << r.status;
  EXPECT_NE(r.criterion.find("navtune's first-order test"), std::string::npos) << r.criterion;
  EXPECT_LE(r.stationarity.largest, 1e-3);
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
  EXPECT_NE(r.criterion.find("Ipopt's optimality"), std::string::npos) << r.criterion;
}

TEST(FirstOrder, NloptConvergesOnlyByNavtunesTest) {
  Settings s;
  s.optimizer = "nlopt:LN_BOBYQA";
  s.max_evaluations = 2000;
  s.relative_tolerance = 1e-12;
  Result r = minimise(bowl(), s);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_NE(r.criterion.find("navtune's first-order test"), std::string::npos) << r.criterion;
  // NLopt's own tolerance stops it far from the minimum: a step test is no first-order test.
  s.relative_tolerance = 0.5;
  r = minimise(bowl(), s);
  EXPECT_NE(r.status.find("tolerance"), std::string::npos) << r.status;
  EXPECT_FALSE(r.converged) << r.status << " at " << r.x[0] << ", " << r.x[1];
}

TEST(FirstOrder, StationarityHoldsABoundOnlyAgainstAnOutwardGradient) {
  // f = x0 + (x1 - 1)^2 + 1 at x = (lower, 3): x0's gradient pushes into its lower bound (held),
  // x1 sits inside. Elasticities (linear): x0 * 1 / f and x1 * 4 / f with f = x0 + 5.
  Problem p;
  p.lower = {0.5, -5};
  p.upper = {5, 5};
  p.start = {0.5, 3};
  p.objective = [](const std::vector<double>& x, std::vector<double>* g) {
    if (g) *g = {1.0, 2 * (x[1] - 1)};
    return x[0] + (x[1] - 1) * (x[1] - 1) + 1;
  };
  const double f = 0.5 + 5.0;
  Stationarity st = stationarity_at(p, {0.5, 3}, f);
  ASSERT_EQ(st.bound.size(), 2u);
  EXPECT_EQ(st.bound[0], -1);
  EXPECT_EQ(st.bound[1], 0);
  EXPECT_DOUBLE_EQ(st.elasticities[0], 0.5 / f);
  EXPECT_DOUBLE_EQ(st.elasticities[1], 3 * 4 / f);
  EXPECT_EQ(st.largest_index, 1);
  EXPECT_DOUBLE_EQ(st.largest, 12 / f);
  // At the upper bound the same gradient points into the box: not held there.
  st = stationarity_at(p, {5, 1}, 6.0);
  EXPECT_EQ(st.bound[0], 0);
  EXPECT_EQ(st.largest_index, 0);
  // Log-scaled coordinates: the elasticity is the gradient over |f|.
  p.log_scaled = {true, true};
  st = stationarity_at(p, {0.5, 3}, f);
  EXPECT_DOUBLE_EQ(st.elasticities[1], 4 / f);
  // Without a gradient, central differences: exact for this quadratic up to rounding.
  p.has_gradient = false;
  int evaluations = 0;
  st = stationarity_at(p, {2, 3}, 7.0, &evaluations);
  EXPECT_TRUE(st.from_differences);
  EXPECT_EQ(evaluations, 4);
  EXPECT_NEAR(st.elasticities[0], 1.0 / 7.0, 1e-9);
  EXPECT_NEAR(st.elasticities[1], 4.0 / 7.0, 1e-9);
}

TEST(PlateauEscape, AFarProbeLeavesAPlateauTheLocalTestCannotSee) {
  Settings s;
  s.max_iterations = 500;
  s.max_evaluations = 2000;
  Result r = minimise(plateau(), s);
  // Without the escape: converged (x1's elasticity is ~0 on the plateau) at the plateau's 2.
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_NEAR(r.value, 2.0, 1e-6);
  EXPECT_EQ(r.plateau_escapes, 0);
  s.plateau.rounds = 3;
  r = minimise(plateau(), s);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_EQ(r.plateau_escapes, 1) << r.status;  // x1's probe at its upper bound, then nothing flat
  EXPECT_NEAR(r.value, 1.5, 1e-6) << r.status;
  EXPECT_NEAR(r.x[0], 1.0, 1e-3);
  EXPECT_GT(r.x[1], 4.0);
  EXPECT_NE(r.status.find("plateau escape"), std::string::npos) << r.status;
}

TEST(PlateauEscape, NloptsBudgetIsItsEvaluationsAlone) {
  // NLopt counts no iterations of its own (Result::iterations is its evaluations): a small
  // max_iterations must not starve its plateau escape.
  Settings s;
  s.optimizer = "nlopt:LN_BOBYQA";
  s.max_iterations = 5;
  s.max_evaluations = 3000;
  s.relative_tolerance = 1e-12;
  s.plateau.rounds = 3;
  const Result r = minimise(plateau(), s);
  EXPECT_EQ(r.plateau_escapes, 1) << r.status;
  EXPECT_NEAR(r.value, 1.5, 1e-6) << r.status;
  EXPECT_TRUE(r.converged) << r.status;
}

TEST(PlateauEscape, NoBudgetLeftAfterABetterProbeIsNotConvergence) {
  // The plain run's own evaluation count as the budget: the local run fits in it exactly, and a
  // better far probe then finds nothing left to search from: that is not convergence.
  Settings plain;
  plain.max_iterations = 500;
  const Result alone = minimise(plateau(), plain);
  Settings tight = plain;
  tight.plateau.rounds = 3;
  tight.max_evaluations = alone.evaluations;
  const Result r = minimise(plateau(), tight);
  EXPECT_EQ(r.plateau_escapes, 0);
  EXPECT_FALSE(r.converged) << r.status;
  EXPECT_NE(r.status.find("no budget left"), std::string::npos) << r.status;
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
