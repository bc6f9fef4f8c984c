// Ekf15 semantics: first-measurement rule, time bookkeeping, gating, angle wrapping, R repair,
// non-finite entries, dynamic process noise.
#include "test_support.hpp"

#include "navtune/core/rotation.hpp"
#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/process_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace navtune::filter {
namespace {

using filter_test::TestRng;

constexpr double kPi = std::numbers::pi;

// A filter initialised at t = 0 with a known diagonal P and state.
filter_test::ClockedEkf filter_with(const StateVector& x, const StateVector& p_diag, double t = 0.0) {
  filter_test::ClockedEkf filter;
  filter.initialize(x, p_diag.asDiagonal(), t);
  return filter;
}

TEST(Ekf15, DefaultsFollowRobotLocalization) {
  const FilterBaseParams params;
  EXPECT_EQ(params.initial_estimate_covariance, 1e-9 * StateMatrix::Identity());
  EXPECT_EQ(params.initial_state, StateVector::Zero());
  EXPECT_FALSE(params.dynamic_process_noise_covariance);
  EXPECT_DOUBLE_EQ(params.process_noise_covariance(kZ, kZ), 0.06);
  EXPECT_DOUBLE_EQ(params.process_noise_covariance(kAz, kAz), 0.015);
  EXPECT_EQ(params.process_noise_covariance(kX, kY), 0.0);
  EXPECT_TRUE(std::isinf(Measurement{}.rejection_threshold));
  const filter_test::ClockedEkf filter(params);
  EXPECT_FALSE(filter.initialized());
}

TEST(Ekf15, FirstMeasurementInitialisesOnlyTheMeasuredEntries) {
  TestRng rng(1);
  FilterBaseParams params;
  StateVector x0, p0;
  for (int i = 0; i < kStateSize; ++i) {
    x0[i] = rng.uniform(-1.0, 1.0);
    p0[i] = rng.uniform(1.0, 2.0);
  }
  params.initial_state = x0;
  params.initial_estimate_covariance = p0.asDiagonal();
  filter_test::ClockedEkf filter(params);

  Measurement m;
  m.time = 12.5;
  StateMatrix r;
  for (int i = 0; i < kStateSize; ++i) {
    for (int j = 0; j < kStateSize; ++j) r(i, j) = 100.0 + i + 0.01 * j;  // also outside the block
  }
  m.covariance = r;
  m.covariance(kYaw, kYaw) = -0.5;  // stored as is: no |.| or floor when initialising
  for (int i : {kX, kYaw, kVy}) m.mask[i] = true;
  m.values.setConstant(7.0);
  m.values[kYaw] = 4.0;          // not wrapped either, as robot_localization
  m.rejection_threshold = 1e-3;  // no gate applies to the initialising measurement

  const filter::ProcessResult result = filter.process(m);
  EXPECT_TRUE(result.initialized_filter);
  EXPECT_FALSE(result.predicted);
  EXPECT_TRUE(filter.initialized());
  EXPECT_EQ(filter.last_time(), 12.5);
  for (int i = 0; i < kStateSize; ++i) {
    const bool measured = m.mask[i];
    EXPECT_EQ(filter.state()[i], measured ? m.values[i] : x0[i]) << i;
    for (int j = 0; j < kStateSize; ++j) {
      const double expected = (measured && m.mask[j]) ? m.covariance(i, j) : (i == j ? p0[i] : 0.0);
      EXPECT_EQ(filter.covariance()(i, j), expected) << i << "," << j;
    }
  }
}

TEST(Ekf15, FirstMeasurementSkipsNonFiniteValues) {
  filter_test::ClockedEkf filter;
  Measurement m;
  m.set(kX, 3.0, 0.25).set(kY, std::nan(""), 0.25);
  filter.process(m);
  EXPECT_EQ(filter.state()[kX], 3.0);
  EXPECT_EQ(filter.state()[kY], 0.0);
  EXPECT_EQ(filter.covariance()(kY, kY), 1e-9);
}

TEST(Ekf15, TimeBookkeepingFollowsProcessMeasurement) {
  filter_test::ClockedEkf filter;
  Measurement m;
  m.set(kX, 0.0, 1.0);
  m.time = 10.0;
  filter.process(m);

  m.time = 10.5;  // dt > 0: predict then correct
  filter::ProcessResult r = filter.process(m);
  EXPECT_TRUE(r.predicted);
  EXPECT_DOUBLE_EQ(r.dt, 0.5);
  EXPECT_EQ(filter.last_time(), 10.5);

  const StateMatrix before = filter.covariance();
  r = filter.process(m);  // dt = 0: correct only
  EXPECT_FALSE(r.predicted);
  EXPECT_TRUE(r.correction.accepted);
  EXPECT_LT(filter.covariance()(kX, kX), before(kX, kX));
  EXPECT_EQ(filter.covariance()(kAz, kAz), before(kAz, kAz));  // no dt Q was added
  EXPECT_EQ(filter.last_time(), 10.5);

  m.time = 10.25;  // dt < 0: correct against the current state, time does not go back
  r = filter.process(m);
  EXPECT_FALSE(r.predicted);
  EXPECT_EQ(r.dt, -0.25);
  EXPECT_TRUE(r.correction.accepted);
  EXPECT_EQ(filter.last_time(), 10.5);
}

TEST(Ekf15, PredictToIsTheTimerPath) {
  filter_test::ClockedEkf filter;
  EXPECT_FALSE(filter.predict_to(5.0));  // not initialised: nothing happens
  EXPECT_EQ(filter.last_time(), 0.0);
  EXPECT_EQ(filter.covariance(), FilterBaseParams{}.initial_estimate_covariance);

  StateVector x = StateVector::Zero();
  x[kVx] = 2.0;
  filter.initialize(x, StateMatrix::Identity(), 1.0);
  EXPECT_FALSE(filter.predict_to(1.0));
  EXPECT_FALSE(filter.predict_to(0.5));
  EXPECT_EQ(filter.state(), x);

  filter_test::ClockedEkf manual;
  manual.initialize(x, StateMatrix::Identity(), 1.0);
  manual.predict(0.75);
  EXPECT_TRUE(filter.predict_to(1.75));
  EXPECT_EQ(filter.last_time(), 1.75);
  EXPECT_EQ(manual.last_time(), 1.0);  // predict() alone leaves the time alone
  EXPECT_EQ(filter.state(), manual.state());
  EXPECT_EQ(filter.covariance(), manual.covariance());
  EXPECT_DOUBLE_EQ(filter.state()[kX], 1.5);
}

TEST(Ekf15Gate, OneDimensionalThresholdIsStrict) {
  // P_xx = 3, R = 1: S = 4; with threshold 3 the gate is d^2 = nu^2 / 4 < 9, i.e. |nu| < 6.
  StateVector p = StateVector::Constant(1.0);
  p[kX] = 3.0;
  for (double factor : {1.0 - 1e-9, 1.0, 1.0 + 1e-9}) {
    filter_test::ClockedEkf filter = filter_with(StateVector::Zero(), p, 5.0);
    Measurement m;
    m.time = 5.0;  // same stamp: no prediction, S is exactly 4
    m.set(kX, 6.0 * factor, 1.0);
    m.rejection_threshold = 3.0;
    const filter::ProcessResult r = filter.process(m);
    EXPECT_NEAR(r.correction.mahalanobis_squared, 9.0 * factor * factor, 1e-14);
    EXPECT_EQ(r.correction.accepted, factor < 1.0) << factor;
    EXPECT_EQ(r.correction.innovation_variance[0], 4.0);
    if (r.correction.accepted) {
      EXPECT_NEAR(filter.state()[kX], 0.75 * 6.0 * factor, 1e-12);  // K = 3/4
      EXPECT_NEAR(filter.covariance()(kX, kX), 0.75, 1e-12);        // (1-K)^2 3 + K^2 1
    } else {
      EXPECT_EQ(filter.state(), StateVector::Zero());
    }
  }
}

TEST(Ekf15Gate, CorrelatedTwoDimensionalCase) {
  // S = P_block + R = [[4, 1], [1, 2]], S^-1 = [[2, -1], [-1, 4]] / 7, nu = c (1, 1):
  // d^2 = 4 c^2 / 7, so with threshold 2 the boundary is c = sqrt(7).
  StateMatrix p = StateMatrix::Identity();
  p(kX, kX) = 3.0;
  p(kY, kY) = 1.0;
  p(kX, kY) = p(kY, kX) = 0.5;
  for (double factor : {1.0 - 1e-7, 1.0 + 1e-7}) {
    filter_test::ClockedEkf filter;
    filter.initialize(StateVector::Zero(), p, 0.0);
    Measurement m;
    const double c = std::sqrt(7.0) * factor;
    m.set(kX, c, 1.0).set(kY, c, 1.0);
    m.covariance(kX, kY) = m.covariance(kY, kX) = 0.5;
    m.rejection_threshold = 2.0;
    const CorrectionResult r = filter.process(m).correction;
    EXPECT_EQ(r.measured_count, 2);
    EXPECT_NEAR(r.mahalanobis_squared, 4.0 * c * c / 7.0, 1e-12);
    EXPECT_EQ(r.accepted, factor < 1.0);
  }
}

TEST(Ekf15Gate, RejectedMeasurementStillAdvancesTime) {
  StateVector x = StateVector::Zero();
  x[kVx] = 1.0;
  filter_test::ClockedEkf filter = filter_with(x, StateVector::Constant(0.1), 2.0);
  filter_test::ClockedEkf predicted_only = filter_with(x, StateVector::Constant(0.1), 2.0);

  Measurement outlier;
  outlier.time = 3.0;
  outlier.set(kY, 50.0, 0.01);
  outlier.rejection_threshold = 3.0;
  const filter::ProcessResult r = filter.process(outlier);
  ASSERT_TRUE(r.predicted);
  EXPECT_FALSE(r.correction.accepted);
  EXPECT_GT(r.correction.mahalanobis_squared, 9.0);

  predicted_only.predict_to(3.0);
  EXPECT_EQ(filter.last_time(), 3.0);
  EXPECT_EQ(filter.state(), predicted_only.state());
  EXPECT_EQ(filter.covariance(), predicted_only.covariance());
}

TEST(Ekf15Wrap, YawInnovationIsTakenTheShortWayRound) {
  // State yaw -3.1, measurement +3.1: the raw difference 6.2 wraps to 6.2 - 2 pi ~ -0.083.
  const double expected_innovation = 6.2 - 2.0 * kPi;
  for (double p_yaw : {1.0, 4.0}) {
    StateVector x = StateVector::Zero();
    x[kYaw] = -3.1;
    StateVector p = StateVector::Constant(1.0);
    p[kYaw] = p_yaw;
    filter_test::ClockedEkf filter = filter_with(x, p);
    Measurement m;
    m.set(kYaw, 3.1, 1.0);
    const CorrectionResult r = filter.process(m).correction;
    ASSERT_TRUE(r.accepted);
    EXPECT_NEAR(r.innovation[0], expected_innovation, 1e-12);
    EXPECT_LT(r.mahalanobis_squared, 0.01);
    const double gain = p_yaw / (p_yaw + 1.0);
    const double yaw = filter.state()[kYaw];
    EXPECT_GT(yaw, -kPi);
    EXPECT_LE(yaw, kPi);
    // Gain 1/2 lands on the wrap point itself (-3.1 - 0.0416 ~ -pi); gain 4/5 crosses it.
    EXPECT_NEAR(wrap_angle(yaw - (-3.1 + gain * expected_innovation)), 0.0, 1e-12);
    if (p_yaw == 4.0) {
      EXPECT_NEAR(yaw, 2.0 * kPi - 3.1 + gain * expected_innovation, 1e-12);
    }
  }
}

TEST(Ekf15Correct, NonFiniteEntriesAreDropped) {
  const StateVector p = StateVector::Constant(2.0);
  filter_test::ClockedEkf with_nan = filter_with(StateVector::Zero(), p);
  filter_test::ClockedEkf x_only = filter_with(StateVector::Zero(), p);
  Measurement m;
  m.set(kX, 1.0, 0.5).set(kY, std::nan(""), 0.5).set(kZ, std::numeric_limits<double>::infinity(), 0.5);
  const CorrectionResult r = with_nan.process(m).correction;
  Measurement single;
  single.set(kX, 1.0, 0.5);
  x_only.process(single);
  EXPECT_EQ(r.measured_count, 1);
  EXPECT_EQ(r.measured_indices[0], kX);
  EXPECT_EQ(with_nan.state(), x_only.state());
  EXPECT_EQ(with_nan.covariance(), x_only.covariance());
  EXPECT_EQ(with_nan.state()[kY], 0.0);
}

TEST(Ekf15Correct, VarianceIsMadePositiveAndFloored) {
  const StateVector p = StateVector::Constant(1e-12);  // tiny P, so the floor decides the gain
  auto run = [&](double variance) {
    filter_test::ClockedEkf filter = filter_with(StateVector::Zero(), p);
    Measurement m;
    m.set(kZ, 1e-6, variance);
    filter.process(m);
    return filter;
  };
  const filter_test::ClockedEkf negative = run(-2.0), positive = run(2.0);
  EXPECT_EQ(negative.state(), positive.state());
  EXPECT_EQ(negative.covariance(), positive.covariance());
  const filter_test::ClockedEkf zero = run(0.0), floor = run(1e-9), tiny = run(1e-15);
  EXPECT_EQ(zero.state(), floor.state());
  EXPECT_EQ(zero.covariance(), floor.covariance());
  EXPECT_EQ(tiny.state(), floor.state());
  EXPECT_NEAR(floor.state()[kZ], 1e-6 * 1e-12 / (1e-12 + 1e-9), 1e-21);
}

TEST(Ekf15Correct, EmptyMeasurementChangesNothing) {
  filter_test::ClockedEkf filter = filter_with(StateVector::Constant(0.3), StateVector::Constant(2.0));
  const StateVector x = filter.state();
  const StateMatrix p = filter.covariance();
  Measurement m;
  m.set(kX, std::nan(""), 1.0);
  const CorrectionResult r = filter.process(m).correction;
  EXPECT_EQ(r.measured_count, 0);
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.mahalanobis_squared, 0.0);
  // Accepted, so the angles are re-wrapped as after any fused update; wrap_angle may move an
  // in-range angle by an ulp, nothing more.
  EXPECT_LE((filter.state() - x).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(filter.covariance(), p);
  m.rejection_threshold = 0.0;  // d^2 = 0 is not < 0: even an empty measurement can be gated
  EXPECT_FALSE(filter.process(m).correction.accepted);
}

TEST(Ekf15Correct, FullMeasurementWithKnownGain) {
  // Measuring every state with R = P gives K = I/2: x moves halfway, P halves (Joseph form:
  // (I/2) P (I/2) + (I/2) P (I/2) = P/2).
  TestRng rng(3);
  const StateMatrix p = filter_test::random_spd(rng, kStateSize, 1.0, 1.0);
  filter_test::ClockedEkf filter;
  filter.initialize(StateVector::Zero(), p, 0.0);
  Measurement m;
  m.mask.fill(true);
  m.values.setConstant(0.2);
  m.covariance = p;
  const CorrectionResult r = filter.process(m).correction;
  EXPECT_EQ(r.measured_count, kStateSize);
  EXPECT_LE((filter.state() - StateVector::Constant(0.1)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((filter.covariance() - 0.5 * p).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Ekf15Predict, DynamicProcessNoiseScalesOnlyThePoseBlock) {
  TestRng rng(4);
  const StateMatrix q = filter_test::random_spd(rng, kStateSize, 0.1, 0.3);
  auto predicted_covariance = [&](const StateVector& x, bool dynamic) {
    FilterBaseParams params;
    params.process_noise_covariance = q;
    params.initial_state = x;
    params.initial_estimate_covariance = StateMatrix::Zero();
    params.dynamic_process_noise_covariance = dynamic;
    filter_test::ClockedEkf filter(params);
    filter.predict(0.5);
    return filter.covariance();
  };
  // At rest J = I and P starts at 0, so P after the step is exactly dt Q'.
  const StateMatrix at_rest = predicted_covariance(StateVector::Zero(), true);
  EXPECT_TRUE((at_rest.topLeftCorner<6, 6>().isZero(0.0)));
  EXPECT_TRUE((at_rest.bottomRows<9>() - 0.5 * q.bottomRows<9>()).isZero(0.0));
  EXPECT_TRUE((at_rest.topRightCorner<6, 9>() - 0.5 * q.topRightCorner<6, 9>()).isZero(0.0));
  EXPECT_EQ(predicted_covariance(StateVector::Zero(), false), 0.5 * q);

  // Moving: with P = 0 before the step, J P J^T = 0, so the pose block is dt s^2 Q_pose,
  // s = |(3, 0, 0, 0, 0, 4)| = 5.
  StateVector moving = StateVector::Zero();
  moving[kVx] = 3.0;
  moving[kVyaw] = 4.0;
  const StateMatrix scaled = predicted_covariance(moving, true);
  EXPECT_LE((scaled.topLeftCorner<6, 6>() - 0.5 * 25.0 * q.topLeftCorner<6, 6>()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_TRUE((scaled.bottomRows<9>() - 0.5 * q.bottomRows<9>()).isZero(0.0));
}

TEST(Ekf15Predict, CovarianceFollowsJacobianAndRateNoise) {
  TestRng rng(6);
  StateVector x;
  for (int i = 0; i < kStateSize; ++i) x[i] = rng.uniform(-1.0, 1.0);
  const StateMatrix p0 = filter_test::random_spd(rng, kStateSize, 1.0, 1.0);
  FilterBaseParams params;
  params.initial_state = x;
  params.initial_estimate_covariance = p0;
  filter_test::ClockedEkf filter(params);
  filter.predict(0.2);
  const StateMatrix j = process_jacobian(x, 0.2);
  const StateMatrix expected = j * p0 * j.transpose() + 0.2 * params.process_noise_covariance;
  EXPECT_LE((filter.covariance() - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ(filter.state(), process_model(x, 0.2));
}

TEST(Ekf15, ResetReturnsToTheInitialEstimate) {
  filter_test::ClockedEkf filter;
  Measurement m;
  m.set(kX, 4.0, 1.0);
  m.time = 3.0;
  filter.process(m);
  filter.reset();
  EXPECT_FALSE(filter.initialized());
  EXPECT_EQ(filter.state(), StateVector::Zero());
  EXPECT_EQ(filter.last_time(), 0.0);
  EXPECT_TRUE(filter.process(m).initialized_filter);
}

}  // namespace
}  // namespace navtune::filter
