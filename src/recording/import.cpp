#include "navtune/recording/import.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string_view>

#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/recording/conversions.hpp"
#include "navtune/recording/reader.hpp"

namespace navtune::recording {
namespace {

using log::SensorKind;

constexpr std::string_view kDefaultTransformsTopic = "/tf_static";
// The frame of imported GNSS positions: east, north, up about the datum.
constexpr std::string_view kLocalEnuFrame = "local_enu";

// ---------------------------------------------------------------------------------------------
// The mapping against the recording: each entry's topic, type and settings.

// The settings of a sensor entry beyond topic, name and type, per message type.
std::vector<std::string> settings_for(MessageType type) {
  switch (type) {
    case MessageType::TwistStamped:
      return {"variances"};
    case MessageType::FluidPressure:
      return {"water_density", "surface_pressure", "pressure_unit", "gravity", "variances"};
    case MessageType::NavSatFix:
      return {"datum"};
    default:
      return {};
  }
}

std::vector<std::string> required_settings(MessageType type) {
  switch (type) {
    case MessageType::TwistStamped:
      return {"variances"};
    case MessageType::FluidPressure:
      return {"water_density", "surface_pressure"};
    default:
      return {};
  }
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string importable_types() {
  std::vector<std::string> names;
  for (int t = 1; t <= static_cast<int>(MessageType::NavSatFix); ++t) names.emplace_back(type_name(MessageType(t)));
  return join(names);
}

std::string topic_list(const Reader& reader) {
  std::vector<std::string> names;
  for (const auto& t : reader.topics()) names.push_back(t.name + " (" + t.type + ")");
  return names.empty() ? "no topics" : join(names);
}

[[noreturn]] void mapping_error(const ImportMapping& mapping, MappingLocation at, const std::string& key,
                                const std::string& problem) {
  throw ConfigError(mapping.file, at.line, at.column, key, problem);
}

MappingLocation location_of(const SensorMapping& entry, const std::string& key) {
  const auto it = entry.written.find(key);
  return it == entry.written.end() ? entry.location : it->second;
}

// The topic an entry maps, checked against what the recording holds and what the entry sets.
const TopicInfo& checked_topic(const ImportMapping& mapping, const SensorMapping& entry, const Reader& reader) {
  const std::string topic_key = entry.key_path + ".topic";
  const TopicInfo* topic = reader.find_topic(entry.topic);
  if (!topic)
    mapping_error(mapping, location_of(entry, "topic"), topic_key,
                  "topic '" + entry.topic + "' is not in the recording " + reader.path().string() + "; it has " +
                      topic_list(reader));
  const std::string where = "topic '" + topic->name + "' is of type " + topic->type;
  if (!entry.expected_type.empty() && normalise_type(entry.expected_type) != topic->type)
    mapping_error(mapping, location_of(entry, "type"), entry.key_path + ".type",
                  "expected type " + normalise_type(entry.expected_type) + ", but " + where);
  if (topic->decoded_as == MessageType::TFMessage)
    mapping_error(mapping, location_of(entry, "topic"), topic_key,
                  where + ": its transforms go to the manifest (the mapping's 'transforms:'), not to a sensor");
  if (topic->decoded_as == MessageType::Unknown)
    mapping_error(mapping, location_of(entry, "topic"), topic_key,
                  where + ", which navtune does not import (it imports " + importable_types() + ")");
  const std::vector<std::string> allowed = settings_for(topic->decoded_as);
  for (const auto& [key, at] : entry.written) {
    if (key == "topic" || key == "name" || key == "type") continue;
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      mapping_error(
          mapping, at, entry.key_path + "." + key,
          "does not apply to " + where +
              (allowed.empty() ? std::string(" (it takes no settings)") : " (it takes " + join(allowed) + ")"));
  }
  for (const auto& key : required_settings(topic->decoded_as)) {
    if (!entry.written.count(key))
      mapping_error(mapping, entry.location, entry.key_path + "." + key,
                    "missing; " + where +
                        (topic->decoded_as == MessageType::TwistStamped
                             ? ", which carries no covariance: give the 6 variances of vx vy vz wx wy wz"
                             : ", which needs water_density (kg/m^3) and surface_pressure (in pressure_unit)"));
  }
  if (entry.written.count("variances")) {
    const std::size_t want = topic->decoded_as == MessageType::TwistStamped ? 6 : 1;
    if (entry.variances.size() != want)
      mapping_error(mapping, location_of(entry, "variances"), entry.key_path + ".variances",
                    "expected " + std::to_string(want) + " variance" + (want == 1 ? " (m^2, of z)" : "s") + " for " +
                        where + ", found " + std::to_string(entry.variances.size()));
  }
  return *topic;
}

// ---------------------------------------------------------------------------------------------
// Messages into rows.

double seconds_of(std::int64_t ns) {
  // As ROS 1's toSec(): whole seconds plus 1e-9 * nanoseconds, in double precision.
  std::int64_t sec = ns / 1'000'000'000;
  std::int64_t nsec = ns % 1'000'000'000;
  if (nsec < 0) {
    --sec;
    nsec += 1'000'000'000;
  }
  return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
}

std::string number(double v) { return shortest(v); }

// The message a sensor is reading, for errors naming the recording, topic and index.
struct MessageContext {
  const std::string& file;
  const Message& message;

  [[noreturn]] void fail(const std::string& problem) const {
    throw RecordingError(file, message.topic->name, message.index, problem);
  }
  // Field names are built only for an error: the fast path allocates nothing.
  void finite(double v, std::string_view field, std::string_view component = {}) const {
    if (!std::isfinite(v))
      fail("field " + std::string(field) + std::string(component) + " is " + number(v) +
           " (navtune refuses NaN and infinite values)");
  }
  void finite(const Vector3& v, std::string_view field) const {
    finite(v.x, field, ".x");
    finite(v.y, field, ".y");
    finite(v.z, field, ".z");
  }
  void finite(const Quaternion& q, std::string_view field) const {
    finite(q.x, field, ".x");
    finite(q.y, field, ".y");
    finite(q.z, field, ".z");
    finite(q.w, field, ".w");
  }
  template <std::size_t N>
  void finite(const std::array<double, N>& values, std::string_view field) const {
    for (std::size_t i = 0; i < N; ++i) {
      if (!std::isfinite(values[i])) finite(values[i], field, "[" + std::to_string(i) + "]");
    }
  }
};

// One log sensor being filled from its topic.
class SensorBuilder {
 public:
  SensorBuilder(const SensorMapping& mapping, const TopicInfo& topic, const std::string& file)
      : mapping_(mapping), file_(file) {
    series_.info.name = mapping.name;
    series_.info.kind = *kind_for(topic.decoded_as);
    series_.info.per_sample_covariance = true;
    series_.info.receive_times = true;
    series_.table.columns = log::table_columns(series_.info);
    series_.table.reserve(static_cast<std::size_t>(topic.message_count));
    row_.resize(series_.table.cols());
    report_.sensor = mapping.name;
    report_.topic = topic.name;
    report_.type = topic.type;
    report_.messages = topic.message_count;
    if (mapping.datum) enu_.emplace(*mapping.datum);
  }

  void add(const Message& m) {
    const MessageContext context{file_, m};
    std::visit([&](const auto& payload) { add_payload(context, payload); }, m.data);
  }

  /// The message index of the first and of the last row (valid when there are rows).
  std::uint64_t first_message_index() const { return first_index_; }
  std::uint64_t last_message_index() const { return last_index_; }

  // The series with its frame, rate and conversion parameters; the report of what was kept.
  log::SensorSeries finish(SensorImport& report) {
    report_.rows = series_.table.rows();
    report = report_;
    set_rate();
    if (enu_) {
      series_.info.parameters["datum_latitude"] = enu_->datum().latitude;
      series_.info.parameters["datum_longitude"] = enu_->datum().longitude;
      series_.info.parameters["datum_altitude"] = enu_->datum().altitude;
    }
    if (series_.info.kind == SensorKind::Depth) {
      series_.info.parameters["water_density"] = mapping_.water_density;
      series_.info.parameters["surface_pressure_pa"] = mapping_.surface_pressure * mapping_.pascals_per_unit;
      series_.info.parameters["gravity"] = mapping_.gravity;
    }
    return std::move(series_);
  }

 private:
  // --- One alternative of the payload each ---
  void add_payload(const MessageContext&, const std::monostate&) {}
  void add_payload(const MessageContext&, const TFMessage&) {}

  void add_payload(const MessageContext& c, const Imu& m) {
    c.finite(m.orientation, "orientation");
    c.finite(m.orientation_covariance, "orientation_covariance");
    c.finite(m.angular_velocity, "angular_velocity");
    c.finite(m.angular_velocity_covariance, "angular_velocity_covariance");
    c.finite(m.linear_acceleration, "linear_acceleration");
    c.finite(m.linear_acceleration_covariance, "linear_acceleration_covariance");
    begin_row(c, m.header);
    put_rpy(m.orientation);
    put(m.angular_velocity);
    put(m.linear_acceleration);
    put_upper(m.orientation_covariance);
    put_upper(m.angular_velocity_covariance);
    put_upper(m.linear_acceleration_covariance);
    end_row(c);
  }

  void add_payload(const MessageContext& c, const Odometry& m) {
    check_pose(c, m.pose);
    check_twist(c, m.twist);
    if (rows() == 0) series_.info.child_frame = m.child_frame_id;
    if (m.child_frame_id != series_.info.child_frame)
      c.fail("child_frame_id changes from '" + series_.info.child_frame + "' to '" + m.child_frame_id +
             "' (navtune keeps one frame per sensor)");
    begin_row(c, m.header);
    put_pose(m.pose.pose);
    put_twist(m.twist.twist);
    put_upper(m.pose.covariance);
    put_upper(m.twist.covariance);
    end_row(c);
  }

  void add_payload(const MessageContext& c, const PoseWithCovarianceStamped& m) {
    check_pose(c, m.pose);
    begin_row(c, m.header);
    put_pose(m.pose.pose);
    put_upper(m.pose.covariance);
    end_row(c);
  }

  void add_payload(const MessageContext& c, const TwistWithCovarianceStamped& m) {
    check_twist(c, m.twist);
    begin_row(c, m.header);
    put_twist(m.twist.twist);
    put_upper(m.twist.covariance);
    end_row(c);
  }

  void add_payload(const MessageContext& c, const TwistStamped& m) {
    c.finite(m.twist.linear, "twist.linear");
    c.finite(m.twist.angular, "twist.angular");
    begin_row(c, m.header);
    put_twist(m.twist);
    Covariance6 covariance{};  // the mapping's variances on the diagonal
    for (std::size_t i = 0; i < 6; ++i) covariance[i * 7] = mapping_.variances[i];
    put_upper(covariance);
    end_row(c);
  }

  void add_payload(const MessageContext& c, const FluidPressure& m) {
    c.finite(m.fluid_pressure, "fluid_pressure");
    c.finite(m.variance, "variance");
    begin_row(c, m.header);
    put(depth_from_pressure(m.fluid_pressure, mapping_));
    // FluidPressure defines a variance of 0 as "unknown": the mapping's, when it gives one.
    const bool unknown = m.variance == 0.0 && !mapping_.variances.empty();
    put(unknown ? mapping_.variances[0] : depth_variance(m.variance, mapping_));
    end_row(c);
  }

  void add_payload(const MessageContext& c, const NavSatFix& m) {
    if (m.status.status < 0) {  // STATUS_NO_FIX: its numbers mean nothing (often NaN)
      ++report_.no_fix;
      return;
    }
    c.finite(m.latitude, "latitude");
    c.finite(m.longitude, "longitude");
    c.finite(m.altitude, "altitude");
    c.finite(m.position_covariance, "position_covariance");
    if (std::fabs(m.latitude) > 90.0) c.fail("field latitude is " + number(m.latitude) + ", outside [-90, 90] degrees");
    if (std::fabs(m.longitude) > 180.0)
      c.fail("field longitude is " + number(m.longitude) + ", outside [-180, 180] degrees");
    if (!enu_) enu_.emplace(GeodeticDatum{m.latitude, m.longitude, m.altitude});  // datum: first_fix
    begin_row(c, m.header);
    if (rows() == 0) {  // the data are in the local ENU frame; the fixes' frame is the antenna's
      series_.info.child_frame = series_.info.frame;
      series_.info.frame = std::string(kLocalEnuFrame);
    }
    put(enu_->forward(m.latitude, m.longitude, m.altitude));
    put_upper(m.position_covariance);  // already east, north, up
    end_row(c);
  }

  static void check_pose(const MessageContext& c, const PoseWithCovariance& p) {
    c.finite(p.pose.position, "pose.pose.position");
    c.finite(p.pose.orientation, "pose.pose.orientation");
    c.finite(p.covariance, "pose.covariance");
  }
  static void check_twist(const MessageContext& c, const TwistWithCovariance& t) {
    c.finite(t.twist.linear, "twist.twist.linear");
    c.finite(t.twist.angular, "twist.twist.angular");
    c.finite(t.covariance, "twist.covariance");
  }

  // --- Rows ---
  std::size_t rows() const { return series_.table.rows(); }
  // The messages' header.frame_id (a position's frame is the local ENU frame instead).
  const std::string& message_frame() const {
    return series_.info.kind == SensorKind::Position ? series_.info.child_frame : series_.info.frame;
  }

  // Checks what every row needs from its header and starts the row.
  void begin_row(const MessageContext& c, const Header& h) {
    if (rows() == 0) {
      series_.info.frame = h.frame_id;
    } else {
      const std::string& frame = message_frame();
      if (h.frame_id != frame)
        c.fail("header.frame_id changes from '" + frame + "' to '" + h.frame_id +
               "' (navtune keeps one frame per sensor)");
      if (h.stamp_ns < last_stamp_ns_)
        c.fail("header stamp " + number(h.stamp_sec) + " s goes backwards (message " + std::to_string(last_index_) +
               " was stamped " + number(last_stamp_sec_) +
               " s); navtune orders a sensor's samples by header stamp and refuses a topic whose stamps decrease");
      if (c.message.receive_time_ns < last_receive_ns_)
        c.fail("receive time goes backwards (the recording is not in receive-time order)");
    }
    if (rows() == 0) first_index_ = c.message.index;
    if (h.stamp_ns == 0) ++report_.zero_stamps;
    last_stamp_ns_ = h.stamp_ns;
    last_stamp_sec_ = h.stamp_sec;
    last_receive_ns_ = c.message.receive_time_ns;
    last_index_ = c.message.index;
    stamp_ = h.stamp_sec;
    cursor_ = 0;
  }

  void end_row(const MessageContext& c) {
    row_[cursor_++] = seconds_of(c.message.receive_time_ns);
    for (std::size_t i = 0; i < row_.size(); ++i) {
      if (!std::isfinite(row_[i]))  // finite fields whose conversion overflows (a huge pressure)
        c.fail("column " + series_.table.columns[i] + " converts to " + number(row_[i]));
    }
    series_.table.append(stamp_, row_.data());
  }

  void put(double v) { row_[cursor_++] = v; }
  void put(const Vector3& v) {
    put(v.x);
    put(v.y);
    put(v.z);
  }
  void put_rpy(const Quaternion& q) {
    const Rpy a = orientation_rpy(q);
    put(a.roll);
    put(a.pitch);
    put(a.yaw);
  }
  void put_pose(const Pose& p) {
    put(p.position);
    put_rpy(p.orientation);
  }
  void put_twist(const Twist& t) {
    put(t.linear);
    put(t.angular);
  }
  // The upper triangle of a row-major N x N matrix, row by row (log::covariance_columns_for).
  template <std::size_t M>
  void put_upper(const std::array<double, M>& matrix) {
    constexpr std::size_t n = M == 9 ? 3 : 6;
    static_assert(n * n == M);
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = a; b < n; ++b) put(matrix[a * n + b]);
    }
  }

  // The mean rate over the stamped rows (zero stamps carry no time).
  void set_rate() {
    const auto& t = series_.table.t;
    const auto first = std::find_if(t.begin(), t.end(), [](double v) { return v != 0.0; });
    const auto count = static_cast<double>(t.end() - first);
    if (count >= 2.0 && t.back() > *first) series_.info.rate_hz = (count - 1.0) / (t.back() - *first);
  }

  const SensorMapping& mapping_;
  std::string file_;  // a copy: the builder moves with the plan that holds it
  log::SensorSeries series_;
  SensorImport report_;
  std::optional<LocalEnu> enu_;
  std::vector<double> row_;
  std::size_t cursor_ = 0;
  double stamp_ = 0.0;
  std::int64_t last_stamp_ns_ = 0;
  double last_stamp_sec_ = 0.0;
  std::int64_t last_receive_ns_ = 0;
  std::uint64_t first_index_ = 0, last_index_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Static transforms.

class TransformCollector {
 public:
  explicit TransformCollector(const std::string& file) : file_(file) {}

  void add(const Message& m) {
    const MessageContext c{file_, m};
    const auto* tf = std::get_if<TFMessage>(&m.data);
    if (!tf) return;
    for (std::size_t i = 0; i < tf->transforms.size(); ++i) add(c, tf->transforms[i], i);
  }

  std::vector<log::FrameTransform> transforms() const { return transforms_; }

 private:
  void add(const MessageContext& c, const TransformStamped& t, std::size_t i) {
    const std::string field = "transforms[" + std::to_string(i) + "]";
    c.finite(t.translation, field + ".transform.translation");
    c.finite(t.rotation, field + ".transform.rotation");
    if (t.header.frame_id.empty() || t.child_frame_id.empty())
      c.fail(field + ": header.frame_id and child_frame_id must both be named");
    if (t.header.frame_id == t.child_frame_id)
      c.fail(field + ": the transform maps frame '" + t.child_frame_id + "' into itself");
    const Quaternion& q = t.rotation;
    const double norm2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    if (std::fabs(norm2 - 1.0) > 0.01)  // tf2 refuses these too (TF_DENORMALIZED_QUATERNION)
      c.fail(field + ": the rotation quaternion's squared norm is " + number(norm2) + ", not 1");
    const double inverse = 1.0 / std::sqrt(norm2);
    log::FrameTransform out;
    out.parent = t.header.frame_id;
    out.child = t.child_frame_id;
    out.translation = {t.translation.x, t.translation.y, t.translation.z};
    out.rotation = {q.x * inverse, q.y * inverse, q.z * inverse, q.w * inverse};
    // A later transform of a frame from the same parent replaces the earlier one (a static
    // broadcaster publishing again); the tree must stay one (the rule of a filter's
    // static_transforms).
    const auto same_child = [&](const log::FrameTransform& f) { return f.child == out.child; };
    const auto it = std::find_if(transforms_.begin(), transforms_.end(), same_child);
    if (it != transforms_.end() && it->parent == out.parent) {
      *it = std::move(out);
      return;
    }
    const auto parent_of = [this](const std::string& frame) -> const std::string* {
      for (const auto& f : transforms_)
        if (f.child == frame) return &f.parent;
      return nullptr;
    };
    switch (log::frame_tree_fault(out, parent_of)) {
      case log::FrameTreeFault::second_parent:
        c.fail(field + ": frame '" + out.child + "' already has the parent '" + it->parent +
               "' from an earlier transform; a frame has one parent");
      case log::FrameTreeFault::loop:
        c.fail(field + ": the transform " + out.parent + " <- " + out.child + " closes a loop of frames");
      case log::FrameTreeFault::none:
        break;
    }
    transforms_.push_back(std::move(out));
  }

  const std::string& file_;
  std::vector<log::FrameTransform> transforms_;
};

// The transforms topic: the mapping's, or /tf_static when the recording has it as a TFMessage.
const TopicInfo* transforms_topic(const ImportMapping& mapping, const Reader& reader) {
  if (!mapping.transforms_topic) {
    const TopicInfo* t = reader.find_topic(std::string(kDefaultTransformsTopic));
    return t && t->decoded_as == MessageType::TFMessage ? t : nullptr;
  }
  if (mapping.transforms_topic->empty()) return nullptr;
  const TopicInfo* t = reader.find_topic(*mapping.transforms_topic);
  if (!t)
    mapping_error(mapping, mapping.transforms_location, "transforms",
                  "topic '" + *mapping.transforms_topic + "' is not in the recording " + reader.path().string() +
                      "; it has " + topic_list(reader) + " (write 'none' to import no transforms)");
  if (t->decoded_as != MessageType::TFMessage)
    mapping_error(
        mapping, mapping.transforms_location, "transforms",
        "topic '" + t->name + "' is of type " + t->type + "; transforms come from a tf2_msgs/TFMessage topic");
  return t;
}

double log_duration(const log::MeasurementLog& log) {
  double first = 0.0, last = 0.0;
  bool any = false;
  for (const auto& s : log.sensors) {
    for (double t : s.table.t) {
      if (t == 0.0) continue;  // unstamped
      first = any ? std::min(first, t) : t;
      last = any ? std::max(last, t) : t;
      any = true;
    }
  }
  return any ? last - first : 0.0;
}

// Which topic feeds which sensor, checked against the recording before a message is read.
struct ImportPlan {
  std::string file;
  std::vector<std::optional<SensorBuilder>> by_topic;  // per topic of the reader
  std::vector<std::size_t> topic_of_sensor;            // per mapping entry
  const TopicInfo* transforms_topic = nullptr;
};

ImportPlan plan_import(const ImportMapping& mapping, const Reader& reader) {
  ImportPlan plan;
  plan.file = reader.path().string();
  plan.by_topic.resize(reader.topics().size());
  std::uint64_t rows = 0;
  for (const SensorMapping& entry : mapping.sensors) {
    const TopicInfo& topic = checked_topic(mapping, entry, reader);
    const auto index = static_cast<std::size_t>(&topic - reader.topics().data());
    if (plan.by_topic[index])
      mapping_error(mapping, location_of(entry, "topic"), entry.key_path + ".topic",
                    "topic '" + topic.name + "' is mapped twice");
    rows += topic.message_count;
    if (rows > limits::kMaxRows)
      throw RecordingError(plan.file, "", std::nullopt,
                           "the mapped topics hold more than " + std::to_string(limits::kMaxRows) +
                               " messages, the most rows a log holds (see core/limits.hpp)");
    plan.by_topic[index].emplace(entry, topic, plan.file);
    plan.topic_of_sensor.push_back(index);
  }
  plan.transforms_topic = transforms_topic(mapping, reader);
  return plan;
}

// The log and the report from the filled sensors and transforms.
// The log loader's span rule (log::span_beyond_limit), so that import never writes a log that
// navtune run refuses: named at the topic and message that ends the span.
void refuse_overlong_span(const ImportPlan& plan, const ImportResult& result) {
  const auto span = log::span_beyond_limit(result.log.sensors);
  if (!span) return;
  const SensorBuilder& ending = *plan.by_topic[plan.topic_of_sensor[span->latest]];
  const SensorBuilder& starting = *plan.by_topic[plan.topic_of_sensor[span->earliest]];
  throw RecordingError(plan.file, result.report.sensors[span->latest].topic, ending.last_message_index(),
                       std::string(span->last_received ? "its receive time " : "its header stamp ") +
                           number(span->last) + " s is " + number(span->last - span->first) + " s after the first " +
                           (span->first_received ? "receive time" : "stamp") + " imported (" + number(span->first) +
                           " s, topic " + result.report.sensors[span->earliest].topic + " message " +
                           std::to_string(starting.first_message_index()) + "); a log spans at most " +
                           number(limits::kMaxDuration) + " s (a time-stamp error?" +
                           (span->first == 0.0 ? " samples stamped 0 count too" : "") + ")");
}

ImportResult assemble(const ImportMapping& mapping, const Reader& reader, ImportPlan& plan,
                      const TransformCollector& transforms) {
  ImportResult result;
  log::Manifest& manifest = result.log.manifest;
  manifest.scenario = mapping.scenario.empty() ? reader.path().filename().string() : mapping.scenario;
  manifest.mission["recording"] = reader.path().filename().string();
  manifest.mission["recording_format"] = format_name(reader.format());
  for (std::size_t s = 0; s < mapping.sensors.size(); ++s) {
    SensorImport& report = result.report.sensors.emplace_back();
    result.log.sensors.push_back(plan.by_topic[plan.topic_of_sensor[s]]->finish(report));
    manifest.sensors.push_back(result.log.sensors.back().info);
    manifest.mission[mapping.sensors[s].name + "_topic"] = report.topic;
  }
  refuse_overlong_span(plan, result);
  manifest.duration = log_duration(result.log);
  manifest.transforms = transforms.transforms();
  if (const TopicInfo* tf = plan.transforms_topic) {
    result.report.transforms_topic = tf->name;
    result.report.transforms = manifest.transforms.size();
    manifest.mission["transforms_topic"] = tf->name;
  }
  for (std::size_t t = 0; t < reader.topics().size(); ++t) {
    const TopicInfo& topic = reader.topics()[t];
    if (plan.by_topic[t] || &topic == plan.transforms_topic) continue;
    result.report.unmapped.push_back(
        {topic.name, topic.type, topic.message_count, topic.decoded_as != MessageType::Unknown});
  }
  return result;
}

}  // namespace

std::optional<log::SensorKind> kind_for(MessageType type) {
  switch (type) {
    case MessageType::Imu:
      return SensorKind::Imu;
    case MessageType::Odometry:
      return SensorKind::Odometry;
    case MessageType::TwistWithCovarianceStamped:
    case MessageType::TwistStamped:
      return SensorKind::Twist;
    case MessageType::PoseWithCovarianceStamped:
      return SensorKind::Pose;
    case MessageType::FluidPressure:
      return SensorKind::Depth;
    case MessageType::NavSatFix:
      return SensorKind::Position;
    case MessageType::TFMessage:
    case MessageType::Unknown:
      break;
  }
  return std::nullopt;
}

ImportResult import_recording(const std::filesystem::path& recording, const ImportMapping& mapping) {
  Reader reader(recording);
  ImportPlan plan = plan_import(mapping, reader);  // every check that needs no message first
  TransformCollector transforms(plan.file);
  Message m;
  while (reader.next(m)) {
    if (auto& builder = plan.by_topic[m.topic_index]) {
      builder->add(m);
    } else if (m.topic == plan.transforms_topic) {
      transforms.add(m);
    }
  }
  return assemble(mapping, reader, plan, transforms);
}

}  // namespace navtune::recording
