// Writes ROS 1 bags with rosbag_storage (C++17: ROS 1's message headers do not compile as C++20).
#include "recording/ros1_writer.hpp"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <stdexcept>

namespace {

// A message of type sensor_msgs/Imu made of arbitrary bytes.
template <bool ImuMd5>
struct RawImu {
  std::vector<std::uint8_t> bytes;
};

}  // namespace

namespace ros::message_traits {
template <bool ImuMd5>
struct MD5Sum<RawImu<ImuMd5>> {
  static const char* value() { return ImuMd5 ? MD5Sum<sensor_msgs::Imu>::value() : "0123456789abcdef0123456789abcdef"; }
  static const char* value(const RawImu<ImuMd5>&) { return value(); }
};
template <bool ImuMd5>
struct DataType<RawImu<ImuMd5>> {
  static const char* value() { return "sensor_msgs/Imu"; }
  static const char* value(const RawImu<ImuMd5>&) { return value(); }
};
template <bool ImuMd5>
struct Definition<RawImu<ImuMd5>> {
  static const char* value() { return Definition<sensor_msgs::Imu>::value(); }
  static const char* value(const RawImu<ImuMd5>&) { return value(); }
};
}  // namespace ros::message_traits

namespace ros::serialization {
template <bool ImuMd5>
struct Serializer<RawImu<ImuMd5>> {
  template <typename Stream>
  static void write(Stream& stream, const RawImu<ImuMd5>& m) {
    if (!m.bytes.empty())
      std::memcpy(stream.advance(static_cast<std::uint32_t>(m.bytes.size())), m.bytes.data(), m.bytes.size());
  }
  template <typename Stream>
  static void read(Stream&, RawImu<ImuMd5>&) {}
  static std::uint32_t serializedLength(const RawImu<ImuMd5>& m) { return static_cast<std::uint32_t>(m.bytes.size()); }
};
}  // namespace ros::serialization

namespace navtune::recording::testing {
namespace {

ros::Time time_of(std::int64_t ns) {
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns));
  return t;
}

std_msgs::Header ros(const Header& h) {
  std_msgs::Header out;
  out.stamp = time_of(h.stamp_ns);
  out.frame_id = h.frame_id;
  return out;
}

geometry_msgs::Vector3 ros(const Vector3& v) {
  geometry_msgs::Vector3 out;
  out.x = v.x;
  out.y = v.y;
  out.z = v.z;
  return out;
}

geometry_msgs::Point point(const Vector3& v) {
  geometry_msgs::Point out;
  out.x = v.x;
  out.y = v.y;
  out.z = v.z;
  return out;
}

geometry_msgs::Quaternion ros(const Quaternion& q) {
  geometry_msgs::Quaternion out;
  out.x = q.x;
  out.y = q.y;
  out.z = q.z;
  out.w = q.w;
  return out;
}

template <std::size_t N>
boost::array<double, N> ros(const std::array<double, N>& a) {
  boost::array<double, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = a[i];
  return out;
}

geometry_msgs::PoseWithCovariance ros(const PoseWithCovariance& p) {
  geometry_msgs::PoseWithCovariance out;
  out.pose.position = point(p.pose.position);
  out.pose.orientation = ros(p.pose.orientation);
  out.covariance = ros(p.covariance);
  return out;
}

geometry_msgs::Twist ros(const Twist& t) {
  geometry_msgs::Twist out;
  out.linear = ros(t.linear);
  out.angular = ros(t.angular);
  return out;
}

geometry_msgs::TwistWithCovariance ros(const TwistWithCovariance& t) {
  geometry_msgs::TwistWithCovariance out;
  out.twist = ros(t.twist);
  out.covariance = ros(t.covariance);
  return out;
}

sensor_msgs::Imu ros(const Imu& m) {
  sensor_msgs::Imu out;
  out.header = ros(m.header);
  out.orientation = ros(m.orientation);
  out.orientation_covariance = ros(m.orientation_covariance);
  out.angular_velocity = ros(m.angular_velocity);
  out.angular_velocity_covariance = ros(m.angular_velocity_covariance);
  out.linear_acceleration = ros(m.linear_acceleration);
  out.linear_acceleration_covariance = ros(m.linear_acceleration_covariance);
  return out;
}

nav_msgs::Odometry ros(const Odometry& m) {
  nav_msgs::Odometry out;
  out.header = ros(m.header);
  out.child_frame_id = m.child_frame_id;
  out.pose = ros(m.pose);
  out.twist = ros(m.twist);
  return out;
}

geometry_msgs::TwistWithCovarianceStamped ros(const TwistWithCovarianceStamped& m) {
  geometry_msgs::TwistWithCovarianceStamped out;
  out.header = ros(m.header);
  out.twist = ros(m.twist);
  return out;
}

geometry_msgs::TwistStamped ros(const TwistStamped& m) {
  geometry_msgs::TwistStamped out;
  out.header = ros(m.header);
  out.twist = ros(m.twist);
  return out;
}

geometry_msgs::PoseWithCovarianceStamped ros(const PoseWithCovarianceStamped& m) {
  geometry_msgs::PoseWithCovarianceStamped out;
  out.header = ros(m.header);
  out.pose = ros(m.pose);
  return out;
}

sensor_msgs::FluidPressure ros(const FluidPressure& m) {
  sensor_msgs::FluidPressure out;
  out.header = ros(m.header);
  out.fluid_pressure = m.fluid_pressure;
  out.variance = m.variance;
  return out;
}

sensor_msgs::NavSatFix ros(const NavSatFix& m) {
  sensor_msgs::NavSatFix out;
  out.header = ros(m.header);
  out.status.status = m.status.status;
  out.status.service = m.status.service;
  out.latitude = m.latitude;
  out.longitude = m.longitude;
  out.altitude = m.altitude;
  out.position_covariance = ros(m.position_covariance);
  out.position_covariance_type = m.position_covariance_type;
  return out;
}

tf2_msgs::TFMessage ros(const TFMessage& m) {
  tf2_msgs::TFMessage out;
  for (const auto& t : m.transforms) {
    geometry_msgs::TransformStamped o;
    o.header = ros(t.header);
    o.child_frame_id = t.child_frame_id;
    o.transform.translation = ros(t.translation);
    o.transform.rotation = ros(t.rotation);
    out.transforms.push_back(o);
  }
  return out;
}

}  // namespace

void write_bag(const std::filesystem::path& path, BagCompression compression, const std::vector<BagMessage>& messages,
               std::uint32_t chunk_threshold) {
  rosbag::Bag bag;
  bag.open(path.string(), rosbag::bagmode::Write);
  bag.setCompression(compression == BagCompression::Bz2   ? rosbag::compression::BZ2
                     : compression == BagCompression::Lz4 ? rosbag::compression::LZ4
                                                          : rosbag::compression::Uncompressed);
  bag.setChunkThreshold(chunk_threshold);
  for (const auto& m : messages) {
    std::visit(
        [&](const auto& msg) {
          if constexpr (std::is_same_v<std::decay_t<decltype(msg)>, std::monostate>) {
            throw std::invalid_argument("write_bag: an empty payload");
          } else {
            bag.write(m.topic, time_of(m.time_ns), ros(msg));
          }
        },
        m.data);
  }
  bag.close();
}

void write_raw_imu_bag(const std::filesystem::path& path, const std::string& topic,
                       const std::vector<std::vector<std::uint8_t>>& payloads, bool imu_md5sum) {
  rosbag::Bag bag;
  bag.open(path.string(), rosbag::bagmode::Write);
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    const ros::Time t(100 + static_cast<std::uint32_t>(i), 0);
    if (imu_md5sum) {
      bag.write(topic, t, RawImu<true>{payloads[i]});
    } else {
      bag.write(topic, t, RawImu<false>{payloads[i]});
    }
  }
  bag.close();
}

namespace {
template <typename Msg>
std::vector<std::uint8_t> serialized(const Msg& msg) {
  std::vector<std::uint8_t> out(ros::serialization::serializationLength(msg));
  ros::serialization::OStream stream(out.data(), static_cast<std::uint32_t>(out.size()));
  ros::serialization::serialize(stream, msg);
  return out;
}
}  // namespace

std::vector<std::uint8_t> serialize_ros1(const Imu& imu) { return serialized(ros(imu)); }
std::vector<std::uint8_t> serialize_ros1(const TFMessage& tf) { return serialized(ros(tf)); }

}  // namespace navtune::recording::testing
