#pragma once
// Private to the log module: manifest.yaml, written by hand for a stable layout and read with
// yaml-cpp with strict validation (unknown keys, wrong types and missing files are errors).
#include "navtune/log/measurement_log.hpp"
#include "navtune/log/yaml_text.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace navtune::log::detail {

/// True for a path that stays inside the log directory: relative, non-empty, no "..", not
/// ending in a separator.
bool is_safe_relative_file(std::string_view file);

using navtune::log::yaml_scalar;  // navtune/log/yaml_text.hpp

/// The manifest text. `truth_file` / `events_file` are listed only when given.
std::string format_manifest(const Manifest& manifest, std::string_view navtune_version,
                            const std::optional<std::string>& truth_file,
                            const std::optional<std::string>& events_file);

struct ParsedManifest {
  Manifest manifest;
  // The truth and events files to read, relative to the log directory, and whether the
  // manifest named them (a named file must exist; the default names are optional).
  std::string truth_file;
  bool truth_required = false;
  std::string events_file;
  bool events_required = false;
};

/// Parses and validates manifest text. `file` is the name used in errors; `dir` is the log
/// directory, used to check that every listed file exists. Throws DataError.
ParsedManifest parse_manifest(const std::string& text, const std::string& file, const std::filesystem::path& dir);

}  // namespace navtune::log::detail
