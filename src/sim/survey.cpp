#include "navtune/sim/survey.hpp"

#include "navtune/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navtune::sim {
namespace {

// At most this many lanes: a mission of a million waypoints is beyond any real survey, and
// the trajectory's size check then reports the duration.
constexpr std::size_t kMaxLanes = 100'000;

// Coordinates in the lanes' frame: u along the lanes, v across them (to the left).
struct LaneFrame {
  double c, s;
  explicit LaneFrame(double heading) : c(std::cos(heading)), s(std::sin(heading)) {}
  Waypoint to_lane(const Waypoint& p) const { return {c * p.x + s * p.y, -s * p.x + c * p.y}; }
  Waypoint to_world(double u, double v) const { return {c * u - s * v, s * u + c * v}; }
};

struct Lane {
  double v, u_min, u_max;
};

// The sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear.
int turn(const Waypoint& a, const Waypoint& b, const Waypoint& c) {
  const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return (cross > 0.0) - (cross < 0.0);
}

// c on the segment a-b, given that the three are collinear.
bool within(const Waypoint& a, const Waypoint& b, const Waypoint& c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

bool segments_meet(const Waypoint& p1, const Waypoint& p2, const Waypoint& q1, const Waypoint& q2) {
  const int a = turn(p1, p2, q1), b = turn(p1, p2, q2), c = turn(q1, q2, p1), d = turn(q1, q2, p2);
  if (a != b && c != d && a != 0 && b != 0 && c != 0 && d != 0) return true;
  return (a == 0 && within(p1, p2, q1)) || (b == 0 && within(p1, p2, q2)) || (c == 0 && within(q1, q2, p1)) ||
         (d == 0 && within(q1, q2, p2));
}

// The extent along u of the line at `v` inside the polygon (its outermost edge crossings), or
// nothing when the line misses it.
std::optional<Lane> clip_lane(const std::vector<Waypoint>& polygon, double v) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Waypoint& a = polygon[i];
    const Waypoint& b = polygon[(i + 1) % polygon.size()];
    if ((a.y <= v) == (b.y <= v)) continue;  // half-open: a vertex on the line counts once
    const double u = a.x + (v - a.y) * (b.x - a.x) / (b.y - a.y);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  if (!(hi > lo)) return std::nullopt;
  return Lane{v, lo, hi};
}

// The area's lanes, centred across it, in the order they lie.
std::vector<Lane> area_lanes(const std::vector<Waypoint>& polygon, double spacing) {
  double v_min = std::numeric_limits<double>::infinity(), v_max = -v_min;
  for (const Waypoint& p : polygon) {
    v_min = std::min(v_min, p.y);
    v_max = std::max(v_max, p.y);
  }
  const double width = v_max - v_min;
  const double count = std::floor(width / spacing);
  if (!(count >= 1.0)) throw InvalidArgument("survey: the area is narrower than one lane spacing");
  if (count > static_cast<double>(kMaxLanes)) throw InvalidArgument("survey: more than 100000 lanes");
  const auto n = static_cast<std::size_t>(count);
  const double first = v_min + 0.5 * (width - static_cast<double>(n - 1) * spacing);
  std::vector<Lane> lanes;
  for (std::size_t k = 0; k < n; ++k)
    if (const auto lane = clip_lane(polygon, first + static_cast<double>(k) * spacing)) lanes.push_back(*lane);
  if (lanes.empty()) throw InvalidArgument("survey: no lane crosses the area");
  return lanes;
}

// Lane index of the k-th lane flown: 0, 1, ..., n-1, n-2, ..., 0, 1, ... (back and forth).
std::size_t ping_pong(std::size_t k, std::size_t n) {
  if (n == 1) return 0;
  const std::size_t period = 2 * (n - 1);
  const std::size_t r = k % period;
  return r < n ? r : period - r;
}

double distance(const Waypoint& a, const Waypoint& b) { return std::hypot(b.x - a.x, b.y - a.y); }

}  // namespace

std::optional<std::pair<std::size_t, std::size_t>> crossing_edges(const std::vector<Waypoint>& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // the closing edge meets the first at vertex 0
      if (segments_meet(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) return {{i, j}};
    }
  return std::nullopt;
}

std::vector<Waypoint> rectangle_area(Waypoint origin, double length, double width, double heading) {
  const LaneFrame f(heading);
  std::vector<Waypoint> out;
  for (const auto& [u, v] : {std::pair{0.0, 0.0}, {length, 0.0}, {length, width}, {0.0, width}}) {
    const Waypoint d = f.to_world(u, v);
    out.push_back({origin.x + d.x, origin.y + d.y});
  }
  return out;
}

std::vector<Waypoint> survey_waypoints(const SurveySpec& survey, double speed) {
  if (survey.area.size() < 3) throw InvalidArgument("survey: the area needs at least three corners");
  if (!(survey.lane_spacing > 0.0)) throw InvalidArgument("survey: lane_spacing must be positive");
  if (!(speed > 0.0)) throw InvalidArgument("survey: speed must be positive");
  if (survey.lanes.has_value() == survey.duration.has_value())
    throw InvalidArgument("survey: give either lanes or duration");
  const LaneFrame frame(survey.lane_heading);
  std::vector<Waypoint> polygon;
  for (const Waypoint& p : survey.area) polygon.push_back(frame.to_lane(p));
  const std::vector<Lane> lanes = area_lanes(polygon, survey.lane_spacing);
  if (lanes.size() == 1 && survey.lanes.value_or(2) != 1)
    throw InvalidArgument("survey: the area holds one lane only; flying it back needs a 180 degree turn");

  const double budget = survey.duration ? *survey.duration * speed : std::numeric_limits<double>::infinity();
  const std::size_t wanted = survey.lanes ? static_cast<std::size_t>(std::max(0, *survey.lanes)) : kMaxLanes;
  std::vector<Waypoint> out;
  double length = 0.0;
  for (std::size_t k = 0; k < wanted; ++k) {
    const Lane& lane = lanes[ping_pong(k, lanes.size())];
    const bool forward = k % 2 == 0;
    const Waypoint start = frame.to_world(forward ? lane.u_min : lane.u_max, lane.v);
    const Waypoint end = frame.to_world(forward ? lane.u_max : lane.u_min, lane.v);
    const double added = (out.empty() ? 0.0 : distance(out.back(), start)) + distance(start, end);
    if (length + added > budget) break;
    length += added;
    out.push_back(start);
    out.push_back(end);
  }
  if (out.empty()) throw InvalidArgument("survey: not one lane fits in the duration at this speed");
  return out;
}

MissionSpec with_survey_duration(const MissionSpec& mission, double duration) {
  if (!mission.survey) throw InvalidArgument("the mission is not a survey: its duration cannot be changed");
  MissionSpec m = mission;
  m.survey->lanes.reset();
  m.survey->duration = duration;
  m.waypoints = survey_waypoints(*m.survey, m.speed);
  return m;
}

}  // namespace navtune::sim
