#include "sensor_fields.hpp"

#include <algorithm>
#include <initializer_list>
#include <vector>

namespace navtune::config {
namespace {

const Range kPositive = Range::positive();
const Range kNonNegative = Range::non_negative();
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
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNonNegative);
  s.gyroscope_noise_density = r.get_double(n, p, "gyroscope_noise_density", s.gyroscope_noise_density, kNonNegative);
  s.gyroscope_random_walk = r.get_double(n, p, "gyroscope_random_walk", s.gyroscope_random_walk, kNonNegative);
  s.gyroscope_bias_correlation_time =
      r.get_double(n, p, "gyroscope_bias_correlation_time", s.gyroscope_bias_correlation_time, kPositive);
  s.gyroscope_turn_on_bias_sigma =
      r.get_double(n, p, "gyroscope_turn_on_bias_sigma", s.gyroscope_turn_on_bias_sigma, kNonNegative);
  s.accelerometer_noise_density =
      r.get_double(n, p, "accelerometer_noise_density", s.accelerometer_noise_density, kNonNegative);
  s.accelerometer_random_walk =
      r.get_double(n, p, "accelerometer_random_walk", s.accelerometer_random_walk, kNonNegative);
  s.accelerometer_bias_correlation_time =
      r.get_double(n, p, "accelerometer_bias_correlation_time", s.accelerometer_bias_correlation_time, kPositive);
  s.accelerometer_turn_on_bias_sigma =
      r.get_double(n, p, "accelerometer_turn_on_bias_sigma", s.accelerometer_turn_on_bias_sigma, kNonNegative);
  s.orientation_noise = r.get_double(n, p, "orientation_noise", s.orientation_noise, kNonNegative);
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
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNonNegative);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNonNegative);
  s.min_altitude = r.get_double(n, p, "min_altitude", s.min_altitude, kNonNegative);
  s.max_altitude = r.get_double(n, p, "max_altitude", s.max_altitude, kPositive);
  if (s.max_altitude <= s.min_altitude)
    r.fail(n["max_altitude"].IsDefined() ? n["max_altitude"] : n, p + ".max_altitude", "must exceed min_altitude");
}

void read_depth(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::DepthSpec& s, Naming naming) {
  r.expect_map(n, p,
               keys(naming, {"name", "rate", "noise_sigma", "noise_amplitude", "standard_pressure", "kpa_per_meter"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNonNegative);
  s.noise_amplitude = r.get_double(n, p, "noise_amplitude", s.noise_amplitude, kNonNegative);
  s.standard_pressure = r.get_double(n, p, "standard_pressure", s.standard_pressure, kNonNegative);
  s.kpa_per_meter = r.get_double(n, p, "kpa_per_meter", s.kpa_per_meter, kPositive);
}

void read_usbl(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::UsblSpec& s, Naming naming) {
  r.expect_map(n, p,
               keys(naming, {"name", "rate", "noise_sigma", "stuck_probability", "stuck_duration",
                             "outlier_probability", "outlier_sigma", "dropout_probability"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNonNegative);
  s.stuck_probability = r.get_double(n, p, "stuck_probability", s.stuck_probability, kProbability);
  s.stuck_duration = r.get_double(n, p, "stuck_duration", s.stuck_duration, kNonNegative);
  s.outlier_probability = r.get_double(n, p, "outlier_probability", s.outlier_probability, kProbability);
  s.outlier_sigma = r.get_double(n, p, "outlier_sigma", s.outlier_sigma, kNonNegative);
  s.dropout_probability = r.get_double(n, p, "dropout_probability", s.dropout_probability, kProbability);
}

void read_surface_fix(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::SurfaceFixSpec& s,
                      Naming naming) {
  r.expect_map(n, p, keys(naming, {"name", "rate", "noise_sigma", "depth_threshold"}));
  s.name = r.get_string(n, p, "name", s.name);
  s.rate = r.get_double(n, p, "rate", s.rate, kPositive);
  s.noise_sigma = r.get_double(n, p, "noise_sigma", s.noise_sigma, kNonNegative);
  s.depth_threshold = r.get_double(n, p, "depth_threshold", s.depth_threshold, kPositive);
}

}  // namespace navtune::config
