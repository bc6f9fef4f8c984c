// ROS 1 bags through Debian's rosbag_storage and the ROS 1 message packages. The only
// translation unit of navtune that includes ROS (and so boost) headers.
#include <console_bridge/console.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <map>
#include <unordered_map>

#include "backend.hpp"

namespace navtune::recording {
namespace {

// The md5sum of the definition navtune's decoder was built against, per decoded type.
std::string md5_of(MessageType type) {
  using ros::message_traits::MD5Sum;
  switch (type) {
    case MessageType::Imu:
      return MD5Sum<sensor_msgs::Imu>::value();
    case MessageType::Odometry:
      return MD5Sum<nav_msgs::Odometry>::value();
    case MessageType::TwistWithCovarianceStamped:
      return MD5Sum<geometry_msgs::TwistWithCovarianceStamped>::value();
    case MessageType::TwistStamped:
      return MD5Sum<geometry_msgs::TwistStamped>::value();
    case MessageType::PoseWithCovarianceStamped:
      return MD5Sum<geometry_msgs::PoseWithCovarianceStamped>::value();
    case MessageType::FluidPressure:
      return MD5Sum<sensor_msgs::FluidPressure>::value();
    case MessageType::NavSatFix:
      return MD5Sum<sensor_msgs::NavSatFix>::value();
    case MessageType::TFMessage:
      return MD5Sum<tf2_msgs::TFMessage>::value();
    case MessageType::Unknown:
      break;
  }
  return "";
}

void convert(const std_msgs::Header& in, Header& out) {
  out.stamp_ns = static_cast<std::int64_t>(in.stamp.toNSec());
  out.stamp_sec = in.stamp.toSec();
  out.frame_id = in.frame_id;
}

void convert(const geometry_msgs::Vector3& in, Vector3& out) { out = {in.x, in.y, in.z}; }
void convert(const geometry_msgs::Point& in, Vector3& out) { out = {in.x, in.y, in.z}; }
void convert(const geometry_msgs::Quaternion& in, Quaternion& out) { out = {in.x, in.y, in.z, in.w}; }

template <std::size_t N>
void convert(const boost::array<double, N>& in, std::array<double, N>& out) {
  std::memcpy(out.data(), in.data(), sizeof(double) * N);
}

void convert(const geometry_msgs::PoseWithCovariance& in, PoseWithCovariance& out) {
  convert(in.pose.position, out.pose.position);
  convert(in.pose.orientation, out.pose.orientation);
  convert(in.covariance, out.covariance);
}

void convert(const geometry_msgs::Twist& in, Twist& out) {
  convert(in.linear, out.linear);
  convert(in.angular, out.angular);
}

void convert(const geometry_msgs::TwistWithCovariance& in, TwistWithCovariance& out) {
  convert(in.twist, out.twist);
  convert(in.covariance, out.covariance);
}

void convert(const sensor_msgs::Imu& in, Imu& out) {
  convert(in.header, out.header);
  convert(in.orientation, out.orientation);
  convert(in.orientation_covariance, out.orientation_covariance);
  convert(in.angular_velocity, out.angular_velocity);
  convert(in.angular_velocity_covariance, out.angular_velocity_covariance);
  convert(in.linear_acceleration, out.linear_acceleration);
  convert(in.linear_acceleration_covariance, out.linear_acceleration_covariance);
}

void convert(const nav_msgs::Odometry& in, Odometry& out) {
  convert(in.header, out.header);
  out.child_frame_id = in.child_frame_id;
  convert(in.pose, out.pose);
  convert(in.twist, out.twist);
}

void convert(const geometry_msgs::TwistWithCovarianceStamped& in, TwistWithCovarianceStamped& out) {
  convert(in.header, out.header);
  convert(in.twist, out.twist);
}

void convert(const geometry_msgs::TwistStamped& in, TwistStamped& out) {
  convert(in.header, out.header);
  convert(in.twist, out.twist);
}

void convert(const geometry_msgs::PoseWithCovarianceStamped& in, PoseWithCovarianceStamped& out) {
  convert(in.header, out.header);
  convert(in.pose, out.pose);
}

void convert(const sensor_msgs::FluidPressure& in, FluidPressure& out) {
  convert(in.header, out.header);
  out.fluid_pressure = in.fluid_pressure;
  out.variance = in.variance;
}

void convert(const sensor_msgs::NavSatFix& in, NavSatFix& out) {
  convert(in.header, out.header);
  out.status.status = in.status.status;
  out.status.service = in.status.service;
  out.latitude = in.latitude;
  out.longitude = in.longitude;
  out.altitude = in.altitude;
  convert(in.position_covariance, out.position_covariance);
  out.position_covariance_type = in.position_covariance_type;
}

void convert(const tf2_msgs::TFMessage& in, TFMessage& out) {
  out.transforms.resize(in.transforms.size());
  for (std::size_t i = 0; i < in.transforms.size(); ++i) {
    const auto& t = in.transforms[i];
    auto& o = out.transforms[i];
    convert(t.header, o.header);
    o.child_frame_id = t.child_frame_id;
    convert(t.transform.translation, o.translation);
    convert(t.transform.rotation, o.rotation);
  }
}

// Deserialises with roscpp's bounds-checked stream and converts into the payload's alternative.
template <typename RosMsg, typename Out>
void decode_ros1(Bytes data, RosMsg& scratch, Payload& out) {
  ros::serialization::IStream stream(const_cast<std::uint8_t*>(data.data), static_cast<std::uint32_t>(data.size));
  try {
    ros::serialization::deserialize(stream, scratch);
  } catch (const ros::serialization::StreamOverrunException& e) {
    throw DecodeFailure("ROS 1 message of " + std::to_string(data.size) + " bytes ends before its fields do (" +
                        e.what() + ")");
  }
  if (!std::holds_alternative<Out>(out)) out.emplace<Out>();
  convert(scratch, std::get<Out>(out));
}

class Ros1Bag final : public Backend {
 public:
  explicit Ros1Bag(const std::filesystem::path& path) : file_(path.string()) {
    // rosbag_storage reports some problems through console_bridge (to stderr) before it throws;
    // navtune's library does not print, and the exception says it all.
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    try {
      bag_.open(file_, rosbag::bagmode::Read);
      view_ = std::make_unique<rosbag::View>(bag_);
      std::map<std::pair<std::string, std::string>, std::size_t> by_key;
      for (const rosbag::ConnectionInfo* c : view_->getConnections()) {
        const std::string type = normalise_type(c->datatype);
        auto [it, inserted] = by_key.try_emplace({c->topic, type}, topics_.size());
        if (inserted) {
          TopicInfo t;
          t.name = c->topic;
          t.type = type;
          t.serialization = "ros1";
          const MessageType known = message_type_of(type);
          // A type of the same name but another definition (md5sum) is not decoded.
          if (known != MessageType::Unknown && (c->md5sum == md5_of(known) || c->md5sum == "*")) t.decoded_as = known;
          topics_.push_back(t);
        }
        by_connection_[c->header.get()] = it->second;
      }
      for (auto& t : topics_) {
        const std::string name = t.name;
        const std::string type = t.type;
        rosbag::View count(bag_, [&](const rosbag::ConnectionInfo* c) {
          return c->topic == name && normalise_type(c->datatype) == type;
        });
        t.message_count = count.size();
      }
      seen_.assign(topics_.size(), 0);
      it_ = view_->begin();
      end_ = view_->end();
    } catch (const RecordingError&) {
      throw;
    } catch (const std::exception& e) {
      throw RecordingError(file_, "", std::nullopt, std::string("cannot read the ROS 1 bag: ") + e.what());
    }
  }

  const std::vector<TopicInfo>& topics() const override { return topics_; }

  bool next(RawMessage& out) override {
    std::size_t topic = topics_.size();
    try {
      if (done_) return false;
      if (started_) ++it_;
      started_ = true;
      if (it_ == end_) {
        done_ = true;  // incrementing an end iterator of rosbag's View crashes
        return false;
      }
      const rosbag::MessageInstance& m = *it_;
      const auto found = by_connection_.find(m.getConnectionHeader().get());
      if (found == by_connection_.end()) {
        throw RecordingError(file_, m.getTopic(), std::nullopt, "message of an unlisted connection");
      }
      topic = found->second;
      out.topic = topic;
      out.time_ns = static_cast<std::int64_t>(m.getTime().toNSec());
      out.data = {};
      if (topics_[topic].decoded_as != MessageType::Unknown) {
        const std::uint32_t size = m.size();
        buffer_.resize(size);
        ros::serialization::OStream stream(buffer_.data(), size);
        m.write(stream);
        out.data = Bytes{buffer_.data(), size};
      }
      ++seen_[topic];
      return true;
    } catch (const RecordingError&) {
      throw;
    } catch (const std::exception& e) {
      if (topic < topics_.size()) {
        throw RecordingError(file_, topics_[topic].name, seen_[topic],
                             std::string("cannot read the message: ") + e.what());
      }
      throw RecordingError(file_, "", std::nullopt, std::string("cannot read the next message: ") + e.what());
    }
  }

  void decode(std::size_t topic, Bytes data, Payload& out) override {
    switch (topics_[topic].decoded_as) {
      case MessageType::Imu:
        return decode_ros1<sensor_msgs::Imu, Imu>(data, imu_, out);
      case MessageType::Odometry:
        return decode_ros1<nav_msgs::Odometry, Odometry>(data, odometry_, out);
      case MessageType::TwistWithCovarianceStamped:
        return decode_ros1<geometry_msgs::TwistWithCovarianceStamped, TwistWithCovarianceStamped>(data, twist_cov_,
                                                                                                  out);
      case MessageType::TwistStamped:
        return decode_ros1<geometry_msgs::TwistStamped, TwistStamped>(data, twist_, out);
      case MessageType::PoseWithCovarianceStamped:
        return decode_ros1<geometry_msgs::PoseWithCovarianceStamped, PoseWithCovarianceStamped>(data, pose_cov_, out);
      case MessageType::FluidPressure:
        return decode_ros1<sensor_msgs::FluidPressure, FluidPressure>(data, pressure_, out);
      case MessageType::NavSatFix:
        return decode_ros1<sensor_msgs::NavSatFix, NavSatFix>(data, fix_, out);
      case MessageType::TFMessage: {
        // roscpp sizes the vector from the count before reading it: bound the count by the
        // bytes (a TransformStamped takes at least 4 + 8 + 4 + 4 + 7 x 8 = 76 bytes).
        std::uint32_t n = 0;
        if (data.size >= 4) std::memcpy(&n, data.data, 4);
        if (data.size < 4 || n > (data.size - 4) / 76) {
          throw DecodeFailure("ROS 1 message of " + std::to_string(data.size) + " bytes claims " + std::to_string(n) +
                              " transforms of at least 76 bytes each");
        }
        return decode_ros1<tf2_msgs::TFMessage, TFMessage>(data, tf_, out);
      }
      case MessageType::Unknown:
        break;
    }
    out.emplace<std::monostate>();
  }

  std::string current_file() const override { return file_; }

 private:
  std::string file_;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  rosbag::View::iterator end_;
  bool started_ = false;
  bool done_ = false;
  std::vector<TopicInfo> topics_;
  std::unordered_map<const void*, std::size_t> by_connection_;
  std::vector<std::uint64_t> seen_;
  std::vector<std::uint8_t> buffer_;
  // Scratch messages, reused so that their strings and vectors keep their capacity.
  sensor_msgs::Imu imu_;
  nav_msgs::Odometry odometry_;
  geometry_msgs::TwistWithCovarianceStamped twist_cov_;
  geometry_msgs::TwistStamped twist_;
  geometry_msgs::PoseWithCovarianceStamped pose_cov_;
  sensor_msgs::FluidPressure pressure_;
  sensor_msgs::NavSatFix fix_;
  tf2_msgs::TFMessage tf_;
};

}  // namespace

std::unique_ptr<Backend> open_ros1_bag(const std::filesystem::path& file) { return std::make_unique<Ros1Bag>(file); }

}  // namespace navtune::recording
