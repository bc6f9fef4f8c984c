#include "navtune/config/scenario_loader.hpp"

#include "navtune/core/limits.hpp"
#include "navtune/sim/scenario_limits.hpp"
#include "navtune/sim/survey.hpp"
#include "navtune/sim/trajectory.hpp"
#include "sensor_fields.hpp"
#include "yaml_reader.hpp"

#include <limits>
#include <numbers>
#include <set>

namespace navtune::config {
namespace {

using sim::ScenarioSpec;

const Range kCoordinate = Range::within(-limits::kMaxCoordinate, limits::kMaxCoordinate);
const Range kDepth = Range::positive_up_to(limits::kMaxDepth);
const Range kSpeed = Range::positive_up_to(limits::kMaxSpeed);
const Range kDuration = Range::positive_up_to(limits::kMaxDuration);
const Range kRate = Range::positive_up_to(limits::kMaxRate);

constexpr double kDegree = std::numbers::pi / 180.0;

// A list of at least `min` [x, y] pairs (m).
std::vector<sim::Waypoint> read_points(const YamlReader& r, const YAML::Node& list, const std::string& key,
                                       std::size_t min) {
  if (!list.IsSequence() || list.size() < min)
    r.fail(list, key, "expected a list of at least " + std::to_string(min) + " [x, y] pairs");
  std::vector<sim::Waypoint> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const YAML::Node w = list[i];
    if (!w.IsSequence() || w.size() != 2) r.fail(w, k, "expected an [x, y] pair in metres");
    out.push_back({r.as_double(w[0], k + ".x", kCoordinate), r.as_double(w[1], k + ".y", kCoordinate)});
  }
  return out;
}

// mission.survey.area: {rectangle: {origin, length, width, heading_deg}} or {polygon: [[x, y], ...]}.
std::vector<sim::Waypoint> read_area(const YamlReader& r, const YAML::Node& n) {
  const std::string p = "mission.survey.area";
  if (!n.IsDefined()) r.fail(r.locate("mission.survey"), p, "missing; expected {rectangle: ...} or {polygon: ...}");
  r.expect_map(n, p, {"rectangle", "polygon"});
  if (n["rectangle"].IsDefined() == n["polygon"].IsDefined())
    r.fail(n, p, "expected exactly one of rectangle and polygon");
  if (const YAML::Node polygon = n["polygon"]; polygon.IsDefined()) {
    if (polygon.IsSequence() && polygon.size() > limits::kMaxPolygonVertices)
      r.fail(polygon, p + ".polygon",
             "expected at most " + std::to_string(limits::kMaxPolygonVertices) + " vertices, found " +
                 std::to_string(polygon.size()));
    const std::vector<sim::Waypoint> area = read_points(r, polygon, p + ".polygon", 3);
    // The lanes are clipped to the polygon's outermost crossings: a bow-tie would give lanes
    // outside the area, not an error later.
    if (const auto edges = sim::crossing_edges(area))
      r.fail(polygon, p + ".polygon",
             "edge " + std::to_string(edges->first) + " (vertices " + std::to_string(edges->first) + "-" +
                 std::to_string((edges->first + 1) % area.size()) + ") meets edge " + std::to_string(edges->second) +
                 " (vertices " + std::to_string(edges->second) + "-" +
                 std::to_string((edges->second + 1) % area.size()) +
                 "): expected a simple polygon (vertices in order around the area, no edge crossing another)");
    return area;
  }
  const YAML::Node rect = n["rectangle"];
  const std::string q = p + ".rectangle";
  r.expect_map(rect, q, {"origin", "length", "width", "heading_deg"});
  const YAML::Node o = rect["origin"];
  sim::Waypoint origin;
  if (o.IsDefined()) {
    if (!o.IsSequence() || o.size() != 2) r.fail(o, q + ".origin", "expected an [x, y] pair in metres");
    origin = {r.as_double(o[0], q + ".origin.x", kCoordinate), r.as_double(o[1], q + ".origin.y", kCoordinate)};
  }
  const double length = r.require_double(rect, q, "length", Range::positive_up_to(limits::kMaxCoordinate));
  const double width = r.require_double(rect, q, "width", Range::positive_up_to(limits::kMaxCoordinate));
  const double heading = r.get_double(rect, q, "heading_deg", 0.0, Range::within(-360.0, 360.0)) * kDegree;
  return sim::rectangle_area(origin, length, width, heading);
}

// mission.survey: the lawnmower's waypoints (see sim::survey_waypoints).
sim::SurveySpec read_survey(const YamlReader& r, const YAML::Node& n, double speed) {
  const std::string p = "mission.survey";
  r.expect_map(n, p, {"area", "lane_spacing", "lane_heading_deg", "lanes", "duration"});
  sim::SurveySpec survey;
  survey.area = read_area(r, n["area"]);
  survey.lane_spacing = r.require_double(n, p, "lane_spacing", Range::positive_up_to(limits::kMaxCoordinate));
  survey.lane_heading = r.get_double(n, p, "lane_heading_deg", 0.0, Range::within(-360.0, 360.0)) * kDegree;
  if (n["lanes"].IsDefined() == n["duration"].IsDefined()) r.fail(n, p, "expected exactly one of lanes and duration");
  if (n["lanes"].IsDefined()) survey.lanes = static_cast<int>(r.get_uint(n, p, "lanes", 1, 1, 100'000));
  if (n["duration"].IsDefined()) survey.duration = r.require_double(n, p, "duration", kDuration);
  try {
    (void)sim::survey_waypoints(survey, speed);
  } catch (const InvalidArgument& e) {
    r.fail(n, p, e.what());
  }
  return survey;
}

void read_mission(const YamlReader& r, const YAML::Node& n, sim::MissionSpec& m) {
  const std::string p = "mission";
  r.expect_map(n, p,
               {"waypoints", "survey", "depth", "altitude", "start_at_surface", "descent_rate", "speed",
                "max_acceleration", "max_yaw_rate", "max_yaw_acceleration", "seabed_depth", "gravity", "latitude"});
  m.speed = r.require_double(n, p, "speed", kSpeed);
  if (n["waypoints"].IsDefined() && n["survey"].IsDefined())
    r.fail(n["survey"], "mission.survey", "give either waypoints or a survey, not both");
  if (n["survey"].IsDefined()) {
    m.survey = read_survey(r, n["survey"], m.speed);
    m.waypoints = sim::survey_waypoints(*m.survey, m.speed);
  } else if (n["waypoints"].IsDefined())
    m.waypoints = read_points(r, n["waypoints"], "mission.waypoints", 2);
  else
    r.fail(n, "mission.waypoints", "missing; expected a list of [x, y] pairs (or a mission.survey)");
  m.seabed_depth = r.get_double(n, p, "seabed_depth", m.seabed_depth, kDepth);
  // A survey flown at a constant altitude over the (flat) seabed is a constant depth.
  if (n["depth"].IsDefined() == n["altitude"].IsDefined())
    r.fail(n, "mission.depth", "expected exactly one of depth and altitude (m above the seabed)");
  if (n["altitude"].IsDefined()) {
    const double altitude = r.require_double(n, p, "altitude", kDepth);
    if (!(altitude < m.seabed_depth))
      r.fail(n["altitude"], "mission.altitude", "must be less than mission.seabed_depth");
    m.depth = m.seabed_depth - altitude;
  } else {
    m.depth = r.require_double(n, p, "depth", kDepth);
  }
  m.latitude = r.get_double(n, p, "latitude", m.latitude, Range::within(-85.0, 85.0));
  m.start_at_surface = r.get_bool(n, p, "start_at_surface", m.start_at_surface);
  m.descent_rate = r.get_double(n, p, "descent_rate", m.descent_rate, kSpeed);
  m.max_acceleration = r.get_double(n, p, "max_acceleration", m.max_acceleration, kSpeed);
  m.max_yaw_rate = r.get_double(n, p, "max_yaw_rate", m.max_yaw_rate, kSpeed);
  m.max_yaw_acceleration = r.get_double(n, p, "max_yaw_acceleration", m.max_yaw_acceleration, kSpeed);
  m.gravity = r.get_double(n, p, "gravity", m.gravity, kSpeed);
  if (m.seabed_depth <= m.depth)
    r.fail(n["seabed_depth"].IsDefined() ? n["seabed_depth"] : n, "mission.seabed_depth",
           "must be deeper than mission.depth");
}

void read_resurfacing(const YamlReader& r, const YAML::Node& n, sim::ResurfacingSpec& s) {
  const std::string p = "resurfacing";
  r.expect_map(n, p, {"mode", "period", "ascent_rate", "descent_rate", "dwell"});
  const std::string mode = r.get_string(n, p, "mode", "none");
  if (mode == "none")
    s.mode = sim::ResurfacingMode::None;
  else if (mode == "manoeuvre")
    s.mode = sim::ResurfacingMode::Manoeuvre;
  else if (mode == "periodic")
    s.mode = sim::ResurfacingMode::Periodic;
  else
    r.fail(n["mode"], "resurfacing.mode", "expected none, manoeuvre or periodic, found '" + mode + "'");
  if (s.mode != sim::ResurfacingMode::None)
    s.period = r.require_double(n, p, "period", kDuration);
  else
    s.period = r.get_double(n, p, "period", s.period, kDuration);
  s.ascent_rate = r.get_double(n, p, "ascent_rate", s.ascent_rate, kSpeed);
  s.descent_rate = r.get_double(n, p, "descent_rate", s.descent_rate, kSpeed);
  s.dwell = r.get_double(n, p, "dwell", s.dwell, Range::up_to(limits::kMaxDuration));
}

// A sensor section is a mapping; `imu: {}` or `imu:` (null) enables the sensor with defaults.
YAML::Node section(const YAML::Node& n) { return n.IsNull() ? YAML::Node(YAML::NodeType::Map) : n; }

}  // namespace

ScenarioSpec load_scenario(const std::filesystem::path& file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    const YAML::Node& root = r.root();
    r.expect_map(root, "", {"name", "preset", "seed", "truth_rate", "mission", "resurfacing", "sensors"});
    ScenarioSpec spec;
    spec.name = r.get_string(root, "", "name", file.stem().string());
    spec.seed = r.get_uint(root, "", "seed", spec.seed, 0, std::numeric_limits<std::uint64_t>::max());
    spec.truth_rate = r.get_double(root, "", "truth_rate", spec.truth_rate, kRate);
    if (!root["mission"].IsDefined())
      r.fail(root, "mission", "missing; expected the mission (waypoints, depth, speed)");
    read_mission(r, root["mission"], spec.mission);
    if (root["resurfacing"].IsDefined()) read_resurfacing(r, root["resurfacing"], spec.resurfacing);

    const YAML::Node sensors = root["sensors"];
    if (!sensors.IsDefined())
      r.fail(root, "sensors", "missing; expected a mapping of sensors (imu, dvl, depth, usbl, surface_fix)");
    r.expect_map(sensors, "sensors", {"imu", "dvl", "depth", "usbl", "surface_fix"});
    // Presence first, then the preset, then the explicit keys, so that a key overrides the preset.
    if (sensors["imu"].IsDefined()) spec.imu.emplace();
    if (sensors["dvl"].IsDefined()) spec.dvl.emplace();
    if (sensors["depth"].IsDefined()) spec.depth.emplace();
    if (sensors["surface_fix"].IsDefined()) spec.surface_fix.emplace();
    if (root["preset"].IsDefined()) {
      const std::string preset = r.get_string(root, "", "preset", "");
      if (preset != "as-intended" && preset != "as-run")
        r.fail(root["preset"], "preset", "expected as-intended or as-run, found '" + preset + "'");
      sim::apply_preset(spec, preset);
    }
    if (spec.imu) read_imu(r, section(sensors["imu"]), "sensors.imu", *spec.imu);
    if (spec.dvl) read_dvl(r, section(sensors["dvl"]), "sensors.dvl", *spec.dvl);
    if (spec.depth) read_depth(r, section(sensors["depth"]), "sensors.depth", *spec.depth);
    if (spec.surface_fix)
      read_surface_fix(r, section(sensors["surface_fix"]), "sensors.surface_fix", *spec.surface_fix);
    if (const YAML::Node usbl = sensors["usbl"]; usbl.IsDefined()) {
      if (usbl.IsSequence()) {
        for (std::size_t i = 0; i < usbl.size(); ++i) {
          sim::UsblSpec u;
          u.name = i == 0 ? "usbl" : "usbl" + std::to_string(i);
          read_usbl(r, section(usbl[i]), "sensors.usbl[" + std::to_string(i) + "]", u);
          spec.usbls.push_back(u);
        }
      } else {
        sim::UsblSpec u;
        read_usbl(r, section(usbl), "sensors.usbl", u);
        spec.usbls.push_back(u);
      }
    }
    // Sensor names become file names and RNG stream names: they must be unique and file-safe.
    std::set<std::string> names;
    auto check_name = [&](const std::string& name, const YAML::Node& where, const std::string& key) {
      const bool safe =
          !name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos;
      if (!safe)
        r.fail(where, key, "a sensor name must be lower-case letters, digits, '_' or '-', found '" + name + "'");
      if (name == "truth" || name == "truth_events" || name == "manifest" || name == "estimate")
        r.fail(where, key, "'" + name + "' is reserved for the log's own files");
      if (!names.insert(name).second) r.fail(where, key, "duplicate sensor name '" + name + "'");
    };
    if (spec.imu) check_name(spec.imu->name, sensors["imu"], "sensors.imu.name");
    if (spec.dvl) check_name(spec.dvl->name, sensors["dvl"], "sensors.dvl.name");
    if (spec.depth) check_name(spec.depth->name, sensors["depth"], "sensors.depth.name");
    for (std::size_t i = 0; i < spec.usbls.size(); ++i)
      check_name(spec.usbls[i].name, sensors["usbl"], "sensors.usbl.name");
    if (spec.surface_fix) check_name(spec.surface_fix->name, sensors["surface_fix"], "sensors.surface_fix.name");
    if (spec.resurfacing.mode == sim::ResurfacingMode::Periodic && !spec.surface_fix)
      r.fail(root["resurfacing"], "resurfacing.mode", "periodic surface fixes need a sensors.surface_fix section");

    // What the simulation would allocate, before the trajectory is built (a tiny speed or yaw rate
    // would make it huge), then a mission that cannot be flown: configuration errors too.
    if (const auto problem = sim::check_scenario_size(spec))
      r.fail(r.locate(problem->key), problem->key, problem->problem);
    try {
      const sim::Trajectory probe(spec.mission, spec.resurfacing);
    } catch (const InvalidArgument& e) {
      r.fail(root["mission"], "mission", e.what());
    }
    return spec;
  });
}

}  // namespace navtune::config
