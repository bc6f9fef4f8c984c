#pragma once
// The vehicle's true motion: a horizontal path through the waypoints with smooth turns, an
// along-track speed profile, and vertical manoeuvres for resurfacing. Every quantity is
// evaluated in closed form (or, for positions inside a turn, by Gauss-Legendre quadrature of
// the exact heading), so velocity, acceleration and rates are exact derivatives of the pose.
//
// The vehicle stays level (roll = pitch = 0, as a hovering ROV); yaw follows the track.
#include "navtune/core/state.hpp"
#include "navtune/sim/scenario_spec.hpp"
#include "navtune/sim/smooth_move.hpp"

#include <vector>

namespace navtune::sim {

/// The horizontal path, parametrised by arclength: straight legs joined by turns whose
/// curvature ramps smoothly, so that yaw rate and yaw acceleration at cruise speed respect the
/// mission's limits. Each turn is symmetric about the corner's bisector and therefore leaves
/// the incoming leg and joins the outgoing one exactly on the legs' lines.
class Path {
 public:
  struct Point {
    double x, y;
    double heading;    // track direction (rad), not wrapped (continuous along the path)
    double curvature;  // d heading / ds (1/m)
  };

  /// Throws InvalidArgument when the waypoints cannot be flown with these limits (two
  /// waypoints coincide, a turn is too sharp, a leg is too short for its turns).
  Path(const std::vector<Waypoint>& waypoints, double cruise_speed, double max_yaw_rate, double max_yaw_acceleration);

  double length() const { return length_; }
  Point at(double s) const;
  int turn_count() const;

 private:
  struct Piece {
    double s0, length;
    double x0, y0, heading0;
    bool is_turn;
    double turn_sign;                    // +1 left (counter-clockwise), -1 right
    SmoothMove curvature;                // |heading change| as a function of arclength
    std::vector<double> knot_x, knot_y;  // turn positions every kKnotSpacing
  };
  Path() = default;                            // an empty path, for probing a turn's shape
  static constexpr double kKnotSpacing = 0.5;  // m between quadrature restart points
  void add_straight(double x0, double y0, double heading, double length);
  void add_turn(double x0, double y0, double heading, double sign, const SmoothMove& profile);
  Point turn_at(const Piece& p, double sigma) const;

  std::vector<Piece> pieces_;
  double length_ = 0.0;
};

struct Interval {
  double start = 0.0;
  double end = 0.0;
};

class Trajectory {
 public:
  /// Throws InvalidArgument on a mission that cannot be flown (see Path).
  Trajectory(const MissionSpec& mission, const ResurfacingSpec& resurfacing);

  double duration() const { return duration_; }
  /// The same mission without any resurfacing manoeuvre.
  double nominal_duration() const { return nominal_duration_; }
  double path_length() const { return path_.length(); }
  int turn_count() const { return path_.turn_count(); }
  /// Each manoeuvre from the start of the ascent to the end of the descent.
  const std::vector<Interval>& surfacings() const { return surfacings_; }
  /// Each stay at the surface (end of ascent to start of descent).
  const std::vector<Interval>& surface_stays() const { return surface_stays_; }

  /// The 15-state truth at time t (clamped to [0, duration]).
  StateVector state_at(double t) const;
  /// World-frame linear acceleration at time t (m/s^2), gravity excluded.
  Vec3 world_acceleration(double t) const;

 private:
  enum class PhaseKind { Along, Ascend, Dwell, Descend };
  struct Phase {
    PhaseKind kind;
    double t0;
    double s0;        // arclength at the start of the phase
    SmoothMove move;  // along-track (Along) or vertical (Ascend/Descend)
    double duration;
  };

  Path path_;
  double depth_;
  std::vector<Phase> phases_;
  double duration_ = 0.0;
  double nominal_duration_ = 0.0;
  std::vector<Interval> surfacings_;
  std::vector<Interval> surface_stays_;
};

}  // namespace navtune::sim
