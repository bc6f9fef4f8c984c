#include "navtune/eval/metrics.hpp"
#include "navtune/core/error.hpp"
#include "navtune/eval/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace navtune::eval {
namespace {

// Truth: x = t^3 / 3 with vx = t^2 (yaw 0), y = 2, yaw near pi; rows every 0.1 s.
log::Table cubic_truth() {
  log::Table t;
  t.columns.assign(kStateNames.begin(), kStateNames.end());
  for (int i = 0; i <= 100; ++i) {
    const double time = 0.1 * i;
    StateVector x = StateVector::Zero();
    x[kX] = time * time * time / 3.0;
    x[kVx] = time * time;
    x[kY] = 2.0;
    x[kYaw] = 0.0;
    t.append(time, x.data());
  }
  return t;
}

filter::EstimateRow row(double t, const StateVector& x, double variance) {
  filter::EstimateRow r;
  r.t = t;
  r.state = x;
  r.variance = StateVector::Constant(variance);
  r.pose_covariance = Eigen::Matrix<double, 6, 6>::Identity() * variance;
  return r;
}

TEST(Metrics, ConstantOffsetsGiveKnownMseMaxAndNees) {
  const log::Table truth = cubic_truth();
  std::vector<filter::EstimateRow> est;
  for (int i = 0; i <= 100; i += 5) {
    StateVector x = Eigen::Map<const StateVector>(truth.row(i));
    x[kX] += (i % 10 == 0) ? 2.0 : -2.0;  // |error| 2 in x
    x[kY] += 1.0;
    est.push_back(row(truth.t[i], x, 4.0));
  }
  const Metrics m = score(est, truth);
  EXPECT_EQ(m.samples, est.size());
  EXPECT_EQ(m.interpolated, 0u);
  EXPECT_DOUBLE_EQ(m.mse[0], 4.0);
  EXPECT_DOUBLE_EQ(m.mse[1], 1.0);
  EXPECT_DOUBLE_EQ(m.rmse[0], 2.0);
  EXPECT_DOUBLE_EQ(m.max_abs[1], 1.0);
  EXPECT_DOUBLE_EQ(m.mse[2], 0.0);
  EXPECT_NEAR(m.final_position_error, std::sqrt(4.0 + 1.0), 1e-12);
  EXPECT_NEAR(m.nees_mean, (4.0 + 1.0) / 4.0, 1e-12);  // e^T P^-1 e with P = 4 I
  EXPECT_FALSE(m.nees_from_diagonal);
}

TEST(Metrics, YawErrorsAreWrapped) {
  log::Table truth = cubic_truth();
  for (std::size_t i = 0; i < truth.rows(); ++i) truth.data[i * truth.cols() + kYaw] = -std::numbers::pi + 0.01;
  StateVector x = Eigen::Map<const StateVector>(truth.row(0));
  x[kYaw] = std::numbers::pi - 0.01;  // 0.02 rad away across +-pi, not 6.26
  const Metrics m = score({row(0.0, x, 1.0)}, truth);
  EXPECT_NEAR(m.max_abs[5], 0.02, 1e-12);
}

TEST(Metrics, InterpolatedTruthIsExactForACubicPosition) {
  // Hermite interpolation with the true velocity reproduces a cubic exactly.
  const log::Table truth = cubic_truth();
  StateVector x = StateVector::Zero();
  const double t = 3.37;
  x[kX] = t * t * t / 3.0;
  x[kY] = 2.0;
  const Metrics m = score({row(t, x, 1.0)}, truth);
  EXPECT_EQ(m.interpolated, 1u);
  EXPECT_LT(m.max_abs[0], 1e-12);
}

TEST(Metrics, EstimateOutsideTruthIsAnError) {
  const log::Table truth = cubic_truth();
  EXPECT_THROW(score({row(20.0, StateVector::Zero(), 1.0)}, truth), DataError);
}

// The NIS sums run over the accepted updates (10 attempted, 3 rejected: 7), the rejected ones
// are a fraction of the attempted.
TEST(Metrics, PartStatisticsBecomeNisAndRejectedFraction) {
  const log::Table truth = cubic_truth();
  filter::MeasurementPart part;
  part.name = "pose1";
  filter::PartStatistics s;
  s.updates = 10;
  s.rejected = 3;
  s.nis_sum = 25.0;
  s.dof_sum = 20;
  const Metrics m = score({row(0.0, Eigen::Map<const StateVector>(truth.row(0)), 1.0)}, truth, {part}, {s});
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_DOUBLE_EQ(m.parts[0].nis_mean, 25.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.parts[0].nis_dof, 20.0 / 7.0);
  EXPECT_EQ(m.parts[0].rejected, 3u);
  EXPECT_DOUBLE_EQ(m.parts[0].rejected_fraction, 0.3);
  s.rejected = 10;  // none accepted: no NIS to average, and no NaN
  const Metrics none = score({row(0.0, Eigen::Map<const StateVector>(truth.row(0)), 1.0)}, truth, {part}, {s});
  EXPECT_EQ(none.parts[0].nis_mean, 0.0);
  EXPECT_EQ(none.parts[0].rejected_fraction, 1.0);
  const std::string json = to_json(m);
  for (const char* key : {"\"mse\"", "\"rmse\"", "\"max_abs\"", "\"final_position_error\"", "\"nees\"", "\"nis\"",
                          "\"rejected_fraction\"", "\"pose1\": 0.3"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
}

TEST(Metrics, EstimateTableRoundTripsAndFallsBackToDiagonalNees) {
  const log::Table truth = cubic_truth();
  StateVector x = Eigen::Map<const StateVector>(truth.row(10));
  x[kX] += 1.0;
  auto r = row(truth.t[10], x, 2.0);
  const auto back = estimate_rows_from_table(estimate_table({r}));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].state, r.state);
  EXPECT_EQ(back[0].variance, r.variance);
  const Metrics m = score(back, truth);
  EXPECT_TRUE(m.nees_from_diagonal);
  EXPECT_NEAR(m.nees_mean, 0.5, 1e-12);
}

TEST(Statistics, MeanAndConfidenceIntervalOfKnownSample) {
  const MeanCi c = mean_ci95({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(c.mean, 3.0);
  EXPECT_NEAR(c.stddev, std::sqrt(2.5), 1e-15);
  EXPECT_NEAR(c.half_width, 2.77645 * std::sqrt(2.5) / std::sqrt(5.0), 1e-5);
  EXPECT_TRUE(std::isinf(mean_ci95({1.0}).half_width));
}

TEST(Statistics, StudentQuantileIsContinuousBeyondTheTable) {
  // Published values: t_{0.975}(40) = 2.02108, t(60) = 2.00030, t(120) = 1.97993.
  EXPECT_NEAR(student_t_975(40), 2.02108, 2e-5);
  EXPECT_NEAR(student_t_975(60), 2.00030, 2e-5);
  EXPECT_NEAR(student_t_975(120), 1.97993, 2e-5);
  EXPECT_NEAR(student_t_975(31), 2.03951, 2e-5);
  EXPECT_GT(student_t_975(30), student_t_975(31));
}

}  // namespace
}  // namespace navtune::eval
