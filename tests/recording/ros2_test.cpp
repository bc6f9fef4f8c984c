// The ROS 2 fixtures (written by make_ros2_fixtures.mjs with Foxglove's CDR writer, the MCAP
// project's writer and better-sqlite3): every format lists the same topics, and every decoded
// message equals, field by field, the ROS 1 message it was made from, as navtune decodes that.
#include "recording/recording_test_support.hpp"

namespace navtune::recording::testing {
namespace {

struct Ros2Fixture {
  std::string path;
  Format format;
};

const std::vector<Ros2Fixture> kRos2 = {{"ros2_test2", Format::Rosbag2Db3},
                                        {"ros2_test2/ros2_test2_0.db3", Format::Rosbag2Db3},
                                        {"ros2_test2_zstd.mcap", Format::Mcap},
                                        {"ros2_test2_lz4.mcap", Format::Mcap},
                                        {"ros2_test2_none.mcap", Format::Mcap}};

void PrintTo(const Ros2Fixture& f, std::ostream* os) { *os << f.path; }

class Ros2Fixtures : public ::testing::TestWithParam<Ros2Fixture> {};

TEST_P(Ros2Fixtures, DetectsTheFormat) {
  EXPECT_EQ(detect_format(fixture(GetParam().path)), GetParam().format);
  EXPECT_EQ(Reader(fixture(GetParam().path)).format(), GetParam().format);
}

TEST_P(Ros2Fixtures, ListsTheTopicsTheScriptWrote) {
  Reader r(fixture(GetParam().path));
  const auto& want = expected().ros2;
  ASSERT_EQ(want.size(), 9u);
  ASSERT_EQ(r.topics().size(), want.size());
  for (const auto& t : r.topics()) {
    ASSERT_TRUE(want.count(t.name)) << t.name;
    EXPECT_EQ(t.type, normalise_type(want.at(t.name).type)) << t.name;
    EXPECT_EQ(t.message_count, want.at(t.name).count) << t.name;
    EXPECT_EQ(t.serialization, "cdr");
    EXPECT_EQ(t.decoded_as, message_type_of(t.type)) << t.name;
  }
  EXPECT_EQ(r.find_topic("/notes")->type, "std_msgs/String");
  EXPECT_EQ(r.find_topic("/notes")->decoded_as, MessageType::Unknown);
  EXPECT_EQ(r.find_topic("/tf")->decoded_as, MessageType::TFMessage);
  EXPECT_EQ(r.find_topic("/odom/pose")->decoded_as, MessageType::PoseWithCovarianceStamped);
}

TEST_P(Ros2Fixtures, MessagesInReceiveTimeOrder) {
  Reader r(fixture(GetParam().path));
  Message m;
  std::int64_t last = INT64_MIN;
  std::map<std::string, std::uint64_t> seen;
  std::uint64_t n = 0;
  while (r.next(m)) {
    ASSERT_GE(m.receive_time_ns, last);
    last = m.receive_time_ns;
    ASSERT_EQ(m.index, seen[m.topic->name]++);
    ASSERT_EQ(m.data.index(), static_cast<std::size_t>(m.topic->decoded_as)) << m.topic->name;
    ++n;
  }
  EXPECT_EQ(n, 1407u);
  EXPECT_FALSE(r.next(m));
}

// Fields of a ROS 1 message restricted to those whose name starts with one of the prefixes.
Fields select(const Fields& all, const std::vector<std::string>& prefixes) {
  Fields out;
  for (const auto& f : all) {
    for (const auto& p : prefixes) {
      if (f.first.rfind(p, 0) == 0) {
        out.push_back(f);
        break;
      }
    }
  }
  return out;
}

void expect_same(const Fields& got, const Fields& want, const std::string& where) {
  ASSERT_EQ(got.size(), want.size()) << where;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].first, want[i].first) << where;
    // Exact equality: the same doubles through two encodings (NaN would need care; none here).
    EXPECT_EQ(got[i].second, want[i].second) << where << " " << got[i].first;
  }
}

// The expected ROS 2 fields of a topic derived from odometry, from the source message.
Fields derived(const std::string& topic, const Odometry& odom, const Fields& source) {
  if (topic == "/odom/twist") return select(source, {"header.", "twist."});
  if (topic == "/odom/pose") return select(source, {"header.", "pose."});
  // /tf: odom -> base_link from the pose, then the fixed base_link -> imu_link.
  TFMessage tf;
  tf.transforms.resize(2);
  for (auto& t : tf.transforms) t.header = odom.header;
  tf.transforms[0].child_frame_id = odom.child_frame_id;
  tf.transforms[0].translation = odom.pose.pose.position;
  tf.transforms[0].rotation = odom.pose.pose.orientation;
  tf.transforms[1].child_frame_id = "imu_link";
  tf.transforms[1].translation = {0.0, -0.3, 0.52};
  tf.transforms[1].rotation = {0.5, -0.5, -0.5, 0.5};
  return flatten(tf);
}

TEST_P(Ros2Fixtures, EveryMessageEqualsItsRos1Source) {
  const auto all = read_all(fixture(GetParam().path));
  std::map<std::string, std::vector<Decoded>> ros1;  // "bag topic" -> messages
  std::size_t compared = 0;
  for (const auto& [topic, info] : expected().ros2) {
    const auto got = of_topic(all, topic);
    ASSERT_EQ(got.size(), info.count) << topic;
    if (info.source_bag == "-") continue;  // /notes: made up, not decoded
    const std::string key = info.source_bag + " " + info.source_topic;
    if (!ros1.count(key)) ros1[key] = of_topic(read_all(fixture(info.source_bag)), info.source_topic);
    const auto& source = ros1[key];
    for (std::size_t i = 0; i < got.size(); ++i) {
      const std::string where = topic + " " + std::to_string(i);
      const auto& src = source.at(i * info.stride);
      EXPECT_EQ(got[i].receive_time_ns, src.receive_time_ns + info.offset_ns) << where;
      const Fields want =
          info.same ? flatten(src.data) : derived(topic, std::get<Odometry>(src.data), flatten(src.data));
      ASSERT_FALSE(want.empty()) << where;
      expect_same(flatten(got[i].data), want, where);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1404u);
}

INSTANTIATE_TEST_SUITE_P(All, Ros2Fixtures, ::testing::ValuesIn(kRos2), [](const auto& info) {
  std::string name = info.param.path;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

TEST(Ros2, AllFormatsDecodeIdentically) {
  const auto reference = read_all(fixture("ros2_test2"));
  for (const auto& f : kRos2) {
    const auto other = read_all(fixture(f.path));
    ASSERT_EQ(other.size(), reference.size()) << f.path;
    for (std::size_t i = 0; i < other.size(); ++i) {
      ASSERT_EQ(other[i].topic, reference[i].topic) << f.path << " " << i;
      ASSERT_EQ(other[i].receive_time_ns, reference[i].receive_time_ns) << f.path << " " << i;
      ASSERT_EQ(flatten(other[i].data), flatten(reference[i].data)) << f.path << " " << i;
    }
  }
}

TEST(Ros2, NavSatFixFieldsOfTheFirstFix) {
  // Cross-check one message against the ROS 1 expected values of test1.bag (fixture script).
  const auto fixes = of_topic(read_all(fixture("ros2_test2_zstd.mcap")), "/fix");
  ASSERT_FALSE(fixes.empty());
  const auto& fix = std::get<NavSatFix>(fixes[0].data);
  const auto& want = expected().fields.at("test1.bag").at("/fix").at(0);
  std::map<std::string, std::string> w(want.begin(), want.end());
  EXPECT_TRUE(matches(w.at("latitude"), fix.latitude));
  EXPECT_TRUE(matches(w.at("longitude"), fix.longitude));
  EXPECT_TRUE(matches(w.at("altitude"), fix.altitude));
  EXPECT_TRUE(matches(w.at("status.status"), std::int64_t{fix.status.status}));
  EXPECT_TRUE(matches(w.at("status.service"), std::int64_t{fix.status.service}));
  EXPECT_TRUE(matches(w.at("position_covariance_type"), std::int64_t{fix.position_covariance_type}));
  EXPECT_TRUE(matches(w.at("position_covariance.0"), fix.position_covariance[0]));
  EXPECT_TRUE(matches(w.at("header.frame_id"), fix.header.frame_id));
  EXPECT_TRUE(matches(w.at("header.stamp_sec"), fix.header.stamp_sec));
}

TEST(Ros2, TypeNamesAreNormalised) {
  EXPECT_EQ(normalise_type("sensor_msgs/msg/Imu"), "sensor_msgs/Imu");
  EXPECT_EQ(normalise_type("sensor_msgs::msg::Imu"), "sensor_msgs/Imu");
  EXPECT_EQ(normalise_type("sensor_msgs/Imu"), "sensor_msgs/Imu");
  EXPECT_EQ(normalise_type("tf2_msgs/msg/TFMessage"), "tf2_msgs/TFMessage");
  EXPECT_EQ(message_type_of("nav_msgs/Odometry"), MessageType::Odometry);
  EXPECT_EQ(message_type_of("nav_msgs/msg/Odometry"), MessageType::Unknown);  // not normalised
  EXPECT_EQ(message_type_of("std_msgs/String"), MessageType::Unknown);
  EXPECT_STREQ(type_name(MessageType::NavSatFix), "sensor_msgs/NavSatFix");
}

}  // namespace
}  // namespace navtune::recording::testing
