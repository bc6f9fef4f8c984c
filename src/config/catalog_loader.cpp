#include "navtune/config/catalog_loader.hpp"

#include "sensor_fields.hpp"
#include "yaml_reader.hpp"

#include <charconv>
#include <cmath>
#include <map>

namespace navtune::config {
namespace {

using selection::SensorKind;
using selection::SensorOption;

const Range kPositive = Range::positive();
const Range kNonNegative = Range::non_negative();

std::string index_path(const std::string& kind, std::size_t i) { return kind + "[" + std::to_string(i) + "]"; }

bool is_number(const std::string& text) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto res = std::from_chars(first, last, v);
  return !text.empty() && res.ec == std::errc() && res.ptr == last;
}

std::string require_string(const YamlReader& r, const YAML::Node& map, const std::string& path, const char* key,
                           const std::string& what) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) r.fail(map, YamlReader::join(path, key), "missing; expected " + what);
  const std::string s = r.get_string(map, path, key, "");
  if (s.empty()) r.fail(n, YamlReader::join(path, key), "expected " + what + ", found an empty string");
  return s;
}

bool require_bool(const YamlReader& r, const YAML::Node& map, const std::string& path, const char* key) {
  if (!map[key].IsDefined()) r.fail(map, YamlReader::join(path, key), "missing; expected true or false");
  return r.get_bool(map, path, key, false);
}

// {amount, source, verified} or {source, verified}: where a number comes from.
void read_price(const YamlReader& r, const YAML::Node& n, const std::string& path, selection::Price& price) {
  if (!n.IsDefined()) r.fail(n, path, "missing; expected {amount, source, verified}");
  r.expect_map(n, path, {"amount", "source", "verified"});
  price.amount = r.require_double(n, path, "amount", kNonNegative);
  price.source = require_string(r, n, path, "source", "a URL or document, or 'estimate: ...'");
  price.verified = require_bool(r, n, path, "verified");
}

void read_accuracy(const YamlReader& r, const YAML::Node& n, const std::string& path, SensorOption& o) {
  r.expect_map(n, path, {"source", "verified"});
  o.accuracy_source = require_string(r, n, path, "source", "where the noise parameters come from");
  o.accuracy_verified = require_bool(r, n, path, "verified");
}

// The catalog's stricter rules on top of the scenario's ranges: a device has some noise.
void require_positive(const YamlReader& r, const YAML::Node& model, const std::string& path, const char* key,
                      double value) {
  if (!(value > 0.0)) {
    const YAML::Node n = model[key];
    r.fail(n.IsDefined() ? n : model, YamlReader::join(path, key),
           "expected a number > 0 (a catalog device has noise), found " + (n.IsDefined() ? n.Scalar() : "0"));
  }
}

void require_amplitude(const YamlReader& r, const YAML::Node& model, const std::string& path, double spec_default) {
  if (!model["noise_amplitude"].IsDefined())
    r.fail(model, YamlReader::join(path, "noise_amplitude"),
           "missing; give it explicitly (usually 1: the catalog's sigmas are physical values; the simulator's default "
           "is " +
               std::to_string(static_cast<int>(spec_default)) + ")");
}

void read_model(const YamlReader& r, const YAML::Node& n, const std::string& path, SensorOption& o) {
  if (!n.IsDefined()) r.fail(n, path, "missing; expected the simulation parameters of this option (a mapping)");
  if (!n.IsMap()) r.expect_map(n, path, std::vector<std::string>{});  // reports "expected a mapping"
  switch (o.kind) {
    case SensorKind::Imu: {
      sim::ImuSpec s;
      require_amplitude(r, n, path, s.noise_amplitude);
      read_imu(r, n, path, s, Naming::Fixed);
      require_positive(r, n, path, "noise_amplitude", s.noise_amplitude);
      require_positive(r, n, path, "gyroscope_noise_density", s.gyroscope_noise_density);
      require_positive(r, n, path, "accelerometer_noise_density", s.accelerometer_noise_density);
      require_positive(r, n, path, "orientation_noise", s.orientation_noise);
      o.imu = s;
      break;
    }
    case SensorKind::Dvl: {
      sim::DvlSpec s;
      require_amplitude(r, n, path, s.noise_amplitude);
      read_dvl(r, n, path, s, Naming::Fixed);
      require_positive(r, n, path, "noise_amplitude", s.noise_amplitude);
      require_positive(r, n, path, "noise_sigma", s.noise_sigma);
      o.dvl = s;
      break;
    }
    case SensorKind::Usbl: {
      sim::UsblSpec s;
      read_usbl(r, n, path, s, Naming::Fixed);
      require_positive(r, n, path, "noise_sigma", s.noise_sigma);
      o.usbl = s;
      break;
    }
    case SensorKind::Depth: {
      sim::DepthSpec s;
      require_amplitude(r, n, path, s.noise_amplitude);
      read_depth(r, n, path, s, Naming::Fixed);
      require_positive(r, n, path, "noise_amplitude", s.noise_amplitude);
      require_positive(r, n, path, "noise_sigma", s.noise_sigma);
      o.depth = s;
      break;
    }
    case SensorKind::SurfaceFix: {
      sim::SurfaceFixSpec s;
      read_surface_fix(r, n, path, s, Naming::Fixed);
      require_positive(r, n, path, "noise_sigma", s.noise_sigma);
      o.surface_fix = s;
      break;
    }
  }
}

void read_surface_method(const YamlReader& r, const YAML::Node& n, const std::string& path, SensorOption& o) {
  const YAML::Node m = n["method"];
  if (!m.IsDefined()) r.fail(n, path + ".method", "missing; expected vehicle_gps or drone_camera");
  const std::string method = r.get_string(n, path, "method", "");
  if (method == "vehicle_gps")
    o.surface_method = selection::SurfaceFixMethod::VehicleGps;
  else if (method == "drone_camera")
    o.surface_method = selection::SurfaceFixMethod::DroneCamera;
  else
    r.fail(m, path + ".method", "expected vehicle_gps or drone_camera, found '" + method + "'");
  const bool gps = o.surface_method == selection::SurfaceFixMethod::VehicleGps;
  o.time_lost_per_fix = gps ? -1.0 : 0.0;
  if (const YAML::Node t = n["time_lost_per_fix"]; t.IsDefined()) {
    const std::string key = path + ".time_lost_per_fix";
    const std::string text = t.IsScalar() ? t.Scalar() : "";
    if (text == "auto") {
      if (!gps)
        r.fail(t, key,
               "'auto' (from the resurfacing manoeuvre) applies to vehicle_gps only; expected a number >= 0 (s)");
      o.time_lost_per_fix = -1.0;
    } else if (is_number(text)) {
      o.time_lost_per_fix = r.as_double(t, key, kNonNegative);
    } else {
      r.fail(t, key,
             std::string("expected ") + (gps ? "auto or " : "") + "a number >= 0 (s), found " +
                 (t.IsScalar() ? "'" + text + "'" : std::string("a non-scalar")));
    }
  }
}

SensorOption read_option(const YamlReader& r, const YAML::Node& n, SensorKind kind, const std::string& path) {
  SensorOption o;
  o.kind = kind;
  if (!n.IsMap()) r.expect_map(n, path, std::vector<std::string>{});
  const YAML::Node id = n["id"];
  if (!id.IsDefined())
    r.fail(n, path + ".id", "missing; expected an id (lower-case letters, digits, '_' or '-'), or none");
  o.id = r.get_string(n, path, "id", "");
  if (o.id.empty() || o.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
    r.fail(
        id, path + ".id",
        "an id must be lower-case letters, digits, '_' or '-' (it names suites and directories), found '" + o.id + "'");
  if (o.id == "none") {
    r.expect_map(n, path, {"id"});  // "no sensor": nothing else to say
    o.none = true;
    o.label = "none";
    o.grade = 0;
    o.time_lost_per_fix = 0.0;
    return o;
  }
  std::vector<std::string> keys = {"id", "label", "grade", "price", "accuracy", "cost_per_hour", "model"};
  if (kind == SensorKind::SurfaceFix) {
    keys.push_back("method");
    keys.push_back("time_lost_per_fix");
  }
  r.expect_map(n, path, keys);
  o.label = r.get_string(n, path, "label", o.id);
  const YAML::Node g = n["grade"];
  if (!g.IsDefined())
    r.fail(n, path + ".grade", "missing; expected an integer >= 1 (the rank within the kind, higher = better)");
  const double grade = r.as_double(g, path + ".grade", Range{1.0, 1e6});
  if (grade != std::floor(grade)) r.fail(g, path + ".grade", "expected an integer >= 1, found " + g.Scalar());
  o.grade = static_cast<int>(grade);
  read_price(r, n["price"], path + ".price", o.price);
  if (!n["accuracy"].IsDefined()) r.fail(n, path + ".accuracy", "missing; expected {source, verified}");
  read_accuracy(r, n["accuracy"], path + ".accuracy", o);
  o.cost_per_hour = r.get_double(n, path, "cost_per_hour", 0.0, kNonNegative);
  if (kind == SensorKind::SurfaceFix) read_surface_method(r, n, path, o);
  read_model(r, n["model"], path + ".model", o);
  return o;
}

}  // namespace

selection::Catalog load_catalog(const std::filesystem::path& file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    const YAML::Node& root = r.root();
    r.expect_map(root, "", {"currency", "operations", "imu", "dvl", "usbl", "depth", "surface_fix"});
    selection::Catalog c;
    c.file = file;
    c.currency = r.get_string(root, "", "currency", c.currency);
    if (c.currency.empty()) r.fail(root["currency"], "currency", "expected a currency code such as USD or EUR");
    if (const YAML::Node ops = root["operations"]; ops.IsDefined()) {
      r.expect_map(ops, "operations", {"cost_per_hour", "planned_hours", "source"});
      c.operations.cost_per_hour = r.require_double(ops, "operations", "cost_per_hour", kNonNegative);
      c.operations.planned_hours = r.require_double(ops, "operations", "planned_hours", kNonNegative);
      c.operations.source =
          require_string(r, ops, "operations", "source", "where cost_per_hour comes from, or 'estimate: ...'");
    }
    for (std::size_t k = 0; k < selection::kKindCount; ++k) {
      const auto kind = static_cast<SensorKind>(k);
      const std::string name = selection::kind_name(kind);
      const YAML::Node list = root[name];
      if (!list.IsDefined()) r.fail(root, name, "missing; expected a list of options (one may be {id: none})");
      if (!list.IsSequence() || list.size() == 0) r.fail(list, name, "expected a non-empty list of options");
      std::map<std::string, std::size_t> seen;
      bool device = false;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string path = index_path(name, i);
        SensorOption o = read_option(r, list[i], kind, path);
        if (const auto it = seen.find(o.id); it != seen.end())
          r.fail(list[i]["id"], path + ".id",
                 o.none ? "'none' may appear only once per kind (first at " + index_path(name, it->second) + ")"
                        : "duplicate id '" + o.id + "' (first at " + index_path(name, it->second) + ")");
        seen.emplace(o.id, i);
        device = device || !o.none;
        c.options.push_back(std::move(o));
      }
      if (kind == SensorKind::Depth && !device)
        r.fail(list, name, "expected at least one depth sensor besides none: every suite has one");
    }
    return c;
  });
}

}  // namespace navtune::config
