#pragma once
// Filter-configuration fields that other config files use too (private to the config module).
#include "navtune/filter/filter_config.hpp"

#include "yaml_reader.hpp"

#include <string>

namespace navtune::config {

/// `node`: which robot_localization node (ekf_localization_node or ukf_localization_node, the
/// ROS 2 names ekf_node and ukf_node too); `fallback` when the key is absent.
filter::FilterType read_node_type(const YamlReader& r, const YAML::Node& map, const std::string& path,
                                  filter::FilterType fallback);

}  // namespace navtune::config
