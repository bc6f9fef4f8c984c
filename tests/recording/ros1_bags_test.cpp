// The shipped ROS 1 bags: topic lists and counts (the facts of the data's README and the
// fixture script's independent decode), receive-time order, per-topic indexes, and the field
// values of messages 0, 1, n/2 and n-1 of every decoded topic against the independent decode.
#include "recording/recording_test_support.hpp"

namespace navtune::recording::testing {
namespace {

const std::vector<std::string> kBags = {"test1.bag", "test2.bag", "x15_2017-11-18-22-17-01.bag",
                                        "y10_2017-11-18-22-52-01.bag"};

std::uint64_t count_of(const Reader& r, const std::string& topic) {
  const TopicInfo* t = r.find_topic(topic);
  return t ? t->message_count : 0;
}

TEST(Ros1Bags, DetectedAsRos1) {
  for (const auto& bag : kBags) {
    EXPECT_EQ(detect_format(fixture(bag)), Format::Ros1Bag) << bag;
    EXPECT_EQ(Reader(fixture(bag)).format(), Format::Ros1Bag) << bag;
  }
}

TEST(Ros1Bags, Test2CountsAsTheReadmeSays) {
  Reader r(fixture("test2.bag"));
  ASSERT_EQ(r.topics().size(), 2u);
  EXPECT_EQ(count_of(r, "/imu/data"), 3061u);
  EXPECT_EQ(count_of(r, "/jackal_velocity_controller/odom"), 3060u);
  EXPECT_EQ(r.find_topic("/imu/data")->type, "sensor_msgs/Imu");
  EXPECT_EQ(r.find_topic("/imu/data")->decoded_as, MessageType::Imu);
  EXPECT_EQ(r.find_topic("/imu/data")->serialization, "ros1");
  EXPECT_EQ(r.find_topic("/jackal_velocity_controller/odom")->decoded_as, MessageType::Odometry);
}

TEST(Ros1Bags, Test1CountsAsTheReadmeSays) {
  Reader r(fixture("test1.bag"));
  ASSERT_EQ(r.topics().size(), 3u);
  EXPECT_EQ(count_of(r, "/imu/data"), 11865u);
  EXPECT_EQ(count_of(r, "/husky_velocity_controller/odom"), 3952u);
  ASSERT_NE(r.find_topic("/fix"), nullptr);
  EXPECT_EQ(r.find_topic("/fix")->type, "sensor_msgs/NavSatFix");
  EXPECT_EQ(r.find_topic("/fix")->decoded_as, MessageType::NavSatFix);
  EXPECT_GT(r.find_topic("/fix")->message_count, 900u);  // 2.5 Hz over 395 s
}

TEST(Ros1Bags, SoniaCustomTypesAreListedButNotDecoded) {
  for (const std::string bag : {"x15_2017-11-18-22-17-01.bag", "y10_2017-11-18-22-52-01.bag"}) {
    Reader r(fixture(bag));
    const TopicInfo* dvl = r.find_topic("/provider_dvl/dvl_data");
    ASSERT_NE(dvl, nullptr) << bag;
    EXPECT_EQ(dvl->type, "provider_dvl/BottomTracking");
    EXPECT_EQ(dvl->decoded_as, MessageType::Unknown);
    EXPECT_GT(dvl->message_count, 0u);
    const TopicInfo* rs485 = r.find_topic("/interface_rs485/dataRx");
    ASSERT_NE(rs485, nullptr);
    EXPECT_EQ(rs485->type, "interface_rs485/SendRS485Msg");
    EXPECT_EQ(rs485->decoded_as, MessageType::Unknown);
    EXPECT_EQ(r.find_topic("/provider_imu/magnetic_field")->decoded_as, MessageType::Unknown);
    EXPECT_EQ(r.find_topic("/provider_imu/quat")->decoded_as, MessageType::Unknown);
    EXPECT_EQ(r.find_topic("/provider_imu/imu")->decoded_as, MessageType::Imu);
    EXPECT_EQ(r.find_topic("/provider_dvl/dvl_twist")->decoded_as, MessageType::TwistStamped);
    EXPECT_EQ(r.find_topic("/provider_dvl/dvl_pressure")->decoded_as, MessageType::FluidPressure);
    EXPECT_EQ(r.find_topic("/provider_imu/twist")->decoded_as, MessageType::TwistWithCovarianceStamped);
  }
}

TEST(Ros1Bags, TopicListsMatchTheIndependentDecoder) {
  for (const auto& bag : kBags) {
    Reader r(fixture(bag));
    const auto& want = expected().topics.at(bag);
    ASSERT_EQ(r.topics().size(), want.size()) << bag;
    for (const auto& t : r.topics()) {
      ASSERT_TRUE(want.count(t.name)) << bag << " " << t.name;
      EXPECT_EQ(t.type, want.at(t.name).type) << bag << " " << t.name;
      EXPECT_EQ(t.message_count, want.at(t.name).count) << bag << " " << t.name;
    }
  }
}

TEST(Ros1Bags, MessagesComeInReceiveTimeOrderWithPerTopicIndexes) {
  for (const auto& bag : kBags) {
    Reader r(fixture(bag));
    std::map<std::string, std::uint64_t> seen;
    std::int64_t last = INT64_MIN;
    std::uint64_t total = 0;
    Message m;
    while (r.next(m)) {
      ASSERT_GE(m.receive_time_ns, last) << bag;
      last = m.receive_time_ns;
      ASSERT_EQ(m.index, seen[m.topic->name]++) << bag;
      ASSERT_EQ(&r.topics()[m.topic_index], m.topic);
      // Unknown types come undecoded; known ones decoded as their type.
      ASSERT_EQ(m.data.index(), static_cast<std::size_t>(m.topic->decoded_as)) << bag << " " << m.topic->name;
      ++total;
    }
    std::uint64_t listed = 0;
    for (const auto& t : r.topics()) {
      EXPECT_EQ(seen[t.name], t.message_count) << bag << " " << t.name;
      listed += t.message_count;
    }
    EXPECT_EQ(total, listed);
    EXPECT_FALSE(r.next(m));  // stays at the end
  }
}

TEST(Ros1Bags, FieldValuesMatchTheIndependentDecoder) {
  for (const auto& bag : kBags) {
    const auto all = read_all(fixture(bag));
    const auto& want = expected().fields.at(bag);
    ASSERT_FALSE(want.empty());
    std::size_t checked = 0;
    for (const auto& [topic, by_index] : want) {
      const auto messages = of_topic(all, topic);
      for (const auto& [index, fields] : by_index) {
        ASSERT_LT(index, messages.size()) << bag << " " << topic;
        const auto& d = messages[index];
        std::map<std::string, Value> got;
        for (auto& [k, v] : flatten(d.data)) got.emplace(k, v);
        got.emplace("receive_time_ns", d.receive_time_ns);
        ASSERT_EQ(got.size(), fields.size()) << bag << " " << topic << " " << index;
        for (const auto& [field, value] : fields) {
          ASSERT_TRUE(got.count(field)) << field;
          EXPECT_TRUE(matches(value, got.at(field))) << bag << " " << topic << " " << index << " " << field;
          ++checked;
        }
      }
    }
    EXPECT_GT(checked, 100u) << bag;
  }
}

TEST(Ros1Bags, StampSecondsAreRos1ToSec) {
  // test2's first IMU stamp is 47.58 s: sec + 1e-9 * nsec, and the ns integer.
  Reader r(fixture("test2.bag"));
  Message m;
  ASSERT_TRUE(r.next(m));
  const auto& imu = std::get<Imu>(m.data);
  EXPECT_EQ(imu.header.stamp_ns, 47'580'000'000);
  EXPECT_EQ(imu.header.stamp_sec, 47.0 + 1e-9 * 580000000.0);
  EXPECT_EQ(imu.header.frame_id, "base_link");
}

}  // namespace
}  // namespace navtune::recording::testing
