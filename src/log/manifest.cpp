#include "manifest.hpp"

#include "csv.hpp"
#include "navtune/core/error.hpp"
#include "navtune/log/yaml_document.hpp"
#include "navtune/log/yaml_text.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace navtune::log::detail {
namespace {

// ---------------------------------------------------------------------------------------------
// Writing

void append_number_list(std::string& out, const std::vector<double>& values) {
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    append_number(out, values[i]);
  }
  out += ']';
}

// ---------------------------------------------------------------------------------------------
// Reading

int line_of(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;  // yaml-cpp counts lines from 0
}

std::string join(const std::vector<std::string_view>& words) {
  std::string text;
  for (auto word : words) {
    if (!text.empty()) text += ", ";
    text += word;
  }
  return text;
}

const char* type_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

struct Entry {
  YAML::Node key;
  YAML::Node value;
};

class ManifestReader {
 public:
  ManifestReader(const std::string& file, const std::filesystem::path& dir) : file_(file), dir_(dir) {}

  ParsedManifest read(const std::string& text) {
    YAML::Node root;
    try {
      root = load_yaml_document(text);  // duplicate keys, non-name keys, depth: refused there
    } catch (const YamlError& error) {
      throw DataError(file_, error.line(),
                      error.key().empty() ? error.problem() : "'" + error.key() + "': " + error.problem());
    }
    if (!root.IsDefined() || root.IsNull()) {
      throw DataError(file_, 1, "empty manifest; expected at least 'format' and 'sensors'");
    }
    if (!root.IsMap()) {
      fail(root, "", std::string("expected a mapping of keys at the top level, found ") + type_name(root));
    }
    try {
      return read_root(root);
    } catch (const YAML::Exception& error) {  // should not happen after the checks; be safe
      throw DataError(file_, error.mark.is_null() ? 0 : error.mark.line + 1, "invalid manifest: " + error.msg);
    }
  }

 private:
  using Entries = std::map<std::string, Entry>;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& context, const std::string& problem) const {
    throw DataError(file_, line_of(at), context.empty() ? problem : context + ": " + problem);
  }

  static std::string key_context(const std::string& context, std::string_view key) {
    std::string quoted = "'" + std::string(key) + "'";
    return context.empty() ? quoted : context + ": " + quoted;
  }

  /// All keys of a mapping; unknown keys are errors (load_yaml_document has already refused
  /// duplicate and non-scalar keys).
  Entries collect(const YAML::Node& map, const std::string& context,
                  const std::vector<std::string_view>& allowed) const {
    Entries entries;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      const std::string& name = key.Scalar();
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), std::string_view(name)) == allowed.end()) {
        fail(key, context, "unknown key '" + name + "' (allowed keys: " + join(allowed) + ")");
      }
      entries.emplace(name, Entry{key, it->second});
    }
    return entries;
  }

  static const Entry* find(const Entries& entries, std::string_view key) {
    const auto it = entries.find(std::string(key));
    return it == entries.end() ? nullptr : &it->second;
  }

  const Entry& require(const Entries& entries, std::string_view key, const YAML::Node& map,
                       const std::string& context) const {
    const Entry* entry = find(entries, key);
    if (!entry) fail(map, context, "missing required key '" + std::string(key) + "'");
    return *entry;
  }

  std::string as_string(const Entry& entry, const std::string& context) const {
    if (!entry.value.IsScalar()) {
      fail(entry.value, key_context(context, entry.key.Scalar()),
           std::string("expected a string, found ") + type_name(entry.value));
    }
    return entry.value.Scalar();
  }

  double as_number(const YAML::Node& value, const std::string& where) const {
    if (!value.IsScalar()) {
      fail(value, where, std::string("expected a number, found ") + type_name(value));
    }
    double number = 0.0;
    const NumberProblem problem = parse_finite_double(value.Scalar(), number);
    if (problem != NumberProblem::None) fail(value, where, describe(problem, value.Scalar()));
    return number;
  }

  std::vector<double> as_number_list(const Entry& entry, const std::string& context) const {
    const std::string where = key_context(context, entry.key.Scalar());
    if (!entry.value.IsSequence()) {
      fail(entry.value, where, std::string("expected a list of numbers, found ") + type_name(entry.value));
    }
    std::vector<double> numbers;
    numbers.reserve(entry.value.size());
    for (std::size_t i = 0; i < entry.value.size(); ++i) {
      numbers.push_back(as_number(entry.value[i], where + " element " + std::to_string(i + 1)));
    }
    return numbers;
  }

  std::string as_relative_file(const Entry& entry, const std::string& context) const {
    std::string file = as_string(entry, context);
    if (!is_safe_relative_file(file)) {
      fail(entry.value, key_context(context, entry.key.Scalar()),
           "'" + file + "' must be a relative path inside the log directory (no '..')");
    }
    return file;
  }

  void require_exists(const std::string& file, const YAML::Node& at, const std::string& context) const {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(dir_ / file, ec);
    if (!std::filesystem::exists(status)) fail(at, context, "file '" + file + "' does not exist in " + dir_.string());
    if (!std::filesystem::is_regular_file(status))
      fail(at, context,
           "file '" + file + "' in " + dir_.string() + " is " +
               (std::filesystem::is_fifo(status) ? "a FIFO" : "not a regular file") + "; expected a regular file");
  }

  /// Every file a log uses must be distinct, or one would silently shadow another.
  void claim_file(const std::string& file, const std::string& owner, const YAML::Node& at, const std::string& context) {
    const std::string normal = std::filesystem::path(file).lexically_normal().string();
    const auto [previous, inserted] = claimed_files_.emplace(normal, owner);
    if (!inserted) {
      fail(at, context, "file '" + file + "' is already used by " + previous->second);
    }
  }

  ParsedManifest read_root(const YAML::Node& root) {
    const Entries entries = collect(root, "",
                                    {"format", "scenario", "seed", "navtune_version", "duration", "mission", "truth",
                                     "events", "sensors", "transforms"});
    ParsedManifest parsed;
    Manifest& manifest = parsed.manifest;

    const Entry& format = require(entries, "format", root, "");
    manifest.format = as_string(format, "");
    if (manifest.format != kLogFormat) {
      fail(format.value, "'format'",
           "unsupported format '" + manifest.format + "' (expected " + std::string(kLogFormat) + ")");
    }
    if (const Entry* e = find(entries, "scenario")) manifest.scenario = as_string(*e, "");
    if (const Entry* e = find(entries, "navtune_version")) {
      manifest.navtune_version = as_string(*e, "");
    }
    if (const Entry* e = find(entries, "seed")) manifest.seed = read_seed(*e);
    if (const Entry* e = find(entries, "duration")) {
      manifest.duration = as_number(e->value, "'duration'");
      if (manifest.duration < 0.0) fail(e->value, "'duration'", "must not be negative");
    }
    if (const Entry* e = find(entries, "mission")) manifest.mission = read_mission(*e);

    claim_file(std::string(kManifestFile), "the manifest", root, "");
    read_optional_file(entries, root, "truth", kTruthFile, parsed.truth_file, parsed.truth_required);
    read_optional_file(entries, root, "events", kEventsFile, parsed.events_file, parsed.events_required);

    const Entry& sensors = require(entries, "sensors", root, "");
    if (!sensors.value.IsSequence()) {
      fail(sensors.value, "'sensors'", std::string("expected a list of sensors, found ") + type_name(sensors.value));
    }
    std::map<std::string, int> name_lines;
    for (std::size_t i = 0; i < sensors.value.size(); ++i) {
      manifest.sensors.push_back(read_sensor(sensors.value[i], i, name_lines));
    }
    if (const Entry* e = find(entries, "transforms")) manifest.transforms = read_transforms(*e);
    return parsed;
  }

  // `truth:` / `events:` name a file that must exist; without the key the default name is
  // read if present (real recorded data usually has neither).
  void read_optional_file(const Entries& entries, const YAML::Node& root, std::string_view key,
                          std::string_view default_file, std::string& file, bool& required) {
    const std::string where = key_context("", key);
    const Entry* entry = find(entries, key);
    file = entry ? as_relative_file(*entry, "") : std::string(default_file);
    required = entry != nullptr;
    const YAML::Node& at = entry ? entry->value : root;
    claim_file(file, "'" + std::string(key) + "'", at, where);
    if (required) require_exists(file, at, where);
  }

  std::uint64_t read_seed(const Entry& entry) const {
    const std::string text = as_string(entry, "");
    std::uint64_t seed = 0;
    const char* end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, seed);
    if (text.empty() || result.ec != std::errc() || result.ptr != end) {
      fail(entry.value, "'seed'", "expected a non-negative integer, found '" + text + "'");
    }
    return seed;
  }

  std::vector<FrameTransform> read_transforms(const Entry& entry) const {
    std::vector<FrameTransform> transforms;
    if (entry.value.IsNull()) return transforms;
    if (!entry.value.IsSequence())
      fail(entry.value, "'transforms'", std::string("expected a list of transforms, found ") + type_name(entry.value));
    for (std::size_t i = 0; i < entry.value.size(); ++i) {
      const YAML::Node node = entry.value[i];
      const std::string context = "transform " + std::to_string(i + 1);
      if (!node.IsMap())
        fail(node, context,
             std::string("expected a mapping (parent, child, translation, rotation), found ") + type_name(node));
      const Entries keys = collect(node, context, {"parent", "child", "translation", "rotation"});
      FrameTransform t;
      t.parent = as_string(require(keys, "parent", node, context), context);
      t.child = as_string(require(keys, "child", node, context), context);
      if (t.parent.empty() || t.child.empty() || t.parent == t.child)
        fail(node, context, "parent and child must be two different, non-empty frame names");
      const Entry& translation = require(keys, "translation", node, context);
      const std::vector<double> xyz = as_number_list(translation, context);
      if (xyz.size() != 3) fail(translation.value, key_context(context, "translation"), "expected [x, y, z] in m");
      const Entry& rotation = require(keys, "rotation", node, context);
      const std::vector<double> q = as_number_list(rotation, context);
      double norm2 = 0.0;
      for (double v : q) norm2 += v * v;
      if (q.size() != 4 || std::fabs(std::sqrt(norm2) - 1.0) > 1e-6)
        fail(rotation.value, key_context(context, "rotation"), "expected a unit quaternion [x, y, z, w]");
      std::copy(xyz.begin(), xyz.end(), t.translation.begin());
      std::copy(q.begin(), q.end(), t.rotation.begin());
      transforms.push_back(std::move(t));
    }
    // One parent a frame, no loop: reported at the transform that breaks the tree.
    if (const auto conflict = first_frame_tree_conflict(transforms)) {
      const FrameTransform& t = transforms[conflict->index];
      const std::string context = "transform " + std::to_string(conflict->index + 1);
      if (conflict->fault == FrameTreeFault::loop)
        fail(entry.value[conflict->index], context,
             "the transform " + t.parent + " <- " + t.child + " closes a loop of frames");
      const auto first = std::find_if(transforms.begin(), transforms.end(),
                                      [&](const FrameTransform& f) { return f.child == t.child; });
      fail(entry.value[conflict->index], context,
           "frame '" + t.child + "' already has the parent '" + first->parent + "'; a frame has one parent");
    }
    return transforms;
  }

  bool as_bool(const Entry& entry, const std::string& context) const {
    const std::string text = as_string(entry, context);
    if (text == "true") return true;
    if (text == "false") return false;
    fail(entry.value, key_context(context, entry.key.Scalar()), "expected true or false, found '" + text + "'");
  }

  std::map<std::string, std::string> read_mission(const Entry& entry) const {
    std::map<std::string, std::string> mission;
    if (entry.value.IsNull()) return mission;
    if (!entry.value.IsMap()) {
      fail(entry.value, "'mission'",
           std::string("expected a mapping of names to values, found ") + type_name(entry.value));
    }
    for (const auto& [name, item] : collect(entry.value, "'mission'", {})) {
      mission.emplace(name, as_string(item, "'mission'"));
    }
    return mission;
  }

  SensorInfo read_sensor(const YAML::Node& node, std::size_t index, std::map<std::string, int>& name_lines) {
    std::string context = "sensor " + std::to_string(index + 1);
    if (!node.IsMap()) {
      fail(node, context, std::string("expected a mapping (name, kind, ...), found ") + type_name(node));
    }
    // Name the sensor in messages as early as possible, even before its keys are checked.
    if (const YAML::Node name = node["name"]; name.IsDefined() && name.IsScalar()) {
      context = "sensor '" + name.Scalar() + "'";
    }
    const Entries entries = collect(node, context,
                                    {"name", "kind", "file", "rate", "frame", "child_frame", "covariance",
                                     "receive_time", "columns", "noise_std", "reported_std", "parameters"});
    SensorInfo info;

    const Entry& name = require(entries, "name", node, context);
    info.name = as_string(name, context);
    if (info.name.empty()) fail(name.value, key_context(context, "name"), "must not be empty");
    const auto [previous, inserted] = name_lines.emplace(info.name, line_of(name.value));
    if (!inserted) {
      fail(
          name.value, key_context(context, "name"),
          "duplicate sensor name '" + info.name + "' (first defined on line " + std::to_string(previous->second) + ")");
    }

    const Entry& kind = require(entries, "kind", node, context);
    const std::string kind_text = as_string(kind, context);
    const auto parsed_kind = sensor_kind_from_string(kind_text);
    if (!parsed_kind) {
      fail(kind.value, key_context(context, "kind"),
           "unknown sensor kind '" + kind_text + "' (expected one of " + sensor_kind_names() + ")");
    }
    info.kind = *parsed_kind;
    const auto& columns = columns_for(info.kind);
    if (const Entry* e = find(entries, "covariance")) {
      const std::string text = as_string(*e, context);
      if (text != "per_sample")
        fail(e->value, key_context(context, "covariance"),
             "expected 'per_sample' (the file carries each sample's covariance), found '" + text + "'");
      info.per_sample_covariance = true;
    }
    if (const Entry* e = find(entries, "receive_time")) info.receive_times = as_bool(*e, context);

    if (const Entry* e = find(entries, "file")) {
      info.file = as_relative_file(*e, context);
    } else {
      info.file = info.name + ".csv";
      if (!is_safe_relative_file(info.file)) {
        fail(name.value, key_context(context, "name"), "cannot be used as a file name; give 'file' explicitly");
      }
    }
    // Without a 'file' key the file comes from the name: point at the sensor entry instead.
    const Entry* file_entry = find(entries, "file");
    const YAML::Node& file_at = file_entry ? file_entry->value : node;
    const std::string file_context = file_entry ? key_context(context, "file") : context;
    claim_file(info.file, "sensor '" + info.name + "'", file_at, file_context);
    require_exists(info.file, file_at, file_context);

    if (const Entry* e = find(entries, "rate")) {
      info.rate_hz = as_number(e->value, key_context(context, "rate"));
      if (!(info.rate_hz > 0.0)) {
        fail(e->value, key_context(context, "rate"), "must be > 0 Hz, found " + e->value.Scalar());
      }
    }
    if (const Entry* e = find(entries, "frame")) info.frame = as_string(*e, context);
    if (const Entry* e = find(entries, "child_frame")) info.child_frame = as_string(*e, context);

    if (const Entry* e = find(entries, "columns")) check_columns(*e, table_columns(info), context);
    for (auto [key, target] :
         {std::pair{"noise_std", &info.noise_std}, std::pair{"reported_std", &info.reported_std}}) {
      const Entry* e = find(entries, key);
      if (!e) continue;
      *target = as_number_list(*e, context);
      if (target->size() != columns.size()) {
        fail(e->value, key_context(context, key),
             "has " + std::to_string(target->size()) + " values but kind '" + kind_text + "' has " +
                 std::to_string(columns.size()) + " columns (" + join_columns(columns) + ")");
      }
      for (double value : *target) {
        if (value < 0.0) fail(e->value, key_context(context, key), "values must not be negative");
      }
    }
    if (const Entry* e = find(entries, "parameters")) {
      info.parameters = read_parameters(*e, key_context(context, "parameters"));
    }
    return info;
  }

  static std::string join_columns(const std::vector<std::string>& columns) {
    std::string text;
    for (const auto& column : columns) {
      if (!text.empty()) text += ", ";
      text += column;
    }
    return text;
  }

  // `columns` is informative (the CSV header is authoritative) but must not contradict the kind.
  void check_columns(const Entry& entry, const std::vector<std::string>& expected, const std::string& context) const {
    const std::string where = key_context(context, "columns");
    bool matches = entry.value.IsSequence() && entry.value.size() == expected.size();
    for (std::size_t i = 0; matches && i < expected.size(); ++i) {
      matches = entry.value[i].IsScalar() && entry.value[i].Scalar() == expected[i];
    }
    if (!matches) fail(entry.value, where, "must be [" + join_columns(expected) + "] for this kind");
  }

  std::map<std::string, double> read_parameters(const Entry& entry, const std::string& where) const {
    std::map<std::string, double> parameters;
    if (entry.value.IsNull()) return parameters;
    if (!entry.value.IsMap()) {
      fail(entry.value, where, std::string("expected a mapping of names to numbers, found ") + type_name(entry.value));
    }
    for (const auto& [name, item] : collect(entry.value, where, {})) {
      parameters.emplace(name, as_number(item.value, where + ": '" + name + "'"));
    }
    return parameters;
  }

  const std::string& file_;
  const std::filesystem::path& dir_;
  std::map<std::string, std::string> claimed_files_;
};

}  // namespace

bool is_safe_relative_file(std::string_view file) {
  if (file.empty() || file.back() == '/' || file.find('\0') != std::string_view::npos) {
    return false;
  }
  const std::filesystem::path path(file);
  if (path.is_absolute() || path.has_root_path()) return false;
  for (const auto& part : path) {
    if (part == "..") return false;
  }
  const auto normal = path.lexically_normal();
  return !normal.empty() && normal != ".";
}

std::string format_manifest(const Manifest& manifest, std::string_view navtune_version,
                            const std::optional<std::string>& truth_file,
                            const std::optional<std::string>& events_file) {
  std::string out;
  out.reserve(1024 + manifest.sensors.size() * 512);
  const auto line = [&out](std::string_view indent, std::string_view key) -> std::string& {
    out += indent;
    out += key;
    out += ": ";
    return out;
  };

  line("", "format") += yaml_scalar(kLogFormat) + "\n";
  line("", "scenario") += yaml_scalar(manifest.scenario) + "\n";
  if (manifest.seed) {
    append_number(line("", "seed"), *manifest.seed);
    out += '\n';
  }
  line("", "navtune_version") += yaml_scalar(navtune_version) + "\n";
  append_number(line("", "duration"), manifest.duration);
  out += '\n';
  if (truth_file) line("", "truth") += yaml_scalar(*truth_file) + "\n";
  if (events_file) line("", "events") += yaml_scalar(*events_file) + "\n";

  if (!manifest.mission.empty()) {
    out += "mission:\n";
    for (const auto& [key, value] : manifest.mission) {
      // Mission facts are strings by contract: always quoted so "3" stays "3" everywhere.
      line("  ", yaml_scalar(key));
      out += yaml_quoted(value);
      out += '\n';
    }
  }

  out += manifest.sensors.empty() ? "sensors: []\n" : "sensors:\n";
  for (const auto& sensor : manifest.sensors) {
    line("  - ", "name") += yaml_scalar(sensor.name) + "\n";
    line("    ", "kind") += std::string(to_string(sensor.kind)) + "\n";
    line("    ", "file") += yaml_scalar(sensor.file.empty() ? sensor.name + ".csv" : sensor.file) + "\n";
    if (sensor.rate_hz > 0.0) {
      append_number(line("    ", "rate"), sensor.rate_hz);
      out += '\n';
    }
    if (!sensor.frame.empty()) line("    ", "frame") += yaml_scalar(sensor.frame) + "\n";
    if (!sensor.child_frame.empty()) line("    ", "child_frame") += yaml_scalar(sensor.child_frame) + "\n";
    if (sensor.per_sample_covariance) line("    ", "covariance") += "per_sample\n";
    if (sensor.receive_times) line("    ", "receive_time") += "true\n";
    line("    ", "columns") += '[';
    const auto columns = table_columns(sensor);
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i > 0) out += ", ";
      out += columns[i];
    }
    out += "]\n";
    if (!sensor.noise_std.empty()) {
      append_number_list(line("    ", "noise_std"), sensor.noise_std);
      out += '\n';
    }
    if (!sensor.reported_std.empty()) {
      append_number_list(line("    ", "reported_std"), sensor.reported_std);
      out += '\n';
    }
    if (!sensor.parameters.empty()) {
      out += "    parameters:\n";
      for (const auto& [key, value] : sensor.parameters) {
        append_number(line("      ", yaml_scalar(key)), value);
        out += '\n';
      }
    }
  }
  if (!manifest.transforms.empty()) {
    out += "transforms:\n";
    for (const FrameTransform& t : manifest.transforms) {
      line("  - ", "parent") += yaml_scalar(t.parent) + "\n";
      line("    ", "child") += yaml_scalar(t.child) + "\n";
      append_number_list(line("    ", "translation"), {t.translation.begin(), t.translation.end()});
      out += '\n';
      append_number_list(line("    ", "rotation"), {t.rotation.begin(), t.rotation.end()});
      out += '\n';
    }
  }
  return out;
}

ParsedManifest parse_manifest(const std::string& text, const std::string& file, const std::filesystem::path& dir) {
  return ManifestReader(file, dir).read(text);
}

}  // namespace navtune::log::detail
