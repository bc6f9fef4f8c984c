#pragma once
// Validating access to a parsed YAML document: every accessor knows the file and the key path,
// and reports problems as ConfigError with the node's line:column. Private to the library.
#include "navtune/core/error.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace navtune::config {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range probability() { return {0.0, 1.0, false, false}; }
  /// (0, max] and [0, max].
  static Range positive_up_to(double max) { return {0.0, max, true, false}; }
  static Range up_to(double max) { return {0.0, max, false, false}; }
  static Range within(double min, double max) { return {min, max, false, false}; }
  std::string describe() const;
  bool contains(double v) const;
};

class YamlReader {
 public:
  /// Parses the file strictly (log::load_yaml_document: no duplicate keys, bounded nesting);
  /// throws ConfigError if it is missing, too large, not valid YAML or breaks those rules.
  explicit YamlReader(const std::filesystem::path& file);
  /// The same for text already in memory; `file` names it in errors.
  YamlReader(const std::string& text, const std::string& file);

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& problem) const;

  /// Requires a mapping and rejects keys outside `allowed` (a typo must not pass silently).
  void expect_map(const YAML::Node& node, const std::string& path, std::initializer_list<const char*> allowed) const;
  void expect_map(const YAML::Node& node, const std::string& path, const std::vector<std::string>& allowed) const;

  double get_double(const YAML::Node& map, const std::string& path, const char* key, double fallback,
                    Range range = {}) const;
  std::optional<double> find_double(const YAML::Node& map, const std::string& path, const char* key,
                                    Range range = {}) const;
  double require_double(const YAML::Node& map, const std::string& path, const char* key, Range range = {}) const;
  bool get_bool(const YAML::Node& map, const std::string& path, const char* key, bool fallback) const;
  std::string get_string(const YAML::Node& map, const std::string& path, const char* key,
                         const std::string& fallback) const;
  /// A whole number in [min, max], parsed with overflow checks ("4294967296" for a count of at
  /// most 10^6 is an error, never a wrap-around).
  std::uint64_t get_uint(const YAML::Node& map, const std::string& path, const char* key, std::uint64_t fallback,
                         std::uint64_t min, std::uint64_t max) const;
  std::uint64_t as_uint(const YAML::Node& node, const std::string& path, std::uint64_t min, std::uint64_t max) const;
  /// A scalar interpreted as a double, with the key path for errors.
  double as_double(const YAML::Node& node, const std::string& path, Range range = {}) const;

  /// Seeds as {first: N, count: M} or an explicit list of distinct seeds; at least one, at most
  /// limits::kMaxSeeds, every seed a 64-bit unsigned integer (first + count - 1 included).
  std::vector<std::uint64_t> seed_list(const YAML::Node& node, const std::string& key) const;

  /// The node at a key path ("sensors.usbl[1].rate"), or the deepest one on the way that
  /// exists (for a location to report); the root for an empty path.
  YAML::Node locate(const std::string& key_path) const;

  /// Runs a loader's body: a yaml-cpp exception escaping it (an access to a missing key's node
  /// throws InvalidNode) becomes a ConfigError naming this file and the key.
  template <class F>
  decltype(auto) guarded(F&& body) const {
    try {
      return body();
    } catch (const YAML::Exception& e) {
      translate(e);
    }
  }
  [[noreturn]] void translate(const YAML::Exception& e) const;

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  void parse(const std::string& text);

  std::string file_;
  YAML::Node root_;
};

}  // namespace navtune::config
