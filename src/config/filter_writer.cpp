#include "navtune/config/filter_writer.hpp"

#include "navtune/core/number_text.hpp"
#include "navtune/log/yaml_text.hpp"

#include <cmath>

namespace navtune::config {
namespace {

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + shortest(v[i]);
  return s + "]";
}

std::string matrix(const StateMatrix& m, bool full) {
  std::vector<double> v;
  if (full || !m.isDiagonal(0.0)) {
    for (int i = 0; i < kStateSize; ++i)
      for (int j = 0; j < kStateSize; ++j) v.push_back(m(i, j));
  } else {
    for (int i = 0; i < kStateSize; ++i) v.push_back(m(i, i));
  }
  return list(v);
}

std::string mask(const filter::StateMask& m) {
  std::string s = "[";
  for (int i = 0; i < kStateSize; ++i) s += std::string(i ? ", " : "") + (m[i] ? "true" : "false");
  return s + "]";
}

}  // namespace

std::string filter_to_yaml(const filter::FilterConfig& c, const std::string& header_comment,
                           const std::string& ros2_node) {
  const bool nested = !ros2_node.empty();
  const std::string in = nested ? "    " : "";
  std::string out;
  for (std::size_t start = 0; start < header_comment.size();) {
    const std::size_t end = header_comment.find('\n', start);
    out += "# " + header_comment.substr(start, end == std::string::npos ? std::string::npos : end - start) + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (nested) out += ros2_node + ":\n  ros__parameters:\n";
  const auto line = [&](const std::string& key, const std::string& value) { out += in + key + ": " + value + "\n"; };
  const auto flag = [](bool b) { return std::string(b ? "true" : "false"); };
  if (c.type == filter::FilterType::Ukf) {
    if (!nested) line("node", "ukf_localization_node");
    line("alpha", shortest(c.ukf.alpha));
    line("kappa", shortest(c.ukf.kappa));
    line("beta", shortest(c.ukf.beta));
  }
  line("frequency", shortest(c.frequency));
  line("sensor_timeout", shortest(c.sensor_timeout));
  line("two_d_mode", flag(c.two_d_mode));
  line("dynamic_process_noise_covariance", flag(c.base.dynamic_process_noise_covariance));
  line("gravitational_acceleration", shortest(c.gravitational_acceleration));
  line("process_noise_covariance", matrix(c.base.process_noise_covariance, nested));
  line("initial_estimate_covariance", matrix(c.base.initial_estimate_covariance, nested));
  if (!c.base.initial_state.isZero(0.0))
    line("initial_state",
         list(std::vector<double>(c.base.initial_state.data(), c.base.initial_state.data() + kStateSize)));
  for (const filter::InputConfig& i : c.inputs) {
    const std::string& p = i.parameter;
    out += "\n";
    line(p, log::yaml_scalar(i.sensor));
    line(p + "_config", mask(i.config));
    const auto threshold = [&](const std::string& key, double v) {
      if (std::isfinite(v)) line(key, shortest(v));
    };
    if (i.type == filter::InputType::Imu) {
      line(p + "_remove_gravitational_acceleration", flag(i.remove_gravitational_acceleration));
      threshold(p + "_pose_rejection_threshold", i.pose_rejection);
      threshold(p + "_twist_rejection_threshold", i.twist_rejection);
      threshold(p + "_linear_acceleration_rejection_threshold", i.linear_acceleration_rejection);
    } else {
      threshold(p + "_rejection_threshold", i.rejection);
    }
    if (nested)
      out += in + "# navtune: robot_localization takes R from each message's covariance; have the sensor\n" + in +
             "# driver publish these variances (one per column of the '" + i.sensor + "' data).\n";
    switch (i.covariance_source) {
      case filter::CovarianceSource::NoiseStd:
        line(p + "_covariance_source", "noise_std");
        break;
      case filter::CovarianceSource::ReportedStd:
        line(p + "_covariance_source", "reported_std");
        break;
      case filter::CovarianceSource::Variances:
        line(p + "_covariance_source", "variances");
        line(p + "_variances", list(i.variances));
        break;
    }
    if (i.covariance_scale != 1.0) line(p + "_covariance_scale", shortest(i.covariance_scale));
  }
  return out;
}

}  // namespace navtune::config
