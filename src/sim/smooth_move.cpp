#include "navtune/sim/smooth_move.hpp"

#include <algorithm>
#include <cmath>

namespace navtune::sim {
namespace {

// Ramp-up from rest over [0, T] with peak V: v = V s(x), x = tau / T.
Motion1d ramp_up(double tau, double peak, double ramp) {
  if (ramp <= 0.0) return {0.0, 0.0, 0.0};
  const double x = tau / ramp;
  const double x2 = x * x;
  return {peak * ramp * (x2 * x - 0.5 * x2 * x2), peak * (3.0 * x2 - 2.0 * x2 * x), peak / ramp * 6.0 * x * (1.0 - x)};
}

}  // namespace

SmoothMove SmoothMove::over_distance(double distance, double max_speed, double max_acceleration) {
  if (distance <= 0.0) return {};
  // Peak acceleration of a smoothstep ramp of duration T to speed V is 1.5 V / T.
  double peak = max_speed;
  double ramp = 1.5 * peak / max_acceleration;
  if (peak * ramp > distance) {  // never reaches cruise speed: two ramps cover the distance
    peak = std::sqrt(distance * max_acceleration / 1.5);
    ramp = 1.5 * peak / max_acceleration;
    return SmoothMove(peak, ramp, 0.0);
  }
  return SmoothMove(peak, ramp, distance / peak - ramp);
}

SmoothMove SmoothMove::over_duration(double duration, double max_speed, double max_acceleration) {
  if (duration <= 0.0) return {};
  const double full_ramp = 1.5 * max_speed / max_acceleration;
  if (duration >= 2.0 * full_ramp) return SmoothMove(max_speed, full_ramp, duration - 2.0 * full_ramp);
  const double ramp = 0.5 * duration;
  return SmoothMove(max_acceleration * ramp / 1.5, ramp, 0.0);
}

Motion1d SmoothMove::at(double tau) const {
  const double total = duration();
  tau = std::clamp(tau, 0.0, total);
  if (tau <= ramp_time_) return ramp_up(tau, peak_speed_, ramp_time_);
  if (tau <= ramp_time_ + cruise_time_) {
    return {peak_speed_ * (0.5 * ramp_time_ + (tau - ramp_time_)), peak_speed_, 0.0};
  }
  // Ramp-down mirrors the ramp-up: p(T - tau) = D - p_up(tau).
  const Motion1d mirror = ramp_up(total - tau, peak_speed_, ramp_time_);
  return {distance() - mirror.position, mirror.velocity, -mirror.acceleration};
}

}  // namespace navtune::sim
