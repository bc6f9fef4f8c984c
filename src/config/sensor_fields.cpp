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

std::vector<std::string> keys(Naming naming, std::initializer_list<const char*> all) {
  std::vector<std::string> out(all.begin(), all.end());
  if (naming == Naming::Fixed) out.erase(std::remove(out.begin(), out.end(), "name"), out.end());
  return out;
}

}  // namespace

void read_imu(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::ImuSpec& s, Naming naming) {
  r.expect_map(
      n, p,
      keys(naming, {"name", "rate", "noise_amplitude", "gyroscope_noise_density", "gyroscope_random_walk",
                    "gyroscope_bias_correlation_time", "gyroscope_turn_on_bias_sigma", "accelerometer_noise_density",
                    "accelerometer_random_walk", "accelerometer_bias_correlation_time",
                    "accelerometer_turn_on_bias_sigma", "orientation_noise", "orientation_noise_model"}));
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
  r.expect_map(n, p, keys(naming, {"name", "rate", "noise_sigma", "noise_amplitude", "min_altitude", "max_altitude"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNoise);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNoise);
  s.min_altitude = r.get_double(n, p, "min_altitude", s.min_altitude, kAltitude);
  s.max_altitude = r.get_double(n, p, "max_altitude", s.max_altitude, Range::positive_up_to(limits::kMaxDepth));
  if (s.max_altitude <= s.min_altitude)
    r.fail(n["max_altitude"].IsDefined() ? n["max_altitude"] : n, p + ".max_altitude", "must exceed min_altitude");
}

void read_depth(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::DepthSpec& s, Naming naming) {
  r.expect_map(n, p,
               keys(naming, {"name", "rate", "noise_sigma", "noise_amplitude", "standard_pressure", "kpa_per_meter"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNoise);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNoise);
  s.standard_pressure = r.get_double(n, p, "standard_pressure", s.standard_pressure, Range::up_to(1e6));
  s.kpa_per_meter = r.get_double(n, p, "kpa_per_meter", s.kpa_per_meter, Range::positive_up_to(1e3));
}

void read_usbl(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::UsblSpec& s, Naming naming) {
  r.expect_map(n, p,
               keys(naming, {"name", "rate", "noise_sigma", "stuck_probability", "stuck_duration",
                             "outlier_probability", "outlier_sigma", "dropout_probability"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNoise);
  s.stuck_probability = r.get_double(n, p, "stuck_probability", s.stuck_probability, kProbability);
  s.stuck_duration = r.get_double(n, p, "stuck_duration", s.stuck_duration, kDuration);
  s.outlier_probability = r.get_double(n, p, "outlier_probability", s.outlier_probability, kProbability);
  s.outlier_sigma = r.get_double(n, p, "outlier_sigma", s.outlier_sigma, kNoise);
  s.dropout_probability = r.get_double(n, p, "dropout_probability", s.dropout_probability, kProbability);
}

void read_surface_fix(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::SurfaceFixSpec& s,
                      Naming naming) {
  r.expect_map(n, p, keys(naming, {"name", "rate", "noise_sigma", "depth_threshold"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kRate);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNoise);
  s.depth_threshold =
      r.get_double(n, p, "depth_threshold", s.depth_threshold, Range::positive_up_to(limits::kMaxDepth));
}

}  // namespace navtune::config
