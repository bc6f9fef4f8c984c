#include "navtune/sim/error_models.hpp"

#include "navtune/core/rotation.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace navtune::sim {

RngStream error_stream(std::uint64_t seed, const std::string& sensor, const char* model) {
  return RngStream(seed, sensor + "/" + model);
}

StationaryGaussMarkov::StationaryGaussMarkov(double sigma, double tau, double dt, RngStream& rng)
    : phi_(std::exp(-dt / tau)), step_std_(sigma * std::sqrt(1.0 - phi_ * phi_)), value_(rng.normal(sigma)) {}

double StationaryGaussMarkov::step(RngStream& rng) {
  value_ = phi_ * value_ + rng.normal(step_std_);
  return value_;
}

double AttitudeErrorModel::heading_sigma(const ImuSpec& spec, double latitude_deg) {
  // A gyrocompass finds north from the horizontal component of the earth's rate, Omega cos(lat):
  // its heading error grows as 1 / cos(latitude) (the datasheets' "secant latitude").
  const double gyrocompass = spec.gyrocompass_heading_sigma / std::cos(latitude_deg * std::numbers::pi / 180.0);
  return std::hypot(spec.heading_error_sigma, gyrocompass);
}

HeadingDeviation::HeadingDeviation(double one_cycle_sigma, double two_cycle_sigma, RngStream& rng) {
  bcde_[0] = rng.normal(one_cycle_sigma);
  bcde_[1] = rng.normal(one_cycle_sigma);
  bcde_[2] = rng.normal(two_cycle_sigma);
  bcde_[3] = rng.normal(two_cycle_sigma);
}

double HeadingDeviation::at_yaw(double yaw) const {
  const double psi = 0.5 * std::numbers::pi - yaw;
  return bcde_[0] * std::sin(psi) + bcde_[1] * std::cos(psi) + bcde_[2] * std::sin(2.0 * psi) +
         bcde_[3] * std::cos(2.0 * psi);
}

AttitudeErrorModel::AttitudeErrorModel(const ImuSpec& spec, double latitude_deg, RngStream rng, RngStream deviation_rng)
    : spec_(spec),
      rng_(std::move(rng)),
      heading_(heading_sigma(spec, latitude_deg), spec.heading_error_time, 1.0 / spec.rate, rng_),
      bias_(spec.heading_bias + rng_.normal(spec.heading_bias_sigma)),
      deviation_(spec.heading_deviation_one_cycle_sigma, spec.heading_deviation_two_cycle_sigma, deviation_rng) {}

Vec3 AttitudeErrorModel::next(double true_yaw) {
  const double heading = first_ ? heading_.value() : heading_.step(rng_);
  first_ = false;
  return {spec_.roll_bias, spec_.pitch_bias, bias_ + heading + deviation_.at_yaw(true_yaw)};
}

void add_attitude_error(double* rpy, const Vec3& error) {
  for (int i = 0; i < 3; ++i) rpy[i] = wrap_angle(rpy[i] + error[i]);
}

DvlErrorModel::DvlErrorModel(const DvlSpec& spec, RngStream rng)
    : spec_(spec),
      rng_(std::move(rng)),
      scale_(1.0 + rng_.normal(spec.scale_factor_sigma)),
      yaw_(spec.misalignment_yaw + rng_.normal(spec.misalignment_yaw_sigma)),
      base_to_dvl_(rotation_from_rpy(spec.misalignment_roll, spec.misalignment_pitch, yaw_).transpose()) {}

double DvlErrorModel::noise_std(double velocity) const {
  return std::hypot(spec_.noise_velocity_fraction * std::abs(velocity), spec_.noise_floor);
}

Vec3 DvlErrorModel::measured(const StateVector& truth) {
  Vec3 v = scale_ * (base_to_dvl_ * Vec3(truth[kVx], truth[kVy], truth[kVz]));
  // Three draws every epoch, whatever the velocity, so the stream does not depend on the motion.
  Vec3 unit;
  for (int i = 0; i < 3; ++i) unit[i] = rng_.normal();
  for (int i = 0; i < 3; ++i) v[i] += noise_std(v[i]) * unit[i];
  return v;
}

DvlDropout::DvlDropout(const DvlSpec& spec, RngStream rng)
    : rng_(std::move(rng)),
      p_start_(-std::expm1(-spec.dropout_episodes_per_hour / 3600.0 / spec.rate)),
      p_end_(-std::expm1(-1.0 / (spec.rate * spec.dropout_mean_duration))) {}

bool DvlDropout::next() {
  const double u = rng_.uniform();
  in_episode_ = in_episode_ ? !(u < p_end_) : u < p_start_;
  return in_episode_;
}

UsblRangeError::UsblRangeError(const UsblSpec& spec, RngStream rng)
    : spec_(spec), rng_(std::move(rng)), transceiver_(spec.transceiver[0], spec.transceiver[1], spec.transceiver[2]) {}

double UsblRangeError::slant_range(const Vec3& position) const { return (position - transceiver_).norm(); }

Vec3 UsblRangeError::measured(const Vec3& mount_position) {
  const Vec3 offset = mount_position - transceiver_;
  const double range = offset.norm();
  // Line of sight and two axes across it (any orthonormal pair: the bearing error is isotropic).
  const Vec3 los = range > 0.0 ? Vec3(offset / range) : Vec3(0.0, 0.0, -1.0);
  const Vec3 helper = std::abs(los.z()) < 0.9 ? Vec3(0.0, 0.0, 1.0) : Vec3(1.0, 0.0, 0.0);
  const Vec3 across1 = los.cross(helper).normalized();
  const Vec3 across2 = los.cross(across1);
  const double along = rng_.normal(spec_.range_sigma);
  const double e1 = rng_.normal(spec_.bearing_sigma * range), e2 = rng_.normal(spec_.bearing_sigma * range);
  return transceiver_ + (1.0 + spec_.sound_speed_error) * offset + along * los + e1 * across1 + e2 * across2;
}

GnssAcquisition::Fix GnssAcquisition::at(double t, bool clear) {
  if (clear && !clear_) cleared_at_ = t;
  clear_ = clear;
  if (!clear) return Fix::None;
  const double since = t - cleared_at_;
  if (since < spec_.time_to_fix) return Fix::None;
  return since < spec_.time_to_fix + spec_.time_to_fixed ? Fix::Float : Fix::Fixed;
}

StateVector at_mount_point(const StateVector& truth, const LeverArm& lever) {
  const Vec3 r(lever[0], lever[1], lever[2]);
  const Mat3 rot = rotation_from_rpy(truth[kRoll], truth[kPitch], truth[kYaw]);
  const Vec3 p = Vec3(truth[kX], truth[kY], truth[kZ]) + rot * r;
  const Vec3 w(truth[kVroll], truth[kVpitch], truth[kVyaw]);
  const Vec3 v = Vec3(truth[kVx], truth[kVy], truth[kVz]) + w.cross(r);
  StateVector out = truth;
  for (int i = 0; i < 3; ++i) {
    out[kX + i] = p[i];
    out[kVx + i] = v[i];
  }
  return out;
}

}  // namespace navtune::sim
