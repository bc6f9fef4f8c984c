#include "navtune/filter/measurement_stream.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace navtune::filter {
namespace {

using log::SensorKind;

bool kind_fits(InputType type, SensorKind kind) {
  switch (type) {
    case InputType::Imu:
      return kind == SensorKind::Imu;
    case InputType::Twist:
      return kind == SensorKind::Dvl;
    case InputType::Pose:
      return kind == SensorKind::Depth || kind == SensorKind::Usbl || kind == SensorKind::SurfaceFix;
  }
  return false;
}

std::string state_name(int i) { return std::string(kStateNames[i]); }

// Per data column of the sensor, the variance R uses.
std::vector<double> column_variances(const InputConfig& in, const log::SensorSeries& s) {
  std::vector<double> var(s.table.cols());
  const std::vector<double>* stds = nullptr;
  if (in.covariance_source == CovarianceSource::NoiseStd) stds = &s.info.noise_std;
  if (in.covariance_source == CovarianceSource::ReportedStd) stds = &s.info.reported_std;
  if (stds) {
    if (stds->size() != var.size())
      throw InvalidArgument(in.parameter + ": sensor '" + s.info.name + "' declares no " +
                            (in.covariance_source == CovarianceSource::NoiseStd ? "noise_std" : "reported_std") +
                            " for its columns; give " + in.parameter + "_variances instead");
    for (std::size_t c = 0; c < var.size(); ++c) var[c] = (*stds)[c] * (*stds)[c];
  } else {
    if (in.variances.size() != var.size())
      throw InvalidArgument(in.parameter + "_variances: expected " + std::to_string(var.size()) +
                            " values (one per column of '" + s.info.name + "'), found " +
                            std::to_string(in.variances.size()));
    var = in.variances;
  }
  for (double& v : var) v *= in.covariance_scale;
  return var;
}

struct PartSource {
  std::size_t sensor;        // index into sensors
  std::vector<int> columns;  // data column per enabled state (part.indices order)
  bool remove_gravity = false;
  int gravity_part = -1;  // for linear acceleration: columns of orientation used for gravity
};

}  // namespace

std::vector<int> column_states(SensorKind kind) {
  switch (kind) {
    case SensorKind::Imu:
      return {kRoll, kPitch, kYaw, kVroll, kVpitch, kVyaw, kAx, kAy, kAz};
    case SensorKind::Dvl:
      return {kVx, kVy, kVz};
    case SensorKind::Depth:
      return {kZ};
    case SensorKind::Usbl:
      return {kX, kY, kZ};
    case SensorKind::SurfaceFix:
      return {kX, kY};
    case SensorKind::Odometry:
      return {kX, kY, kZ, kRoll, kPitch, kYaw, kVx, kVy, kVz, kVroll, kVpitch, kVyaw};
    case SensorKind::Pose:
      return {kX, kY, kZ, kRoll, kPitch, kYaw};
    case SensorKind::Twist:
      return {kVx, kVy, kVz, kVroll, kVpitch, kVyaw};
    case SensorKind::Position:
      return {kX, kY, kZ};
  }
  return {};
}

MeasurementStream prepare_measurements(const FilterConfig& config, const std::vector<log::SensorSeries>& sensors) {
  MeasurementStream stream;
  std::vector<PartSource> sources;
  for (std::size_t i = 0; i < config.inputs.size(); ++i) {
    const InputConfig& in = config.inputs[i];
    const auto it =
        std::find_if(sensors.begin(), sensors.end(), [&](const auto& s) { return s.info.name == in.sensor; });
    if (it == sensors.end()) throw InvalidArgument(in.parameter + ": the log has no sensor '" + in.sensor + "'");
    const log::SensorSeries& s = *it;
    if (!kind_fits(in.type, s.info.kind))
      throw InvalidArgument(in.parameter + ": sensor '" + in.sensor + "' is a " +
                            std::string(log::to_string(s.info.kind)) + ", which does not fit this input type");
    const std::vector<int> states = column_states(s.info.kind);
    const std::vector<double> var = column_variances(in, s);
    // robot_localization ignores config entries outside the message's fields (an IMU never
    // gives position or velocity); navtune's logs carry only some fields, so a config entry
    // for a field the file lacks is an error rather than a silent zero measurement.
    for (int k = 0; k < kStateSize; ++k) {
      if (!in.config[k]) continue;
      const bool outside_imu = in.type == InputType::Imu && (k < kRoll || (k >= kVx && k <= kVz));
      if (outside_imu) continue;
      if (std::find(states.begin(), states.end(), k) == states.end())
        throw InvalidArgument(in.parameter + "_config enables " + state_name(k) + " but sensor '" + in.sensor +
                              "' does not measure it");
    }
    struct Group {
      const char* suffix;
      int first, last;
      double threshold;
    };
    std::vector<Group> groups;
    if (in.type == InputType::Imu)
      groups = {{".orientation", kRoll, kYaw, in.pose_rejection},
                {".angular_velocity", kVroll, kVyaw, in.twist_rejection},
                {".linear_acceleration", kAx, kAz, in.linear_acceleration_rejection}};
    else
      groups = {{"", 0, kStateSize - 1, in.rejection}};
    for (const Group& g : groups) {
      MeasurementPart part;
      part.input = static_cast<int>(i);
      part.name = in.parameter + g.suffix;
      part.rejection_threshold = g.threshold;
      PartSource src{static_cast<std::size_t>(it - sensors.begin()), {}, false, -1};
      for (std::size_t c = 0; c < states.size(); ++c) {
        const int k = states[c];
        if (k < g.first || k > g.last || !in.config[k]) continue;
        part.mask[k] = true;
        part.indices.push_back(k);
        part.variance[k] = var[c];
        src.columns.push_back(static_cast<int>(c));
      }
      if (config.two_d_mode) {
        // robot_localization's forceTwoD, on every part: z, roll, pitch, vz, vroll, vpitch and az
        // are fused as 0 with variance 1e-6, measured or not.
        for (int k : {kZ, kRoll, kPitch, kVz, kVroll, kVpitch, kAz}) {
          part.mask[k] = true;
          part.forced[k] = true;
          part.variance[k] = 1e-6;
        }
        part.indices.clear();
        src.columns.clear();
        for (int k = 0; k < kStateSize; ++k) {
          if (!part.mask[k]) continue;
          part.indices.push_back(k);
          const auto pos = std::find(states.begin(), states.end(), k);
          src.columns.push_back(part.forced[k] || pos == states.end() ? -1 : static_cast<int>(pos - states.begin()));
        }
      }
      if (part.indices.empty()) continue;
      src.remove_gravity = in.type == InputType::Imu && g.first == kAx && in.remove_gravitational_acceleration;
      stream.parts.push_back(std::move(part));
      sources.push_back(std::move(src));
    }
  }
  if (stream.parts.size() > 65535) throw InvalidArgument("too many measurement parts");

  // Merge all parts' samples by (time, part order): a stable sort over the concatenation.
  struct Entry {
    double time;
    std::uint16_t part;
    std::uint32_t row;
  };
  std::vector<Entry> entries;
  for (std::size_t p = 0; p < stream.parts.size(); ++p) {
    const auto& t = sensors[sources[p].sensor].table.t;
    for (std::size_t r = 0; r < t.size(); ++r)
      entries.push_back({t[r], static_cast<std::uint16_t>(p), static_cast<std::uint32_t>(r)});
  }
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
  stream.time.reserve(entries.size());
  stream.part.reserve(entries.size());
  stream.offset.reserve(entries.size());
  for (const Entry& e : entries) {
    const MeasurementPart& part = stream.parts[e.part];
    const PartSource& src = sources[e.part];
    const log::Table& table = sensors[src.sensor].table;
    const double* row = table.row(e.row);
    stream.time.push_back(e.time);
    stream.part.push_back(e.part);
    stream.offset.push_back(static_cast<std::uint32_t>(stream.values.size()));
    Vec3 gravity_in_sensor = Vec3::Zero();
    if (src.remove_gravity) {
      // robot_localization subtracts R(q_imu)^T [0, 0, g] using the IMU's own orientation.
      const Mat3 r = rotation_from_rpy(row[0], row[1], row[2]);
      gravity_in_sensor = r.transpose() * Vec3(0.0, 0.0, config.gravitational_acceleration);
    }
    for (std::size_t j = 0; j < part.indices.size(); ++j) {
      const int k = part.indices[j];
      const int c = src.columns[j];
      double v = c >= 0 ? row[c] : 0.0;  // two_d_mode's forced entries are 0
      if (src.remove_gravity && k >= kAx) v -= gravity_in_sensor[k - kAx];
      stream.values.push_back(v);
    }
  }
  return stream;
}

MeasurementFeed::MeasurementFeed(const MeasurementStream& stream, const std::vector<double>& scales)
    : stream_(stream), parts_(stream.parts.size()) {
  if (!scales.empty() && scales.size() != stream.parts.size())
    throw InvalidArgument("expected " + std::to_string(stream.parts.size()) +
                          " measurement scales (one per measurement part), found " + std::to_string(scales.size()));
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const MeasurementPart& part = stream.parts[p];
    const double scale = scales.empty() ? 1.0 : scales[p];
    Measurement& m = parts_[p];
    for (int k : part.indices) m.set(k, 0.0, part.forced[k] ? part.variance[k] : scale * part.variance[k]);
    m.rejection_threshold = part.rejection_threshold;
    m.source_id = static_cast<int>(p);
  }
}

const Measurement& MeasurementFeed::at(std::size_t i) {
  const MeasurementPart& part = stream_.parts[stream_.part[i]];
  Measurement& m = parts_[stream_.part[i]];
  m.time = stream_.time[i];
  const double* v = stream_.values_of(i);
  for (std::size_t j = 0; j < part.indices.size(); ++j) m.values[part.indices[j]] = v[j];
  return m;
}

}  // namespace navtune::filter
