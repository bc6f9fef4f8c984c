#pragma once
#include "navtune/selection/catalog.hpp"

#include <filesystem>

namespace navtune::config {

/// Loads a sensor catalog (configs/sensors/*.yaml):
///   currency: USD
///   operations: {cost_per_hour: 150, planned_hours: 300, source: "estimate: ..."}   # optional
///   imu:                                  # likewise dvl, usbl, depth, surface_fix (all five)
///     - id: mems-adis16448                # unique within the kind; [a-z0-9_-]
///       label: "Analog Devices ADIS16448 class"
///       grade: 1                          # integer >= 1, higher = better
///       price: {amount: 750, source: "...", verified: false}
///       accuracy: {source: "...", verified: true}
///       cost_per_hour: 0                  # optional operating cost while the mission runs
///       model: {noise_amplitude: 1, gyroscope_noise_density: 3.394e-4, ...}
///   dvl:
///     - {id: none}                        # "no sensor of this kind": grade 0, price 0, alone
///   surface_fix:
///     - {id: gps-rtk, method: vehicle_gps, time_lost_per_fix: auto, ...}   # auto: from the manoeuvre
///     - {id: drone-camera, method: drone_camera, time_lost_per_fix: 0, cost_per_hour: 60, ...}
/// `model` takes the sim::*Spec fields by name except `name` (a suite's sensors keep the default
/// names); keys left out keep the Spec's default, but `noise_amplitude` must be given for the
/// IMU, the DVL and the depth sensor (their defaults, 1, 2 and 0, are uuv_simulator's). Rates,
/// noise sigmas and densities, the IMU's orientation noise and every amplitude must be > 0.
/// The depth kind needs an option other than none. Errors throw ConfigError naming the file,
/// line:column and the key path (e.g. dvl[2].model.noise_sigma).
selection::Catalog load_catalog(const std::filesystem::path& file);

}  // namespace navtune::config
