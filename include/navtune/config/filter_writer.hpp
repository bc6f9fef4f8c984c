#pragma once
#include "navtune/filter/filter_config.hpp"

#include <string>

namespace navtune::config {

/// A filter configuration as YAML that load_filter() reads back to the same numbers.
/// ros2_node: nest the parameters as <node>: ros__parameters: (a robot_localization ROS 2
/// parameter file, process_noise_covariance and initial_estimate_covariance as 225 values);
/// otherwise flat with diagonals where the matrices are diagonal.
std::string filter_to_yaml(const filter::FilterConfig& config, const std::string& header_comment,
                           const std::string& ros2_node = "");

}  // namespace navtune::config
