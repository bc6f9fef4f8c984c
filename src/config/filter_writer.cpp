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

// Only the frames that differ from robot_localization's defaults, so that files without frames
// stay as they were.
template <class Line>
void write_frames(const filter::FrameNames& f, const Line& line) {
  const filter::FrameNames defaults;
  if (f.map != defaults.map) line("map_frame", log::yaml_scalar(f.map));
  if (f.odom != defaults.odom) line("odom_frame", log::yaml_scalar(f.odom));
  if (f.base_link != defaults.base_link) line("base_link_frame", log::yaml_scalar(f.base_link));
  if (f.world != f.odom) line("world_frame", log::yaml_scalar(f.world));
}

// navtune's static_transforms key; in a robot_localization file, which has no such parameter, the
// launch file's static_transform_publisher lines as comments.
std::string static_transforms_text(const std::vector<log::FrameTransform>& transforms, bool nested,
                                   const std::string& in) {
  std::string out;
  if (nested) {
    out += in + "# navtune: the static transforms this filter assumes; publish them, e.g.\n";
    for (const log::FrameTransform& t : transforms) {
      out += in + "#   ros2 run tf2_ros static_transform_publisher";
      for (double v : t.translation) out += " " + shortest(v);
      for (double v : t.rotation) out += " " + shortest(v);
      out += " " + t.parent + " " + t.child + "\n";
    }
    return out;
  }
  out += "static_transforms:\n";
  for (const log::FrameTransform& t : transforms) {
    out += "  - {parent: " + log::yaml_scalar(t.parent) + ", child: " + log::yaml_scalar(t.child) +
           ", translation: " + list({t.translation.begin(), t.translation.end()}) +
           ", rotation: " + list({t.rotation.begin(), t.rotation.end()}) + "}\n";
  }
  return out;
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
  // navtune's own record, never in a robot_localization parameter file (the nested export).
  if (c.tuned_on && !nested) {
    const filter::TunedOn& t = *c.tuned_on;
    std::string v = "{study: " + log::yaml_quoted(t.study) + ", scenario: " + log::yaml_quoted(t.scenario);
    if (!t.preset.empty()) v += ", preset: " + log::yaml_quoted(t.preset);
    if (!t.recordings.empty()) {
      v += ", recordings: [";
      for (std::size_t i = 0; i < t.recordings.size(); ++i) v += (i ? ", " : "") + log::yaml_quoted(t.recordings[i]);
      v += "]";
    }
    line("tuned_on", v + "}");
  }
  line("frequency", shortest(c.frequency));
  line("sensor_timeout", shortest(c.sensor_timeout));
  line("two_d_mode", flag(c.two_d_mode));
  line("dynamic_process_noise_covariance", flag(c.base.dynamic_process_noise_covariance));
  line("gravitational_acceleration", shortest(c.gravitational_acceleration));
  line("process_noise_covariance", matrix(c.base.process_noise_covariance, nested));
  line("initial_estimate_covariance", matrix(c.base.initial_estimate_covariance, nested));
  write_frames(c.frames, line);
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
    if (i.type == filter::InputType::Imu)
      line(p + "_remove_gravitational_acceleration", flag(i.remove_gravitational_acceleration));
    if (i.type == filter::InputType::Imu || i.type == filter::InputType::Odom) {
      threshold(p + "_pose_rejection_threshold", i.pose_rejection);
      threshold(p + "_twist_rejection_threshold", i.twist_rejection);
    } else {
      threshold(p + "_rejection_threshold", i.rejection);
    }
    if (i.type == filter::InputType::Imu)
      threshold(p + "_linear_acceleration_rejection_threshold", i.linear_acceleration_rejection);
    if (i.differential) line(p + "_differential", "true");
    if (i.relative) line(p + "_relative", "true");
    if (i.pose_use_child_frame) line(p + "_pose_use_child_frame", "true");
    if (i.queue_size != 1) line(p + "_queue_size", std::to_string(i.queue_size));
    if (nested && (i.covariance_source == filter::CovarianceSource::Automatic ||
                   i.covariance_source == filter::CovarianceSource::Message))
      out += in + "# navtune: R is each message's covariance, as robot_localization takes it.\n";
    else if (nested)
      out += in + "# navtune: robot_localization takes R from each message's covariance; have the sensor\n" + in +
             "# driver publish these variances (one per column of the '" + i.sensor + "' data).\n";
    switch (i.covariance_source) {
      case filter::CovarianceSource::Automatic:
        break;
      case filter::CovarianceSource::Message:
        line(p + "_covariance_source", "message");
        break;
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
  if (!c.static_transforms.empty()) out += "\n" + static_transforms_text(c.static_transforms, nested, in);
  return out;
}

}  // namespace navtune::config
