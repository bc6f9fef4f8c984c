#pragma once
// Writing YAML by hand for a stable layout, in one place for every file navtune writes (the
// manifest here; filter configurations, tuned files and robot_localization exports in config):
// strings quoted whenever a YAML reader could misread them, numbers in the shortest form that
// reads back as the identical double.
#include <string>
#include <string_view>
#include <vector>

namespace navtune::log {

/// A string as a YAML scalar: plain when that cannot be misread (as a number, bool, null,
/// indicator, ...), double-quoted with escapes otherwise.
std::string yaml_scalar(std::string_view text);
/// Always double-quoted, with '"', '\\', line breaks, tabs and control characters escaped.
std::string yaml_quoted(std::string_view text);
/// The shortest text that reads back as the identical double.
std::string yaml_number(double value);
/// "[a, b, c]".
std::string yaml_number_list(const std::vector<double>& values);

}  // namespace navtune::log
