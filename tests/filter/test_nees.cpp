// Consistency (NEES) on a linear-Gaussian case embedded in the 15-state filter: 1-D motion along
// x with states (x, vx, ax), every other state zero. At zero attitude the x, vx and ax rows of
// f are linear, f = F3 (x, vx, ax) with F3 = [[1, dt, dt^2/2], [0, 1, dt], [0, 0, 1]], and no
// other state couples into them, so the filter is an exact Kalman filter for this block if the
// truth is driven by the filter's own discretisation: w ~ N(0, dt Q3) added after F3.
#include "test_support.hpp"

#include "navtune/filter/ekf15.hpp"

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include <cmath>
#include <string>
#include <vector>

namespace navtune::filter {
namespace {

using filter_test::TestRng;

// Quantile of chi-square(nu) by the Wilson-Hilferty normal approximation,
//   chi2_p(nu) ~ nu (1 - 2/(9 nu) + z_p sqrt(2/(9 nu)))^3,
// whose relative error is below 1e-3 for nu in the hundreds.
double chi_square_quantile(double nu, double z_p) {
  const double c = 2.0 / (9.0 * nu);
  return nu * std::pow(1.0 - c + z_p * std::sqrt(c), 3);
}

struct NeesResult {
  std::vector<double> mean_nees;  // per time step, averaged over the runs
  double lower = 0.0, upper = 0.0;
};

// The truth noise uses the true rates; the filter is told filter_q_scale times those.
NeesResult run_monte_carlo(int runs, int steps, double filter_q_scale) {
  constexpr double dt = 0.1;
  constexpr double q_x = 0.01, q_v = 0.2, q_a = 0.05;  // per-second variance rates
  constexpr double r_x = 1.0, r_v = 0.04;              // measurement variances
  constexpr double p0_v = 1.0, p0_a = 0.1;             // prior variances of vx and ax

  FilterBaseParams params;
  params.process_noise_covariance(kX, kX) = filter_q_scale * q_x;
  params.process_noise_covariance(kVx, kVx) = filter_q_scale * q_v;
  params.process_noise_covariance(kAx, kAx) = filter_q_scale * q_a;
  params.initial_estimate_covariance(kVx, kVx) = p0_v;
  params.initial_estimate_covariance(kAx, kAx) = p0_a;

  NeesResult result;
  result.mean_nees.assign(steps, 0.0);
  for (int run = 0; run < runs; ++run) {
    TestRng rng(1000 + run);
    // The filter starts at vx = ax = 0 with variances p0, so the truth is drawn from that prior.
    double x = 50.0, v = rng.normal(std::sqrt(p0_v)), a = rng.normal(std::sqrt(p0_a));
    filter_test::ClockedEkf filter(params);
    Measurement position, velocity;
    position.set(kX, 0.0, r_x);
    velocity.set(kVx, 0.0, r_v);
    position.values[kX] = x + rng.normal(std::sqrt(r_x));
    filter.process(position);  // initialises x (error ~ N(0, r_x), matching P_xx = r_x)

    for (int k = 0; k < steps; ++k) {
      const double t = (k + 1) * dt;
      x += v * dt + 0.5 * a * dt * dt + rng.normal(std::sqrt(q_x * dt));
      v += a * dt + rng.normal(std::sqrt(q_v * dt));
      a += rng.normal(std::sqrt(q_a * dt));

      position.time = t;
      position.values[kX] = x + rng.normal(std::sqrt(r_x));
      filter.process(position);
      if (k % 5 == 4) {  // a second measurement at the same stamp (dt = 0 path)
        velocity.time = t;
        velocity.values[kVx] = v + rng.normal(std::sqrt(r_v));
        filter.process(velocity);
      }
      const Eigen::Vector2d error(x - filter.state()[kX], v - filter.state()[kVx]);
      Eigen::Matrix2d p;
      p << filter.covariance()(kX, kX), filter.covariance()(kX, kVx), filter.covariance()(kVx, kX),
          filter.covariance()(kVx, kVx);
      result.mean_nees[k] += error.dot(p.llt().solve(error)) / runs;
    }
  }
  // Runs are independent, so runs * mean NEES ~ chi2(runs * 2) at each step. Two-sided 99%:
  // z_0.995 = 2.5758293.
  const double dof = 2.0 * runs;
  result.lower = chi_square_quantile(dof, -2.5758293035489) / runs;
  result.upper = chi_square_quantile(dof, 2.5758293035489) / runs;
  return result;
}

int steps_outside(const NeesResult& r) {
  int outside = 0;
  for (double nees : r.mean_nees) outside += (nees < r.lower || nees > r.upper);
  return outside;
}

TEST(Ekf15Consistency, NeesOfPositionVelocityBlockIsChiSquare) {
  constexpr int kRuns = 200, kSteps = 100;
  const NeesResult r = run_monte_carlo(kRuns, kSteps, 1.0);
  // For 200 runs and 2 dof: mean NEES in [1.654, 2.383] with 99% probability per step.
  EXPECT_NEAR(r.lower, 1.654, 2e-3);
  EXPECT_NEAR(r.upper, 2.383, 2e-3);
  // The final step alone is an exact 99% test. Over all steps about 1 in 100 falls outside by
  // chance (more in clusters, as neighbouring steps are correlated), so allow a few.
  EXPECT_GE(r.mean_nees.back(), r.lower);
  EXPECT_LE(r.mean_nees.back(), r.upper);
  EXPECT_LE(steps_outside(r), 5);
  double overall = 0.0;
  for (double nees : r.mean_nees) overall += nees / kSteps;
  EXPECT_NEAR(overall, 2.0, 0.1);
  RecordProperty("final_mean_nees", std::to_string(r.mean_nees.back()));
  RecordProperty("steps_outside", steps_outside(r));
  RecordProperty("overall_mean_nees", std::to_string(overall));
}

TEST(Ekf15Consistency, NeesDetectsUnderstatedProcessNoise) {
  // Negative control: telling the filter a tenth of the true Q makes it overconfident.
  const NeesResult r = run_monte_carlo(200, 100, 0.1);
  EXPECT_GT(steps_outside(r), 50);
  EXPECT_GT(r.mean_nees.back(), r.upper);
  RecordProperty("final_mean_nees", std::to_string(r.mean_nees.back()));
  RecordProperty("steps_outside", steps_outside(r));
}

}  // namespace
}  // namespace navtune::filter
