#pragma once
// A rest-to-rest move along one coordinate with continuous acceleration: the velocity ramps
// up along a smoothstep (3x^2 - 2x^3), cruises, and ramps down symmetrically. Acceleration is
// then continuous with peak 1.5 V / T_ramp, so position, velocity and acceleration are exact
// closed-form derivatives of one another. Used for along-track motion, vertical motion and (in
// arclength) the curvature profile of turns.
namespace navtune::sim {

struct Motion1d {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
};

class SmoothMove {
 public:
  SmoothMove() = default;
  /// Covers `distance` (>= 0) with speed <= max_speed and |acceleration| <= max_acceleration,
  /// in the least time such a profile allows.
  static SmoothMove over_distance(double distance, double max_speed, double max_acceleration);
  /// Moves as far as it can in exactly `duration` under the same limits.
  static SmoothMove over_duration(double duration, double max_speed, double max_acceleration);

  double duration() const { return 2.0 * ramp_time_ + cruise_time_; }
  double distance() const { return peak_speed_ * (ramp_time_ + cruise_time_); }
  double peak_speed() const { return peak_speed_; }
  /// Position, velocity and acceleration at time tau in [0, duration()] (clamped outside).
  Motion1d at(double tau) const;

 private:
  SmoothMove(double peak_speed, double ramp_time, double cruise_time)
      : peak_speed_(peak_speed), ramp_time_(ramp_time), cruise_time_(cruise_time) {}
  double peak_speed_ = 0.0;
  double ramp_time_ = 0.0;
  double cruise_time_ = 0.0;
};

}  // namespace navtune::sim
