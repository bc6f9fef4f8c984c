#include "navtune/core/rotation.hpp"
#include "navtune/sim/sensor_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace navtune::sim {
namespace {

// Non-overlapping Allan variance at cluster size n of a series.
double allan_variance(const std::vector<double>& y, std::size_t n) {
  const std::size_t clusters = y.size() / n;
  std::vector<double> mean(clusters, 0.0);
  for (std::size_t k = 0; k < clusters; ++k) {
    for (std::size_t i = 0; i < n; ++i) mean[k] += y[k * n + i];
    mean[k] /= static_cast<double>(n);
  }
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < clusters; ++k) sum += (mean[k + 1] - mean[k]) * (mean[k + 1] - mean[k]);
  return sum / (2.0 * static_cast<double>(clusters - 1));
}

TEST(ImuModel, AllanDeviationAtOneSecondMatchesNoiseDensity) {
  ImuSpec spec;                          // the paper's Table I values, amplitude 1
  spec.accelerometer_random_walk = 0.0;  // the accel walk (K^2/3 ~ 0.75 N^2) would dominate at 1 s
  ImuModel imu(spec, 9.8, RngStream(11, "imu"));
  const double hours = 1.0;
  const std::size_t samples = static_cast<std::size_t>(hours * 3600.0 * spec.rate);
  std::vector<std::vector<double>> axes(6, std::vector<double>(samples));
  const StateVector rest = StateVector::Zero();
  for (std::size_t k = 0; k < samples; ++k) {
    const auto y = imu.sample(rest);
    for (int a = 0; a < 6; ++a) axes[a][k] = y[3 + a];
  }
  // White noise of density N gives AVAR(tau) = N^2 / tau; a bias random walk adds K^2 tau / 3
  // (tau << correlation time). With M clusters the estimator's relative std is sqrt(3/(M-1))
  // (lag-one correlation of successive differences is -1/2), so the deviation's is half that.
  const std::size_t n = static_cast<std::size_t>(spec.rate);  // tau = 1 s
  const double clusters = static_cast<double>(samples / n);
  const double rel_sd = 0.5 * std::sqrt(3.0 / (clusters - 1.0));
  for (int a = 0; a < 6; ++a) {
    const bool gyro = a < 3;
    const double density = gyro ? spec.gyroscope_noise_density : spec.accelerometer_noise_density;
    const double walk = gyro ? spec.gyroscope_random_walk : spec.accelerometer_random_walk;
    const double expected = std::sqrt(density * density + walk * walk / 3.0);
    const double measured = std::sqrt(allan_variance(axes[a], n));
    EXPECT_NEAR(measured / expected, 1.0, 4.0 * rel_sd) << (gyro ? "gyro" : "accel") << " axis " << a % 3;
  }
}

TEST(ImuModel, BiasVarianceConvergesToStationaryValue) {
  // Ensemble of independent IMUs at 0.1 Hz (the discretisation is exact for any dt), bias
  // started at 0: Var b(t) = K^2 tau/2 (1 - exp(-2t/tau)). The sample variance of N draws has
  // relative std sqrt(2/(N-1)); the tolerance is 4 of those.
  ImuSpec spec;
  spec.rate = 0.1;
  spec.gyroscope_turn_on_bias_sigma = 0.0;
  spec.accelerometer_turn_on_bias_sigma = 0.0;
  const int chains = 10000;
  const double tau = spec.accelerometer_bias_correlation_time;
  const double k = spec.accelerometer_random_walk;
  const int early_steps = 15, late_steps = 150;  // t = tau/2 and t = 5 tau
  double sum_early = 0, sq_early = 0, sum_late = 0, sq_late = 0;
  for (int c = 0; c < chains; ++c) {
    ImuModel imu(spec, 9.8, RngStream(1000 + c, "imu"));
    const StateVector rest = StateVector::Zero();
    for (int s = 1; s <= late_steps; ++s) {
      imu.sample(rest);
      const double b = imu.accel_bias()[0];
      if (s == early_steps) {
        sum_early += b;
        sq_early += b * b;
      }
      if (s == late_steps) {
        sum_late += b;
        sq_late += b * b;
      }
    }
  }
  const auto variance = [&](double sum, double sq) { return (sq - sum * sum / chains) / (chains - 1); };
  const double tol = 4.0 * std::sqrt(2.0 / (chains - 1));
  const double t_early = early_steps / spec.rate, t_late = late_steps / spec.rate;
  const double stationary = k * k * tau / 2.0;
  EXPECT_NEAR(variance(sum_early, sq_early) / (stationary * (1 - std::exp(-2 * t_early / tau))), 1.0, tol);
  EXPECT_NEAR(variance(sum_late, sq_late) / (stationary * (1 - std::exp(-2 * t_late / tau))), 1.0, tol);
}

TEST(ImuModel, AmplitudeZeroGivesTruthExactly) {
  ImuSpec spec;
  spec.noise_amplitude = 0.0;
  spec.orientation_noise = 0.0;
  ImuModel imu(spec, 9.8, RngStream(3, "imu"));
  StateVector x = StateVector::Zero();
  x[kRoll] = 0.1;
  x[kPitch] = -0.2;
  x[kYaw] = 2.5;
  x[kVroll] = 0.01;
  x[kVpitch] = -0.03;
  x[kVyaw] = 0.2;
  x[kAx] = 0.3;
  x[kAy] = -0.1;
  x[kAz] = 0.05;
  const Vec3 f =
      Vec3(x[kAx], x[kAy], x[kAz]) + rotation_from_rpy(x[kRoll], x[kPitch], x[kYaw]).transpose() * Vec3(0, 0, 9.8);
  for (int k = 0; k < 100; ++k) {
    const auto y = imu.sample(x);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(y[i], x[kRoll + i]);
      EXPECT_EQ(y[3 + i], x[kVroll + i]);
      EXPECT_EQ(y[6 + i], f[i]);
    }
  }
}

TEST(ImuModel, SpecificForceAtRestIsPlusGOnBodyZ) {
  ImuSpec spec;
  spec.noise_amplitude = 0.0;
  ImuModel imu(spec, 9.8, RngStream(5, "imu"));
  const auto level = imu.sample(StateVector::Zero());
  EXPECT_DOUBLE_EQ(level[6], 0.0);
  EXPECT_DOUBLE_EQ(level[7], 0.0);
  EXPECT_DOUBLE_EQ(level[8], 9.8);
  // Rolled +90 deg (left side up... body y axis pointing down): gravity's reaction appears on +y.
  StateVector rolled = StateVector::Zero();
  rolled[kRoll] = std::numbers::pi / 2;
  const auto y = imu.sample(rolled);
  EXPECT_NEAR(y[7], 9.8, 1e-12);
  EXPECT_NEAR(y[8], 0.0, 1e-12);
}

TEST(ImuModel, OrientationNoiseStdFollowsTheSelectedModel) {
  // Per-axis attitude error std: sigma (intended) or sigma^2 (uuv_simulator's quirk).
  for (const bool quirk : {false, true}) {
    ImuSpec spec;
    spec.orientation_noise = 0.02;
    spec.orientation_noise_uuv_quirk = quirk;
    ImuModel imu(spec, 9.8, RngStream(9, "imu"));
    const int n = 20000;
    double sq = 0.0;
    for (int k = 0; k < n; ++k) sq += std::pow(imu.sample(StateVector::Zero())[0], 2);
    const double expected = quirk ? 0.02 * 0.02 : 0.02;
    // Sample std of n draws: relative std 1/sqrt(2n); 4 of those.
    EXPECT_NEAR(std::sqrt(sq / n) / expected, 1.0, 4.0 / std::sqrt(2.0 * n)) << "quirk " << quirk;
  }
}

}  // namespace
}  // namespace navtune::sim
