// Malformed recordings give typed errors that name the file, and where known the topic, the
// message's index in it and what was expected.
#include <sqlite3.h>
#include <sys/stat.h>

#include <cstring>
#include <functional>

#include "recording/recording_test_support.hpp"

namespace navtune::recording::testing {
namespace {

using navtune::testing::read_file;
using navtune::testing::TempDir;
using navtune::testing::write_file;

// The error of reading `path` through to the end (or of opening it).
template <typename E = RecordingError>
E error_of(const std::filesystem::path& path) {
  try {
    Reader r(path);
    Message m;
    while (r.next(m)) {}
  } catch (const E& e) {
    return e;
  }
  throw std::runtime_error("no error reading " + path.string());
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(Errors, MissingPathIsAnIoError) {
  EXPECT_THROW(Reader("no/such/file.bag"), IoError);
  EXPECT_THROW(detect_format("no/such/file.bag"), IoError);
}

// A FIFO would block the read forever: refused by what it is before anything opens it, as a
// recording and as a rosbag2 directory's storage file.
TEST(Errors, AFifoIsRefusedBeforeItIsOpened) {
  TempDir dir("recording-fifo");
  const std::filesystem::path fifo = dir / "x.bag";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& open :
       {std::function<void()>([&] { Reader r(fifo); }), std::function<void()>([&] { detect_format(fifo); })}) {
    try {
      open();
      ADD_FAILURE() << "a FIFO was opened";
    } catch (const InvalidArgument& e) {
      expect_contains(e.what(), "x.bag: a FIFO; expected a recording file");
    }
  }
  const std::filesystem::path bag2 = dir / "bag2";
  std::filesystem::create_directories(bag2);
  write_file(bag2 / "metadata.yaml",
             "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n  relative_file_paths: "
             "[x_0.db3]\n  topics_with_message_count: []\n");
  ASSERT_EQ(mkfifo((bag2 / "x_0.db3").c_str(), 0600), 0);
  try {
    Reader r(bag2);
    ADD_FAILURE() << "a FIFO storage file was opened";
  } catch (const InvalidArgument& e) {
    expect_contains(e.what(), "x_0.db3: a FIFO");
  } catch (const Error& e) {
    ADD_FAILURE() << "refused for another reason first: " << e.what();
  }
}

TEST(Errors, WrongMagicSaysWhatWasExpected) {
  TempDir dir("recording-magic");
  write_file(dir / "x.bag", "hello, this is not a bag at all");
  const auto e = error_of(dir / "x.bag");
  EXPECT_EQ(e.file(), (dir / "x.bag").string());
  expect_contains(e.what(), (dir / "x.bag").string());
  expect_contains(e.what(), "#ROSBAG V2.0");
  expect_contains(e.what(), "MCAP");
  write_file(dir / "old.bag", "#ROSBAG V1.2\nwhatever");
  expect_contains(error_of(dir / "old.bag").what(), "unsupported ROS bag version 'ROSBAG V1.2'");
  write_file(dir / "empty.mcap", "");
  EXPECT_THROW(Reader(dir / "empty.mcap"), RecordingError);
}

TEST(Errors, Rosbag2DirectoryProblems) {
  TempDir dir("recording-dir");
  std::filesystem::create_directories(dir / "empty");
  expect_contains(error_of(dir / "empty").what(), "expected a metadata.yaml");

  // Without metadata.yaml, the one storage file is read.
  std::filesystem::create_directories(dir / "bare");
  std::filesystem::copy_file(fixture("ros2_test2_lz4.mcap"), dir / "bare" / "run_0.mcap");
  EXPECT_EQ(Reader(dir / "bare").format(), Format::Mcap);
  EXPECT_EQ(Reader(dir / "bare").topics().size(), 9u);

  const std::string metadata = read_file(fixture("ros2_test2/metadata.yaml"));
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::filesystem::create_directories(dir / name);
    std::string text = metadata;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    write_file(dir / name / "metadata.yaml", text);
    std::filesystem::copy_file(fixture("ros2_test2/ros2_test2_0.db3"), dir / name / "ros2_test2_0.db3");
    return dir / name;
  };
  {
    const auto e = error_of<DataError>(variant("zstd", "compression_format: \"\"\n  compression_mode: \"\"",
                                               "compression_format: zstd\n  compression_mode: FILE"));
    expect_contains(e.what(), "metadata.yaml");
    expect_contains(e.what(), "rosbag2 compression 'zstd' (mode FILE) is not supported");
    EXPECT_GT(e.line(), 0);
  }
  expect_contains(
      error_of<DataError>(variant("storage", "storage_identifier: sqlite3", "storage_identifier: leveldb")).what(),
      "expected sqlite3 or mcap, got 'leveldb'");
  expect_contains(error_of(variant("missing", "    - ros2_test2_0.db3", "    - ros2_test2_1.db3")).what(),
                  "lists 'ros2_test2_1.db3', which does not exist");
  expect_contains(error_of(variant("mismatch", "storage_identifier: sqlite3", "storage_identifier: mcap")).what(),
                  "expected a MCAP file, as metadata.yaml says");
}

TEST(Errors, SplitRosbag2DirectoryIsMergedInReceiveTimeOrder) {
  // Two copies of the same file listed as the two parts of one recording: each topic twice as
  // long, every message twice, still in receive-time order.
  TempDir dir("recording-split");
  std::filesystem::create_directories(dir / "split");
  std::string metadata = read_file(fixture("ros2_test2/metadata.yaml"));
  const std::string one = "    - ros2_test2_0.db3\n";
  metadata.replace(metadata.find(one), one.size(), one + "    - ros2_test2_1.db3\n");
  write_file(dir / "split" / "metadata.yaml", metadata);
  std::filesystem::copy_file(fixture("ros2_test2/ros2_test2_0.db3"), dir / "split" / "ros2_test2_0.db3");
  std::filesystem::copy_file(fixture("ros2_test2/ros2_test2_0.db3"), dir / "split" / "ros2_test2_1.db3");
  Reader r(dir / "split");
  EXPECT_EQ(r.find_topic("/imu/data")->message_count, 1000u);
  Message m;
  std::int64_t last = INT64_MIN;
  std::uint64_t n = 0;
  while (r.next(m)) {
    ASSERT_GE(m.receive_time_ns, last);
    last = m.receive_time_ns;
    ++n;
  }
  EXPECT_EQ(n, 2u * 1407u);
}

// --- MCAP built by hand -------------------------------------------------------------------

std::string le(std::uint64_t v, int bytes) {
  std::string s(static_cast<std::size_t>(bytes), '\0');
  for (int i = 0; i < bytes; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>(v >> (8 * i));
  return s;
}
std::string str(const std::string& s) { return le(s.size(), 4) + s; }
std::string record(std::uint8_t op, const std::string& content) {
  return std::string(1, static_cast<char>(op)) + le(content.size(), 8) + content;
}
const std::string kMagic("\x89MCAP0\r\n", 8);

std::string imu_cdr(std::size_t keep) {
  // Encapsulation, stamp, "imu", padding, then 4 + 9 + 3 + 9 + 3 + 9 float64 of zero.
  std::string b("\x00\x01\x00\x00", 4);
  b += le(5, 4) + le(6, 4) + str(std::string("imu\0", 4));
  b += std::string(4, '\0');
  b += std::string(8 * (4 + 9 + 3 + 9 + 3 + 9), '\0');
  return b.substr(0, keep);
}

std::string hand_made_mcap(const std::vector<std::string>& imu_payloads, bool channel = true) {
  std::string f = kMagic + record(0x01, str("ros2") + str("test"));
  f += record(0x03, le(1, 2) + str("sensor_msgs/msg/Imu") + str("ros2msg") + str(""));
  if (channel) f += record(0x04, le(1, 2) + le(1, 2) + str("/imu") + str("cdr") + le(0, 4));
  for (std::size_t i = 0; i < imu_payloads.size(); ++i) {
    f += record(0x05, le(1, 2) + le(i, 4) + le(1000 + i, 8) + le(1000 + i, 8) + imu_payloads[i]);
  }
  f += record(0x0f, le(0, 4));
  f += record(0x02, le(0, 8) + le(0, 8) + le(0, 4));
  return f + kMagic;
}

TEST(Errors, McapPayloadTooShortNamesTopicIndexAndField) {
  TempDir dir("recording-mcap-short");
  const auto full = imu_cdr(10000);
  write_file(dir / "ok.mcap", hand_made_mcap({full, full}));
  EXPECT_EQ(read_all(dir / "ok.mcap").size(), 2u);
  const auto path = dir / "short.mcap";
  write_file(path, hand_made_mcap({full, imu_cdr(60)}));
  const auto e = error_of(path);
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(e.topic(), "/imu");
  ASSERT_TRUE(e.message_index());
  EXPECT_EQ(*e.message_index(), 1u);
  expect_contains(e.what(), path.string() + ": topic '/imu' message 1: sensor_msgs/Imu: CDR payload of 56 bytes");
  expect_contains(e.what(), "ends inside field 'orientation_covariance'");
}

TEST(Errors, McapStructureProblems) {
  TempDir dir("recording-mcap");
  const auto full = imu_cdr(10000);
  write_file(dir / "nochannel.mcap", hand_made_mcap({full}, false));
  expect_contains(error_of(dir / "nochannel.mcap").what(), "refers to channel 1, which the file does not define");

  std::string f = hand_made_mcap({full});
  std::string bad = f;
  bad.erase(bad.size() - 8);  // no closing magic
  write_file(dir / "nomagic.mcap", bad);
  expect_contains(error_of(dir / "nomagic.mcap").what(), "expected the closing MCAP magic");

  // A message record whose length runs past the end of the file.
  bad = f;
  const auto at = bad.find(std::string(1, '\x05') + le(2 + 4 + 8 + 8 + full.size(), 8));
  ASSERT_NE(at, std::string::npos);
  bad.replace(at + 1, 8, le(1'000'000, 8));
  write_file(dir / "long.mcap", bad);
  expect_contains(error_of(dir / "long.mcap").what(),
                  "MCAP Message record at offset " + std::to_string(at) + ": its length 1000000 runs past the end");

  // A record too short for its fixed fields.
  bad = f;
  const std::string channel = record(0x04, le(1, 2) + le(1, 2) + str("/imu") + str("cdr") + le(0, 4));
  const auto c = bad.find(channel);
  ASSERT_NE(c, std::string::npos);
  bad.replace(c, channel.size(), record(0x04, le(1, 2) + le(1, 2) + le(400, 4) + "/imu"));
  write_file(dir / "channel.mcap", bad);
  expect_contains(error_of(dir / "channel.mcap").what(), "MCAP Channel record at offset");
  expect_contains(error_of(dir / "channel.mcap").what(), "field 'topic' needs 400 bytes");
}

TEST(Errors, McapUnsupportedCompressionAndBadCrcs) {
  TempDir dir("recording-mcap-crc");
  std::string f = read_file(fixture("ros2_test2_zstd.mcap"));
  const std::string zstd = le(4, 4) + "zstd";
  const auto at = f.find(zstd);
  ASSERT_NE(at, std::string::npos);

  std::string bad = f;
  bad.replace(at + 4, 4, "brot");
  write_file(dir / "brot.mcap", bad);
  expect_contains(error_of(dir / "brot.mcap").what(),
                  "unsupported chunk compression 'brot' (expected '', 'zstd' or 'lz4')");

  bad = f;
  bad[at - 1] = static_cast<char>(bad[at - 1] ^ 0x10);  // the chunk's uncompressed_crc
  write_file(dir / "crc.mcap", bad);
  expect_contains(error_of(dir / "crc.mcap").what(), "CRC of the uncompressed records is");

  // A flipped byte of a message in an unchunked file: the data section CRC.
  std::string none = read_file(fixture("ros2_test2_none.mcap"));
  const auto frame = none.find("base_link");
  ASSERT_NE(frame, std::string::npos);
  none[frame] = 'B';
  write_file(dir / "data.mcap", none);
  expect_contains(error_of(dir / "data.mcap").what(), "data section CRC is");
}

// --- rosbag2 sqlite3 edited with sqlite itself --------------------------------------------

void exec(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.string().c_str(), &h), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(h, sql.c_str(), nullptr, nullptr, &err);
  const std::string problem = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(h);
  ASSERT_EQ(rc, SQLITE_OK) << problem;
}

TEST(Errors, Db3PayloadTooShortNamesTopicAndIndex) {
  TempDir dir("recording-db3");
  const auto db = dir / "bag.db3";
  std::filesystem::copy_file(fixture("ros2_test2/ros2_test2_0.db3"), db);
  // The third /fix message (index 2) loses all but 30 bytes.
  exec(db,
       "UPDATE messages SET data = substr(data, 1, 30) WHERE id = (SELECT m.id FROM messages m JOIN topics t ON "
       "m.topic_id = t.id WHERE t.name = '/fix' ORDER BY m.timestamp, m.id LIMIT 1 OFFSET 2)");
  const auto e = error_of(db);
  EXPECT_EQ(e.file(), db.string());
  EXPECT_EQ(e.topic(), "/fix");
  ASSERT_TRUE(e.message_index());
  EXPECT_EQ(*e.message_index(), 2u);
  expect_contains(e.what(), "sensor_msgs/NavSatFix: CDR payload of 26 bytes (after its header) ends inside field");
}

TEST(Errors, Db3TablesAndTopicIds) {
  TempDir dir("recording-db3-ids");
  const auto db = dir / "bag.db3";
  std::filesystem::copy_file(fixture("ros2_test2/ros2_test2_0.db3"), db);
  exec(db, "DELETE FROM topics WHERE name = '/tf'");
  expect_contains(error_of(db).what(), "not in table 'topics'");

  const auto empty = dir / "other.db3";
  exec(empty, "CREATE TABLE something(x INTEGER)");
  expect_contains(error_of(empty).what(), "expected a rosbag2 table 'topics'");
}

}  // namespace
}  // namespace navtune::recording::testing
