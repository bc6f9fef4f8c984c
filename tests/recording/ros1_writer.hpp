#pragma once
// ROS 1 bags written with rosbag_storage itself (ros1_writer.cpp, compiled as C++17 like
// every user of ROS 1's message headers), for the tests to read back with navtune's Reader.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "navtune/recording/messages.hpp"

namespace navtune::recording::testing {

enum class BagCompression { None, Bz2, Lz4 };

struct BagMessage {
  std::string topic;
  std::int64_t time_ns = 0;
  Payload data;  // any decoded type (converted to its ROS 1 message)
};

/// A bag of these messages, chunks of about chunk_threshold bytes compressed as asked.
void write_bag(const std::filesystem::path& path, BagCompression compression, const std::vector<BagMessage>& messages,
               std::uint32_t chunk_threshold = 4096);

/// A bag with one topic of type sensor_msgs/Imu whose messages are the given raw bytes, with the
/// md5sum of sensor_msgs/Imu (or another one, for a definition navtune does not know).
void write_raw_imu_bag(const std::filesystem::path& path, const std::string& topic,
                       const std::vector<std::vector<std::uint8_t>>& payloads, bool imu_md5sum = true);

/// The ROS 1 serialisation of an Imu message (roscpp's).
std::vector<std::uint8_t> serialize_ros1(const Imu& imu);
std::vector<std::uint8_t> serialize_ros1(const TFMessage& tf);

}  // namespace navtune::recording::testing
