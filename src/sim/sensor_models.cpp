#include "navtune/sim/sensor_models.hpp"

#include "navtune/core/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace navtune::sim {

GaussMarkov GaussMarkov::discretise(double random_walk, double correlation_time, double dt) {
  const double phi = std::exp(-dt / correlation_time);
  const double var =
      random_walk * random_walk * correlation_time / 2.0 * (1.0 - std::exp(-2.0 * dt / correlation_time));
  return {phi, std::sqrt(var)};
}

ImuModel::ImuModel(const ImuSpec& spec, double gravity, RngStream rng)
    : spec_(spec), gravity_(gravity), rng_(std::move(rng)), dt_(1.0 / spec.rate) {
  const GaussMarkov g = GaussMarkov::discretise(spec.gyroscope_random_walk, spec.gyroscope_bias_correlation_time, dt_);
  const GaussMarkov a =
      GaussMarkov::discretise(spec.accelerometer_random_walk, spec.accelerometer_bias_correlation_time, dt_);
  gyro_phi_ = g.phi;
  gyro_step_std_ = g.step_std;
  accel_phi_ = a.phi;
  accel_step_std_ = a.step_std;
  const double amp = spec.noise_amplitude;
  for (int i = 0; i < 3; ++i) gyro_turn_on_[i] = amp * rng_.normal(spec.gyroscope_turn_on_bias_sigma);
  for (int i = 0; i < 3; ++i) accel_turn_on_[i] = amp * rng_.normal(spec.accelerometer_turn_on_bias_sigma);
}

double ImuModel::gyro_white_std() const {
  return spec_.noise_amplitude * spec_.gyroscope_noise_density / std::sqrt(dt_);
}
double ImuModel::accel_white_std() const {
  return spec_.noise_amplitude * spec_.accelerometer_noise_density / std::sqrt(dt_);
}
double ImuModel::attitude_std() const {
  return spec_.orientation_noise_uuv_quirk ? spec_.orientation_noise * spec_.orientation_noise
                                           : spec_.orientation_noise;
}

std::array<double, 9> ImuModel::sample(const StateVector& truth) {
  const double amp = spec_.noise_amplitude;
  const double gyro_white = gyro_white_std(), accel_white = accel_white_std();
  // The draw order is fixed (gyro bias, gyro white, accel bias, accel white, attitude), and
  // every draw is made even at amplitude 0, so the stream never depends on the settings.
  Vec3 gyro_noise, accel_noise;
  for (int i = 0; i < 3; ++i) gyro_bias_[i] = gyro_phi_ * gyro_bias_[i] + amp * rng_.normal(gyro_step_std_);
  for (int i = 0; i < 3; ++i) gyro_noise[i] = rng_.normal(gyro_white);
  for (int i = 0; i < 3; ++i) accel_bias_[i] = accel_phi_ * accel_bias_[i] + amp * rng_.normal(accel_step_std_);
  for (int i = 0; i < 3; ++i) accel_noise[i] = rng_.normal(accel_white);
  Vec3 attitude_error;
  for (int i = 0; i < 3; ++i) attitude_error[i] = rng_.normal(attitude_std());

  const Mat3 r = rotation_from_rpy(truth[kRoll], truth[kPitch], truth[kYaw]);
  const Vec3 specific_force = Vec3(truth[kAx], truth[kAy], truth[kAz]) + r.transpose() * Vec3(0, 0, gravity_);
  std::array<double, 9> out;
  if (attitude_std() > 0.0) {
    const Vec3 rpy = rpy_from_rotation(r * rotation_from_vector(attitude_error));
    out[0] = rpy[0];
    out[1] = rpy[1];
    out[2] = rpy[2];
  } else {
    out[0] = truth[kRoll];
    out[1] = truth[kPitch];
    out[2] = truth[kYaw];
  }
  for (int i = 0; i < 3; ++i) {
    out[3 + i] = truth[kVroll + i] + gyro_bias_[i] + gyro_turn_on_[i] + gyro_noise[i];
    out[6 + i] = specific_force[i] + accel_bias_[i] + accel_turn_on_[i] + accel_noise[i];
  }
  return out;
}

DvlModel::DvlModel(const DvlSpec& spec, double seabed_depth, RngStream rng)
    : spec_(spec), seabed_depth_(seabed_depth), rng_(std::move(rng)) {}

std::optional<std::array<double, 3>> DvlModel::sample(const StateVector& truth) {
  std::array<double, 3> noise;
  for (double& n : noise) n = spec_.noise_amplitude * rng_.normal(spec_.noise_sigma);
  const double altitude = seabed_depth_ - std::max(0.0, -truth[kZ]);
  if (altitude < spec_.min_altitude || altitude > spec_.max_altitude) return std::nullopt;
  return std::array<double, 3>{truth[kVx] + noise[0], truth[kVy] + noise[1], truth[kVz] + noise[2]};
}

DepthModel::DepthModel(const DepthSpec& spec, RngStream rng) : spec_(spec), rng_(std::move(rng)) {}

double DepthModel::sample(const StateVector& truth) {
  const double depth = std::max(0.0, -truth[kZ]);
  const double pressure =
      spec_.standard_pressure + spec_.kpa_per_meter * depth + spec_.noise_amplitude * rng_.normal(spec_.noise_sigma);
  return -(pressure - spec_.standard_pressure) / spec_.kpa_per_meter;
}

UsblModel::UsblModel(const UsblSpec& spec, RngStream rng)
    : spec_(spec),
      rng_(std::move(rng)),
      hold_epochs_(std::max(0, static_cast<int>(std::lround(spec.stuck_duration * spec.rate)) - 1)) {}

UsblModel::Output UsblModel::sample(const StateVector& truth) {
  // Fixed draw order per epoch so that the probabilities can change without shifting the stream.
  const double u_dropout = rng_.uniform();
  const double u_stuck = rng_.uniform();
  const double u_outlier = rng_.uniform();
  std::array<double, 3> noise, outlier;
  for (double& n : noise) n = rng_.normal(spec_.noise_sigma);
  for (double& n : outlier) n = rng_.normal(spec_.outlier_sigma);

  Output out;
  out.dropout = u_dropout < spec_.dropout_probability;
  std::array<double, 3> value;
  if (held_remaining_ > 0) {
    --held_remaining_;
    out.held = true;
    value = held_;
  } else {
    out.outlier = u_outlier < spec_.outlier_probability;
    for (int i = 0; i < 3; ++i) value[i] = truth[kX + i] + noise[i] + (out.outlier ? outlier[i] : 0.0);
    if (u_stuck < spec_.stuck_probability && hold_epochs_ > 0) {
      out.stuck_started = true;
      held_ = value;
      held_remaining_ = hold_epochs_;
    }
  }
  if (!out.dropout) out.fix = value;
  return out;
}

SurfaceFixModel::SurfaceFixModel(const SurfaceFixSpec& spec, RngStream rng) : spec_(spec), rng_(std::move(rng)) {}

std::array<double, 2> SurfaceFixModel::sample(const StateVector& truth, double sigma) {
  const double nx = rng_.normal(sigma), ny = rng_.normal(sigma);
  return {truth[kX] + nx, truth[kY] + ny};
}

}  // namespace navtune::sim
