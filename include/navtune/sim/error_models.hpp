#pragma once
// Error models that decide real navigation, beyond the white noise of sensor_models.hpp: AHRS
// and gyrocompass heading errors, DVL scale factor, misalignment, velocity-proportional noise and
// bottom-lock dropouts, USBL slant-range errors, GNSS acquisition after surfacing, and lever arms.
// Each model draws from its own stream (the sensor's name plus a suffix), so switching one on
// leaves every other draw, and with it the logs of scenarios that do not use it, unchanged.
#include "navtune/core/rng.hpp"
#include "navtune/core/state.hpp"
#include "navtune/sim/scenario_spec.hpp"

#include <array>
#include <string>

namespace navtune::sim {

/// The stream of one error model of a sensor: (seed, "<sensor>/<model>"). Sensor names cannot
/// contain '/', so it never coincides with a sensor's own stream.
RngStream error_stream(std::uint64_t seed, const std::string& sensor, const char* model);

/// A stationary first-order Gauss-Markov process sampled every dt: x[0] ~ N(0, sigma^2), then
/// x[k] = phi x[k-1] + N(0, sigma^2 (1 - phi^2)) with phi = exp(-dt / tau), so that every x[k]
/// has variance sigma^2 and corr(x[k], x[k+m]) = exp(-m dt / tau).
class StationaryGaussMarkov {
 public:
  StationaryGaussMarkov(double sigma, double tau, double dt, RngStream& rng);
  double value() const { return value_; }
  /// Advances one step and returns the new value.
  double step(RngStream& rng);
  double phi() const { return phi_; }

 private:
  double phi_, step_std_, value_;
};

/// A compass's residual deviation curve after calibration, fixed for a run: the error at heading
/// psi (clockwise from north) is B sin psi + C cos psi + D sin 2psi + E cos 2psi. The one-cycle
/// part (B, C) changes sign on a reciprocal heading, so on a lawnmower it does not cancel: it
/// pushes every lane the same way, like a false current. The two-cycle part (D, E) does not.
class HeadingDeviation {
 public:
  HeadingDeviation() = default;
  /// Draws B, C ~ N(0, one_cycle^2) and D, E ~ N(0, two_cycle^2), in that order.
  HeadingDeviation(double one_cycle_sigma, double two_cycle_sigma, RngStream& rng);
  /// The deviation at an ENU yaw (counter-clockwise from east), i.e. at psi = pi/2 - yaw.
  double at_yaw(double yaw) const;
  const std::array<double, 4>& coefficients() const { return bcde_; }  // B, C, D, E

 private:
  std::array<double, 4> bcde_{};
};

/// The attitude error an AHRS or a gyrocompass adds to the IMU's orientation: constant roll and
/// pitch biases, and heading = heading_bias + N(0, heading_bias_sigma^2) (drawn at construction)
/// + a stationary Gauss-Markov error (heading_sigma(), heading_error_time) + the compass's
/// deviation at the true heading (drawn from `deviation_rng`, so that switching it on leaves the
/// other draws unchanged).
class AttitudeErrorModel {
 public:
  AttitudeErrorModel(const ImuSpec& spec, double latitude_deg, RngStream rng, RngStream deviation_rng);
  /// hypot(heading_error_sigma, gyrocompass_heading_sigma / cos(latitude)).
  static double heading_sigma(const ImuSpec& spec, double latitude_deg);
  /// The error of the next sample (roll, pitch, yaw; rad) at the vehicle's true yaw; the first
  /// call gives the first sample's.
  Vec3 next(double true_yaw);
  const HeadingDeviation& deviation() const { return deviation_; }
  /// heading_bias plus this run's draw.
  double heading_bias() const { return bias_; }

 private:
  ImuSpec spec_;
  RngStream rng_;
  StationaryGaussMarkov heading_;
  double bias_;
  HeadingDeviation deviation_;
  bool first_ = true;
};

/// Adds an attitude error to an IMU sample's roll, pitch, yaw (the first three values), each
/// wrapped to (-pi, pi].
void add_attitude_error(double* rpy, const Vec3& error);

/// The velocity a DVL at lever arm r measures, before white noise: base_link's velocity at the
/// mount point (v + w x r), in the DVL's (misaligned) axes, times the run's scale factor
/// 1 + N(0, scale_factor_sigma^2); plus the datasheet noise hypot(fraction |v_i|, floor) per axis.
/// The scale factor and the misalignment's random yaw are drawn at construction.
class DvlErrorModel {
 public:
  DvlErrorModel(const DvlSpec& spec, RngStream rng);
  Vec3 measured(const StateVector& truth);
  double scale_factor() const { return scale_; }
  double misalignment_yaw() const { return yaw_; }
  /// The per-axis std of the velocity-proportional noise at a measured velocity component.
  double noise_std(double velocity) const;

 private:
  DvlSpec spec_;
  RngStream rng_;
  double scale_;
  double yaw_;
  Mat3 base_to_dvl_;
};

/// Random bottom-lock loss as a two-state Markov chain advanced once per DVL epoch: while locked
/// an episode starts with probability 1 - exp(-lambda dt) (lambda = episodes per second); during
/// one it ends with probability 1 - exp(-dt / mean_duration). Episode lengths are then geometric
/// with mean 1 / p_end epochs (about mean_duration), and the long-run fraction of epochs without
/// lock is p_start / (p_start + p_end).
class DvlDropout {
 public:
  DvlDropout(const DvlSpec& spec, RngStream rng);
  bool enabled() const { return p_start_ > 0.0; }
  /// Whether this epoch is inside a dropout episode.
  bool next();
  double start_probability() const { return p_start_; }
  double end_probability() const { return p_end_; }

 private:
  RngStream rng_;
  double p_start_, p_end_;
  bool in_episode_ = false;
};

/// The position a USBL reports before its white noise, stuck fixes and outliers: the mount
/// point, its range from the transceiver scaled by 1 + sound_speed_error, plus N(0, range_sigma^2)
/// along the line of sight and N(0, (bearing_sigma R)^2) on two axes across it.
class UsblRangeError {
 public:
  UsblRangeError(const UsblSpec& spec, RngStream rng);
  Vec3 measured(const Vec3& mount_position);
  /// Slant range from the transceiver to `position`.
  double slant_range(const Vec3& position) const;

 private:
  UsblSpec spec_;
  RngStream rng_;
  Vec3 transceiver_;
};

/// A GNSS receiver after surfacing: no solution for time_to_fix after the antenna clears the
/// water, then RTK float for time_to_fixed, then RTK fixed; under water again, it starts over.
class GnssAcquisition {
 public:
  enum class Fix { None, Float, Fixed };
  explicit GnssAcquisition(const SurfaceFixSpec& spec) : spec_(spec) {}
  /// The solution at epoch t (epochs in time order); `clear`: the antenna is out of the water.
  Fix at(double t, bool clear);

 private:
  SurfaceFixSpec spec_;
  bool clear_ = false;
  double cleared_at_ = 0.0;
};

/// The instant a sensor mounted at r sits at: the state with position p + R r and (for a DVL)
/// body velocity v + w x r; attitude and rates unchanged.
StateVector at_mount_point(const StateVector& truth, const LeverArm& r);

}  // namespace navtune::sim
