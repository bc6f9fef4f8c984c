#pragma once
#include "navtune/filter/filter_config.hpp"

#include <filesystem>

namespace navtune::config {

/// Loads configs/filters/*.yaml: robot_localization's ekf_localization_node parameters (flat, or
/// nested as <node>: ros__parameters: as ROS 2 parameter files are), plus navtune's keys
/// <input>_covariance_source, <input>_variances and <input>_covariance_scale. Errors throw
/// ConfigError with file, line:column and key.
filter::FilterConfig load_filter(const std::filesystem::path& file);

}  // namespace navtune::config
