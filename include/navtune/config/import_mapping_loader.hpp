#pragma once
#include "navtune/recording/import.hpp"

#include <filesystem>

namespace navtune::config {

/// Loads a `navtune import` mapping (configs/recordings/*.yaml; docs/recordings.md):
///   scenario: husky parking lot          # optional: the manifest's scenario text
///   sensors:
///     - topic: /imu/data                 # the recording's topic
///       name: imu                        # the log sensor (file imu.csv)
///       type: sensor_msgs/Imu            # optional: the type the topic must have
///     - topic: /fix
///       name: gps
///       datum: first_fix                 # NavSatFix: or {latitude: .., longitude: .., altitude: ..}
///     - topic: /dvl/twist
///       name: dvl
///       variances: [1e-4, 1e-4, 1e-4, 1e-2, 1e-2, 1e-2]   # TwistStamped: required
///     - topic: /dvl/pressure
///       name: depth
///       water_density: 997               # FluidPressure: kg/m^3, required
///       surface_pressure: 101325         # FluidPressure: in pressure_unit, required
///       pressure_unit: Pa                # Pa (default), hPa, mbar, kPa, dbar, bar, psi
///       gravity: 9.80665                 # m/s^2 (default)
///       variances: [1e-4]                # m^2, for readings whose variance is 0 ("unknown")
///   transforms: /tf_static               # optional (default: /tf_static if present); none: no transforms
/// What only the recording can tell (a setting that does not apply to the topic's type, a
/// missing topic) is checked by recording::import_recording, which names this file, the key and
/// its line too. Every problem here throws ConfigError naming the file, line:column and key.
recording::ImportMapping load_import_mapping(const std::filesystem::path& file);

}  // namespace navtune::config
