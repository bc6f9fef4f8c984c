#include "navtune/config/scenario_loader.hpp"

#include "navtune/core/limits.hpp"
#include "navtune/sim/scenario_limits.hpp"
#include "navtune/sim/trajectory.hpp"
#include "sensor_fields.hpp"
#include "yaml_reader.hpp"

#include <limits>
#include <set>

namespace navtune::config {
namespace {

using sim::ScenarioSpec;

const Range kCoordinate = Range::within(-limits::kMaxCoordinate, limits::kMaxCoordinate);
const Range kDepth = Range::positive_up_to(limits::kMaxDepth);
const Range kSpeed = Range::positive_up_to(limits::kMaxSpeed);
const Range kDuration = Range::positive_up_to(limits::kMaxDuration);
const Range kRate = Range::positive_up_to(limits::kMaxRate);

void read_mission(const YamlReader& r, const YAML::Node& n, sim::MissionSpec& m) {
  const std::string p = "mission";
  r.expect_map(n, p,
               {"waypoints", "depth", "start_at_surface", "descent_rate", "speed", "max_acceleration", "max_yaw_rate",
                "max_yaw_acceleration", "seabed_depth", "gravity"});
  const YAML::Node wps = n["waypoints"];
  if (!wps.IsDefined()) r.fail(n, "mission.waypoints", "missing; expected a list of [x, y] pairs");
  if (!wps.IsSequence() || wps.size() < 2)
    r.fail(wps, "mission.waypoints", "expected a list of at least two [x, y] pairs");
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const std::string key = "mission.waypoints[" + std::to_string(i) + "]";
    const YAML::Node w = wps[i];
    if (!w.IsSequence() || w.size() != 2) r.fail(w, key, "expected an [x, y] pair in metres");
    m.waypoints.push_back({r.as_double(w[0], key + ".x", kCoordinate), r.as_double(w[1], key + ".y", kCoordinate)});
  }
  m.depth = r.require_double(n, p, "depth", kDepth);
  m.start_at_surface = r.get_bool(n, p, "start_at_surface", m.start_at_surface);
  m.descent_rate = r.get_double(n, p, "descent_rate", m.descent_rate, kSpeed);
  m.speed = r.require_double(n, p, "speed", kSpeed);
  m.max_acceleration = r.get_double(n, p, "max_acceleration", m.max_acceleration, kSpeed);
  m.max_yaw_rate = r.get_double(n, p, "max_yaw_rate", m.max_yaw_rate, kSpeed);
  m.max_yaw_acceleration = r.get_double(n, p, "max_yaw_acceleration", m.max_yaw_acceleration, kSpeed);
  m.seabed_depth = r.get_double(n, p, "seabed_depth", m.seabed_depth, kDepth);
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
