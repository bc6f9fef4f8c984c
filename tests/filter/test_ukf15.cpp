// Ukf15 against the plain reference on long random streams, and robot_localization's UKF quirks
// (robot_localization_ukf.md), each with a number worked out independently.
#include "plain_reference_ukf.hpp"
#include "test_support.hpp"

#include "navtune/filter/ukf15.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <ostream>
#include <string>

namespace navtune::filter {
namespace {

using filter_test::RandomStream;

double sum_of_absolute_weights(const UkfParams& p) {
  const UkfWeights w(p);
  double sum = 0.0;
  for (int i = 0; i < kSigmaPoints; ++i) sum += std::fabs(w.mean[i]) + std::fabs(w.covariance[i]);
  return sum;
}

struct UkfCase {
  std::string name;
  std::uint64_t seed;
  double alpha;
  int steps;
  bool dynamic;
  friend void PrintTo(const UkfCase& c, std::ostream* os) { *os << c.name; }
};

class UkfPlainAgreement : public ::testing::TestWithParam<UkfCase> {};

// Tolerance, from rounding. The two filters sum the same terms in other orders (F chi against the
// model's p + R d, Eigen's fixed-size against dynamic products), so a step's discrepancy is about
// n eps times the terms summed, and the sigma-point sums weight terms of size |x| by |W_i|: a step
// adds about W n eps relative to max(|x_i|, sigma_i), W = sum |Wm_i| + |Wc_i| (about 4e6 at
// ukf_localization_node's alpha = 1e-3, 47 at alpha = 0.3). Added up linearly over N steps
// (without assuming the damping the filter has): N W n eps.
TEST_P(UkfPlainAgreement, StatesCovariancesAndDecisionsMatch) {
  const UkfCase& c = GetParam();
  UkfParams ukf;
  ukf.alpha = c.alpha;
  FilterBaseParams params;
  params.dynamic_process_noise_covariance = c.dynamic;
  params.initial_state[kYaw] = -3.0;
  params.initial_state[kVx] = 0.5;
  params.initial_estimate_covariance = 0.01 * StateMatrix::Identity();
  Ukf15 fast(params, ukf);
  reference::PlainReferenceUkf plain(params.process_noise_covariance, params.initial_estimate_covariance,
                                     params.initial_state, c.dynamic, ukf.alpha, ukf.kappa, ukf.beta);
  const double tolerance = c.steps * sum_of_absolute_weights(ukf) * kStateSize * std::numeric_limits<double>::epsilon();
  RandomStream stream(c.seed, /*exactly_symmetric_r=*/true);
  bool initialized = false;
  double last = 0.0, worst_state = 0.0, worst_covariance = 0.0;
  int accepted = 0, rejected = 0, predicted = 0, negative_dt = 0;
  for (int step = 0; step < c.steps; ++step) {
    const Measurement m = stream.next();
    if (!initialized) {
      fast.initialize(m);
      plain.initialize(m.mask, m.values, m.covariance);
      initialized = true;
      last = m.time;
      continue;
    }
    const double dt = m.time - last;
    if (dt > 0.0) {
      fast.predict(dt);
      plain.predict(dt);
      ++predicted;
    }
    negative_dt += dt < 0.0;
    const CorrectionResult r = fast.correct(m);
    const reference::PlainUkfResult rr = plain.correct(m.mask, m.values, m.covariance, m.rejection_threshold);
    if (dt >= 0.0) last = m.time;
    ASSERT_EQ(r.accepted, rr.accepted) << "step " << step;
    ASSERT_EQ(r.measured_count, rr.measured_count) << "step " << step;
    (r.accepted ? accepted : rejected) += 1;
    const auto d = filter_test::relative_difference(fast.state(), fast.covariance(), plain.state(), plain.covariance());
    worst_state = std::max(worst_state, d.state);
    worst_covariance = std::max(worst_covariance, d.covariance);
    ASSERT_LE(d.state, tolerance) << "state differs at step " << step;
    ASSERT_LE(d.covariance, tolerance) << "covariance differs at step " << step;
  }
  EXPECT_EQ(fast.failed_factorizations(), 0u);
  EXPECT_GT(rejected, c.steps / 100);
  EXPECT_GT(accepted, c.steps / 2);
  EXPECT_GT(predicted, c.steps / 3);
  EXPECT_GT(negative_dt, c.steps / 20);
  char text[96];
  std::snprintf(text, sizeof text, "%.3e / %.3e (tolerance %.3e)", worst_state, worst_covariance, tolerance);
  RecordProperty("worst_state_covariance_difference", text);
  std::printf("  %s: worst state / covariance difference %s\n", c.name.c_str(), text);
}

INSTANTIATE_TEST_SUITE_P(RandomStreams, UkfPlainAgreement,
                         ::testing::Values(UkfCase{"Alpha0p3", 41, 0.3, 6000, false},
                                           UkfCase{"Alpha0p3DynamicQ", 42, 0.3, 6000, true},
                                           UkfCase{"DefaultAlpha", 43, 1e-3, 600, false}),
                         [](const ::testing::TestParamInfo<UkfCase>& info) { return info.param.name; });

Measurement pose_of(std::initializer_list<std::pair<int, double>> entries, double variance) {
  Measurement m;
  for (const auto& [i, v] : entries) m.set(i, v, variance);
  return m;
}

TEST(Ukf15, WeightsAreUkfLocalizationNodes) {
  // robot_localization_ukf.md section 1, the defaults in double arithmetic.
  const UkfWeights w{UkfParams{}};
  EXPECT_NEAR(w.lambda, -14.999985, 1e-9);
  EXPECT_NEAR(w.scale, 1.4999999999432134e-05, 1e-20);
  EXPECT_NEAR(w.mean[0], -999999.0000378577, 1e-6);
  EXPECT_NEAR(w.covariance[0], -999996.0000388577, 1e-6);
  EXPECT_NEAR(w.mean[1], 33333.33333459526, 1e-8);
  double sum_mean = 0.0, sum_covariance = 0.0;
  for (int i = 0; i < kSigmaPoints; ++i) sum_mean += w.mean[i], sum_covariance += w.covariance[i];
  EXPECT_NEAR(sum_mean, 1.0, 1e-9);
  EXPECT_NEAR(sum_covariance, 2.0 - 1e-6 + 2.0, 1e-9);
}

TEST(Ukf15, CorrectionsBeforeTheFirstPredictIgnoreTheMeasurement) {
  // The kept sigma points are all zero until the first predict: Pzz = Pxz = 0, so K = 0 and the
  // correction changes nothing, though it passes the gate (the EKF would fuse it).
  Ukf15 ukf;
  ukf.initialize(pose_of({{kX, 1.0}}, 1.0));
  const StateVector x = ukf.state();
  const StateMatrix p = ukf.covariance();
  const CorrectionResult r = ukf.correct(pose_of({{kY, 4.0}}, 1.0));
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(ukf.state(), x);
  EXPECT_EQ(ukf.covariance(), p);
  EXPECT_FALSE(ukf.uses_kept_sigma_points());       // used up all the same
  EXPECT_DOUBLE_EQ(r.innovation_variance[0], 1.0);  // S = R
}

TEST(Ukf15, FirstCorrectionAfterAPredictIgnoresThatStepsProcessNoise) {
  // robot_localization_ukf.md section 7.2: default weights and Q, P = 0.01 I, x = 0, dt = 0.1. At
  // rest the model is linear in x: the projected points carry P_sigma(x, x) =
  // 0.01 (1 + dt^2 + dt^4 / 4) (position, velocity, acceleration), and the prior adds dt Q_xx. The
  // first correction's Pzz(x, x) is P_sigma(x, x), without this step's dt Q.
  Ukf15 ukf;
  ukf.set_estimate(StateVector::Zero(), 0.01 * StateMatrix::Identity());
  const double dt = 0.1;
  ukf.predict(dt);
  const double p_sigma = 0.01 * (1.0 + dt * dt + dt * dt * dt * dt / 4.0);
  const double prior = p_sigma + dt * default_process_noise_covariance()(kX, kX);
  EXPECT_NEAR(ukf.covariance()(kX, kX), prior, 1e-9);
  const double r = 1e-3;
  const CorrectionResult first = ukf.correct(pose_of({{kX, 0.0}}, r));
  EXPECT_NEAR(first.innovation_variance[0] - r, p_sigma, 1e-9);
  // The next correction draws fresh points from the corrected P: its Pzz is P(x, x) itself.
  const double p_xx = ukf.covariance()(kX, kX);
  const CorrectionResult second = ukf.correct(pose_of({{kX, 0.0}}, r));
  EXPECT_NEAR(second.innovation_variance[0] - r, p_xx, 1e-9 * p_xx);
}

TEST(Ukf15, CovarianceUpdateSubtractsKPzzKNotKSK) {
  // Scalar check on x after fresh sigma points: Pzz = P_xx = p, S = p + r, K = p / (p + r):
  // robot_localization's P+ = p - K^2 p, the textbook's p - K^2 (p + r) = p r / (p + r).
  Ukf15 ukf(FilterBaseParams{}, UkfParams{0.3, 0.0, 2.0});
  const double p = 0.04, r = 0.01;
  ukf.set_estimate(StateVector::Zero(), p * StateMatrix::Identity());
  ukf.predict(0.0);                         // fresh points, dt Q = 0
  ukf.correct(pose_of({{kVx, 0.0}}, 1e9));  // used up the kept points; changes nothing at this R
  const double p_xx = ukf.covariance()(kX, kX);
  ukf.correct(pose_of({{kX, 0.2}}, r));
  const double k = p_xx / (p_xx + r);
  EXPECT_NEAR(ukf.covariance()(kX, kX), p_xx - k * k * p_xx, 1e-12);
  EXPECT_GT(ukf.covariance()(kX, kX), p_xx * r / (p_xx + r) * 1.5);  // well above the textbook's
  EXPECT_NEAR(ukf.state()[kX], k * 0.2, 1e-12);
}

TEST(Ukf15, CrossCovarianceWrapsTheSubsetIndexNotTheState) {
  // robot_localization_ukf.md section 7.4: yaw = pi - 1e-3, wz = 0.5, vx = 1, dt = 0.1, P = 0.01 I,
  // then (x, y, yaw) measured with R = 0.01 I. The projected yaw points cross +-pi while their mean
  // is wrapped; the wrap at subset position 2 (y) instead of at the yaw leaves every dx[yaw]
  // 2 pi off, and K[yaw, x] is -0.94 where the correct wrap gives -2.5e-5: a 1 m innovation in x
  // turns the heading by about 0.94 rad.
  Ukf15 ukf;
  StateVector x = StateVector::Zero();
  x[kYaw] = std::numbers::pi - 1e-3;
  x[kVyaw] = 0.5;
  x[kVx] = 1.0;
  ukf.set_estimate(x, 0.01 * StateMatrix::Identity());
  ukf.predict(0.1);
  const StateVector predicted = ukf.state();
  ukf.correct(pose_of({{kX, predicted[kX] + 1.0}, {kY, predicted[kY]}, {kYaw, predicted[kYaw]}}, 0.01));
  const double turned = wrap_angle(ukf.state()[kYaw] - predicted[kYaw]);
  EXPECT_NEAR(turned, -0.94, 0.02);
}

TEST(Ukf15, DynamicProcessNoiseUsesThePredictedMeansSpeed) {
  // At rest before the predict and moving after it (a = 1 for 1 s): the EKF would add no pose
  // noise, the UKF adds dt |v+|^2 Q_pose with v+ = 1.
  FilterBaseParams params;
  params.dynamic_process_noise_covariance = true;
  Ukf15 ukf(params, UkfParams{0.3, 0.0, 2.0});
  StateVector x = StateVector::Zero();
  x[kAx] = 1.0;
  ukf.set_estimate(x, 1e-9 * StateMatrix::Identity());
  ukf.predict(1.0);
  EXPECT_NEAR(ukf.covariance()(kYaw, kYaw), 1.0 * params.process_noise_covariance(kYaw, kYaw), 1e-6);
}

TEST(Ukf15, AFailedCholeskyIsCountedAndTheFilterGoesOn) {
  Ukf15 ukf;
  StateMatrix p = 0.01 * StateMatrix::Identity();
  p(kZ, kZ) = -1.0;  // not positive definite
  ukf.set_estimate(StateVector::Zero(), p);
  ukf.predict(0.1);
  EXPECT_EQ(ukf.failed_factorizations(), 1u);
}

// Where an angle's variance is large the sums over fresh points are not P's moments: the circular
// mean's resultant 1 - 2W sum_j (1 - cos L_kj) turns negative past about P_kk = 2.8 (alpha 0.3,
// diagonal P: L = sqrt(1.35 P_kk), 2W = 0.74) and robot_localization's predicted yaw flips by pi.
// Ukf15 sums there (P_kk >= 1.5) and takes the moments below: both agree with the plain
// reference to its rounding bound (3 steps x W n eps, W = 47 at alpha 0.3).
TEST(Ukf15, LargeAngleVariancesAreSummedAsRobotLocalizationSumsThem) {
  const UkfParams ukf{0.3, 0.0, 2.0};
  const double tolerance = 3.0 * sum_of_absolute_weights(ukf) * kStateSize * std::numeric_limits<double>::epsilon();
  for (const double yaw_variance : {1.0, 3.5}) {
    FilterBaseParams params;
    params.initial_state[kYaw] = 0.4;
    params.initial_state[kVx] = 1.0;
    params.initial_estimate_covariance = 0.01 * StateMatrix::Identity();
    params.initial_estimate_covariance(kYaw, kYaw) = yaw_variance;
    Ukf15 fast(params, ukf);
    reference::PlainReferenceUkf plain(params.process_noise_covariance, params.initial_estimate_covariance,
                                       params.initial_state, false, ukf.alpha, ukf.kappa, ukf.beta);
    // Before any predict: uses up the (zero) kept points, then the yaw fix draws fresh ones from
    // P0 itself (a predict would already have flipped the state's yaw and inflated its variance).
    const Measurement speed = pose_of({{kVx, 1.0}}, 0.01);
    fast.correct(speed);
    plain.correct(speed.mask, speed.values, speed.covariance, speed.rejection_threshold);
    const double yaw_before = fast.state()[kYaw];
    const Measurement yaw = pose_of({{kYaw, 0.5}}, 0.01);
    const CorrectionResult r = fast.correct(yaw);
    plain.correct(yaw.mask, yaw.values, yaw.covariance, yaw.rejection_threshold);
    const auto d = filter_test::relative_difference(fast.state(), fast.covariance(), plain.state(), plain.covariance());
    EXPECT_LE(d.state, tolerance) << yaw_variance;
    EXPECT_LE(d.covariance, tolerance) << yaw_variance;
    ASSERT_EQ(r.innovation.size(), 1);
    const double flipped = wrap_angle(0.5 - yaw_before - std::numbers::pi);
    if (yaw_variance > 2.8) {
      EXPECT_NEAR(r.innovation[0], flipped, 1e-9) << "the predicted yaw is the mean flipped by pi";
    } else {
      EXPECT_NEAR(r.innovation[0], 0.5 - yaw_before, 1e-12) << "the predicted yaw is the mean";
    }
  }
}

}  // namespace
}  // namespace navtune::filter
