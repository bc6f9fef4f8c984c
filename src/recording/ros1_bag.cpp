// ROS 1 bags through Debian's rosbag_storage and the ROS 1 message packages. The only
// translation unit of navtune that includes ROS (and so boost) headers.
#include <bzlib.h>
#include <console_bridge/console.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <roslz4/lz4s.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <map>
#include <set>
#include <unordered_map>

#include "backend.hpp"
#include "mapped_file.hpp"
#include "navtune/core/limits.hpp"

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

// rosbag_storage trusts the offsets of its index into a decompressed chunk, and the lengths of the
// records there: a corrupt bag makes it read out of bounds. So before rosbag opens a bag, this
// reads what rosbag will read (the bag header, the connection and chunk info records at
// index_pos, each chunk and the index records after it), decompresses each chunk, walks its
// records, and requires every index entry to point at a message data record that fits.
class BagStructure {
 public:
  explicit BagStructure(const std::string& file) : file_(file), map_(file) {}

  void check() {
    static const char kMagic[] = "#ROSBAG V2.0\n";
    if (map_.size() < 13 || std::memcmp(map_.data(), kMagic, 13) != 0) fail(0, "expected the magic #ROSBAG V2.0");
    Record header = record(13, "the bag header");
    expect_op(header, 0x03, "bag header");
    const std::uint64_t index_pos = u64(header, "index_pos");
    const std::uint32_t conn_count = u32(header, "conn_count");
    const std::uint32_t chunk_count = u32(header, "chunk_count");
    if (index_pos == 0) return;  // not indexed: rosbag says so
    std::uint64_t pos = index_pos;
    std::set<std::uint32_t> connections;
    for (std::uint32_t i = 0; i < conn_count; ++i) {
      Record c = record(pos, "a connection record at index_pos");
      expect_op(c, 0x07, "connection");
      connections.insert(u32(c, "conn"));
      pos = c.end;
    }
    std::vector<std::pair<std::uint64_t, std::uint32_t>> chunks;  // position, index records
    for (std::uint32_t i = 0; i < chunk_count; ++i) {
      Record c = record(pos, "a chunk info record at index_pos");
      expect_op(c, 0x06, "chunk info");
      if (u32(c, "ver") != 1) fail(c.pos, "chunk info version is not 1");
      const std::uint32_t count = u32(c, "count");
      if (c.data_len != 8ull * count)
        fail(c.pos, "chunk info data does not hold its " + std::to_string(count) + " entries");
      chunks.emplace_back(u64(c, "chunk_pos"), count);
      pos = c.end;
    }
    for (const auto& [chunk_pos, index_records] : chunks) check_chunk(chunk_pos, index_records, connections);
  }

 private:
  struct Record {
    std::uint64_t pos = 0;
    std::uint64_t end = 0;
    std::map<std::string, std::string> fields;
    const std::uint8_t* data = nullptr;
    std::uint64_t data_len = 0;
  };

  [[noreturn]] void fail(std::uint64_t pos, const std::string& problem) const {
    throw RecordingError(file_, "", std::nullopt,
                         "corrupt ROS 1 bag: record at offset " + std::to_string(pos) + ": " + problem);
  }

  static std::uint32_t le32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
  }

  // The header fields (name=value, each with a 4-byte length) of a header of `len` bytes.
  static bool parse_fields(const std::uint8_t* p, std::uint64_t len, std::map<std::string, std::string>* out) {
    std::uint64_t at = 0;
    while (at < len) {
      if (len - at < 4) return false;
      const std::uint32_t n = le32(p + at);
      at += 4;
      if (n > len - at) return false;
      const auto* f = reinterpret_cast<const char*>(p + at);
      const auto eq = static_cast<const char*>(std::memchr(f, '=', n));
      if (!eq) return false;
      if (out) out->emplace(std::string(f, eq), std::string(eq + 1, f + n));
      at += n;
    }
    return true;
  }

  // A record (header length, header, data length, data) of the file at pos.
  Record record(std::uint64_t pos, const char* what) const {
    Record r;
    r.pos = pos;
    if (!read_record(map_.data(), map_.size(), pos, r, true)) {
      fail(pos, std::string("expected ") + what + " within the file's " + std::to_string(map_.size()) +
                    " bytes: the bag is truncated or corrupt");
    }
    return r;
  }

  static bool read_record(const std::uint8_t* base, std::uint64_t size, std::uint64_t pos, Record& r, bool fields) {
    if (pos > size || size - pos < 4) return false;
    const std::uint32_t header_len = le32(base + pos);
    std::uint64_t at = pos + 4;
    if (header_len > size - at) return false;
    if (!parse_fields(base + at, header_len, fields ? &r.fields : nullptr)) return false;
    at += header_len;
    if (size - at < 4) return false;
    r.data_len = le32(base + at);
    at += 4;
    if (r.data_len > size - at) return false;
    r.data = base + at;
    r.end = at + r.data_len;
    return true;
  }

  void expect_op(const Record& r, std::uint8_t op, const char* what) const {
    const auto f = r.fields.find("op");
    if (f == r.fields.end() || f->second.size() != 1 || static_cast<std::uint8_t>(f->second[0]) != op) {
      fail(r.pos, std::string("expected a ") + what + " record");
    }
  }

  const std::string& field(const Record& r, const char* name) const {
    const auto f = r.fields.find(name);
    if (f == r.fields.end()) fail(r.pos, std::string("has no field '") + name + "'");
    return f->second;
  }

  std::uint32_t u32(const Record& r, const char* name) const {
    const std::string& v = field(r, name);
    if (v.size() != 4) fail(r.pos, std::string("field '") + name + "' is not 4 bytes");
    return le32(reinterpret_cast<const std::uint8_t*>(v.data()));
  }

  std::uint64_t u64(const Record& r, const char* name) const {
    const std::string& v = field(r, name);
    if (v.size() != 8) fail(r.pos, std::string("field '") + name + "' is not 8 bytes");
    std::uint64_t x;
    std::memcpy(&x, v.data(), 8);
    return x;
  }

  void check_chunk(std::uint64_t chunk_pos, std::uint32_t index_records, const std::set<std::uint32_t>& connections) {
    Record chunk = record(chunk_pos, "a chunk record at a chunk info's chunk_pos");
    expect_op(chunk, 0x05, "chunk");
    const std::string compression = field(chunk, "compression");
    const std::uint32_t size = u32(chunk, "size");
    const std::uint8_t* records = chunk.data;
    if (compression == "none") {
      if (chunk.data_len != size) fail(chunk.pos, "uncompressed chunk's size differs from its data length");
    } else if (compression == "bz2" || compression == "lz4") {
      if (size > limits::kMaxDecompressionRatio * chunk.data_len)
        fail(chunk.pos, compression + " chunk claims " + std::to_string(size) + " bytes uncompressed from " +
                            std::to_string(chunk.data_len) + ", more than " +
                            std::to_string(limits::kMaxDecompressionRatio) +
                            " times its size (the most navtune decompresses; see core/limits.hpp)");
      buffer_.resize(size);
      unsigned int out = size;
      const bool ok = compression == "bz2"
                          ? BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(buffer_.data()), &out,
                                                       const_cast<char*>(reinterpret_cast<const char*>(chunk.data)),
                                                       static_cast<unsigned int>(chunk.data_len), 0, 0) == BZ_OK
                          : roslz4_buffToBuffDecompress(const_cast<char*>(reinterpret_cast<const char*>(chunk.data)),
                                                        static_cast<unsigned int>(chunk.data_len),
                                                        reinterpret_cast<char*>(buffer_.data()), &out) == ROSLZ4_OK;
      if (!ok || out != size) {
        fail(chunk.pos, compression + " chunk does not decompress to its " + std::to_string(size) + " bytes");
      }
      records = buffer_.data();
    } else {
      fail(chunk.pos, "unsupported chunk compression '" + compression + "' (expected none, bz2 or lz4)");
    }
    // The records of the chunk: where the message data records start.
    std::set<std::uint64_t> messages;
    for (std::uint64_t at = 0; at < size;) {
      Record r;
      if (!read_record(records, size, at, r, true)) {
        fail(chunk.pos, "a record inside the chunk, at offset " + std::to_string(at) + ", runs past its end");
      }
      const auto op = r.fields.find("op");
      if (op != r.fields.end() && op->second == std::string(1, '\x02')) messages.insert(at);
      at = r.end;
    }
    // The index records after the chunk: every entry must point at one of them.
    std::uint64_t pos = chunk.end;
    for (std::uint32_t i = 0; i < index_records; ++i) {
      Record index = record(pos, "an index data record after its chunk");
      expect_op(index, 0x04, "index data");
      if (u32(index, "ver") != 1) fail(index.pos, "index data version is not 1");
      if (!connections.count(u32(index, "conn"))) fail(index.pos, "index data of an unlisted connection");
      const std::uint32_t count = u32(index, "count");
      if (index.data_len != 12ull * count)
        fail(index.pos, "index data does not hold its " + std::to_string(count) + " entries");
      for (std::uint32_t k = 0; k < count; ++k) {
        const std::uint32_t offset = le32(index.data + 12 * k + 8);
        if (!messages.count(offset)) {
          fail(index.pos, "index entry " + std::to_string(k) + " points at offset " + std::to_string(offset) +
                              " of its chunk, where no message data record starts");
        }
      }
      pos = index.end;
    }
  }

  std::string file_;
  MappedFile map_;
  std::vector<std::uint8_t> buffer_;
};

class Ros1Bag final : public Backend {
 public:
  explicit Ros1Bag(const std::filesystem::path& path) : file_(path.string()) {
    // rosbag_storage reports some problems through console_bridge (to stderr) before it throws;
    // navtune's library does not print, and the exception says it all.
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    BagStructure(file_).check();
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
