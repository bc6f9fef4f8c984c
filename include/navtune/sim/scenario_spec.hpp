#pragma once
// Plain description of a simulated scenario: the mission, the resurfacing policy and the
// sensors. Filled by config::load_scenario from YAML, or built in code (tests, benchmarks).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace navtune::sim {

struct Waypoint {
  double x = 0.0;  // world ENU (m)
  double y = 0.0;
};

/// A survey as users plan it (sim/survey.hpp turns it into waypoints).
struct SurveySpec {
  std::vector<Waypoint> area;      // polygon corners in order (a rectangle has four), world ENU (m)
  double lane_spacing = 10.0;      // m between adjacent lanes
  double lane_heading = 0.0;       // rad, direction of the lanes from the x (East) axis
  std::optional<int> lanes;        // lanes flown; when the area has fewer, the pattern flies back
  std::optional<double> duration;  // s: as many lanes as fit at `speed` (nominal path length)
};

struct MissionSpec {
  std::vector<Waypoint> waypoints;    // visited in order; the vehicle starts at rest at the first
  std::optional<SurveySpec> survey;   // when the waypoints were generated from a survey
  double depth = 5.0;                 // mission depth (m, positive down)
  bool start_at_surface = false;      // dive from the surface at descent_rate before the first leg
  double descent_rate = 0.5;          // m/s, for the initial dive
  double speed = 0.5;                 // cruise speed along track (m/s)
  double max_acceleration = 0.1;      // along-track and vertical (m/s^2)
  double max_yaw_rate = 0.2;          // rad/s
  double max_yaw_acceleration = 0.1;  // rad/s^2
  double seabed_depth = 20.0;         // flat seabed (m below the surface)
  double gravity = 9.8;               // m/s^2 (Gazebo's default world)
  double latitude = 0.0;              // deg; only a gyrocompass's heading accuracy depends on it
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
  // Attitude and heading reference errors, on top of the white orientation noise (all 0: off).
  // Heading error = heading_bias + N(0, heading_bias_sigma^2) drawn once per run (the residual
  // of a compass calibration) + a first-order Gauss-Markov process (correlation time
  // heading_error_time) whose stationary std is hypot(heading_error_sigma,
  // gyrocompass_heading_sigma / cos(latitude)): a magnetometer AHRS gives the first, a
  // gyrocompassing FOG the second ("x deg secant latitude"). A magnetic compass also keeps the
  // residual deviation curve of its calibration, a function of the heading psi (clockwise from
  // north): B sin psi + C cos psi (one-cycle, hard iron) + D sin 2psi + E cos 2psi (two-cycle,
  // soft iron), B, C ~ N(0, one_cycle^2) and D, E ~ N(0, two_cycle^2) drawn once per run.
  double roll_bias = 0.0;                          // rad
  double pitch_bias = 0.0;                         // rad
  double heading_bias = 0.0;                       // rad
  double heading_bias_sigma = 0.0;                 // rad
  double heading_error_sigma = 0.0;                // rad
  double heading_error_time = 300.0;               // s
  double gyrocompass_heading_sigma = 0.0;          // rad at the equator
  double heading_deviation_one_cycle_sigma = 0.0;  // rad
  double heading_deviation_two_cycle_sigma = 0.0;  // rad
  bool has_heading_deviation() const {
    return heading_deviation_one_cycle_sigma > 0.0 || heading_deviation_two_cycle_sigma > 0.0;
  }
  bool has_attitude_errors() const {
    return roll_bias != 0.0 || pitch_bias != 0.0 || heading_bias != 0.0 || heading_bias_sigma > 0.0 ||
           heading_error_sigma > 0.0 || gyrocompass_heading_sigma > 0.0 || has_heading_deviation();
  }
};

/// Where a sensor is mounted: its offset from the vehicle origin (base_link), in base_link axes.
using LeverArm = std::array<double, 3>;
inline bool is_mounted_off_origin(const LeverArm& r) { return r[0] != 0.0 || r[1] != 0.0 || r[2] != 0.0; }

struct DvlSpec {
  std::string name = "dvl";
  double rate = 7.0;
  double noise_sigma = 0.05;  // m/s
  double noise_amplitude = 2.0;
  double min_altitude = 0.5;   // m above the seabed; closer than this: no bottom lock
  double max_altitude = 80.0;  // m; higher: no bottom lock
  // Error models beyond white noise (all 0: off).
  double scale_factor_sigma = 0.0;  // std of the scale-factor error (fraction), drawn once per run
  // Unknown mounting misalignment: the DVL's axes are base_link's rotated by these (rad), the yaw
  // plus N(0, misalignment_yaw_sigma^2) drawn once per run.
  double misalignment_roll = 0.0, misalignment_pitch = 0.0, misalignment_yaw = 0.0;
  double misalignment_yaw_sigma = 0.0;
  // Datasheet noise "+-fraction of velocity +-floor": per axis std hypot(fraction |v_axis|, floor).
  double noise_velocity_fraction = 0.0;
  double noise_floor = 0.0;  // m/s
  // Random bottom-lock loss: episodes start at this rate while locked and last an exponentially
  // distributed time with the given mean (a two-state Markov chain sampled at the DVL's rate).
  double dropout_episodes_per_hour = 0.0;
  double dropout_mean_duration = 30.0;  // s
  LeverArm lever_arm{};                 // m
  bool has_error_models() const {
    return scale_factor_sigma > 0.0 || misalignment_roll != 0.0 || misalignment_pitch != 0.0 ||
           misalignment_yaw != 0.0 || misalignment_yaw_sigma > 0.0 || noise_velocity_fraction > 0.0 ||
           noise_floor > 0.0;
  }
};

struct DepthSpec {
  std::string name = "depth";
  double rate = 10.0;
  double noise_sigma = 3.0;  // kPa
  double noise_amplitude = 0.0;
  double standard_pressure = 101.325;  // kPa
  double kpa_per_meter = 9.80638;
  LeverArm lever_arm{};  // m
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
  // Slant-range dependent accuracy (0: off): per fix, N(0, range_sigma^2) along the line of
  // sight from the transceiver and N(0, (bearing_sigma R)^2) on each axis across it, on top of
  // noise_sigma (then the floor). A sound-speed error scales every range by 1 + sound_speed_error.
  std::array<double, 3> transceiver{};  // world ENU position of the transceiver (m)
  double bearing_sigma = 0.0;           // rad
  double range_sigma = 0.0;             // m
  double sound_speed_error = 0.0;       // fraction (dc / c)
  // Interrogation cycle: with acoustic_interval, the next fix comes
  // max(1 / rate, 2 R / sound_speed + processing_time) after this one.
  bool acoustic_interval = false;
  double sound_speed = 1500.0;   // m/s
  double processing_time = 0.0;  // s
  LeverArm lever_arm{};          // m
  bool has_range_model() const { return bearing_sigma > 0.0 || range_sigma > 0.0 || sound_speed_error != 0.0; }
};

struct SurfaceFixSpec {
  std::string name = "surface_fix";
  double rate = 1.0;             // Hz while at the surface (Manoeuvre mode)
  double noise_sigma = 0.05;     // m per axis
  double depth_threshold = 0.2;  // m: a fix only while shallower than this
  // A receiver's behaviour after surfacing (manoeuvre mode; 0: off): no fix for time_to_fix,
  // then RTK float (float_sigma per axis) for time_to_fixed, then RTK fixed (noise_sigma).
  double time_to_fix = 0.0;    // s
  double float_sigma = 0.0;    // m per axis
  double time_to_fixed = 0.0;  // s
  LeverArm lever_arm{};        // m
  bool has_acquisition() const { return time_to_fix > 0.0 || time_to_fixed > 0.0; }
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
