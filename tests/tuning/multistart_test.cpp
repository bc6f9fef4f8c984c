// Screening and the deterministic multi-start (tuning/multistart.hpp) on small synthetic
// objectives whose elasticities and basins are known in closed form.
#include "navtune/tuning/multistart.hpp"

#include "navtune/core/error.hpp"
#include "navtune/tuning/tuner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace navtune::tuning {
namespace {

std::vector<FreeParameter> log_parameters(std::size_t n) {
  std::vector<FreeParameter> p;
  for (std::size_t i = 0; i < n; ++i) p.push_back({"p" + std::to_string(i), i, 1e-6, 1e6, true});
  return p;
}

// J = 1 + sum c_i theta_i with x = log theta: at x = 0 the elasticity of theta_i is c_i / J.
optim::Problem linear_in_theta(const std::vector<double>& c) {
  optim::Problem p;
  p.lower.assign(c.size(), std::log(1e-6));
  p.upper.assign(c.size(), std::log(1e6));
  p.start.assign(c.size(), 0.0);
  p.objective = [c](const std::vector<double>& x, std::vector<double>* g) {
    double v = 1.0;
    if (g) g->assign(c.size(), 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      v += c[i] * std::exp(x[i]);
      if (g) (*g)[i] = c[i] * std::exp(x[i]);
    }
    return v;
  };
  return p;
}

// A double well in one log-parameter, its hump 10 high: minima near x = -1 (the lower, 1.7) and x = +1 (2.3).
optim::Problem double_well(double start) {
  optim::Problem p;
  p.lower = {-3};
  p.upper = {3};
  p.start = {start};
  p.objective = [](const std::vector<double>& x, std::vector<double>* g) {
    const double u = x[0] * x[0] - 1;
    if (g) *g = {40 * x[0] * u + 0.3};
    return 10 * u * u + 0.3 * x[0] + 2;
  };
  return p;
}

optim::Settings ipopt() {
  optim::Settings s = default_optimizer_settings();
  s.max_iterations = 200;
  s.max_evaluations = 2000;
  return s;
}

TEST(Elasticities, AreTheLogDerivativeForLogAndLinearParameters) {
  std::vector<FreeParameter> p = log_parameters(2);
  p[1].log_scale = false;
  // J = 4; dJ/dx = (2, 3) at x = (0.5, 2): log theta_0 -> 2 / 4; linear theta_1 = 2 -> 2 * 3 / 4.
  const std::vector<double> e = elasticities(p, {0.5, 2.0}, 4.0, {2.0, 3.0});
  EXPECT_DOUBLE_EQ(e[0], 0.5);
  EXPECT_DOUBLE_EQ(e[1], 1.5);
  EXPECT_THROW(elasticities(p, {0.5, 2.0}, 0.0, {2.0, 3.0}), InvalidArgument);
}

TEST(Screening, FlagsExactlyTheParametersBelowTheThresholdAsFlat) {
  // J(0) = 1 + 0.5 + 1e-8 + 2.5e-6 + 0.25: elasticities 0.29, 5.7e-9, 1.43e-6, 0.14, 0 at the
  // start; at the first optimum every theta is at its lower bound 1e-6, so all are below 1e-6.
  const std::vector<double> c = {0.5, 1e-8, 2.5e-6, 0.25, 0.0};
  const optim::Problem problem = linear_in_theta(c);
  const SearchOutcome out = search(problem, log_parameters(c.size()), {}, {1e-6}, {3, 1.0, 5}, ipopt());
  ASSERT_EQ(out.screening.size(), c.size());
  const std::vector<bool> expected = {false, true, false, false, true};
  const double j0 = problem.objective(problem.start, nullptr);
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(out.screening[i].flat, expected[i]) << out.screening[i].name << " " << out.screening[i].at_start;
    EXPECT_NEAR(out.screening[i].at_start, c[i] / j0, 1e-15);
    EXPECT_LT(std::abs(out.screening[i].at_first_optimum), 1e-6);
  }
  // The other starts search every parameter, the flat ones too: each starts perturbed (off 0).
  ASSERT_EQ(out.starts.size(), 3u);
  for (std::size_t k = 1; k < out.starts.size(); ++k) {
    EXPECT_NE(out.starts[k].start[1], 0.0);
    EXPECT_NE(out.starts[k].start[4], 0.0);
    EXPECT_LT(out.starts[k].result.x[0], -5.0);
  }
}

TEST(Screening, KeepsAParameterThatMattersOnlyAtTheFirstOptimum) {
  // J = 1 + (x0 - 3)^2 + 1e-9 exp(5 x0 + x1), x1 in [-1, 1]: x1's elasticity is 1e-10 at the start
  // (0, 0) but about 1e-3 near the optimum x0 ~ 3, x1 = -1.
  optim::Problem p;
  p.lower = {-5, -1};
  p.upper = {5, 1};
  p.start = {0, 0};
  p.objective = [](const std::vector<double>& x, std::vector<double>* g) {
    const double t = 1e-9 * std::exp(5 * x[0] + x[1]);
    if (g) *g = {2 * (x[0] - 3) + 5 * t, t};
    return 1 + (x[0] - 3) * (x[0] - 3) + t;
  };
  const SearchOutcome out = search(p, log_parameters(2), {}, {1e-6}, {2, 1.0, 1}, ipopt());
  ASSERT_EQ(out.screening.size(), 2u);
  EXPECT_LT(std::abs(out.screening[1].at_start), 1e-6);
  EXPECT_GT(std::abs(out.screening[1].at_first_optimum), 1e-6);
  EXPECT_FALSE(out.screening[1].flat);
}

TEST(Screening, OffRecordsNothing) {
  const optim::Problem problem = linear_in_theta({0.5, 1e-8});
  const SearchOutcome out = search(problem, log_parameters(2), {}, {0.0}, {2, 1.0, 1}, ipopt());
  EXPECT_TRUE(out.screening.empty());
  EXPECT_NE(out.starts[1].result.x[1], out.starts[1].start[1]);
}

TEST(Search, EveryStartIsJudgedByAFirstOrderCriterionAtItsOptimum) {
  const SearchOutcome out = search(double_well(0.9), log_parameters(1), {}, {0.0}, {3, 1.0, 1}, ipopt());
  for (const auto& s : out.starts) {
    ASSERT_TRUE(s.result.converged) << s.result.status;
    EXPECT_FALSE(s.result.criterion.empty());
    EXPECT_LE(s.result.stationarity.largest, 1e-3);
    ASSERT_EQ(s.result.stationarity.elasticities.size(), 1u);
  }
}

TEST(MultiStart, PerturbedStartsAreDeterministicInsideTheBounds) {
  optim::Problem problem = linear_in_theta({1, 1, 1});
  problem.upper[2] = 0.5;
  const MultiStart ms{6, 2.0, 42};
  const auto a = perturbed_starts(problem, log_parameters(3), ms);
  const auto b = perturbed_starts(problem, log_parameters(3), ms);
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a, b);
  for (const auto& x : a) {
    EXPECT_LE(x[2], 0.5);
    EXPECT_NE(x[0], 0.0);
    EXPECT_NE(x[1], 0.0);
  }
  EXPECT_NE(a, perturbed_starts(problem, log_parameters(3), {6, 2.0, 43}));
}

TEST(MultiStart, PicksTheBestBasinAndRepeatsBitForBit) {
  // From x = 0.9 the local optimiser ends in the upper well; some perturbed start finds the lower.
  const optim::Problem problem = double_well(0.9);
  const MultiStart ms{6, 1.5, 3};
  const SearchOutcome a = search(problem, log_parameters(1), {}, {0.0}, ms, ipopt());
  ASSERT_EQ(a.starts.size(), 6u);
  EXPECT_GT(a.starts[0].result.x[0], 0.0) << "the configured start should end in the upper well";
  EXPECT_LT(a.best().result.x[0], 0.0);
  EXPECT_NE(a.chosen, 0u);
  for (const auto& s : a.starts) EXPECT_LE(a.best().result.value, s.result.value);
  const SearchOutcome b = search(problem, log_parameters(1), {}, {0.0}, ms, ipopt());
  ASSERT_EQ(b.starts.size(), a.starts.size());
  EXPECT_EQ(b.chosen, a.chosen);
  for (std::size_t i = 0; i < a.starts.size(); ++i) {
    EXPECT_EQ(b.starts[i].start, a.starts[i].start);
    EXPECT_EQ(b.starts[i].result.x, a.starts[i].result.x);
    EXPECT_EQ(b.starts[i].result.value, a.starts[i].result.value);
    EXPECT_EQ(b.starts[i].result.status, a.starts[i].result.status);
  }
}

TEST(MultiStart, EqualOptimaGoToTheFirstStart) {
  const optim::Problem problem = double_well(0.9);
  const SearchOutcome out = search(problem, log_parameters(1), {problem.start}, {0.0}, {}, ipopt());
  ASSERT_EQ(out.starts.size(), 2u);
  EXPECT_EQ(out.starts[1].origin, "warm");
  EXPECT_EQ(out.starts[0].result.value, out.starts[1].result.value);
  EXPECT_EQ(out.chosen, 0u);
}

TEST(MultiStart, TotalsSumEveryStart) {
  const SearchOutcome out = search(double_well(0.9), log_parameters(1), {}, {0.0}, {3, 1.0, 1}, ipopt());
  const optim::Result r = out.chosen_with_totals();
  int evaluations = 0;
  for (const auto& s : out.starts) evaluations += s.result.evaluations;
  EXPECT_EQ(r.evaluations, evaluations);
  EXPECT_EQ(r.x, out.best().result.x);
}

TEST(MultiStart, AZeroCountIsRefused) {
  EXPECT_THROW(search(double_well(0.9), log_parameters(1), {}, {0.0}, {0, 1.0, 1}, ipopt()), InvalidArgument);
}

}  // namespace
}  // namespace navtune::tuning
