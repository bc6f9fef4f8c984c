// Measurement preparation and the node-style replay (robot_localization's RosFilter loop).
#include "navtune/filter/replay.hpp"
#include "navtune/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace navtune::filter {
namespace {

log::SensorSeries series(const std::string& name, log::SensorKind kind, double rate, int samples,
                         const std::vector<double>& row, double t0 = 0.0) {
  log::SensorSeries s;
  s.info.name = name;
  s.info.kind = kind;
  s.info.rate_hz = rate;
  s.table.columns = log::columns_for(kind);
  s.info.noise_std.assign(s.table.cols(), 0.1);
  s.info.reported_std.assign(s.table.cols(), 0.2);
  for (int k = 0; k < samples; ++k) s.table.append(t0 + k / rate, row.data());
  return s;
}

StateMask mask_of(std::initializer_list<int> states) {
  StateMask m{};
  for (int s : states) m[s] = true;
  return m;
}

InputConfig imu_input() {
  InputConfig in;
  in.parameter = "imu0";
  in.type = InputType::Imu;
  in.sensor = "imu";
  in.config = mask_of({kRoll, kPitch, kYaw, kVroll, kVpitch, kVyaw, kAx, kAy, kAz});
  in.remove_gravitational_acceleration = true;
  return in;
}

InputConfig pose_input(const std::string& param, const std::string& sensor, StateMask mask) {
  InputConfig in;
  in.parameter = param;
  in.type = InputType::Pose;
  in.sensor = sensor;
  in.config = mask;
  return in;
}

TEST(PrepareMeasurements, ImuSplitsIntoThreePartsAndGravityIsRemoved) {
  FilterConfig cfg;
  cfg.gravitational_acceleration = 9.8;
  cfg.inputs = {imu_input()};
  // Level, at rest: the accelerometer reads +g on z; robot_localization subtracts R^T [0 0 g].
  const auto imu = series("imu", log::SensorKind::Imu, 50, 3, {0, 0, 0.3, 0.01, 0.02, 0.03, 0.1, 0.2, 9.8});
  const MeasurementStream s = prepare_measurements(cfg, {imu});
  ASSERT_EQ(s.parts.size(), 3u);
  EXPECT_EQ(s.parts[0].name, "imu0.orientation");
  EXPECT_EQ(s.parts[2].name, "imu0.linear_acceleration");
  EXPECT_EQ(s.parts[1].indices, (std::vector<int>{kVroll, kVpitch, kVyaw}));
  ASSERT_EQ(s.size(), 9u);
  const double* acc = s.values.data() + s.offset[2];
  EXPECT_DOUBLE_EQ(acc[0], 0.1);
  EXPECT_DOUBLE_EQ(acc[1], 0.2);
  EXPECT_NEAR(acc[2], 0.0, 1e-15);
  // R is the manifest's noise_std squared (the default source), times the scale.
  EXPECT_DOUBLE_EQ(s.parts[0].variance[kYaw], 0.1 * 0.1);
}

TEST(PrepareMeasurements, GravityFollowsTheImusOwnOrientation) {
  FilterConfig cfg;
  cfg.gravitational_acceleration = 9.8;
  cfg.inputs = {imu_input()};
  // Rolled by 0.5 rad at rest: specific force (0, g sin r, g cos r) minus R^T g gives zero.
  const double r = 0.5;
  const auto imu =
      series("imu", log::SensorKind::Imu, 50, 1, {r, 0, 0, 0, 0, 0, 0, 9.8 * std::sin(r), 9.8 * std::cos(r)});
  const MeasurementStream s = prepare_measurements(cfg, {imu});
  const double* acc = s.values.data() + s.offset[2];
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(acc[i], 0.0, 1e-14);
}

TEST(PrepareMeasurements, OrderIsByStampThenInputThenPart) {
  FilterConfig cfg;
  cfg.inputs = {pose_input("pose0", "depth", mask_of({kZ})), imu_input()};
  const auto depth = series("depth", log::SensorKind::Depth, 10, 2, {-5});
  const auto imu = series("imu", log::SensorKind::Imu, 50, 6, {0, 0, 0, 0, 0, 0, 0, 0, 9.8});
  const MeasurementStream s = prepare_measurements(cfg, {imu, depth});
  ASSERT_EQ(s.size(), 2u + 18u);
  for (std::size_t i = 1; i < s.size(); ++i) {
    ASSERT_LE(s.time[i - 1], s.time[i]);
    if (s.time[i - 1] == s.time[i]) {
      EXPECT_LT(s.part[i - 1], s.part[i]);
    }
  }
  EXPECT_EQ(s.parts[s.part[0]].name, "pose0");  // depth is input 0: first at t = 0
}

TEST(PrepareMeasurements, MismatchesNameTheInput) {
  FilterConfig cfg;
  cfg.inputs = {pose_input("pose3", "usbl", mask_of({kX, kYaw}))};
  const auto usbl = series("usbl", log::SensorKind::Usbl, 1, 2, {1, 2, 3});
  try {
    prepare_measurements(cfg, {usbl});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("pose3_config enables yaw"), std::string::npos) << e.what();
  }
  cfg.inputs = {pose_input("pose0", "gps", mask_of({kX}))};
  EXPECT_THROW(prepare_measurements(cfg, {usbl}), InvalidArgument);
  InputConfig twist = pose_input("twist0", "usbl", mask_of({kVx}));
  twist.type = InputType::Twist;
  cfg.inputs = {twist};
  EXPECT_THROW(prepare_measurements(cfg, {usbl}), InvalidArgument);  // a USBL is no twist source
}

TEST(PrepareMeasurements, CovarianceSourcesAndScale) {
  FilterConfig cfg;
  InputConfig in = pose_input("pose0", "usbl", mask_of({kX, kY}));
  in.covariance_source = CovarianceSource::ReportedStd;
  in.covariance_scale = 3.0;
  cfg.inputs = {in};
  const auto usbl = series("usbl", log::SensorKind::Usbl, 1, 1, {1, 2, 3});
  EXPECT_DOUBLE_EQ(prepare_measurements(cfg, {usbl}).parts[0].variance[kX], 3.0 * 0.2 * 0.2);
  cfg.inputs[0].covariance_source = CovarianceSource::Variances;
  cfg.inputs[0].variances = {0.5, 0.6, 0.7};
  EXPECT_DOUBLE_EQ(prepare_measurements(cfg, {usbl}).parts[0].variance[kY], 3.0 * 0.6);
  cfg.inputs[0].variances = {0.5};
  EXPECT_THROW(prepare_measurements(cfg, {usbl}), InvalidArgument);
}

TEST(Replay, TimerPredictsWhenMeasurementsAreSparse) {
  // A 1 Hz position source and a 20 Hz node with sensor_timeout 0.05 s: between fixes the timer
  // predicts on idle ticks (schedule_test.cpp checks on which ones, exactly), so the estimate
  // advances between the fixes, one row per predicting tick.
  FilterConfig cfg;
  cfg.frequency = 20;
  cfg.sensor_timeout = 0.05;
  cfg.inputs = {pose_input("pose0", "usbl", mask_of({kX, kY, kZ}))};
  const auto usbl = series("usbl", log::SensorKind::Usbl, 1, 5, {1, 2, 3});
  const ReplayResult r = replay(cfg, prepare_measurements(cfg, {usbl}));
  EXPECT_EQ(r.estimate.size(), r.schedule.publish_times.size());
  // Each predict and the 4 fixes after the first: the first fix initialised the filter at t = 0,
  // where robot_localization publishes nothing (its last published stamp starts at 0).
  EXPECT_EQ(r.estimate.size(), r.schedule.timer_predicts + 4u);
  EXPECT_GT(r.schedule.timer_predicts, 20u);
  for (std::size_t i = 1; i < r.estimate.size(); ++i) {
    EXPECT_LT(r.estimate[i - 1].t, r.estimate[i].t);                // no row repeats a stamp
    EXPECT_LE(r.estimate[i].t - r.estimate[i - 1].t, 0.1 + 1e-12);  // at most one tick skipped in a row
  }
  EXPECT_GT(r.estimate.front().t, 0.0);
  EXPECT_LE(r.estimate.front().t, 0.1 + 1e-12);         // the first predicting tick
  EXPECT_DOUBLE_EQ(r.estimate.front().state[kX], 1.0);  // the first fix, predicted at rest
  EXPECT_EQ(r.statistics[0].updates, 4u);               // the first of 5 fixes initialised, 4 corrected
}

TEST(PrepareMeasurements, TwoDModeForcesSevenEntriesOnEveryPart) {
  // robot_localization's forceTwoD on every measurement, each IMU part included: z, roll, pitch,
  // vz, vroll, vpitch and az fused as 0 at variance 1e-6, over whatever the sensor measured.
  FilterConfig cfg;
  cfg.two_d_mode = true;
  cfg.gravitational_acceleration = 9.8;
  cfg.inputs = {imu_input(), pose_input("pose0", "usbl", mask_of({kX, kY, kZ}))};
  const auto imu = series("imu", log::SensorKind::Imu, 50, 2, {0.1, 0.2, 0.3, 0.01, 0.02, 0.03, 0.1, 0.2, 9.8});
  const auto usbl = series("usbl", log::SensorKind::Usbl, 1, 1, {1, 2, 3});
  const MeasurementStream s = prepare_measurements(cfg, {imu, usbl});
  ASSERT_EQ(s.parts.size(), 4u);
  const std::vector<int> forced = {kZ, kRoll, kPitch, kVz, kVroll, kVpitch, kAz};
  for (const MeasurementPart& part : s.parts) {
    for (int k : forced) {
      EXPECT_TRUE(part.mask[k]) << part.name << " " << kStateNames[k];
      EXPECT_TRUE(part.forced[k]) << part.name << " " << kStateNames[k];
      EXPECT_EQ(part.variance[k], 1e-6) << part.name << " " << kStateNames[k];
    }
  }
  // The orientation part keeps its measured yaw and fuses roll = pitch = 0 (not 0.1, 0.2); the
  // angular velocity part adds the seven to its own vyaw; the USBL's z of 3 m is fused as 0.
  MeasurementFeed feed(s);
  const Measurement& orientation = feed.at(0);
  EXPECT_EQ(orientation.values[kRoll], 0.0);
  EXPECT_EQ(orientation.values[kPitch], 0.0);
  EXPECT_EQ(orientation.values[kYaw], 0.3);
  EXPECT_EQ(orientation.values[kZ], 0.0);
  EXPECT_EQ(orientation.covariance(kRoll, kRoll), 1e-6);
  EXPECT_EQ(s.parts[1].indices, (std::vector<int>{kZ, kRoll, kPitch, kVz, kVroll, kVpitch, kVyaw, kAz}));
  const Measurement& fix = feed.at(3);
  EXPECT_EQ(fix.values[kX], 1.0);
  EXPECT_EQ(fix.values[kZ], 0.0);
  EXPECT_EQ(fix.covariance(kZ, kZ), 1e-6);
  EXPECT_EQ(fix.covariance(kX, kX), 0.1 * 0.1);
  // Scaling a part's R leaves the forced entries at 1e-6.
  MeasurementFeed scaled(s, {1.0, 1.0, 1.0, 4.0});
  EXPECT_EQ(scaled.at(3).covariance(kZ, kZ), 1e-6);
  EXPECT_DOUBLE_EQ(scaled.at(3).covariance(kX, kX), 4.0 * 0.1 * 0.1);
}

TEST(Replay, DenseMeasurementsSetTheStampsAndNoTimerPredictRuns) {
  FilterConfig cfg;
  cfg.frequency = 20;
  cfg.sensor_timeout = 0.05;
  cfg.inputs = {imu_input()};
  const auto imu = series("imu", log::SensorKind::Imu, 50, 200, {0, 0, 0, 0, 0, 0, 0, 0, 9.8});
  const ReplayResult r = replay(cfg, prepare_measurements(cfg, {imu}), true);
  // Each tick at k/20 processes the IMU samples up to it; the last one is at a multiple of
  // 0.02, so the stamps are IMU instants, never tick instants such as 0.05.
  for (const auto& row : r.estimate) {
    const double k = row.t * 50.0;
    EXPECT_NEAR(k, std::round(k), 1e-9) << row.t;
  }
  ASSERT_EQ(r.trace.size(), 600u);
  EXPECT_TRUE(r.trace[0].initialized_filter);
  EXPECT_FALSE(r.trace[1].initialized_filter);
  for (const auto& t : r.trace) EXPECT_TRUE(t.accepted);  // no gate configured
}

// A USBL at 1 Hz for 20 s at the origin, gated at 3 sigma, with one outlier `x` in x at t = 10.
ReplayResult gated_usbl_with_outlier(double x) {
  FilterConfig cfg;
  InputConfig in = pose_input("pose0", "usbl", mask_of({kX}));
  in.rejection = 3.0;
  cfg.inputs = {in};
  auto usbl = series("usbl", log::SensorKind::Usbl, 1, 20, {0, 0, 0});
  usbl.table.data[10 * 3] = x;
  return replay(cfg, prepare_measurements(cfg, {usbl}), true);
}

TEST(Replay, GateRejectsAnOutlierAndCountsIt) {
  const ReplayResult r = gated_usbl_with_outlier(1000.0);  // one gross outlier
  EXPECT_EQ(r.statistics[0].rejected, 1u);
  EXPECT_FALSE(r.trace[10].accepted);
  for (const auto& row : r.estimate) EXPECT_LT(std::abs(row.state[kX]), 1e-6);
}

// A rejected update's d^2 may overflow (an outlier of 1e200 m): the NIS sums hold the accepted
// updates only, so they stay finite and equal the sum over the trace's accepted rows.
TEST(Replay, RejectedUpdatesStayOutOfTheNisSums) {
  const ReplayResult r = gated_usbl_with_outlier(1e200);
  EXPECT_FALSE(std::isfinite(r.trace[10].mahalanobis_squared));
  const PartStatistics& s = r.statistics[0];
  EXPECT_EQ(s.rejected, 1u);
  double sum = 0.0;
  std::uint64_t dof = 0, accepted = 0;
  for (const auto& t : r.trace) {
    if (t.initialized_filter || !t.accepted) continue;
    sum += t.mahalanobis_squared;
    dof += static_cast<std::uint64_t>(t.measured);
    ++accepted;
  }
  EXPECT_EQ(s.accepted(), accepted);
  EXPECT_EQ(s.nis_sum, sum);
  EXPECT_EQ(s.dof_sum, dof);
}

}  // namespace
}  // namespace navtune::filter

namespace navtune::filter {
namespace {

TEST(Replay, ADivergingFilterStopsWithTheTimeAndMeasurementInsteadOfWritingNaN) {
  // Q = 1e307 overflows P within a few ticks: the replay must not publish an infinite or NaN
  // estimate, and its error names when and after which measurement.
  FilterConfig cfg;
  cfg.frequency = 20;
  cfg.sensor_timeout = 0.05;
  cfg.base.process_noise_covariance = 1e307 * StateMatrix::Identity();
  cfg.inputs = {pose_input("pose0", "usbl", mask_of({kX, kY, kZ}))};
  const auto usbl = series("usbl", log::SensorKind::Usbl, 1, 5, {1, 2, 3});
  const MeasurementStream stream = prepare_measurements(cfg, {usbl});
  try {
    replay(cfg, stream);
    FAIL() << "expected FilterDivergence";
  } catch (const FilterDivergence& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("diverged by t = "), std::string::npos) << what;
    EXPECT_NE(what.find("pose0 at t = "), std::string::npos) << what;
  }
  // The same configuration with a sane Q publishes only healthy estimates.
  cfg.base.process_noise_covariance = default_process_noise_covariance();
  for (const EstimateRow& row : replay(cfg, stream).estimate) EXPECT_TRUE(row.state.allFinite());
}

}  // namespace
}  // namespace navtune::filter
