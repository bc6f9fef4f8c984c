#include "navtune/sim/scenario_limits.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/sim/trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace navtune::sim {
namespace {

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// An upper bound on the arclength of a turn by `delta` (SmoothMove::over_distance on the heading
// with the curvature limits): cruise at the largest curvature plus its ramps, or two ramps.
double turn_length(const MissionSpec& m, double delta) {
  const double curvature = m.max_yaw_rate / m.speed;
  const double curvature_rate = m.max_yaw_acceleration / (m.speed * m.speed);
  const double ramp = 1.5 * curvature / curvature_rate;
  return delta / curvature + ramp + 3.0 * std::sqrt(delta / (1.5 * curvature_rate));
}

}  // namespace

std::vector<log::SensorSeries> sensor_layout(const ScenarioSpec& spec) {
  std::vector<log::SensorSeries> out;
  const auto add = [&](const std::string& name, log::SensorKind kind) {
    log::SensorSeries s;
    s.info.name = name;
    s.info.kind = kind;
    s.table.columns = log::columns_for(kind);
    s.info.noise_std.assign(s.table.columns.size(), 1.0);
    s.info.reported_std = s.info.noise_std;
    out.push_back(std::move(s));
  };
  if (spec.imu) add(spec.imu->name, log::SensorKind::Imu);
  if (spec.dvl) add(spec.dvl->name, log::SensorKind::Dvl);
  if (spec.depth) add(spec.depth->name, log::SensorKind::Depth);
  for (const UsblSpec& u : spec.usbls) add(u.name, log::SensorKind::Usbl);
  if (spec.surface_fix) add(spec.surface_fix->name, log::SensorKind::SurfaceFix);
  return out;
}

double log_rows(const ScenarioSpec& spec, double duration) {
  // Each sensor has a table and adds its instants to the truth's.
  double rate = spec.truth_rate;
  const auto add = [&](double r) { rate += 2.0 * r; };
  if (spec.imu) add(spec.imu->rate);
  if (spec.dvl) add(spec.dvl->rate);
  if (spec.depth) add(spec.depth->rate);
  for (const UsblSpec& u : spec.usbls) add(u.rate);
  if (spec.surface_fix)
    add(spec.resurfacing.mode == ResurfacingMode::Periodic ? 1.0 / spec.resurfacing.period : spec.surface_fix->rate);
  return rate * duration + 2.0 * (5 + spec.usbls.size());
}

std::optional<ScenarioProblem> check_scenario_size(const ScenarioSpec& spec) {
  const MissionSpec& m = spec.mission;
  const ResurfacingSpec& r = spec.resurfacing;
  double length = 0.0;
  for (std::size_t i = 1; i < m.waypoints.size(); ++i)
    length += std::hypot(m.waypoints[i].x - m.waypoints[i - 1].x, m.waypoints[i].y - m.waypoints[i - 1].y);
  if (!std::isfinite(length)) return ScenarioProblem{"mission.waypoints", "the path's length is not finite"};
  const double max_duration = limits::kMaxDuration;
  const std::string cap =
      " s; a mission lasts at most " + g(max_duration) + " s (" + g(max_duration / 86400) + " days)";
  if (!(length / m.speed <= max_duration))
    return ScenarioProblem{"mission.speed",
                           "the " + g(length) + " m path at " + g(m.speed) + " m/s takes " + g(length / m.speed) + cap};
  if (m.start_at_surface && !(m.depth / m.descent_rate <= max_duration))
    return ScenarioProblem{"mission.descent_rate", "the dive to " + g(m.depth) + " m at " + g(m.descent_rate) +
                                                       " m/s takes " + g(m.depth / m.descent_rate) + cap};
  // The trajectory keeps a knot every 0.5 m along every turn (before it checks that the turns
  // fit their legs): bounded by the rows budget.
  double turns = 0.0;
  for (std::size_t k = 1; k + 1 < m.waypoints.size(); ++k) {
    const double in = std::atan2(m.waypoints[k].y - m.waypoints[k - 1].y, m.waypoints[k].x - m.waypoints[k - 1].x);
    const double out = std::atan2(m.waypoints[k + 1].y - m.waypoints[k].y, m.waypoints[k + 1].x - m.waypoints[k].x);
    turns += turn_length(m, std::abs(std::remainder(out - in, 2.0 * std::numbers::pi)));
  }
  if (!(turns / 0.5 <= static_cast<double>(limits::kMaxRows)))
    return ScenarioProblem{"mission.max_yaw_rate", "at " + g(m.speed) + " m/s, max_yaw_rate " + g(m.max_yaw_rate) +
                                                       " and max_yaw_acceleration " + g(m.max_yaw_acceleration) +
                                                       " the turns need about " + g(turns) + " m of track for a " +
                                                       g(length) + " m path"};
  if (r.mode == ResurfacingMode::Manoeuvre) {
    const double surfacings = length / m.speed / r.period;
    if (!(surfacings <= limits::kMaxSurfacings))
      return ScenarioProblem{"resurfacing.period", "a period of " + g(r.period) + " s gives about " + g(surfacings) +
                                                       " surfacings; at most " + g(limits::kMaxSurfacings)};
    const double stop = m.depth / r.ascent_rate + r.dwell + m.depth / r.descent_rate;
    if (!(surfacings * stop <= max_duration))
      return ScenarioProblem{"resurfacing.ascent_rate", "each surfacing takes " + g(stop) +
                                                            " s (ascent, dwell, descent); the " + g(surfacings) +
                                                            " surfacings take " + g(surfacings * stop) + cap};
  }
  if (r.mode == ResurfacingMode::Periodic && !(length / m.speed / r.period <= static_cast<double>(limits::kMaxRows)))
    return ScenarioProblem{"resurfacing.period", "a period of " + g(r.period) + " s gives too many surface fixes"};

  double duration = 0.0;
  try {
    duration = Trajectory(m, r).duration();
  } catch (const InvalidArgument&) {
    return std::nullopt;  // an unflyable mission: the caller's own check reports it
  }
  if (!(duration <= max_duration))
    return ScenarioProblem{"mission.max_acceleration", "the mission takes " + g(duration) + cap};
  const double rows = log_rows(spec, duration);
  if (!(rows <= static_cast<double>(limits::kMaxRows))) {
    // Blame the fastest clock.
    std::string key = "truth_rate";
    double fastest = spec.truth_rate;
    const auto consider = [&](const std::string& k, double rate) {
      if (rate > fastest) {
        fastest = rate;
        key = k;
      }
    };
    if (spec.imu) consider("sensors.imu.rate", spec.imu->rate);
    if (spec.dvl) consider("sensors.dvl.rate", spec.dvl->rate);
    if (spec.depth) consider("sensors.depth.rate", spec.depth->rate);
    for (std::size_t i = 0; i < spec.usbls.size(); ++i)
      consider(spec.usbls.size() > 1 ? "sensors.usbl[" + std::to_string(i) + "].rate" : "sensors.usbl.rate",
               spec.usbls[i].rate);
    if (spec.surface_fix && spec.resurfacing.mode != ResurfacingMode::Periodic)
      consider("sensors.surface_fix.rate", spec.surface_fix->rate);
    return ScenarioProblem{key, g(fastest) + " Hz over the mission's " + g(duration) + " s gives a log of " + g(rows) +
                                    " rows; a log holds at most " + std::to_string(limits::kMaxRows) +
                                    " rows (4 GiB at 512 B a row)"};
  }
  return std::nullopt;
}

}  // namespace navtune::sim
