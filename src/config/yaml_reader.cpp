#include "yaml_reader.hpp"

#include "navtune/core/limits.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/log/yaml_document.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

namespace navtune::config {
namespace {

std::string node_type(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "an undefined value";
  }
}

}  // namespace

std::string Range::describe() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi)
    return std::string("a number in ") + (min_exclusive ? "(" : "[") + shortest(min) + ", " + shortest(max) +
           (max_exclusive ? ")" : "]");
  if (lo) return std::string("a number ") + (min_exclusive ? "> " : ">= ") + shortest(min);
  if (hi) return std::string("a number ") + (max_exclusive ? "< " : "<= ") + shortest(max);
  return "a number";
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_exclusive ? !(v > min) : !(v >= min)) return false;
  if (max_exclusive ? !(v < max) : !(v <= max)) return false;
  return true;
}

YamlReader::YamlReader(const std::filesystem::path& file) : file_(file.string()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw ConfigError(file_, 0, 0, "", "cannot open the file (it does not exist or is not a regular file)");
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > limits::kMaxYamlBytes)
    throw ConfigError(file_, 0, 0, "",
                      "the file has " + std::to_string(size) + " bytes; a configuration has at most " +
                          std::to_string(limits::kMaxYamlBytes));
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf()) || in.bad()) throw ConfigError(file_, 0, 0, "", "cannot read the file");
  parse(text.str());
}

YamlReader::YamlReader(const std::string& text, const std::string& file) : file_(file) {
  if (text.size() > limits::kMaxYamlBytes)
    throw ConfigError(file_, 0, 0, "",
                      "a configuration has at most " + std::to_string(limits::kMaxYamlBytes) + " bytes");
  parse(text);
}

void YamlReader::parse(const std::string& text) {
  try {
    root_ = log::load_yaml_document(text);
  } catch (const log::YamlError& e) {
    throw ConfigError(file_, e.line(), e.column(), e.key(), e.problem());
  }
}

void YamlReader::fail(const YAML::Node& node, const std::string& key, const std::string& problem) const {
  int line = 0, column = 0;
  if (node.IsDefined() && node.Mark().line >= 0) {
    line = node.Mark().line + 1;
    column = node.Mark().column + 1;
  }
  throw ConfigError(file_, line, column, key, problem);
}

void YamlReader::expect_map(const YAML::Node& node, const std::string& path,
                            std::initializer_list<const char*> allowed) const {
  expect_map(node, path, std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlReader::expect_map(const YAML::Node& node, const std::string& path,
                            const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) fail(node, path.empty() ? "(document)" : path, "expected a mapping, found " + node_type(node));
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, join(path, key), "unknown key; expected one of: " + list);
    }
  }
}

double YamlReader::as_double(const YAML::Node& node, const std::string& path, Range range) const {
  if (!node.IsScalar()) fail(node, path, "expected " + range.describe() + ", found " + node_type(node));
  const std::string& text = node.Scalar();
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && *first == '+') ++first;
  const auto res = std::from_chars(first, last, v);
  if (res.ec != std::errc() || res.ptr != last || text.empty())
    fail(node, path, "expected " + range.describe() + ", found '" + text + "'");
  if (!range.contains(v)) fail(node, path, "expected " + range.describe() + ", found " + text);
  return v;
}

std::optional<double> YamlReader::find_double(const YAML::Node& map, const std::string& path, const char* key,
                                              Range range) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return std::nullopt;
  return as_double(n, join(path, key), range);
}

double YamlReader::get_double(const YAML::Node& map, const std::string& path, const char* key, double fallback,
                              Range range) const {
  return find_double(map, path, key, range).value_or(fallback);
}

double YamlReader::require_double(const YAML::Node& map, const std::string& path, const char* key, Range range) const {
  const auto v = find_double(map, path, key, range);
  if (!v) fail(map, join(path, key), "missing; expected " + range.describe());
  return *v;
}

bool YamlReader::get_bool(const YAML::Node& map, const std::string& path, const char* key, bool fallback) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return fallback;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true") return true;
  if (s == "false") return false;
  fail(n, join(path, key), "expected true or false, found " + node_type(n));
}

std::string YamlReader::get_string(const YAML::Node& map, const std::string& path, const char* key,
                                   const std::string& fallback) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return fallback;
  if (!n.IsScalar()) fail(n, join(path, key), "expected a string, found " + node_type(n));
  return n.Scalar();
}

std::uint64_t YamlReader::as_uint(const YAML::Node& n, const std::string& path, std::uint64_t min,
                                  std::uint64_t max) const {
  const std::string range = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!n.IsScalar()) fail(n, path, "expected " + range + ", found " + node_type(n));
  const std::string& s = n.Scalar();
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  std::uint64_t v = 0;
  const auto res = std::from_chars(first, last, v);
  if (res.ec == std::errc::result_out_of_range)
    fail(n, path, "expected " + range + ", found " + s + " (beyond 64 bits)");
  if (s.empty() || res.ec != std::errc() || res.ptr != last) fail(n, path, "expected " + range + ", found '" + s + "'");
  if (v < min || v > max) fail(n, path, "expected " + range + ", found " + s);
  return v;
}

std::uint64_t YamlReader::get_uint(const YAML::Node& map, const std::string& path, const char* key,
                                   std::uint64_t fallback, std::uint64_t min, std::uint64_t max) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return fallback;
  return as_uint(n, join(path, key), min, max);
}

void YamlReader::translate(const YAML::Exception& e) const {
  // InvalidNode's message: invalid node; first invalid key: "runs"
  const std::size_t open = e.msg.find('"'), close = e.msg.rfind('"');
  const std::string key = open != std::string::npos && close > open ? e.msg.substr(open + 1, close - open - 1) : "";
  if (dynamic_cast<const YAML::InvalidNode*>(&e))
    throw ConfigError(file_, 0, 0, key, "missing, or not of the kind expected here");
  if (e.mark.is_null()) throw ConfigError(file_, 0, 0, key, "unexpected YAML: " + e.msg);
  throw ConfigError(file_, e.mark.line + 1, e.mark.column + 1, key, "unexpected YAML: " + e.msg);
}

YAML::Node YamlReader::locate(const std::string& key_path) const {
  // Node::operator= assigns through the reference (it would edit the document): rebind with reset().
  YAML::Node at;
  at.reset(root_);
  std::size_t i = 0;
  while (i < key_path.size()) {
    YAML::Node next;  // bound once below
    if (key_path[i] == '[') {
      const std::size_t close = key_path.find(']', i);
      if (close == std::string::npos) break;
      std::size_t index = 0;
      const auto res = std::from_chars(key_path.data() + i + 1, key_path.data() + close, index);
      if (res.ec != std::errc() || !at.IsSequence() || index >= at.size()) break;
      next.reset(std::as_const(at)[index]);
      i = close + 1;
    } else {
      if (key_path[i] == '.') ++i;
      const std::size_t end = key_path.find_first_of(".[", i);
      const std::string key = key_path.substr(i, end == std::string::npos ? std::string::npos : end - i);
      if (!at.IsMap() || !std::as_const(at)[key].IsDefined()) break;
      next.reset(std::as_const(at)[key]);
      i = end == std::string::npos ? key_path.size() : end;
    }
    at.reset(next);
  }
  return at;
}

std::vector<std::uint64_t> YamlReader::seed_list(const YAML::Node& node, const std::string& key) const {
  constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();
  std::vector<std::uint64_t> seeds;
  if (!node.IsDefined()) fail(node, key, "missing; expected {first: N, count: M} or a list of seeds");
  if (node.IsSequence()) {
    if (node.size() > limits::kMaxSeeds)
      fail(node, key,
           "lists " + std::to_string(node.size()) + " seeds; at most " + std::to_string(limits::kMaxSeeds) +
               " (each is a simulation and a filter run)");
    std::set<std::uint64_t> seen;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string at = key + "[" + std::to_string(i) + "]";
      const std::uint64_t seed = as_uint(node[i], at, 0, kMaxSeed);
      if (!seen.insert(seed).second) fail(node[i], at, "seed " + std::to_string(seed) + " is listed twice");
      seeds.push_back(seed);
    }
  } else {
    expect_map(node, key, {"first", "count"});
    const std::uint64_t first = get_uint(node, key, "first", 1, 0, kMaxSeed);
    if (!node["count"].IsDefined()) fail(node, key + ".count", "missing; expected the number of seeds");
    const std::uint64_t count = get_uint(node, key, "count", 0, 1, limits::kMaxSeeds);
    if (count - 1 > kMaxSeed - first)
      fail(node["count"], key + ".count",
           std::to_string(count) + " seeds from " + std::to_string(first) + " run past the largest seed " +
               std::to_string(kMaxSeed));
    for (std::uint64_t i = 0; i < count; ++i) seeds.push_back(first + i);
  }
  if (seeds.empty()) fail(node, key, "expected at least one seed");
  return seeds;
}

}  // namespace navtune::config
