#pragma once
// Plain description of a simulated scenario: the mission, the resurfacing policy and the
// sensors. Filled by config::load_scenario from YAML, or built in code (tests, benchmarks).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace navtune::sim {

struct Waypoint {
  double x = 0.0;  // world ENU (m)
  double y = 0.0;
};

struct MissionSpec {
  std::vector<Waypoint> waypoints;    // visited in order; the vehicle starts at rest at the first
  double depth = 5.0;                 // mission depth (m, positive down)
  bool start_at_surface = false;      // dive from the surface at descent_rate before the first leg
  double descent_rate = 0.5;          // m/s, for the initial dive
  double speed = 0.5;                 // cruise speed along track (m/s)
  double max_acceleration = 0.1;      // along-track and vertical (m/s^2)
  double max_yaw_rate = 0.2;          // rad/s
  double max_yaw_acceleration = 0.1;  // rad/s^2
  double seabed_depth = 20.0;         // flat seabed (m below the surface)
  double gravity = 9.8;               // m/s^2 (Gazebo's default world)
};

enum class ResurfacingMode {
  None,       // stays submerged
  Manoeuvre,  // every period: stop, ascend, dwell at the surface, descend, resume
  Periodic    // the paper's simplified mode: a surface fix every period, no manoeuvre
};

struct ResurfacingSpec {
  ResurfacingMode mode = ResurfacingMode::None;
  double period = 60.0;       // s of submerged mission time between surfacings / fixes
  double ascent_rate = 0.5;   // m/s
  double descent_rate = 0.5;  // m/s
  double dwell = 10.0;        // s at the surface
};

struct ImuSpec {
  std::string name = "imu";
  double rate = 50.0;                                  // Hz
  double noise_amplitude = 1.0;                        // uuv_simulator's noise_amplitude
  double gyroscope_noise_density = 3.394e-4;           // rad/s/sqrt(Hz)
  double gyroscope_random_walk = 3.8785e-5;            // rad/s^2/sqrt(Hz)
  double gyroscope_bias_correlation_time = 1000.0;     // s
  double gyroscope_turn_on_bias_sigma = 0.0087;        // rad/s
  double accelerometer_noise_density = 0.004;          // m/s^2/sqrt(Hz)
  double accelerometer_random_walk = 0.006;            // m/s^3/sqrt(Hz)
  double accelerometer_bias_correlation_time = 300.0;  // s
  double accelerometer_turn_on_bias_sigma = 0.196;     // m/s^2
  double orientation_noise = 0.01;                     // rad (uuv's orientation_noise tag)
  // uuv_simulator's quirk gives an effective attitude std of orientation_noise^2; "intended"
  // applies orientation_noise itself. Orientation noise ignores noise_amplitude, as in uuv.
  bool orientation_noise_uuv_quirk = false;
};

struct DvlSpec {
  std::string name = "dvl";
  double rate = 7.0;
  double noise_sigma = 0.05;  // m/s
  double noise_amplitude = 2.0;
  double min_altitude = 0.5;   // m above the seabed; closer than this: no bottom lock
  double max_altitude = 80.0;  // m; higher: no bottom lock
};

struct DepthSpec {
  std::string name = "depth";
  double rate = 10.0;
  double noise_sigma = 3.0;  // kPa
  double noise_amplitude = 0.0;
  double standard_pressure = 101.325;  // kPa
  double kpa_per_meter = 9.80638;
};

struct UsblSpec {
  std::string name = "usbl";
  double rate = 1.0;
  double noise_sigma = 0.5;         // m per axis
  double stuck_probability = 0.05;  // per fresh fix
  double stuck_duration = 10.0;     // s the stuck value is repeated
  double outlier_probability = 0.0;
  double outlier_sigma = 10.0;  // m per axis, added on an outlier
  double dropout_probability = 0.0;
};

struct SurfaceFixSpec {
  std::string name = "surface_fix";
  double rate = 1.0;             // Hz while at the surface (Manoeuvre mode)
  double noise_sigma = 0.05;     // m per axis
  double depth_threshold = 0.2;  // m: a fix only while shallower than this
};

struct ScenarioSpec {
  std::string name = "scenario";
  std::string preset;  // "as-intended", "as-run" or "" (free)
  std::uint64_t seed = 1;
  double truth_rate = 100.0;  // Hz
  MissionSpec mission;
  ResurfacingSpec resurfacing;
  std::optional<ImuSpec> imu;
  std::optional<DvlSpec> dvl;
  std::optional<DepthSpec> depth;
  std::vector<UsblSpec> usbls;  // several get their own files (usbl, usbl1, ...)
  std::optional<SurfaceFixSpec> surface_fix;
};

/// Applies one of the paper's Table I presets to the sensors present in `spec`:
///   "as-intended": every listed noise applies (IMU and pressure amplitude 1, DVL amplitude 2);
///   "as-run": uuv_simulator as shipped (IMU amplitude 0, DVL amplitude 2, pressure amplitude 0,
///             orientation noise with uuv's squared-sigma quirk).
/// Throws InvalidArgument for another name.
void apply_preset(ScenarioSpec& spec, const std::string& preset);

}  // namespace navtune::sim
