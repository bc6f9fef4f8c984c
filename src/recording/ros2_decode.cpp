// ROS 2 messages from CDR, field by field in the order of their .msg definitions (Humble).
#include "cdr.hpp"

namespace navtune::recording {
namespace {

void read(CdrReader& r, Header& h) {
  r.field("header.stamp.sec");
  const std::int32_t sec = r.i32();
  r.field("header.stamp.nanosec");
  const std::uint32_t nsec = r.u32();
  h.stamp_ns = static_cast<std::int64_t>(sec) * 1'000'000'000 + nsec;
  h.stamp_sec = stamp_seconds(sec, nsec);
  r.field("header.frame_id");
  h.frame_id = r.string();
}

void read(CdrReader& r, Vector3& v) {
  v.x = r.f64();
  v.y = r.f64();
  v.z = r.f64();
}

void read(CdrReader& r, Quaternion& q) {
  q.x = r.f64();
  q.y = r.f64();
  q.z = r.f64();
  q.w = r.f64();
}

void read(CdrReader& r, Pose& p) {
  r.field("pose.position");
  read(r, p.position);
  r.field("pose.orientation");
  read(r, p.orientation);
}

void read(CdrReader& r, Twist& t) {
  r.field("twist.linear");
  read(r, t.linear);
  r.field("twist.angular");
  read(r, t.angular);
}

void read(CdrReader& r, PoseWithCovariance& p) {
  read(r, p.pose);
  r.field("pose.covariance");
  r.f64_array(p.covariance);
}

void read(CdrReader& r, TwistWithCovariance& t) {
  read(r, t.twist);
  r.field("twist.covariance");
  r.f64_array(t.covariance);
}

void read(CdrReader& r, Imu& m) {
  read(r, m.header);
  r.field("orientation");
  read(r, m.orientation);
  r.field("orientation_covariance");
  r.f64_array(m.orientation_covariance);
  r.field("angular_velocity");
  read(r, m.angular_velocity);
  r.field("angular_velocity_covariance");
  r.f64_array(m.angular_velocity_covariance);
  r.field("linear_acceleration");
  read(r, m.linear_acceleration);
  r.field("linear_acceleration_covariance");
  r.f64_array(m.linear_acceleration_covariance);
}

void read(CdrReader& r, Odometry& m) {
  read(r, m.header);
  r.field("child_frame_id");
  m.child_frame_id = r.string();
  read(r, m.pose);
  read(r, m.twist);
}

void read(CdrReader& r, TwistWithCovarianceStamped& m) {
  read(r, m.header);
  read(r, m.twist);
}

void read(CdrReader& r, TwistStamped& m) {
  read(r, m.header);
  read(r, m.twist);
}

void read(CdrReader& r, PoseWithCovarianceStamped& m) {
  read(r, m.header);
  read(r, m.pose);
}

void read(CdrReader& r, FluidPressure& m) {
  read(r, m.header);
  r.field("fluid_pressure");
  m.fluid_pressure = r.f64();
  r.field("variance");
  m.variance = r.f64();
}

void read(CdrReader& r, NavSatFix& m) {
  read(r, m.header);
  r.field("status.status");
  m.status.status = r.i8();
  r.field("status.service");
  m.status.service = r.u16();
  r.field("latitude");
  m.latitude = r.f64();
  r.field("longitude");
  m.longitude = r.f64();
  r.field("altitude");
  m.altitude = r.f64();
  r.field("position_covariance");
  r.f64_array(m.position_covariance);
  r.field("position_covariance_type");
  m.position_covariance_type = r.u8();
}

void read(CdrReader& r, TFMessage& m) {
  r.field("transforms");
  // The smallest TransformStamped: stamp (8), two empty strings (2 x 4, no NUL) and 7 float64.
  const std::uint32_t n = r.sequence_length(8 + 4 + 4 + 7 * 8);
  m.transforms.resize(n);
  for (auto& t : m.transforms) {
    read(r, t.header);
    r.field("transforms.child_frame_id");
    t.child_frame_id = r.string();
    r.field("transforms.transform.translation");
    read(r, t.translation);
    r.field("transforms.transform.rotation");
    read(r, t.rotation);
  }
}

template <typename T>
void decode_as(CdrReader& r, Payload& out) {
  // Reuse the alternative already held (its strings and vectors keep their capacity).
  if (!std::holds_alternative<T>(out)) out.emplace<T>();
  read(r, std::get<T>(out));
}

}  // namespace

void decode_cdr(MessageType type, Bytes data, Payload& out) {
  CdrReader r(data);
  switch (type) {
    case MessageType::Imu:
      return decode_as<Imu>(r, out);
    case MessageType::Odometry:
      return decode_as<Odometry>(r, out);
    case MessageType::TwistWithCovarianceStamped:
      return decode_as<TwistWithCovarianceStamped>(r, out);
    case MessageType::TwistStamped:
      return decode_as<TwistStamped>(r, out);
    case MessageType::PoseWithCovarianceStamped:
      return decode_as<PoseWithCovarianceStamped>(r, out);
    case MessageType::FluidPressure:
      return decode_as<FluidPressure>(r, out);
    case MessageType::NavSatFix:
      return decode_as<NavSatFix>(r, out);
    case MessageType::TFMessage:
      return decode_as<TFMessage>(r, out);
    case MessageType::Unknown:
      break;
  }
  out.emplace<std::monostate>();
}

}  // namespace navtune::recording
