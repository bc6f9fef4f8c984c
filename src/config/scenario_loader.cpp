#include "navtune/config/scenario_loader.hpp"

#include "navtune/sim/trajectory.hpp"
#include "yaml_reader.hpp"

#include <set>

namespace navtune::config {
namespace {

using sim::ScenarioSpec;

const Range kPositive = Range::positive();
const Range kNonNegative = Range::non_negative();
const Range kProbability = Range::probability();

void read_mission(const YamlReader& r, const YAML::Node& n, sim::MissionSpec& m) {
  const std::string p = "mission";
  r.expect_map(n, p, {"waypoints", "depth", "start_at_surface", "descent_rate", "speed", "max_acceleration", "max_yaw_rate",
                      "max_yaw_acceleration", "seabed_depth", "gravity"});
  const YAML::Node wps = n["waypoints"];
  if (!wps.IsDefined()) r.fail(n, "mission.waypoints", "missing; expected a list of [x, y] pairs");
  if (!wps.IsSequence() || wps.size() < 2)
    r.fail(wps, "mission.waypoints", "expected a list of at least two [x, y] pairs");
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const std::string key = "mission.waypoints[" + std::to_string(i) + "]";
    const YAML::Node w = wps[i];
    if (!w.IsSequence() || w.size() != 2) r.fail(w, key, "expected an [x, y] pair in metres");
    m.waypoints.push_back({r.as_double(w[0], key + ".x"), r.as_double(w[1], key + ".y")});
  }
  m.depth = r.require_double(n, p, "depth", kPositive);
  m.start_at_surface = r.get_bool(n, p, "start_at_surface", m.start_at_surface);
  m.descent_rate = r.get_double(n, p, "descent_rate", m.descent_rate, kPositive);
  m.speed = r.require_double(n, p, "speed", kPositive);
  m.max_acceleration = r.get_double(n, p, "max_acceleration", m.max_acceleration, kPositive);
  m.max_yaw_rate = r.get_double(n, p, "max_yaw_rate", m.max_yaw_rate, kPositive);
  m.max_yaw_acceleration = r.get_double(n, p, "max_yaw_acceleration", m.max_yaw_acceleration, kPositive);
  m.seabed_depth = r.get_double(n, p, "seabed_depth", m.seabed_depth, kPositive);
  m.gravity = r.get_double(n, p, "gravity", m.gravity, kPositive);
  if (m.seabed_depth <= m.depth) r.fail(n["seabed_depth"].IsDefined() ? n["seabed_depth"] : n, "mission.seabed_depth",
                                        "must be deeper than mission.depth");
}

void read_resurfacing(const YamlReader& r, const YAML::Node& n, sim::ResurfacingSpec& s) {
  const std::string p = "resurfacing";
  r.expect_map(n, p, {"mode", "period", "ascent_rate", "descent_rate", "dwell"});
  const std::string mode = r.get_string(n, p, "mode", "none");
  if (mode == "none") s.mode = sim::ResurfacingMode::None;
  else if (mode == "manoeuvre") s.mode = sim::ResurfacingMode::Manoeuvre;
  else if (mode == "periodic") s.mode = sim::ResurfacingMode::Periodic;
  else r.fail(n["mode"], "resurfacing.mode", "expected none, manoeuvre or periodic, found '" + mode + "'");
  if (s.mode != sim::ResurfacingMode::None) s.period = r.require_double(n, p, "period", kPositive);
  else s.period = r.get_double(n, p, "period", s.period, kPositive);
  s.ascent_rate = r.get_double(n, p, "ascent_rate", s.ascent_rate, kPositive);
  s.descent_rate = r.get_double(n, p, "descent_rate", s.descent_rate, kPositive);
  s.dwell = r.get_double(n, p, "dwell", s.dwell, kNonNegative);
}

void read_imu(const YamlReader& r, const YAML::Node& n, sim::ImuSpec& s) {
  const std::string p = "sensors.imu";
  r.expect_map(n, p, {"name", "rate", "noise_amplitude", "gyroscope_noise_density", "gyroscope_random_walk",
                      "gyroscope_bias_correlation_time", "gyroscope_turn_on_bias_sigma",
                      "accelerometer_noise_density", "accelerometer_random_walk",
                      "accelerometer_bias_correlation_time", "accelerometer_turn_on_bias_sigma",
                      "orientation_noise", "orientation_noise_model"});
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNonNegative);
  s.gyroscope_noise_density = r.get_double(n, p, "gyroscope_noise_density", s.gyroscope_noise_density, kNonNegative);
  s.gyroscope_random_walk = r.get_double(n, p, "gyroscope_random_walk", s.gyroscope_random_walk, kNonNegative);
  s.gyroscope_bias_correlation_time =
      r.get_double(n, p, "gyroscope_bias_correlation_time", s.gyroscope_bias_correlation_time, kPositive);
  s.gyroscope_turn_on_bias_sigma =
      r.get_double(n, p, "gyroscope_turn_on_bias_sigma", s.gyroscope_turn_on_bias_sigma, kNonNegative);
  s.accelerometer_noise_density =
      r.get_double(n, p, "accelerometer_noise_density", s.accelerometer_noise_density, kNonNegative);
  s.accelerometer_random_walk =
      r.get_double(n, p, "accelerometer_random_walk", s.accelerometer_random_walk, kNonNegative);
  s.accelerometer_bias_correlation_time =
      r.get_double(n, p, "accelerometer_bias_correlation_time", s.accelerometer_bias_correlation_time, kPositive);
  s.accelerometer_turn_on_bias_sigma =
      r.get_double(n, p, "accelerometer_turn_on_bias_sigma", s.accelerometer_turn_on_bias_sigma, kNonNegative);
  s.orientation_noise = r.get_double(n, p, "orientation_noise", s.orientation_noise, kNonNegative);
  if (n["orientation_noise_model"].IsDefined()) {
    const std::string model = r.get_string(n, p, "orientation_noise_model", "");
    if (model == "uuv") s.orientation_noise_uuv_quirk = true;
    else if (model == "intended") s.orientation_noise_uuv_quirk = false;
    else r.fail(n["orientation_noise_model"], p + ".orientation_noise_model", "expected uuv or intended, found '" + model + "'");
  }
}

void read_dvl(const YamlReader& r, const YAML::Node& n, sim::DvlSpec& s) {
  const std::string p = "sensors.dvl";
  r.expect_map(n, p, {"name", "rate", "noise_sigma", "noise_amplitude", "min_altitude", "max_altitude"});
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNonNegative);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNonNegative);
  s.min_altitude = r.get_double(n, p, "min_altitude", s.min_altitude, kNonNegative);
  s.max_altitude = r.get_double(n, p, "max_altitude", s.max_altitude, kPositive);
  if (s.max_altitude <= s.min_altitude) r.fail(n["max_altitude"].IsDefined() ? n["max_altitude"] : n, p + ".max_altitude", "must exceed min_altitude");
}

void read_depth(const YamlReader& r, const YAML::Node& n, sim::DepthSpec& s) {
  const std::string p = "sensors.depth";
  r.expect_map(n, p, {"name", "rate", "noise_sigma", "noise_amplitude", "standard_pressure", "kpa_per_meter"});
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNonNegative);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNonNegative);
  s.standard_pressure = r.get_double(n, p, "standard_pressure", s.standard_pressure, kNonNegative);
  s.kpa_per_meter = r.get_double(n, p, "kpa_per_meter", s.kpa_per_meter, kPositive);
}

void read_usbl(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::UsblSpec& s) {
  r.expect_map(n, p, {"name", "rate", "noise_sigma", "stuck_probability", "stuck_duration",
                      "outlier_probability", "outlier_sigma", "dropout_probability"});
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNonNegative);
  s.stuck_probability = r.get_double(n, p, "stuck_probability", s.stuck_probability, kProbability);
  s.stuck_duration = r.get_double(n, p, "stuck_duration", s.stuck_duration, kNonNegative);
  s.outlier_probability = r.get_double(n, p, "outlier_probability", s.outlier_probability, kProbability);
  s.outlier_sigma = r.get_double(n, p, "outlier_sigma", s.outlier_sigma, kNonNegative);
  s.dropout_probability = r.get_double(n, p, "dropout_probability", s.dropout_probability, kProbability);
}

void read_surface_fix(const YamlReader& r, const YAML::Node& n, sim::SurfaceFixSpec& s) {
  const std::string p = "sensors.surface_fix";
  r.expect_map(n, p, {"name", "rate", "noise_sigma", "depth_threshold"});
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNonNegative);
  s.depth_threshold = r.get_double(n, p, "depth_threshold", s.depth_threshold, kPositive);
}

// A sensor section is a mapping; `imu: {}` or `imu:` (null) enables the sensor with defaults.
YAML::Node section(const YAML::Node& n) { return n.IsNull() ? YAML::Node(YAML::NodeType::Map) : n; }

}  // namespace

ScenarioSpec load_scenario(const std::filesystem::path& file) {
  const YamlReader r(file);
  const YAML::Node& root = r.root();
  r.expect_map(root, "", {"name", "preset", "seed", "truth_rate", "mission", "resurfacing", "sensors"});
  ScenarioSpec spec;
  spec.name = r.get_string(root, "", "name", file.stem().string());
  spec.seed = r.get_uint(root, "", "seed", spec.seed);
  spec.truth_rate = r.get_double(root, "", "truth_rate", spec.truth_rate, kPositive);
  if (!root["mission"].IsDefined()) r.fail(root, "mission", "missing; expected the mission (waypoints, depth, speed)");
  read_mission(r, root["mission"], spec.mission);
  if (root["resurfacing"].IsDefined()) read_resurfacing(r, root["resurfacing"], spec.resurfacing);

  const YAML::Node sensors = root["sensors"];
  if (!sensors.IsDefined()) r.fail(root, "sensors", "missing; expected a mapping of sensors (imu, dvl, depth, usbl, surface_fix)");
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
  if (spec.imu) read_imu(r, section(sensors["imu"]), *spec.imu);
  if (spec.dvl) read_dvl(r, section(sensors["dvl"]), *spec.dvl);
  if (spec.depth) read_depth(r, section(sensors["depth"]), *spec.depth);
  if (spec.surface_fix) read_surface_fix(r, section(sensors["surface_fix"]), *spec.surface_fix);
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
    const bool safe = !name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos;
    if (!safe) r.fail(where, key, "a sensor name must be lower-case letters, digits, '_' or '-', found '" + name + "'");
    if (name == "truth" || name == "truth_events" || name == "manifest" || name == "estimate")
      r.fail(where, key, "'" + name + "' is reserved for the log's own files");
    if (!names.insert(name).second) r.fail(where, key, "duplicate sensor name '" + name + "'");
  };
  if (spec.imu) check_name(spec.imu->name, sensors["imu"], "sensors.imu.name");
  if (spec.dvl) check_name(spec.dvl->name, sensors["dvl"], "sensors.dvl.name");
  if (spec.depth) check_name(spec.depth->name, sensors["depth"], "sensors.depth.name");
  for (std::size_t i = 0; i < spec.usbls.size(); ++i) check_name(spec.usbls[i].name, sensors["usbl"], "sensors.usbl.name");
  if (spec.surface_fix) check_name(spec.surface_fix->name, sensors["surface_fix"], "sensors.surface_fix.name");
  if (spec.resurfacing.mode == sim::ResurfacingMode::Periodic && !spec.surface_fix)
    r.fail(root["resurfacing"], "resurfacing.mode", "periodic surface fixes need a sensors.surface_fix section");

  // A mission that cannot be flown is a configuration error too: report it against the mission.
  try {
    const sim::Trajectory probe(spec.mission, spec.resurfacing);
  } catch (const InvalidArgument& e) {
    r.fail(root["mission"], "mission", e.what());
  }
  return spec;
}

}  // namespace navtune::config
