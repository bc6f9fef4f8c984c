#pragma once
// One reader for ROS 1 bags, rosbag2 recordings (sqlite3 .db3, a directory with metadata.yaml)
// and MCAP files: it lists the topics and yields the messages in receive-time order, decoding
// the types of messages.hpp.
//
//   navtune::recording::Reader reader("run.bag");
//   for (const auto& t : reader.topics())
//     if (t.decoded_as == MessageType::Unknown) { /* "skipped topic t.name of type t.type" */ }
//   navtune::recording::Message m;
//   while (reader.next(m))
//     if (const auto* imu = std::get_if<Imu>(&m.data)) { ... }
//
// Errors: a file that cannot be opened is an IoError; anything malformed (wrong magic, a
// truncated or corrupt file, a record or payload that runs past its end, a bad CRC, an
// unsupported compression or encoding) a RecordingError naming the file and, where known, the
// topic and the message's index in it. NaN values are data, not errors.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "navtune/core/error.hpp"
#include "navtune/recording/messages.hpp"

namespace navtune::recording {

enum class Format {
  Ros1Bag,     ///< "#ROSBAG V2.0" file
  Rosbag2Db3,  ///< rosbag2 sqlite3 storage (a .db3 file, or a directory whose metadata.yaml says so)
  Mcap,        ///< MCAP file (alone, or the storage of a rosbag2 directory)
};

/// "ROS 1 bag", "rosbag2 sqlite3", "MCAP".
const char* format_name(Format format);

/// The format of a path, from its magic bytes (a directory: from its metadata.yaml). Throws
/// IoError when it cannot be read, RecordingError when it is none of them.
Format detect_format(const std::filesystem::path& path);

/// "sensor_msgs/msg/Imu" (ROS 2) and "sensor_msgs::msg::Imu" (IDL) become "sensor_msgs/Imu" (ROS 1).
std::string normalise_type(const std::string& type);

struct TopicInfo {
  std::string name;
  std::string type;           ///< normalised: "sensor_msgs/Imu"
  std::string serialization;  ///< "ros1" (ROS 1 bags), "cdr" (ROS 2), or an MCAP channel's encoding
  std::uint64_t message_count = 0;
  MessageType decoded_as = MessageType::Unknown;  ///< Unknown: listed, messages not decoded
};

struct Message {
  const TopicInfo* topic = nullptr;  ///< into the reader's topics(), valid as long as the reader
  std::size_t topic_index = 0;       ///< position of *topic in topics()
  std::int64_t receive_time_ns = 0;  ///< when the recorder received it (ns since the epoch)
  std::uint64_t index = 0;           ///< 0-based index of the message within its topic
  Payload data;                      ///< std::monostate for a topic of an Unknown type
};

/// A malformed recording. what(): "<file>: [topic '<t>' message <i>: ]<problem>".
class RecordingError : public DataError {
 public:
  RecordingError(std::string file, std::string topic, std::optional<std::uint64_t> message_index, std::string problem);
  const std::string& topic() const { return topic_; }  ///< "" when not known
  std::optional<std::uint64_t> message_index() const { return message_index_; }

 private:
  std::string topic_;
  std::optional<std::uint64_t> message_index_;
};

class Backend;

class Reader {
 public:
  /// Opens a recording: a ROS 1 bag, a rosbag2 directory or .db3 file, or an MCAP file. Reads
  /// its index (the whole file for MCAP) to list the topics and their message counts.
  explicit Reader(const std::filesystem::path& path);
  ~Reader();
  Reader(Reader&&) noexcept;
  Reader& operator=(Reader&&) noexcept;

  Format format() const { return format_; }
  const std::filesystem::path& path() const { return path_; }
  /// Sorted by name (then type).
  const std::vector<TopicInfo>& topics() const { return topics_; }
  /// The topic of that name, or nullptr.
  const TopicInfo* find_topic(const std::string& name) const;

  /// The next message in receive-time order (ties in the order recorded); false at the end.
  /// Messages of an Unknown type come with an empty payload.
  bool next(Message& out);

 private:
  std::filesystem::path path_;
  Format format_;
  std::unique_ptr<Backend> backend_;
  std::vector<TopicInfo> topics_;
  std::vector<std::size_t> order_;  // backend topic -> position in topics_
  std::vector<std::uint64_t> seen_;
};

}  // namespace navtune::recording
