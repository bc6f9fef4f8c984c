// Statistical tests of the error models. Fixed seeds; each tolerance is a multiple (4 to 4.5) of
// the standard error the statistic has under the model, derived in the comment beside it, so a
// test fails only when the model is wrong (or with a probability of the order of 1e-5).
#include "navtune/sim/error_models.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/core/rotation.hpp"
#include "navtune/sim/simulator.hpp"
#include "navtune/sim/trajectory.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace navtune::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(StationaryGaussMarkov, VarianceAndAutocorrelationAtTauMatchTheProcess) {
  // M independent replicas (one stream each), sampled at dt = tau / 10. x[0] and x[10] are jointly
  // normal with variance s^2 and correlation rho = exp(-1). Over M replicas the mean of
  // x[0] x[10] estimates rho s^2 with standard error s^2 sqrt((1 + rho^2) / M) (Var(XY) for a
  // bivariate normal pair), and the mean of x[10]^2 estimates s^2 with standard error
  // s^2 sqrt(2 / M).
  const double sigma = 2.0, tau = 10.0, dt = 1.0;
  const int m = 20000;
  double cross = 0.0, square = 0.0;
  for (int k = 0; k < m; ++k) {
    RngStream rng(static_cast<std::uint64_t>(k + 1), "gm");
    StationaryGaussMarkov gm(sigma, tau, dt, rng);
    const double x0 = gm.value();
    double x = x0;
    for (int i = 0; i < 10; ++i) x = gm.step(rng);
    cross += x0 * x;
    square += x * x;
  }
  const double s2 = sigma * sigma, rho = std::exp(-1.0);
  EXPECT_NEAR(cross / m, rho * s2, 4.5 * s2 * std::sqrt((1.0 + rho * rho) / m));
  EXPECT_NEAR(square / m, s2, 4.5 * s2 * std::sqrt(2.0 / m));
}

TEST(AttitudeErrorModel, GyrocompassHeadingGrowsWithTheSecantOfLatitude) {
  ImuSpec s;
  s.gyrocompass_heading_sigma = 0.001;
  EXPECT_DOUBLE_EQ(AttitudeErrorModel::heading_sigma(s, 0.0), 0.001);
  EXPECT_NEAR(AttitudeErrorModel::heading_sigma(s, 60.0), 0.002, 1e-15);  // 1 / cos 60 deg = 2
  s.heading_error_sigma = 0.0015;
  EXPECT_NEAR(AttitudeErrorModel::heading_sigma(s, 60.0), 0.0025, 1e-15);  // hypot(1.5, 2) mrad
}

TEST(AttitudeErrorModel, BiasesAreConstantAndTheHeadingErrorIsCentredOnTheBias) {
  // The first heading error of M runs: heading_bias + N(0, s^2) iid, so their mean is within
  // 4.5 s / sqrt(M) of the bias; roll and pitch carry their biases exactly.
  ImuSpec s;
  s.roll_bias = 0.01;
  s.pitch_bias = -0.02;
  s.heading_bias = 0.05;
  s.heading_error_sigma = 0.03;
  const int m = 10000;
  double sum = 0.0;
  for (int k = 0; k < m; ++k) {
    const auto seed = static_cast<std::uint64_t>(k);
    AttitudeErrorModel model(s, 0.0, error_stream(seed, "imu", "attitude"), error_stream(seed, "imu", "deviation"));
    const Vec3 e = model.next(0.3);
    EXPECT_EQ(e[0], 0.01);
    EXPECT_EQ(e[1], -0.02);
    sum += e[2];
  }
  EXPECT_NEAR(sum / m, 0.05, 4.5 * 0.03 / std::sqrt(m));
}

TEST(HeadingDeviation, OneCycleFlipsOnReciprocalHeadingsAndTwoCycleDoesNot) {
  // Exact identities of the curve, per run: one-cycle terms change sign under psi -> psi + pi,
  // two-cycle terms do not; and psi = pi/2 - yaw (north is yaw pi/2, east yaw 0).
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RngStream a(seed, "a"), b(seed, "b");
    const HeadingDeviation one(0.02, 0.0, a), two(0.0, 0.01, b);
    for (double yaw : {-2.0, -0.4, 0.0, 0.7, 1.9}) {
      EXPECT_NEAR(one.at_yaw(yaw) + one.at_yaw(yaw + kPi), 0.0, 1e-15);
      EXPECT_NEAR(two.at_yaw(yaw) - two.at_yaw(yaw + kPi), 0.0, 1e-15);
    }
    EXPECT_NEAR(one.at_yaw(0.5 * kPi), one.coefficients()[1], 1e-15);  // north: C cos 0
    EXPECT_NEAR(one.at_yaw(0.0), one.coefficients()[0], 1e-15);        // east: B sin(pi/2)
  }
}

TEST(HeadingDeviation, DeviationAtAHeadingHasTheSumOfTheCycleVariances) {
  // At any fixed heading the deviation over M runs is N(0, s1^2 + s2^2) (the squared sines and
  // cosines sum to one), iid: its sample variance is within 4.5 sd of the chi-square's relative
  // sd sqrt(2 / M); the B coefficients alone have variance s1^2 likewise.
  const double s1 = 0.0122, s2 = 0.0052, yaw = 0.37;
  const int m = 20000;
  double sum_d = 0.0, sum_b = 0.0;
  for (int k = 0; k < m; ++k) {
    RngStream rng(static_cast<std::uint64_t>(k), "imu/deviation");
    const HeadingDeviation d(s1, s2, rng);
    sum_d += d.at_yaw(yaw) * d.at_yaw(yaw);
    sum_b += d.coefficients()[0] * d.coefficients()[0];
  }
  const double v = s1 * s1 + s2 * s2, tol = 4.5 * std::sqrt(2.0 / m);
  EXPECT_NEAR(sum_d / m / v, 1.0, tol);
  EXPECT_NEAR(sum_b / m / (s1 * s1), 1.0, tol);
}

TEST(AttitudeErrorModel, DeviationFollowsTheTrueHeadingAndLeavesTheOtherDrawsAlone) {
  // With the deviation on, the heading error is the same run's error without it plus the curve at
  // the true yaw, exactly: its draws come from their own stream.
  ImuSpec off;
  off.heading_bias_sigma = 0.01;
  off.heading_error_sigma = 0.005;
  ImuSpec on = off;
  on.heading_deviation_one_cycle_sigma = 0.02;
  on.heading_deviation_two_cycle_sigma = 0.01;
  AttitudeErrorModel a(off, 0.0, error_stream(3, "imu", "attitude"), error_stream(3, "imu", "deviation"));
  AttitudeErrorModel b(on, 0.0, error_stream(3, "imu", "attitude"), error_stream(3, "imu", "deviation"));
  ASSERT_NE(b.deviation().coefficients()[0], 0.0);
  for (double yaw : {0.0, 1.0, -2.5, 3.0}) {
    const double plain = a.next(yaw)[2];
    EXPECT_NEAR(b.next(yaw)[2], plain + b.deviation().at_yaw(yaw), 1e-15);
  }
}

TEST(AttitudeErrorModel, AddedHeadingIsWrapped) {
  double rpy[3] = {0.0, 0.0, 3.1};
  add_attitude_error(rpy, Vec3(0.0, 0.0, 0.1));
  EXPECT_NEAR(rpy[2], 3.2 - 2.0 * kPi, 1e-12);
}

TEST(DvlErrorModel, YawMisalignmentRotatesTheMeasuredVelocity) {
  DvlSpec s;
  s.misalignment_yaw = 0.1;
  DvlErrorModel model(s, RngStream(1, "dvl/errors"));
  StateVector x = StateVector::Zero();
  x[kVx] = 1.0;
  const Vec3 v = model.measured(x);
  // The DVL's x axis is base_link's turned 0.1 rad left: it sees the forward motion at -0.1 rad.
  EXPECT_NEAR(v[0], std::cos(0.1), 1e-15);
  EXPECT_NEAR(v[1], -std::sin(0.1), 1e-15);
  EXPECT_NEAR(v[2], 0.0, 1e-15);
}

TEST(DvlErrorModel, ScaleFactorIsDrawnOncePerRunWithTheDatasheetSpread) {
  // One scale factor per run: over M runs, (scale - 1) are iid N(0, s^2); the mean is within
  // 4.5 s / sqrt(M) of 0, the sample variance within 4.5 s^2 sqrt(2 / (M - 1)) of s^2.
  DvlSpec s;
  s.scale_factor_sigma = 0.002;
  const int m = 10000;
  double sum = 0.0, sum2 = 0.0;
  StateVector x = StateVector::Zero();
  x[kVx] = 1.0;
  for (int k = 0; k < m; ++k) {
    DvlErrorModel model(s, error_stream(static_cast<std::uint64_t>(k), "dvl", "errors"));
    const double e = model.scale_factor() - 1.0;
    EXPECT_EQ(model.measured(x)[0], model.scale_factor());  // no noise configured
    EXPECT_EQ(model.measured(x)[0], model.scale_factor());  // and constant within the run
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / m, var = (sum2 - m * mean * mean) / (m - 1);
  EXPECT_NEAR(mean, 0.0, 4.5 * 0.002 / std::sqrt(m));
  EXPECT_NEAR(var, 0.002 * 0.002, 4.5 * 0.002 * 0.002 * std::sqrt(2.0 / (m - 1)));
}

TEST(DvlErrorModel, NoiseIsAPercentOfVelocityPlusAFloor) {
  // At v = (2, 0, 0) with 1 % and a 1 mm/s floor the per-axis stds are hypot(0.02, 0.001) and
  // 0.001. n samples: the mean square of each axis's error estimates its variance with standard
  // error var sqrt(2 / n).
  DvlSpec s;
  s.noise_velocity_fraction = 0.01;
  s.noise_floor = 0.001;
  DvlErrorModel model(s, RngStream(3, "dvl/errors"));
  StateVector x = StateVector::Zero();
  x[kVx] = 2.0;
  const int n = 40000;
  Vec3 sq = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const Vec3 e = model.measured(x) - Vec3(2.0, 0.0, 0.0);
    sq += e.cwiseProduct(e);
  }
  const double var_x = std::pow(std::hypot(0.02, 0.001), 2), var_y = 1e-6;
  EXPECT_NEAR(sq[0] / n, var_x, 4.5 * var_x * std::sqrt(2.0 / n));
  EXPECT_NEAR(sq[1] / n, var_y, 4.5 * var_y * std::sqrt(2.0 / n));
  EXPECT_NEAR(sq[2] / n, var_y, 4.5 * var_y * std::sqrt(2.0 / n));
}

TEST(DvlDropout, EpisodeAndGapLengthsAreGeometricWithTheConfiguredMeans) {
  // Episode lengths (epochs) are iid geometric with mean 1 / p_end and variance (1 - p) / p^2;
  // so are the locked gaps with p_start. The mean of n lengths is within 4.5 sqrt(var / n).
  DvlSpec s;
  s.rate = 10.0;
  s.dropout_episodes_per_hour = 360.0;  // one per 10 s of lock
  s.dropout_mean_duration = 5.0;
  DvlDropout d(s, RngStream(5, "dvl/dropout"));
  ASSERT_TRUE(d.enabled());
  std::vector<int> episodes, gaps;
  bool previous = false;
  int run = 0;
  for (int k = 0; k < 2'000'000; ++k) {
    const bool lost = d.next();
    if (k > 0 && lost != previous) {
      (previous ? episodes : gaps).push_back(run);
      run = 0;
    }
    ++run;
    previous = lost;
  }
  const auto check = [](const std::vector<int>& lengths, double p) {
    ASSERT_GT(lengths.size(), 1000u);
    double sum = 0.0;
    for (int l : lengths) sum += l;
    const double n = static_cast<double>(lengths.size());
    EXPECT_NEAR(sum / n, 1.0 / p, 4.5 * std::sqrt((1.0 - p) / (p * p) / n));
  };
  check(episodes, d.end_probability());
  check(gaps, d.start_probability());
  EXPECT_NEAR(1.0 / d.end_probability() / s.rate, 5.0, 0.06);  // the mean episode is about 5 s
}

TEST(UsblRangeError, ErrorGrowsWithSlantRangeAcrossTheLineOfSight) {
  // At 100 m straight below the transceiver: along the line of sight (z) std range_sigma = 0.05,
  // across it (x, y) bearing_sigma R = 1 m. Mean squares estimate the variances with standard
  // error var sqrt(2 / n).
  UsblSpec s;
  s.bearing_sigma = 0.01;
  s.range_sigma = 0.05;
  UsblRangeError model(s, RngStream(7, "usbl/range"));
  const Vec3 p(0.0, 0.0, -100.0);
  EXPECT_DOUBLE_EQ(model.slant_range(p), 100.0);
  const int n = 40000;
  Vec3 sq = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const Vec3 e = model.measured(p) - p;
    sq += e.cwiseProduct(e);
  }
  EXPECT_NEAR(sq[0] / n, 1.0, 4.5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sq[1] / n, 1.0, 4.5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sq[2] / n, 0.0025, 4.5 * 0.0025 * std::sqrt(2.0 / n));
}

TEST(UsblRangeError, SoundSpeedErrorScalesTheRange) {
  UsblSpec s;
  s.transceiver = {10.0, 0.0, 0.0};
  s.sound_speed_error = 0.01;
  UsblRangeError model(s, RngStream(7, "usbl/range"));
  const Vec3 m = model.measured(Vec3(10.0, 30.0, -40.0));  // 50 m away -> 50.5 m
  EXPECT_NEAR(m[0], 10.0, 1e-12);
  EXPECT_NEAR(m[1], 30.3, 1e-12);
  EXPECT_NEAR(m[2], -40.4, 1e-12);
}

TEST(GnssAcquisition, NoFixThenFloatThenFixedAfterEachSurfacing) {
  SurfaceFixSpec s;
  s.time_to_fix = 5.0;
  s.float_sigma = 0.5;
  s.time_to_fixed = 10.0;
  GnssAcquisition g(s);
  using F = GnssAcquisition::Fix;
  EXPECT_EQ(g.at(0.0, false), F::None);
  EXPECT_EQ(g.at(1.0, true), F::None);   // surfaced at 1 s
  EXPECT_EQ(g.at(5.9, true), F::None);   // 4.9 s
  EXPECT_EQ(g.at(6.0, true), F::Float);  // 5 s: first fix, float
  EXPECT_EQ(g.at(15.9, true), F::Float);
  EXPECT_EQ(g.at(16.0, true), F::Fixed);  // 15 s
  EXPECT_EQ(g.at(17.0, false), F::None);  // dived
  EXPECT_EQ(g.at(20.0, true), F::None);   // surfaced again: starts over
  EXPECT_EQ(g.at(25.0, true), F::Float);
}

TEST(LeverArm, MountPointMovesWithAttitudeAndRotation) {
  StateVector x = StateVector::Zero();
  x[kX] = 1.0;
  x[kYaw] = kPi / 2;  // facing +y
  x[kVx] = 0.5;
  x[kVyaw] = 0.2;
  const StateVector m = at_mount_point(x, {2.0, 0.0, -1.0});
  EXPECT_NEAR(m[kX], 1.0, 1e-12);  // 2 m forward is +y
  EXPECT_NEAR(m[kY], 2.0, 1e-12);
  EXPECT_NEAR(m[kZ], -1.0, 1e-12);
  EXPECT_NEAR(m[kVx], 0.5, 1e-12);  // w x r = (0, 0, 0.2) x (2, 0, -1) = (0, 0.4, 0)
  EXPECT_NEAR(m[kVy], 0.4, 1e-12);
  EXPECT_EQ(m[kYaw], x[kYaw]);
}

ScenarioSpec straight_run() {
  ScenarioSpec s;
  s.mission.waypoints = {{0, 0}, {300, 0}};
  s.mission.depth = 10;
  s.mission.seabed_depth = 30;
  s.mission.speed = 1.0;
  s.truth_rate = 10;
  s.dvl.emplace();
  UsblSpec u;
  u.stuck_probability = 0.0;
  s.usbls.push_back(u);
  return s;
}

TEST(Simulate, LeverArmsBecomeStaticTransformsAndFrames) {
  ScenarioSpec s = straight_run();
  s.dvl->lever_arm = {0.3, 0.0, -0.2};
  const log::MeasurementLog log = simulate(s, 1);
  ASSERT_EQ(log.manifest.transforms.size(), 1u);
  const log::FrameTransform& t = log.manifest.transforms[0];
  EXPECT_EQ(t.parent, "base_link");
  EXPECT_EQ(t.child, "dvl_link");
  EXPECT_EQ(t.translation, (std::array<double, 3>{0.3, 0.0, -0.2}));
  EXPECT_EQ(log.find("dvl")->info.frame, "dvl_link");
  EXPECT_EQ(log.find("usbl")->info.frame, "odom");  // not mounted off the origin
  EXPECT_TRUE(simulate(straight_run(), 1).manifest.transforms.empty());
}

TEST(Simulate, NewModelsDoNotTouchOtherSensorsStreams) {
  // Switching the DVL's error models on changes the DVL only.
  ScenarioSpec with = straight_run();
  with.dvl->scale_factor_sigma = 0.01;
  with.dvl->dropout_episodes_per_hour = 100;
  const log::MeasurementLog a = simulate(straight_run(), 3), b = simulate(with, 3);
  EXPECT_EQ(a.find("usbl")->table.data, b.find("usbl")->table.data);
  EXPECT_NE(a.find("dvl")->table.data, b.find("dvl")->table.data);
  EXPECT_EQ(a.truth->data, b.truth->data);
}

TEST(Simulate, AcousticCycleWaitsForTheRoundTrip) {
  // Each next fix comes max(1 / rate, 2 R / c + processing) after the previous, R the slant range
  // from the transceiver at the previous fix.
  ScenarioSpec s = straight_run();
  UsblSpec& u = s.usbls[0];
  u.rate = 2.0;
  u.acoustic_interval = true;
  u.processing_time = 0.5;
  u.dropout_probability = 0.0;
  const Trajectory trajectory(s.mission, s.resurfacing);
  const std::vector<double> times = usbl_times(u, trajectory, trajectory.duration());
  ASSERT_GT(times.size(), 100u);
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    const double r = trajectory.state_at(times[i]).head<3>().norm();
    EXPECT_NEAR(times[i + 1] - times[i], std::max(0.5, 2.0 * r / 1500.0 + 0.5), 1e-9);
  }
  const log::MeasurementLog log = simulate(s, 1);
  EXPECT_EQ(log.find("usbl")->table.t, times);
}

TEST(Simulate, HeadingBiasShiftsTheImuYawByItsValue) {
  // Yaw error = 0.1 rad + the white orientation noise (std 0.01 rad): the mean of n samples is
  // within 4.5 x 0.01 / sqrt(n) of 0.1.
  ScenarioSpec s = straight_run();
  s.imu.emplace();
  s.imu->heading_bias = 0.1;
  const log::MeasurementLog log = simulate(s, 2);
  const log::Table& imu = log.find("imu")->table;
  const log::Table& truth = *log.truth;
  double sum = 0.0;
  std::size_t row = 0;
  for (std::size_t i = 0; i < imu.rows(); ++i) {
    while (truth.t[row] < imu.t[i]) ++row;  // truth has a row at every sensor instant
    sum += wrap_angle(imu.at(i, 2) - truth.at(row, kYaw));
  }
  const double n = static_cast<double>(imu.rows());
  EXPECT_NEAR(sum / n, 0.1, 4.5 * 0.01 / std::sqrt(n));
  EXPECT_EQ(log.find("imu")->info.parameters.at("heading_bias"), 0.1);
}

TEST(Simulate, DvlDropoutEpisodesAreEventsWithoutSamples) {
  ScenarioSpec s = straight_run();
  s.dvl->dropout_episodes_per_hour = 120;
  s.dvl->dropout_mean_duration = 5;
  const log::MeasurementLog log = simulate(s, 4);
  const log::Table& dvl = log.find("dvl")->table;
  int episodes = 0;
  for (const log::TruthEvent& e : log.events) {
    if (e.kind != "dvl_dropout") continue;
    ++episodes;
    for (double t : dvl.t) EXPECT_FALSE(t >= e.t_start && t <= e.t_end) << t;
  }
  EXPECT_GT(episodes, 0);
  // Every epoch is either a sample or inside an episode (the mission keeps bottom lock).
  const double epochs = std::floor(log.manifest.duration * s.dvl->rate) + 1;
  double lost = 0.0;
  for (const log::TruthEvent& e : log.events)
    if (e.kind == "dvl_dropout") lost += std::round((e.t_end - e.t_start) * s.dvl->rate) + 1;
  EXPECT_EQ(static_cast<double>(dvl.rows()) + lost, epochs);
}

TEST(Simulate, GnssFixesStartTimeToFixAfterTheAntennaClearsTheWater) {
  // Fix epochs are whole seconds (1 Hz). In each run of epochs with the antenna out of the water
  // (shallower than depth_threshold) starting at c, the first fix comes at c + time_to_fix.
  ScenarioSpec s = straight_run();
  s.resurfacing.mode = ResurfacingMode::Manoeuvre;
  s.resurfacing.period = 60;
  s.resurfacing.dwell = 20;
  s.surface_fix.emplace();
  s.surface_fix->time_to_fix = 5;
  s.surface_fix->float_sigma = 0.5;
  s.surface_fix->time_to_fixed = 8;
  const log::MeasurementLog log = simulate(s, 5);
  const std::vector<double>& fixes = log.find("surface_fix")->table.t;
  ASSERT_FALSE(fixes.empty());
  const log::Table& truth = *log.truth;
  std::vector<double> cleared;  // the first epoch of each run out of the water
  bool clear = false;
  for (std::size_t r = 0; r < truth.rows(); ++r) {
    if (truth.t[r] != std::floor(truth.t[r])) continue;  // fix epochs only
    const bool now = -truth.at(r, kZ) < s.surface_fix->depth_threshold;
    if (now && !clear) cleared.push_back(truth.t[r]);
    clear = now;
  }
  ASSERT_GE(cleared.size(), 2u);
  for (double c : cleared) {
    const auto first = std::lower_bound(fixes.begin(), fixes.end(), c);
    ASSERT_NE(first, fixes.end());
    EXPECT_EQ(*first, c + 5.0) << "cleared at " << c;
  }
}

}  // namespace
}  // namespace navtune::sim
