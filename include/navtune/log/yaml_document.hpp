#pragma once
// The one strict YAML front door of navtune's readers: the manifest (log) and every configuration
// (config) parse their text here. yaml-cpp parses; then every mapping and list is walked once,
// refusing what yaml-cpp accepts silently: a duplicate key (yaml-cpp keeps the first value), a
// key that is not a plain name, nesting deeper than limits::kMaxYamlDepth, and more than
// limits::kMaxYamlNodes nodes (aliases can expand a small text exponentially).
//
// Includes yaml-cpp: only the modules that link it (log, config, recording) may include this header.
#include "navtune/core/error.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

namespace navtune::log {

/// A YAML text that navtune refuses: 1-based line and column (0 when unknown), the key path
/// where one applies ("mission.waypoints[2]", empty for the document) and the problem. Readers
/// turn it into their own error type (ConfigError, DataError) with the file name.
class YamlError : public Error {
 public:
  YamlError(int line, int column, std::string key, std::string problem);
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  int line_, column_;
  std::string key_, problem_;
};

/// Parses `text` and checks its structure (see above). Throws YamlError.
YAML::Node load_yaml_document(const std::string& text);

/// "path.key", or "key" at the top level: the key paths YamlError and the config reader use.
std::string yaml_key_path(const std::string& path, const std::string& key);

}  // namespace navtune::log
