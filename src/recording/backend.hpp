#pragma once
// The reader's internal interface to each container format. A backend lists its topics and
// yields raw messages in receive-time order; decode() turns one payload into a struct. Decoders
// throw DecodeFailure with the problem only; the Reader adds the file, topic and index.
// C++17: ros1_bag.cpp includes it, and ROS 1's message headers do not compile as C++20.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "navtune/recording/reader.hpp"

namespace navtune::recording {

/// A payload that cannot be decoded (runs past its end, bad encapsulation...).
class DecodeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A payload's bytes (std::span is C++20, and the ROS 1 translation unit is C++17).
struct Bytes {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

struct RawMessage {
  std::size_t topic = 0;  // into Backend::topics()
  std::int64_t time_ns = 0;
  Bytes data;  // valid until the backend's next call to next()
};

class Backend {
 public:
  virtual ~Backend() = default;
  /// Topics with message_count and decoded_as filled in, in any order.
  virtual const std::vector<TopicInfo>& topics() const = 0;
  /// The next message in receive-time order; false at the end. Throws RecordingError.
  virtual bool next(RawMessage& out) = 0;
  /// Decodes a message of topics()[topic] (whose decoded_as is not Unknown). Throws DecodeFailure.
  virtual void decode(std::size_t topic, Bytes data, Payload& out) = 0;
  /// The file the last message came from (for error messages).
  virtual std::string current_file() const = 0;
};

std::unique_ptr<Backend> open_ros1_bag(const std::filesystem::path& file);
std::unique_ptr<Backend> open_db3(const std::filesystem::path& file);
std::unique_ptr<Backend> open_mcap(const std::filesystem::path& file);
/// Several backends (the files of one rosbag2 directory) merged in receive-time order.
std::unique_ptr<Backend> merge_backends(std::vector<std::unique_ptr<Backend>> parts);

/// A CDR-encoded ROS 2 message of a decoded type (ros2_decode.cpp).
void decode_cdr(MessageType type, Bytes data, Payload& out);

/// ROS 1's Time::toSec() of a stamp given in ns (sec + 1e-9 * nsec), for ROS 2 stamps too.
inline double stamp_seconds(std::int64_t sec, std::uint32_t nsec) {
  return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
}

}  // namespace navtune::recording
