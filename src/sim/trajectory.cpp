#include "navtune/sim/trajectory.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/rotation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace navtune::sim {
namespace {

// 8-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 15. Over a knot
// interval of 0.5 m the heading changes by at most a few tenths of a radian, so the position
// integral is accurate to rounding.
constexpr std::array<double, 8> kGlNodes = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                            -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                            0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGlWeights = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                              0.2223810344533745, 0.1012285362903763};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

Path::Path(const std::vector<Waypoint>& wp, double cruise_speed, double max_yaw_rate, double max_yaw_acceleration) {
  if (wp.size() < 2) throw InvalidArgument("a mission needs at least two waypoints");
  const std::size_t legs = wp.size() - 1;
  std::vector<double> heading(legs), leg_length(legs);
  for (std::size_t i = 0; i < legs; ++i) {
    const double dx = wp[i + 1].x - wp[i].x, dy = wp[i + 1].y - wp[i].y;
    leg_length[i] = std::hypot(dx, dy);
    if (leg_length[i] < 1e-6)
      throw InvalidArgument("waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide");
    heading[i] = std::atan2(dy, dx);
  }
  // Curvature limits that keep yaw rate and yaw acceleration within bounds at cruise speed.
  const double max_curvature = max_yaw_rate / cruise_speed;
  const double max_curvature_rate = max_yaw_acceleration / (cruise_speed * cruise_speed);

  // Shape of each turn and the distance from its start to the corner.
  struct Turn {
    double delta = 0.0;   // signed heading change
    double offset = 0.0;  // distance from the corner to where the turn starts (= where it ends)
    SmoothMove profile;
  };
  std::vector<Turn> turns(wp.size());
  for (std::size_t k = 1; k < legs; ++k) {
    const double delta = wrap_angle(heading[k] - heading[k - 1]);
    if (std::abs(delta) < 1e-9) continue;
    if (std::abs(delta) > 170.0 * std::numbers::pi / 180.0)
      throw InvalidArgument("the turn at waypoint " + std::to_string(k) + " is " +
                            fmt(std::abs(delta) * 180.0 / std::numbers::pi) +
                            " deg; at most 170 deg is supported (add an intermediate waypoint)");
    Turn& turn = turns[k];
    turn.delta = delta;
    turn.profile = SmoothMove::over_distance(std::abs(delta), max_curvature, max_curvature_rate);
    // Endpoint of the turn in a frame where it starts at the origin heading along +x.
    Path probe;
    probe.add_turn(0.0, 0.0, 0.0, delta > 0 ? 1.0 : -1.0, turn.profile);
    const Point end = probe.at(probe.length());
    // The exit line passes through `end` with direction delta; where it meets the x axis is the
    // corner. By symmetry the turn ends as far past the corner as it started before it.
    turn.offset = end.x - end.y / std::sin(delta) * std::cos(delta);
  }
  double x = wp[0].x, y = wp[0].y;
  for (std::size_t i = 0; i < legs; ++i) {
    const double before = turns[i].offset;     // consumed at the start of this leg by turn i
    const double after = turns[i + 1].offset;  // consumed at its end by turn i + 1
    const double straight = leg_length[i] - before - after;
    if (straight < -1e-9)
      throw InvalidArgument("leg " + std::to_string(i) + " (waypoint " + std::to_string(i) + " to " +
                            std::to_string(i + 1) + ") is " + fmt(leg_length[i]) + " m long but its turns need " +
                            fmt(before + after) + " m; lower the speed or raise max_yaw_rate / max_yaw_acceleration");
    const double c = std::cos(heading[i]), s = std::sin(heading[i]);
    x = wp[i].x + before * c;
    y = wp[i].y + before * s;
    // The heading is kept continuous (unwrapped) along the path.
    const double h = pieces_.empty() ? heading[i] : at(length_).heading;
    add_straight(x, y, h, std::max(0.0, straight));
    if (i + 1 < legs && turns[i + 1].delta != 0.0) {
      const Point p = at(length_);
      add_turn(p.x, p.y, p.heading, turns[i + 1].delta > 0 ? 1.0 : -1.0, turns[i + 1].profile);
    }
  }
}

void Path::add_straight(double x0, double y0, double heading, double length) {
  Piece p{length_, length, x0, y0, heading, false, 0.0, {}, {}, {}};
  pieces_.push_back(std::move(p));
  length_ += length;
}

void Path::add_turn(double x0, double y0, double heading, double sign, const SmoothMove& profile) {
  Piece p{length_, profile.duration(), x0, y0, heading, true, sign, profile, {}, {}};
  // Positions at the knots, each integrated from the previous knot.
  const int knots = static_cast<int>(std::ceil(p.length / kKnotSpacing)) + 1;
  p.knot_x.resize(knots);
  p.knot_y.resize(knots);
  p.knot_x[0] = x0;
  p.knot_y[0] = y0;
  for (int k = 1; k < knots; ++k) {
    const double a = (k - 1) * kKnotSpacing, b = std::min(k * kKnotSpacing, p.length);
    double ix = 0.0, iy = 0.0;
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int n = 0; n < 8; ++n) {
      const double h = heading + sign * profile.at(mid + half * kGlNodes[n]).position;
      ix += kGlWeights[n] * std::cos(h);
      iy += kGlWeights[n] * std::sin(h);
    }
    p.knot_x[k] = p.knot_x[k - 1] + half * ix;
    p.knot_y[k] = p.knot_y[k - 1] + half * iy;
  }
  pieces_.push_back(std::move(p));
  length_ += profile.duration();
}

int Path::turn_count() const {
  return static_cast<int>(std::count_if(pieces_.begin(), pieces_.end(), [](const Piece& p) { return p.is_turn; }));
}

Path::Point Path::turn_at(const Piece& p, double sigma) const {
  const Motion1d k = p.curvature.at(sigma);
  const int knot = std::min(static_cast<int>(sigma / kKnotSpacing), static_cast<int>(p.knot_x.size()) - 1);
  const double a = knot * kKnotSpacing;
  double x = p.knot_x[knot], y = p.knot_y[knot];
  if (sigma > a) {
    const double half = 0.5 * (sigma - a), mid = 0.5 * (sigma + a);
    double ix = 0.0, iy = 0.0;
    for (int n = 0; n < 8; ++n) {
      const double h = p.heading0 + p.turn_sign * p.curvature.at(mid + half * kGlNodes[n]).position;
      ix += kGlWeights[n] * std::cos(h);
      iy += kGlWeights[n] * std::sin(h);
    }
    x += half * ix;
    y += half * iy;
  }
  return {x, y, p.heading0 + p.turn_sign * k.position, p.turn_sign * k.velocity};
}

Path::Point Path::at(double s) const {
  s = std::clamp(s, 0.0, length_);
  // Last piece starting at or before s.
  auto it =
      std::upper_bound(pieces_.begin(), pieces_.end(), s, [](double value, const Piece& p) { return value < p.s0; });
  const Piece& p = *(it == pieces_.begin() ? it : std::prev(it));
  const double sigma = std::min(s - p.s0, p.length);
  if (p.is_turn) return turn_at(p, sigma);
  return {p.x0 + sigma * std::cos(p.heading0), p.y0 + sigma * std::sin(p.heading0), p.heading0, 0.0};
}

Trajectory::Trajectory(const MissionSpec& m, const ResurfacingSpec& r)
    : path_(m.waypoints, m.speed, m.max_yaw_rate, m.max_yaw_acceleration), depth_(m.depth) {
  const double length = path_.length();
  const SmoothMove whole = SmoothMove::over_distance(length, m.speed, m.max_acceleration);
  double t = 0.0, s = 0.0;
  auto push = [&](PhaseKind kind, const SmoothMove& move, double duration) {
    phases_.push_back({kind, t, s, move, duration});
    t += duration;
  };
  if (m.start_at_surface) {
    const SmoothMove dive = SmoothMove::over_distance(m.depth, m.descent_rate, m.max_acceleration);
    push(PhaseKind::Descend, dive, dive.duration());
  }
  nominal_duration_ = t + whole.duration();
  if (r.mode != ResurfacingMode::Manoeuvre) {
    push(PhaseKind::Along, whole, whole.duration());
  } else {
    // Submerged for `period` seconds (rest to rest), then ascend, dwell, descend, repeat.
    const SmoothMove ascent = SmoothMove::over_distance(m.depth, r.ascent_rate, m.max_acceleration);
    const SmoothMove descent = SmoothMove::over_distance(m.depth, r.descent_rate, m.max_acceleration);
    while (true) {
      const SmoothMove leg = SmoothMove::over_duration(r.period, m.speed, m.max_acceleration);
      if (leg.distance() >= length - s - 1e-9) {
        const SmoothMove last = SmoothMove::over_distance(length - s, m.speed, m.max_acceleration);
        push(PhaseKind::Along, last, last.duration());
        break;
      }
      push(PhaseKind::Along, leg, leg.duration());
      s += leg.distance();
      const double start = t;
      push(PhaseKind::Ascend, ascent, ascent.duration());
      const double arrive = t;
      push(PhaseKind::Dwell, SmoothMove{}, r.dwell);
      surface_stays_.push_back({arrive, t});
      push(PhaseKind::Descend, descent, descent.duration());
      surfacings_.push_back({start, t});
    }
  }
  duration_ = t;
}

StateVector Trajectory::state_at(double t) const {
  t = std::clamp(t, 0.0, duration_);
  auto it =
      std::upper_bound(phases_.begin(), phases_.end(), t, [](double value, const Phase& p) { return value < p.t0; });
  const Phase& ph = *(it == phases_.begin() ? it : std::prev(it));
  const double tau = t - ph.t0;
  StateVector x = StateVector::Zero();
  double s = ph.s0, u = 0.0, du = 0.0, z = -depth_, w = 0.0, dw = 0.0;
  switch (ph.kind) {
    case PhaseKind::Along: {
      const Motion1d a = ph.move.at(tau);
      s += a.position;
      u = a.velocity;
      du = a.acceleration;
      break;
    }
    case PhaseKind::Ascend: {
      const Motion1d v = ph.move.at(tau);
      z = -depth_ + v.position;
      w = v.velocity;
      dw = v.acceleration;
      break;
    }
    case PhaseKind::Dwell:
      z = 0.0;
      break;
    case PhaseKind::Descend: {
      const Motion1d v = ph.move.at(tau);
      z = -v.position;
      w = -v.velocity;
      dw = -v.acceleration;
      break;
    }
  }
  const Path::Point p = path_.at(s);
  x[kX] = p.x;
  x[kY] = p.y;
  x[kZ] = z;
  x[kYaw] = wrap_angle(p.heading);
  // Level vehicle: the body frame is the world frame rotated by yaw, so body velocity is the
  // along-track speed and the vertical rate, and body acceleration is R^T times the world one:
  // tangential u', centripetal kappa u^2 to the left, vertical w'.
  x[kVx] = u;
  x[kVz] = w;
  x[kVyaw] = p.curvature * u;
  x[kAx] = du;
  x[kAy] = p.curvature * u * u;
  x[kAz] = dw;
  return x;
}

Vec3 Trajectory::world_acceleration(double t) const {
  const StateVector x = state_at(t);
  return rotation_from_rpy(x[kRoll], x[kPitch], x[kYaw]) * Vec3(x[kAx], x[kAy], x[kAz]);
}

}  // namespace navtune::sim
