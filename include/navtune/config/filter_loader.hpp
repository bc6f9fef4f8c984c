#pragma once
#include "navtune/filter/filter_config.hpp"
#include "navtune/log/measurement_log.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace navtune::config {

/// Loads configs/filters/*.yaml: robot_localization's ekf_localization_node parameters (flat, or
/// nested as <node>: ros__parameters: as ROS 2 parameter files are), plus navtune's keys
/// <input>_covariance_source, <input>_variances and <input>_covariance_scale. Errors throw
/// ConfigError with file, line:column and key.
filter::FilterConfig load_filter(const std::filesystem::path& file);

/// Why a matrix is not a covariance (a non-finite entry, a negative diagonal, asymmetry, a
/// negative eigenvalue beyond rounding), or nothing when it is one.
std::optional<std::string> covariance_problem(const StateMatrix& m);

/// Checks, before a run, that the filter loaded from `file` fits a log's sensors (every input
/// names a sensor of the right kind, its _config enables only states the sensor measures, its
/// R can be built) and that its estimate over `time_span` seconds fits in memory (frequency x
/// span rows, see core/limits.hpp). Throws ConfigError at the key in `file`; `span_source` names
/// the log or scenario in the message ("the log out/run1").
void check_filter_fits(const std::filesystem::path& file, const filter::FilterConfig& cfg,
                       const std::vector<log::SensorSeries>& sensors, double time_span, const std::string& span_source,
                       const std::vector<log::FrameTransform>& recorded_transforms = {});

}  // namespace navtune::config
