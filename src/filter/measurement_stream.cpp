#include "navtune/filter/measurement_stream.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/rotation.hpp"
#include "navtune/filter/frames.hpp"

#include "node_prepare.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace navtune::filter {
namespace {

using log::SensorKind;
using node::PartKind;
using node::PartPreparer;
using node::PartSetup;
using node::Prepared;
using node::Sample;

bool kind_fits(InputType type, SensorKind kind) {
  switch (type) {
    case InputType::Odom:
      return kind == SensorKind::Odometry;
    case InputType::Imu:
      return kind == SensorKind::Imu;
    case InputType::Twist:
      return kind == SensorKind::Dvl || kind == SensorKind::Twist;
    case InputType::Pose:
      return kind == SensorKind::Depth || kind == SensorKind::Usbl || kind == SensorKind::SurfaceFix ||
             kind == SensorKind::Pose || kind == SensorKind::Position;
  }
  return false;
}

// A recorded message type carries every field of its parts; the simulator's kinds carry some.
bool carries_every_field(SensorKind kind) {
  return kind == SensorKind::Odometry || kind == SensorKind::Pose || kind == SensorKind::Twist;
}

std::string state_name(int i) { return std::string(kStateNames[i]); }

CovarianceSource resolved(const InputConfig& in, const log::SensorInfo& info) {
  if (in.covariance_source != CovarianceSource::Automatic) return in.covariance_source;
  return info.per_sample_covariance ? CovarianceSource::Message : CovarianceSource::NoiseStd;
}

// Per data column of the sensor, the variance R uses (all sources but Message).
std::vector<double> column_variances(const InputConfig& in, CovarianceSource source, const log::SensorSeries& s) {
  const std::size_t columns = log::columns_for(s.info.kind).size();
  std::vector<double> var(columns);
  const std::vector<double>* stds = nullptr;
  if (source == CovarianceSource::NoiseStd) stds = &s.info.noise_std;
  if (source == CovarianceSource::ReportedStd) stds = &s.info.reported_std;
  if (stds) {
    if (stds->size() != var.size())
      throw InvalidArgument(in.parameter + ": sensor '" + s.info.name + "' declares no " +
                            (source == CovarianceSource::NoiseStd ? "noise_std" : "reported_std") +
                            " for its columns; give " + in.parameter + "_variances instead");
    for (std::size_t c = 0; c < var.size(); ++c) var[c] = (*stds)[c] * (*stds)[c];
  } else {
    if (in.variances.size() != var.size())
      throw InvalidArgument(in.parameter + "_variances: expected " + std::to_string(var.size()) +
                            " values (one per column of '" + s.info.name + "'), found " +
                            std::to_string(in.variances.size()));
    var = in.variances;
  }
  return var;
}

// The parts robot_localization's callback makes of a message, each with the entries of the
// input's _config it keeps (RosFilter::loadParams: the masks of each CallbackData).
struct PartTemplate {
  const char* suffix;
  PartKind kind;
  int first, last;          // the entries of _config kept
  bool keeps_acceleration;  // the acceleration entries the node forgets to clear
  double threshold;
};

std::vector<PartTemplate> part_templates(const InputConfig& in) {
  switch (in.type) {
    case InputType::Odom:
      return {{".pose", PartKind::Pose, kX, kYaw, true, in.pose_rejection},
              {".twist", PartKind::Twist, kVx, kVyaw, true, in.twist_rejection}};
    case InputType::Pose:
      return {{"", PartKind::Pose, kX, kYaw, false, in.rejection}};
    case InputType::Twist:
      return {{"", PartKind::Twist, kVx, kVyaw, true, in.rejection}};
    case InputType::Imu:
      return {{".orientation", PartKind::ImuOrientation, kRoll, kYaw, false, in.pose_rejection},
              {".angular_velocity", PartKind::ImuAngularVelocity, kVroll, kVyaw, false, in.twist_rejection},
              {".linear_acceleration", PartKind::ImuAcceleration, kAx, kAz, false, in.linear_acceleration_rejection}};
  }
  return {};
}

// robot_localization ignores config entries outside the message's fields (an IMU never gives
// position or velocity, a pose no twist). The simulator's kinds carry only some of a message's
// fields, so a config entry for a field the file lacks is an error there rather than a silent
// zero measurement.
void check_fields(const InputConfig& in, const log::SensorSeries& s) {
  if (carries_every_field(s.info.kind)) return;
  const std::vector<int> states = column_states(s.info.kind);
  for (int k = 0; k < kStateSize; ++k) {
    if (!in.config[k]) continue;
    if (in.type == InputType::Imu && (k < kRoll || (k >= kVx && k <= kVz))) continue;
    if (std::find(states.begin(), states.end(), k) == states.end())
      throw InvalidArgument(in.parameter + "_config enables " + state_name(k) + " but sensor '" + in.sensor +
                            "' does not measure it");
  }
}

class FrameLookup {
 public:
  FrameLookup(const FilterConfig& config, const std::vector<log::FrameTransform>& recorded) : config_(config) {
    for (const auto& t : config.static_transforms) tree_.add(t, "static_transforms");
    for (const auto& t : recorded) {
      // A launch file's static transform and the recording's /tf_static may both give one.
      if (tree_.lookup(t.parent, t.child)) continue;
      tree_.add(t, "the log's transforms");
    }
  }

  /// T_target<-frame for an input's data. A sensor without a frame is taken to be in the target
  /// frame (robot_localization drops pose data without a frame_id, and takes twists and
  /// accelerations to be in base_link).
  RigidTransform require(const InputConfig& in, const std::string& target, const std::string& frame) const {
    if (frame.empty()) return RigidTransform::identity();
    if (const auto t = tree_.lookup(target, frame)) return *t;
    throw InvalidArgument(
        in.parameter + ": no transform from frame '" + frame + "' (sensor '" + in.sensor + "') to '" + target +
        "'; give one under static_transforms, set " +
        (target == config_.frames.world ? std::string("world_frame") : std::string("base_link_frame")) +
        ", or record /tf_static");
  }

  std::optional<RigidTransform> find(const std::string& target, const std::string& source) const {
    return tree_.lookup(target, source);
  }

 private:
  const FilterConfig& config_;
  FrameTree tree_;
};

PartSetup setup_part(const FilterConfig& config, const InputConfig& in, const log::SensorInfo& info,
                     const PartTemplate& t, const FrameLookup& frames) {
  PartSetup setup;
  setup.kind = t.kind;
  for (int k = t.first; k <= t.last; ++k) setup.mask[k] = in.config[k];
  if (t.keeps_acceleration && carries_every_field(info.kind))
    for (int k = kAx; k <= kAz; ++k) setup.mask[k] = in.config[k];
  setup.differential = in.differential;
  setup.relative = in.relative && !in.differential;  // differential wins when both are set
  setup.two_d_mode = config.two_d_mode;
  setup.remove_gravity = in.remove_gravitational_acceleration;
  setup.gravity = config.gravitational_acceleration;
  const std::string& base = config.frames.base_link;
  switch (t.kind) {
    case PartKind::Pose: {
      // Odometry's pose is of base_link, or of the child frame with _pose_use_child_frame.
      const std::string source = in.pose_use_child_frame ? info.child_frame : base;
      if (!source.empty() && source != base) setup.source_from_base = frames.find(source, base);
      if (setup.differential)  // never moved into the world frame; its twist is in the source frame
        setup.base_from_twist_frame = frames.require(in, base, source);
      else
        setup.target_from_frame = frames.require(in, config.frames.world, info.frame);
      break;
    }
    case PartKind::Twist:
      // Odometry's twist is in its child frame.
      setup.target_from_frame = frames.require(in, base, in.type == InputType::Odom ? info.child_frame : info.frame);
      break;
    case PartKind::ImuOrientation:
    case PartKind::ImuAngularVelocity:
    case PartKind::ImuAcceleration:
      setup.target_from_frame = frames.require(in, base, info.frame);
      break;
  }
  return setup;
}

// One sample of a sensor: the row's fields at the states they measure, and its covariance.
class SampleReader {
 public:
  SampleReader(const log::SensorSeries& s, CovarianceSource source, std::vector<double> column_variance,
               double message_scale)
      : series_(s),
        states_(column_states(s.info.kind)),
        message_(source == CovarianceSource::Message),
        column_variance_(std::move(column_variance)),
        message_scale_(message_scale) {}

  void read(std::size_t r, Sample& sample) const {
    const double* row = series_.table.row(r);
    sample.stamp = series_.table.t[r];
    sample.values.setZero();
    sample.covariance.setZero();
    for (std::size_t c = 0; c < states_.size(); ++c) sample.values[states_[c]] = row[c];
    if (!message_) {
      for (std::size_t c = 0; c < states_.size(); ++c) sample.covariance(states_[c], states_[c]) = column_variance_[c];
      return;
    }
    const double* cov = row + states_.size();
    for (const auto& block : log::covariance_blocks(series_.info.kind)) {
      for (std::size_t a = 0; a < block.size(); ++a) {
        for (std::size_t b = a; b < block.size(); ++b) {
          const int i = states_[static_cast<std::size_t>(block[a])], j = states_[static_cast<std::size_t>(block[b])];
          sample.covariance(i, j) = sample.covariance(j, i) = message_scale_ * *cov++;
        }
      }
    }
  }

  double arrival(std::size_t r) const {
    return series_.info.receive_times ? series_.table.at(r, series_.table.cols() - 1) : series_.table.t[r];
  }

 private:
  const log::SensorSeries& series_;
  std::vector<int> states_;
  bool message_;
  std::vector<double> column_variance_;
  double message_scale_;  // the input's covariance_scale, on each message's covariance
};

// A part's prepared measurements before they are merged into the stream.
struct PartOutput {
  std::vector<double> stamp, arrival, values, covariances;
  std::vector<std::uint8_t> terms;
};

// Whether every prepared sample of a part shares one diagonal R (then only the part keeps it).
bool same_diagonal(const StateMatrix& r, const MeasurementPart& part, bool first) {
  for (int j : part.indices) {
    for (int l : part.indices)
      if (j != l && r(j, l) != 0.0) return false;
    if (!first && r(j, j) != part.variance[j]) return false;
  }
  return true;
}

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

MeasurementStream prepare_measurements(const FilterConfig& config, const std::vector<log::SensorSeries>& sensors,
                                       const std::vector<log::FrameTransform>& recorded_transforms) {
  MeasurementStream stream;
  stream.gravitational_acceleration = config.gravitational_acceleration;
  const FrameLookup frames(config, recorded_transforms);
  std::vector<PartOutput> outputs;
  for (std::size_t i = 0; i < config.inputs.size(); ++i) {
    const InputConfig& in = config.inputs[i];
    const auto it =
        std::find_if(sensors.begin(), sensors.end(), [&](const auto& s) { return s.info.name == in.sensor; });
    if (it == sensors.end()) throw InvalidArgument(in.parameter + ": the log has no sensor '" + in.sensor + "'");
    const log::SensorSeries& s = *it;
    if (!kind_fits(in.type, s.info.kind))
      throw InvalidArgument(in.parameter + ": sensor '" + in.sensor + "' is a " +
                            std::string(log::to_string(s.info.kind)) + ", which does not fit this input type");
    check_fields(in, s);
    const CovarianceSource source = resolved(in, s.info);
    if (source == CovarianceSource::Message && !s.info.per_sample_covariance)
      throw InvalidArgument(in.parameter + "_covariance_source: sensor '" + in.sensor +
                            "' carries no per-sample covariance in the log");
    std::vector<double> variance;
    if (source != CovarianceSource::Message) variance = column_variances(in, source, s);
    for (double& v : variance) v *= in.covariance_scale;
    const SampleReader reader(s, source, std::move(variance), in.covariance_scale);

    // The input's parts, skipping those with nothing to fuse (the node never subscribes them).
    std::vector<PartPreparer> preparers;
    std::vector<std::size_t> part_index;
    for (const PartTemplate& t : part_templates(in)) {
      PartSetup setup = setup_part(config, in, s.info, t, frames);
      if (std::none_of(setup.mask.begin(), setup.mask.end(), [](bool b) { return b; })) continue;
      MeasurementPart part;
      part.input = static_cast<int>(i);
      part.name = in.parameter + t.suffix;
      part.rejection_threshold = t.threshold;
      part.lever_arm =
          setup.differential ? setup.base_from_twist_frame.translation : setup.target_from_frame.translation;
      part.mount = setup.target_from_frame.rotation;
      part_index.push_back(stream.parts.size());
      stream.parts.push_back(std::move(part));
      preparers.emplace_back(std::move(setup));
      outputs.emplace_back();
    }

    // Every sample through every part, in the order the node's callbacks see them.
    Sample sample;
    for (std::size_t r = 0; r < s.table.rows(); ++r) {
      reader.read(r, sample);
      // The node drops data stamped at or before its last set_pose, initially time 0; a
      // simulated log's clock starts at 0 with the mission, so only recordings are held to it.
      if (s.info.receive_times && !(sample.stamp > 0.0)) continue;
      const double arrival = reader.arrival(r);
      for (std::size_t j = 0; j < preparers.size(); ++j) {
        const std::optional<Prepared> prepared = preparers[j].prepare(sample);
        if (!prepared) continue;
        MeasurementPart& part = stream.parts[part_index[j]];
        PartOutput& out = outputs[part_index[j]];
        const bool first = out.stamp.empty();
        if (first) {
          part.mask = prepared->mask;
          for (int k = 0; k < kStateSize; ++k) {
            if (!part.mask[k]) continue;
            part.indices.push_back(k);
            part.variance[k] = prepared->r(k, k);
            part.forced[k] = config.two_d_mode && (k == kZ || k == kRoll || k == kPitch || k == kVz || k == kVroll ||
                                                   k == kVpitch || k == kAz);
          }
        } else if (prepared->mask != part.mask) {
          throw InvalidArgument(in.parameter + ": the entries fused changed between samples (a bug)");
        }
        if (!part.per_sample_covariance && !same_diagonal(prepared->r, part, first)) {
          // From here on R is kept per sample; the samples so far had the part's variance.
          part.per_sample_covariance = true;
          const std::size_t m = part.indices.size();
          for (std::size_t n = 0; n < out.stamp.size(); ++n) {
            for (std::size_t a = 0; a < m; ++a)
              for (std::size_t b = 0; b < m; ++b)
                out.covariances.push_back(a == b ? part.variance[part.indices[a]] : 0.0);
          }
        }
        out.stamp.push_back(sample.stamp);
        out.arrival.push_back(arrival);
        for (int k : part.indices) out.values.push_back(prepared->z[k]);
        if (part.per_sample_covariance)
          for (int a : part.indices)
            for (int b : part.indices) out.covariances.push_back(prepared->r(a, b));
        out.terms.push_back(prepared->state_terms);
      }
    }
  }
  if (stream.parts.size() > 65535) throw InvalidArgument("too many measurement parts");

  // Merge all parts' samples by (arrival, part order): a stable sort over the concatenation.
  struct Entry {
    double arrival;
    std::uint16_t part;
    std::uint32_t row;
  };
  std::vector<Entry> entries;
  bool any_receive_time = false, any_state_term = false, any_per_sample = false;
  for (std::size_t p = 0; p < outputs.size(); ++p) {
    const PartOutput& out = outputs[p];
    for (std::size_t r = 0; r < out.stamp.size(); ++r) {
      entries.push_back({out.arrival[r], static_cast<std::uint16_t>(p), static_cast<std::uint32_t>(r)});
      any_receive_time |= out.arrival[r] != out.stamp[r];
      any_state_term |= out.terms[r] != kNoStateTerm;
    }
    any_per_sample |= stream.parts[p].per_sample_covariance;
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.arrival < b.arrival; });
  const std::size_t n = entries.size();
  stream.time.reserve(n);
  stream.part.reserve(n);
  stream.offset.reserve(n);
  if (any_receive_time) stream.arrival.reserve(n);
  if (any_state_term) stream.state_terms.reserve(n);
  if (any_per_sample) stream.covariance_offset.reserve(n);
  for (const Entry& e : entries) {
    const MeasurementPart& part = stream.parts[e.part];
    const PartOutput& out = outputs[e.part];
    const std::size_t m = part.indices.size();
    stream.time.push_back(out.stamp[e.row]);
    stream.part.push_back(e.part);
    stream.offset.push_back(static_cast<std::uint32_t>(stream.values.size()));
    stream.values.insert(stream.values.end(), out.values.begin() + static_cast<std::ptrdiff_t>(e.row * m),
                         out.values.begin() + static_cast<std::ptrdiff_t>((e.row + 1) * m));
    if (any_receive_time) stream.arrival.push_back(e.arrival);
    if (any_state_term) stream.state_terms.push_back(out.terms[e.row]);
    if (any_per_sample) {
      stream.covariance_offset.push_back(static_cast<std::uint32_t>(stream.covariances.size()));
      if (part.per_sample_covariance)
        stream.covariances.insert(stream.covariances.end(),
                                  out.covariances.begin() + static_cast<std::ptrdiff_t>(e.row * m * m),
                                  out.covariances.begin() + static_cast<std::ptrdiff_t>((e.row + 1) * m * m));
    }
  }
  if (stream.values.size() > 0xffffffffu || stream.covariances.size() > 0xffffffffu)
    throw InvalidArgument("the log holds more measurement values than a stream indexes (2^32)");
  return stream;
}

Vec3 state_term(const MeasurementStream& stream, std::size_t i, const StateVector& x, const Vec3& alpha) {
  const std::uint8_t terms = stream.state_terms_of(i);
  const MeasurementPart& part = stream.parts[stream.part[i]];
  const Vec3& t = part.lever_arm;
  const Vec3 omega = x.segment<3>(kVroll);
  Vec3 term = Vec3::Zero();
  if (terms & kTwistLeverArm) term += t.cross(omega);
  if (terms & kAccelerationLeverArm) term += t.cross(alpha) - t.cross(omega).cross(omega);
  if (terms & kGravityFromState) {
    const Mat3 orientation = rotation_from_rpy(x.segment<3>(kRoll)) * part.mount;
    term -= part.mount * (orientation.transpose() * Vec3(0.0, 0.0, stream.gravitational_acceleration));
  }
  return term;
}

StateTermInputs state_term_adjoint(const MeasurementStream& stream, std::size_t i, const StateTermInputs& at,
                                   const Vec3& term_bar) {
  const std::uint8_t terms = stream.state_terms_of(i);
  const MeasurementPart& part = stream.parts[stream.part[i]];
  const Vec3& t = part.lever_arm;
  const Vec3& omega = at.rate;
  StateTermInputs bar;
  // d/d omega of  term_bar . (t x omega)  is  term_bar x t.
  if (terms & kTwistLeverArm) bar.rate += term_bar.cross(t);
  if (terms & kAccelerationLeverArm) {
    // term = t x alpha - (t x omega) x omega = t x alpha + omega x u, u = t x omega:
    // d/d omega = u x term_bar + (term_bar x omega) x t.
    const Vec3 u = t.cross(omega);
    bar.angular_acceleration += term_bar.cross(t);
    bar.rate += u.cross(term_bar) + term_bar.cross(omega).cross(t);
  }
  if (terms & kGravityFromState) {
    // term = -M M^T R^T g with R = Rz(y) Ry(p) Rx(r): d/d theta = -g^T (dR/d theta) M M^T term_bar.
    const Vec3 g(0.0, 0.0, stream.gravitational_acceleration);
    const Vec3 u = part.mount * (part.mount.transpose() * term_bar);
    const Mat3 rx = rotation_from_rpy(at.rpy[0], 0.0, 0.0), ry = rotation_from_rpy(0.0, at.rpy[1], 0.0),
               rz = rotation_from_rpy(0.0, 0.0, at.rpy[2]);
    const auto skew = [](const Vec3& v) {
      Mat3 s;
      s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
      return s;
    };
    const Mat3 d_roll = rz * ry * rx * skew(Vec3::UnitX());
    const Mat3 d_pitch = rz * ry * skew(Vec3::UnitY()) * rx;
    const Mat3 d_yaw = skew(Vec3::UnitZ()) * rz * ry * rx;
    bar.rpy += Vec3(-g.dot(d_roll * u), -g.dot(d_pitch * u), -g.dot(d_yaw * u));
  }
  return bar;
}

MeasurementFeed::MeasurementFeed(const MeasurementStream& stream, const std::vector<double>& scales)
    : stream_(stream), scales_(scales), parts_(stream.parts.size()) {
  if (!scales.empty() && scales.size() != stream.parts.size())
    throw InvalidArgument("expected " + std::to_string(stream.parts.size()) +
                          " measurement scales (one per measurement part), found " + std::to_string(scales.size()));
  if (scales_.empty()) scales_.assign(stream.parts.size(), 1.0);
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const MeasurementPart& part = stream.parts[p];
    Measurement& m = parts_[p];
    for (int k : part.indices) m.set(k, 0.0, part.forced[k] ? part.variance[k] : scales_[p] * part.variance[k]);
    m.rejection_threshold = part.rejection_threshold;
    m.source_id = static_cast<int>(p);
  }
  if (!stream.state_terms.empty()) {
    term_slot_.resize(stream.size());
    std::uint32_t terms = 0;
    for (std::size_t i = 0; i < stream.size(); ++i)
      term_slot_[i] = stream.state_terms[i] == kNoStateTerm ? kNoTermSlot : terms++;
    state_term_.assign(terms, Vec3::Zero());
    inputs_.assign(terms, StateTermInputs{});
  }
}

void MeasurementFeed::arrive(std::size_t i, const StateVector& state, const Vec3& angular_acceleration) {
  if (stream_.state_terms_of(i) == kNoStateTerm) return;
  state_term_[term_slot_[i]] = state_term(stream_, i, state, angular_acceleration);
  inputs_[term_slot_[i]] = {state.segment<3>(kRoll), state.segment<3>(kVroll), angular_acceleration};
}

const Measurement& MeasurementFeed::at(std::size_t i) {
  const std::size_t p = stream_.part[i];
  const MeasurementPart& part = stream_.parts[p];
  Measurement& m = parts_[p];
  m.time = stream_.time[i];
  const double* v = stream_.values_of(i);
  const std::size_t n = part.indices.size();
  for (std::size_t j = 0; j < n; ++j) m.values[part.indices[j]] = v[j];
  if (stream_.state_terms_of(i) != kNoStateTerm) {
    // The twist lever arm adds to vx..vz, the acceleration terms to ax..az (forced entries stay 0).
    const int first = (stream_.state_terms_of(i) & kTwistLeverArm) ? kVx : kAx;
    for (int k = first; k < first + 3; ++k)
      if (part.mask[k] && !part.forced[k]) m.values[k] += state_term_[term_slot_[i]][k - first];
  }
  if (part.per_sample_covariance) {
    const double* c = stream_.covariance_of(i);
    const double scale = scales_[p];
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) {
        const int ka = part.indices[a], kb = part.indices[b];
        const bool forced_variance = a == b && part.forced[ka];
        m.covariance(ka, kb) = forced_variance ? c[a * n + b] : scale * c[a * n + b];
      }
    }
  }
  return m;
}

}  // namespace navtune::filter
