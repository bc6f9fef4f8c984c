#include "navtune/config/import_mapping_loader.hpp"

#include "navtune/core/limits.hpp"
#include "yaml_reader.hpp"

#include <set>
#include <utility>

namespace navtune::config {
namespace {

using recording::GeodeticDatum;
using recording::MappingLocation;
using recording::SensorMapping;

constexpr std::size_t kMaxSensors = 1'000;

const std::vector<std::string> kSensorKeys = {
    "topic", "name", "type", "variances", "datum", "water_density", "surface_pressure", "pressure_unit", "gravity"};

// A pressure unit's size in pascals (psi: the avoirdupois pound-force per square inch).
const std::vector<std::pair<std::string, double>> kPressureUnits = {
    {"Pa", 1.0},   {"hPa", 100.0}, {"mbar", 100.0},           {"kPa", 1000.0},
    {"dbar", 1e4}, {"bar", 1e5},   {"psi", 6894.757293168361}};

MappingLocation location(const YAML::Node& node) {
  if (!node.IsDefined() || node.Mark().is_null()) return {};
  return {node.Mark().line + 1, node.Mark().column + 1};
}

// A log sensor's name is its file's name: plain, and not one of the log's own files.
void check_sensor_name(const YamlReader& r, const YAML::Node& node, const std::string& key, const std::string& name) {
  const bool plain = !name.empty() && name.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-") == std::string::npos;
  if (!plain)
    r.fail(node, key,
           "expected a plain name (letters, digits, '_' and '-': it names the file <name>.csv), found '" + name + "'");
  if (name == "truth" || name == "truth_events")
    r.fail(node, key, "'" + name + "' is the name of a log's own file (" + name + ".csv); choose another");
}

std::vector<double> read_variances(const YamlReader& r, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || (node.size() != 1 && node.size() != 6))
    r.fail(node, key,
           "expected a list of variances: 6 for a geometry_msgs/TwistStamped (vx vy vz wx wy wz), 1 for a "
           "sensor_msgs/FluidPressure (z, m^2)");
  std::vector<double> values;
  const double max = limits::kMaxNoise * limits::kMaxNoise;
  for (std::size_t i = 0; i < node.size(); ++i)
    values.push_back(r.as_double(node[i], key + "[" + std::to_string(i) + "]", Range::up_to(max)));
  return values;
}

std::optional<GeodeticDatum> read_datum(const YamlReader& r, const YAML::Node& node, const std::string& key) {
  if (node.IsScalar() && node.Scalar() == "first_fix") return std::nullopt;
  if (!node.IsMap())
    r.fail(node, key, "expected first_fix or {latitude: deg, longitude: deg, altitude: m above the WGS 84 ellipsoid}");
  r.expect_map(node, key, {"latitude", "longitude", "altitude"});
  GeodeticDatum datum;
  datum.latitude = r.require_double(node, key, "latitude", Range::within(-90.0, 90.0));
  datum.longitude = r.require_double(node, key, "longitude", Range::within(-180.0, 180.0));
  datum.altitude = r.require_double(node, key, "altitude", Range::within(-1e4, 1e5));
  return datum;
}

double read_pressure_unit(const YamlReader& r, const YAML::Node& map, const std::string& path) {
  const std::string unit = r.get_string(map, path, "pressure_unit", "Pa");
  for (const auto& [name, pascals] : kPressureUnits) {
    if (unit == name) return pascals;
  }
  std::string names;
  for (const auto& entry : kPressureUnits) names += (names.empty() ? "" : ", ") + entry.first;
  r.fail(map["pressure_unit"], YamlReader::join(path, "pressure_unit"),
         "expected one of " + names + ", found '" + unit + "'");
}

SensorMapping read_sensor(const YamlReader& r, const YAML::Node& n, const std::string& p) {
  r.expect_map(n, p, kSensorKeys);
  SensorMapping s;
  s.key_path = p;
  s.location = location(n);
  for (const auto& kv : n) s.written[kv.first.Scalar()] = location(kv.first);
  s.topic = r.get_string(n, p, "topic", "");
  if (s.topic.empty()) r.fail(n, p + ".topic", "missing; expected the recording's topic name");
  s.name = r.get_string(n, p, "name", "");
  if (!n["name"].IsDefined()) r.fail(n, p + ".name", "missing; expected the log sensor's name (its file <name>.csv)");
  check_sensor_name(r, n["name"], p + ".name", s.name);
  s.expected_type = r.get_string(n, p, "type", "");
  if (n["type"].IsDefined() && s.expected_type.find('/') == std::string::npos)
    r.fail(n["type"], p + ".type", "expected a message type such as sensor_msgs/Imu, found '" + s.expected_type + "'");
  if (n["variances"].IsDefined()) s.variances = read_variances(r, n["variances"], p + ".variances");
  if (n["datum"].IsDefined()) s.datum = read_datum(r, n["datum"], p + ".datum");
  s.water_density = r.get_double(n, p, "water_density", 0.0, Range::within(500.0, 2000.0));
  s.surface_pressure = r.get_double(n, p, "surface_pressure", 0.0);
  s.pascals_per_unit = read_pressure_unit(r, n, p);
  s.gravity = r.get_double(n, p, "gravity", s.gravity, Range::within(9.7, 9.9));
  return s;
}

}  // namespace

recording::ImportMapping load_import_mapping(const std::filesystem::path& file) {
  const YamlReader r(file);
  return r.guarded([&] {
    const YAML::Node& root = r.root();
    r.expect_map(root, "", {"scenario", "sensors", "transforms"});
    recording::ImportMapping mapping;
    mapping.file = file.string();
    mapping.scenario = r.get_string(root, "", "scenario", "");
    const YAML::Node sensors = root["sensors"];
    if (!sensors.IsDefined() || !sensors.IsSequence() || sensors.size() == 0)
      r.fail(sensors.IsDefined() ? sensors : root, "sensors", "expected a list of {topic, name, ...} entries");
    if (sensors.size() > kMaxSensors)
      r.fail(sensors, "sensors",
             "lists " + std::to_string(sensors.size()) + " sensors; at most " + std::to_string(kMaxSensors));
    std::map<std::string, std::string> names, topics;  // -> the key path that gave it first
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      const std::string p = "sensors[" + std::to_string(i) + "]";
      SensorMapping s = read_sensor(r, sensors[i], p);
      if (const auto [it, fresh] = names.emplace(s.name, p); !fresh)
        r.fail(sensors[i]["name"], p + ".name", "sensor name '" + s.name + "' is already used by " + it->second);
      if (const auto [it, fresh] = topics.emplace(s.topic, p); !fresh)
        r.fail(sensors[i]["topic"], p + ".topic", "topic '" + s.topic + "' is already mapped by " + it->second);
      mapping.sensors.push_back(std::move(s));
    }
    if (const YAML::Node t = root["transforms"]; t.IsDefined()) {
      const std::string topic = r.get_string(root, "", "transforms", "");
      if (topic.empty()) r.fail(t, "transforms", "expected a tf2_msgs/TFMessage topic (such as /tf_static), or none");
      if (topics.count(topic)) r.fail(t, "transforms", "topic '" + topic + "' is already mapped by " + topics[topic]);
      mapping.transforms_topic = topic == "none" ? "" : topic;
      mapping.transforms_location = location(t);
    }
    return mapping;
  });
}

}  // namespace navtune::config
