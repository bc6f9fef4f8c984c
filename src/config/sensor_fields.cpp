#include "sensor_fields.hpp"

#include "navtune/core/limits.hpp"

#include <algorithm>
#include <initializer_list>
#include <vector>

namespace navtune::config {
namespace {

const Range kRate = Range::positive_up_to(limits::kMaxRate);
// Noise standard deviations, densities and amplitudes: finite variances and samples.
const Range kNoise = Range::up_to(limits::kMaxNoise);
const Range kTime = Range::positive_up_to(1e12);  // correlation times (s): exp(-dt/tau) stays exact
const Range kDuration = Range::up_to(limits::kMaxDuration);
const Range kAltitude = Range::up_to(limits::kMaxDepth);
const Range kProbability = Range::probability();
const Range kAngle = Range::within(-3.14159, 3.14159);  // rad, a bias or misalignment within (-pi, pi)
const Range kLeverArm = Range::within(-100.0, 100.0);   // m from the vehicle origin
const Range kFraction = Range::within(-0.5, 0.5);       // a scale error (dc/c, ...)

std::vector<std::string> keys(Naming naming, std::initializer_list<const char*> all) {
  std::vector<std::string> out(all.begin(), all.end());
  if (naming == Naming::Fixed) out.erase(std::remove(out.begin(), out.end(), "name"), out.end());
  return out;
}

// An optional [x, y, z] (m) from the vehicle origin in base_link axes.
void read_lever_arm(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::LeverArm& out) {
  const YAML::Node v = n["lever_arm"];
  if (!v.IsDefined()) return;
  const std::string key = p + ".lever_arm";
  if (!v.IsSequence() || v.size() != 3) r.fail(v, key, "expected [x, y, z] in metres (base_link axes)");
  for (std::size_t i = 0; i < 3; ++i) out[i] = r.as_double(v[i], key + "[" + std::to_string(i) + "]", kLeverArm);
}

}  // namespace

void read_imu(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::ImuSpec& s, Naming naming) {
  r.expect_map(n, p,
               keys(naming, {"name",
                             "rate",
                             "noise_amplitude",
                             "gyroscope_noise_density",
                             "gyroscope_random_walk",
                             "gyroscope_bias_correlation_time",
                             "gyroscope_turn_on_bias_sigma",
                             "accelerometer_noise_density",
                             "accelerometer_random_walk",
                             "accelerometer_bias_correlation_time",
                             "accelerometer_turn_on_bias_sigma",
                             "orientation_noise",
                             "orientation_noise_model",
                             "roll_bias",
                             "pitch_bias",
                             "heading_bias",
                             "heading_bias_sigma",
                             "heading_error_sigma",
                             "heading_error_time",
                             "gyrocompass_heading_sigma",
                             "heading_deviation_one_cycle_sigma",
                             "heading_deviation_two_cycle_sigma"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNoise);
  s.gyroscope_noise_density = r.get_double(n, p, "gyroscope_noise_density", s.gyroscope_noise_density, kNoise);
  s.gyroscope_random_walk = r.get_double(n, p, "gyroscope_random_walk", s.gyroscope_random_walk, kNoise);
  s.gyroscope_bias_correlation_time =
      r.get_double(n, p, "gyroscope_bias_correlation_time", s.gyroscope_bias_correlation_time, kTime);
  s.gyroscope_turn_on_bias_sigma =
      r.get_double(n, p, "gyroscope_turn_on_bias_sigma", s.gyroscope_turn_on_bias_sigma, kNoise);
  s.accelerometer_noise_density =
      r.get_double(n, p, "accelerometer_noise_density", s.accelerometer_noise_density, kNoise);
  s.accelerometer_random_walk = r.get_double(n, p, "accelerometer_random_walk", s.accelerometer_random_walk, kNoise);
  s.accelerometer_bias_correlation_time =
      r.get_double(n, p, "accelerometer_bias_correlation_time", s.accelerometer_bias_correlation_time, kTime);
  s.accelerometer_turn_on_bias_sigma =
      r.get_double(n, p, "accelerometer_turn_on_bias_sigma", s.accelerometer_turn_on_bias_sigma, kNoise);
  s.orientation_noise = r.get_double(n, p, "orientation_noise", s.orientation_noise, kNoise);
  s.roll_bias = r.get_double(n, p, "roll_bias", s.roll_bias, kAngle);
  s.pitch_bias = r.get_double(n, p, "pitch_bias", s.pitch_bias, kAngle);
  s.heading_bias = r.get_double(n, p, "heading_bias", s.heading_bias, kAngle);
  s.heading_bias_sigma = r.get_double(n, p, "heading_bias_sigma", s.heading_bias_sigma, Range::up_to(1.0));
  s.heading_error_sigma = r.get_double(n, p, "heading_error_sigma", s.heading_error_sigma, Range::up_to(1.0));
  s.heading_error_time = r.get_double(n, p, "heading_error_time", s.heading_error_time, kTime);
  s.gyrocompass_heading_sigma =
      r.get_double(n, p, "gyrocompass_heading_sigma", s.gyrocompass_heading_sigma, Range::up_to(0.1));
  s.heading_deviation_one_cycle_sigma =
      r.get_double(n, p, "heading_deviation_one_cycle_sigma", s.heading_deviation_one_cycle_sigma, Range::up_to(1.0));
  s.heading_deviation_two_cycle_sigma =
      r.get_double(n, p, "heading_deviation_two_cycle_sigma", s.heading_deviation_two_cycle_sigma, Range::up_to(1.0));
  if (n["orientation_noise_model"].IsDefined()) {
    const std::string model = r.get_string(n, p, "orientation_noise_model", "");
    if (model == "uuv")
      s.orientation_noise_uuv_quirk = true;
    else if (model == "intended")
      s.orientation_noise_uuv_quirk = false;
    else
      r.fail(n["orientation_noise_model"], p + ".orientation_noise_model",
             "expected uuv or intended, found '" + model + "'");
  }
}

void read_dvl(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::DvlSpec& s, Naming naming) {
  r.expect_map(n, p,
               keys(naming, {"name", "rate", "noise_sigma", "noise_amplitude", "min_altitude", "max_altitude",
                             "scale_factor_sigma", "misalignment_roll", "misalignment_pitch", "misalignment_yaw",
                             "misalignment_yaw_sigma", "noise_velocity_fraction", "noise_floor",
                             "dropout_episodes_per_hour", "dropout_mean_duration", "lever_arm"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNoise);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNoise);
  s.min_altitude = r.get_double(n, p, "min_altitude", s.min_altitude, kAltitude);
  s.max_altitude = r.get_double(n, p, "max_altitude", s.max_altitude, Range::positive_up_to(limits::kMaxDepth));
  if (s.max_altitude <= s.min_altitude)
    r.fail(n["max_altitude"].IsDefined() ? n["max_altitude"] : n, p + ".max_altitude", "must exceed min_altitude");
  s.scale_factor_sigma = r.get_double(n, p, "scale_factor_sigma", s.scale_factor_sigma, Range::up_to(0.5));
  s.misalignment_roll = r.get_double(n, p, "misalignment_roll", s.misalignment_roll, kAngle);
  s.misalignment_pitch = r.get_double(n, p, "misalignment_pitch", s.misalignment_pitch, kAngle);
  s.misalignment_yaw = r.get_double(n, p, "misalignment_yaw", s.misalignment_yaw, kAngle);
  s.misalignment_yaw_sigma = r.get_double(n, p, "misalignment_yaw_sigma", s.misalignment_yaw_sigma, Range::up_to(0.5));
  s.noise_velocity_fraction =
      r.get_double(n, p, "noise_velocity_fraction", s.noise_velocity_fraction, Range::up_to(1.0));
  s.noise_floor = r.get_double(n, p, "noise_floor", s.noise_floor, kNoise);
  s.dropout_episodes_per_hour =
      r.get_double(n, p, "dropout_episodes_per_hour", s.dropout_episodes_per_hour, Range::up_to(3600.0 * 1e3));
  s.dropout_mean_duration = r.get_double(n, p, "dropout_mean_duration", s.dropout_mean_duration, kTime);
  read_lever_arm(r, n, p, s.lever_arm);
}

void read_depth(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::DepthSpec& s, Naming naming) {
  r.expect_map(n, p,
               keys(naming, {"name", "rate", "noise_sigma", "noise_amplitude", "standard_pressure", "kpa_per_meter",
                             "lever_arm"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNoise);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNoise);
  s.standard_pressure = r.get_double(n, p, "standard_pressure", s.standard_pressure, Range::up_to(1e6));
  s.kpa_per_meter = r.get_double(n, p, "kpa_per_meter", s.kpa_per_meter, Range::positive_up_to(1e3));
  read_lever_arm(r, n, p, s.lever_arm);
}

void read_usbl(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::UsblSpec& s, Naming naming) {
  r.expect_map(
      n, p,
      keys(naming, {"name", "rate", "noise_sigma", "stuck_probability", "stuck_duration", "outlier_probability",
                    "outlier_sigma", "dropout_probability", "transceiver", "bearing_sigma", "range_sigma",
                    "sound_speed_error", "acoustic_interval", "sound_speed", "processing_time", "lever_arm"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNoise);
  s.stuck_probability = r.get_double(n, p, "stuck_probability", s.stuck_probability, kProbability);
  s.stuck_duration = r.get_double(n, p, "stuck_duration", s.stuck_duration, kDuration);
  s.outlier_probability = r.get_double(n, p, "outlier_probability", s.outlier_probability, kProbability);
  s.outlier_sigma = r.get_double(n, p, "outlier_sigma", s.outlier_sigma, kNoise);
  s.dropout_probability = r.get_double(n, p, "dropout_probability", s.dropout_probability, kProbability);
  if (const YAML::Node v = n["transceiver"]; v.IsDefined()) {
    if (!v.IsSequence() || v.size() != 3) r.fail(v, p + ".transceiver", "expected [x, y, z] in metres (world ENU)");
    for (std::size_t i = 0; i < 3; ++i)
      s.transceiver[i] = r.as_double(v[i], p + ".transceiver[" + std::to_string(i) + "]",
                                     Range::within(-limits::kMaxCoordinate, limits::kMaxCoordinate));
  }
  s.bearing_sigma = r.get_double(n, p, "bearing_sigma", s.bearing_sigma, Range::up_to(0.5));
  s.range_sigma = r.get_double(n, p, "range_sigma", s.range_sigma, kNoise);
  s.sound_speed_error = r.get_double(n, p, "sound_speed_error", s.sound_speed_error, kFraction);
  s.acoustic_interval = r.get_bool(n, p, "acoustic_interval", s.acoustic_interval);
  s.sound_speed = r.get_double(n, p, "sound_speed", s.sound_speed, Range::within(1300.0, 1700.0));
  s.processing_time = r.get_double(n, p, "processing_time", s.processing_time, Range::up_to(60.0));
  read_lever_arm(r, n, p, s.lever_arm);
}

void read_surface_fix(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::SurfaceFixSpec& s,
                      Naming naming) {
  r.expect_map(n, p,
               keys(naming, {"name", "rate", "noise_sigma", "depth_threshold", "time_to_fix", "float_sigma",
                             "time_to_fixed", "lever_arm"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNoise);
  s.depth_threshold =
      r.get_double(n, p, "depth_threshold", s.depth_threshold, Range::positive_up_to(limits::kMaxDepth));
  s.time_to_fix = r.get_double(n, p, "time_to_fix", s.time_to_fix, Range::up_to(3600.0));
  s.float_sigma = r.get_double(n, p, "float_sigma", s.float_sigma, kNoise);
  s.time_to_fixed = r.get_double(n, p, "time_to_fixed", s.time_to_fixed, Range::up_to(3600.0));
  if (s.time_to_fixed > 0.0 && !(s.float_sigma > 0.0))
    r.fail(n["time_to_fixed"], p + ".time_to_fixed", "an RTK float phase needs float_sigma (m per axis)");
  read_lever_arm(r, n, p, s.lever_arm);
}

}  // namespace navtune::config
