#include "navtune/recording/reader.hpp"

#include <yaml-cpp/yaml.h>

#include "navtune/core/limits.hpp"
#include "navtune/log/yaml_document.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <map>
#include <queue>

#include "backend.hpp"

namespace navtune::recording {
namespace {

// A recording is a regular file or a rosbag2 directory: a FIFO, socket or device would block the
// read or never end, so it is refused before anything opens it.
void require_regular_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw IoError(path.string() + ": no such file or directory");
  if (std::filesystem::is_regular_file(status)) return;
  const char* what = std::filesystem::is_fifo(status)     ? "a FIFO"
                     : std::filesystem::is_socket(status) ? "a socket"
                     : std::filesystem::is_block_file(status) || std::filesystem::is_character_file(status)
                         ? "a device"
                         : "not a regular file";
  throw InvalidArgument(path.string() + ": " + what +
                        "; expected a recording file (.bag, .db3, .mcap) or a rosbag2 directory");
}

constexpr std::array<const char*, 9> kTypeNames = {
    "",
    "sensor_msgs/Imu",
    "nav_msgs/Odometry",
    "geometry_msgs/TwistWithCovarianceStamped",
    "geometry_msgs/TwistStamped",
    "geometry_msgs/PoseWithCovarianceStamped",
    "sensor_msgs/FluidPressure",
    "sensor_msgs/NavSatFix",
    "tf2_msgs/TFMessage",
};

std::string context_message(const std::string& topic, std::optional<std::uint64_t> index, const std::string& problem) {
  std::string msg;
  if (!topic.empty()) {
    msg.append("topic '").append(topic).append("'");
    if (index) msg.append(" message ").append(std::to_string(*index));
    msg.append(": ");
  }
  return msg.append(problem);
}

// The first bytes of a file (fewer if it is shorter).
std::string head_bytes(const std::filesystem::path& file, std::size_t n) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file.string() + ": cannot open for reading");
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

const std::string kRos1Magic = "#ROSBAG V2.0\n";
const std::string kSqliteMagic = std::string("SQLite format 3\0", 16);
const std::string kMcapMagic = "\x89MCAP0\r\n";

Format detect_file(const std::filesystem::path& file) {
  const std::string head = head_bytes(file, 16);
  if (head.starts_with(kRos1Magic)) return Format::Ros1Bag;
  if (head.starts_with(kSqliteMagic)) return Format::Rosbag2Db3;
  if (head.starts_with(kMcapMagic)) return Format::Mcap;
  if (head.starts_with("#ROSBAG V")) {
    throw RecordingError(file.string(), "", std::nullopt,
                         "unsupported ROS bag version '" + head.substr(1, 11) + "' (expected #ROSBAG V2.0)");
  }
  throw RecordingError(file.string(), "", std::nullopt,
                       "not a recording: expected the magic of a ROS 1 bag (#ROSBAG V2.0), an MCAP file "
                       "(\\x89MCAP0\\r\\n) or a rosbag2 sqlite3 database (SQLite format 3)");
}

struct Rosbag2Directory {
  Format format;
  std::vector<std::filesystem::path> files;
};

// A rosbag2 directory: its metadata.yaml names the storage and the files.
Rosbag2Directory read_rosbag2_directory(const std::filesystem::path& dir) {
  const auto metadata = dir / "metadata.yaml";
  Rosbag2Directory out{};
  if (!std::filesystem::exists(metadata)) {
    // No metadata.yaml (a recorder that crashed before writing it): the one storage file inside.
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const auto ext = entry.path().extension();
      if (entry.is_regular_file() && (ext == ".db3" || ext == ".mcap")) out.files.push_back(entry.path());
    }
    if (out.files.size() != 1) {
      throw RecordingError(dir.string(), "", std::nullopt,
                           "not a rosbag2 directory: expected a metadata.yaml, or else exactly one .db3 or .mcap "
                           "file (found " +
                               std::to_string(out.files.size()) + ")");
    }
    out.format = detect_file(out.files[0]);
    return out;
  }
  const std::string file = metadata.string();
  auto fail = [&](int line, const std::string& problem) { throw DataError(file, line, problem); };
  if (!std::filesystem::is_regular_file(metadata))
    throw RecordingError(file, "", std::nullopt,
                         "not a regular file; a rosbag2 directory's metadata.yaml is a YAML file");
  if (std::filesystem::file_size(metadata) > limits::kMaxYamlBytes)
    fail(0, "larger than " + std::to_string(limits::kMaxYamlBytes) + " bytes, the most navtune reads as YAML");
  YAML::Node info;
  try {
    std::ifstream in(metadata, std::ios::binary);
    if (!in) throw IoError(file + ": cannot open for reading");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // navtune's strict YAML reader: a duplicate key is refused (yaml-cpp alone keeps the first).
    const YAML::Node document = log::load_yaml_document(text);
    const YAML::Node bagfile = document.IsMap() ? document["rosbag2_bagfile_information"] : YAML::Node();
    if (!bagfile || !bagfile.IsMap()) fail(0, "expected a map 'rosbag2_bagfile_information' (rosbag2 metadata)");
    info = bagfile;
  } catch (const log::YamlError& e) {
    throw DataError(file, e.line(), (e.key().empty() ? std::string() : "'" + e.key() + "': ") + e.problem());
  } catch (const YAML::Exception& e) {
    fail(e.mark.line + 1, "not valid rosbag2 metadata: " + e.msg);
  }
  try {
    const auto line = [](const YAML::Node& n) { return n.Mark().line + 1; };
    const std::string storage = info["storage_identifier"] ? info["storage_identifier"].as<std::string>() : "";
    if (storage == "sqlite3") {
      out.format = Format::Rosbag2Db3;
    } else if (storage == "mcap") {
      out.format = Format::Mcap;
    } else {
      fail(info["storage_identifier"] ? line(info["storage_identifier"]) : line(info),
           "'storage_identifier': expected sqlite3 or mcap, got '" + storage + "'");
    }
    const std::string compression = info["compression_format"] ? info["compression_format"].as<std::string>() : "";
    if (!compression.empty()) {
      const std::string mode = info["compression_mode"] ? info["compression_mode"].as<std::string>() : "";
      fail(line(info["compression_format"]),
           "rosbag2 compression '" + compression + "' (mode " + mode + ") is not supported (expected none)");
    }
    const auto paths = info["relative_file_paths"];
    if (!paths || !paths.IsSequence() || paths.size() == 0) {
      fail(paths ? line(paths) : line(info), "'relative_file_paths': expected a list of at least one file");
    }
    for (const auto& p : paths) out.files.push_back(dir / p.as<std::string>());
  } catch (const YAML::Exception& e) {
    fail(e.mark.line + 1, "unexpected value: " + e.msg);
  }
  for (const auto& f : out.files) {
    std::error_code ec;
    if (!std::filesystem::exists(f, ec)) {
      throw RecordingError(file, "", std::nullopt, "lists '" + f.filename().string() + "', which does not exist");
    }
    require_regular_file(f);
    if (detect_file(f) != out.format) {
      throw RecordingError(f.string(), "", std::nullopt,
                           std::string("expected a ") + format_name(out.format) + " file, as metadata.yaml says");
    }
  }
  return out;
}

std::unique_ptr<Backend> open_file(Format format, const std::filesystem::path& file) {
  switch (format) {
    case Format::Ros1Bag:
      return open_ros1_bag(file);
    case Format::Rosbag2Db3:
      return open_db3(file);
    case Format::Mcap:
      return open_mcap(file);
  }
  return nullptr;
}

// The files of one rosbag2 directory (split by size or duration), merged by receive time.
class MergedBackend final : public Backend {
 public:
  explicit MergedBackend(std::vector<std::unique_ptr<Backend>> parts) : parts_(std::move(parts)) {
    std::map<std::pair<std::string, std::string>, std::size_t> by_key;
    for (std::size_t p = 0; p < parts_.size(); ++p) {
      auto& map = local_to_global_.emplace_back();
      for (const auto& t : parts_[p]->topics()) {
        auto [it, inserted] = by_key.try_emplace({t.name, t.type}, topics_.size());
        if (inserted) {
          topics_.push_back(t);
        } else {
          topics_[it->second].message_count += t.message_count;
        }
        map.push_back(it->second);
      }
    }
    heads_.resize(parts_.size());
    for (std::size_t p = 0; p < parts_.size(); ++p) advance(p);
  }

  const std::vector<TopicInfo>& topics() const override { return topics_; }

  bool next(RawMessage& out) override {
    // The part that yielded the last message moves on only now, so that its payload stayed
    // valid until the caller was done with it.
    if (pending_) {
      pending_ = false;
      advance(current_);
    }
    if (queue_.empty()) return false;
    const std::size_t p = queue_.top().second;
    queue_.pop();
    current_ = p;
    out = heads_[p];
    out.topic = local_to_global_[p][out.topic];
    pending_ = true;
    return true;
  }

  void decode(std::size_t topic, Bytes data, Payload& out) override {
    const auto& map = local_to_global_[current_];
    const auto local = std::find(map.begin(), map.end(), topic) - map.begin();
    parts_[current_]->decode(static_cast<std::size_t>(local), data, out);
  }

  std::string current_file() const override { return parts_[current_]->current_file(); }

 private:
  void advance(std::size_t p) {
    if (parts_[p]->next(heads_[p])) queue_.push({{heads_[p].time_ns, order_++}, p});
  }

  using Key = std::pair<std::pair<std::int64_t, std::uint64_t>, std::size_t>;
  std::vector<std::unique_ptr<Backend>> parts_;
  std::vector<std::vector<std::size_t>> local_to_global_;
  std::vector<TopicInfo> topics_;
  std::vector<RawMessage> heads_;
  std::priority_queue<Key, std::vector<Key>, std::greater<Key>> queue_;
  std::uint64_t order_ = 0;
  std::size_t current_ = 0;
  bool pending_ = false;
};

}  // namespace

RecordingError::RecordingError(std::string file, std::string topic, std::optional<std::uint64_t> message_index,
                               std::string problem)
    : DataError(std::move(file), 0, context_message(topic, message_index, problem)),
      topic_(std::move(topic)),
      message_index_(message_index) {}

const char* format_name(Format format) {
  switch (format) {
    case Format::Ros1Bag:
      return "ROS 1 bag";
    case Format::Rosbag2Db3:
      return "rosbag2 sqlite3";
    case Format::Mcap:
      return "MCAP";
  }
  return "";
}

MessageType message_type_of(const std::string& normalised_type) {
  for (std::size_t i = 1; i < kTypeNames.size(); ++i) {
    if (normalised_type == kTypeNames[i]) return static_cast<MessageType>(i);
  }
  return MessageType::Unknown;
}

const char* type_name(MessageType type) { return kTypeNames[static_cast<std::size_t>(type)]; }

std::string normalise_type(const std::string& type) {
  std::string out = type;
  for (const std::string sep : {"/msg/", "::msg::"}) {
    const auto at = out.find(sep);
    if (at != std::string::npos) {
      out.replace(at, sep.size(), "/");
      break;
    }
  }
  if (const auto at = out.find("::"); at != std::string::npos) out.replace(at, 2, "/");
  return out;
}

Format detect_format(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return read_rosbag2_directory(path).format;
  require_regular_file(path);
  return detect_file(path);
}

std::unique_ptr<Backend> merge_backends(std::vector<std::unique_ptr<Backend>> parts) {
  return std::make_unique<MergedBackend>(std::move(parts));
}

Reader::Reader(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    const auto dir = read_rosbag2_directory(path);
    format_ = dir.format;
    if (dir.files.size() == 1) {
      backend_ = open_file(format_, dir.files[0]);
    } else {
      std::vector<std::unique_ptr<Backend>> parts;
      for (const auto& f : dir.files) parts.push_back(open_file(format_, f));
      backend_ = merge_backends(std::move(parts));
    }
  } else {
    require_regular_file(path);
    format_ = detect_file(path);
    backend_ = open_file(format_, path);
  }
  const auto& raw = backend_->topics();
  std::vector<std::size_t> sorted(raw.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) sorted[i] = i;
  std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(raw[a].name, raw[a].type) < std::tie(raw[b].name, raw[b].type);
  });
  order_.resize(raw.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    topics_.push_back(raw[sorted[i]]);
    order_[sorted[i]] = i;
  }
  seen_.assign(topics_.size(), 0);
}

Reader::~Reader() = default;
Reader::Reader(Reader&&) noexcept = default;
Reader& Reader::operator=(Reader&&) noexcept = default;

const TopicInfo* Reader::find_topic(const std::string& name) const {
  for (const auto& t : topics_) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

bool Reader::next(Message& out) {
  RawMessage raw;
  if (!backend_->next(raw)) return false;
  const std::size_t t = order_.at(raw.topic);
  out.topic_index = t;
  out.topic = &topics_[t];
  out.receive_time_ns = raw.time_ns;
  out.index = seen_[t]++;
  if (out.topic->decoded_as == MessageType::Unknown) {
    out.data.emplace<std::monostate>();
    return true;
  }
  try {
    backend_->decode(raw.topic, raw.data, out.data);
  } catch (const DecodeFailure& e) {
    throw RecordingError(backend_->current_file(), out.topic->name, out.index,
                         std::string(type_name(out.topic->decoded_as)) + ": " + e.what());
  }
  return true;
}

}  // namespace navtune::recording
