// Bags written by rosbag_storage itself, uncompressed and with bz2 and lz4 chunks: every decoded
// type reads back field for field (NaN included, which is data at this layer), and damaged
// payloads and unknown definitions are reported or skipped as documented.
#include <cmath>
#include <cstring>
#include <random>

#include "recording/recording_test_support.hpp"
#include "recording/ros1_writer.hpp"

namespace navtune::recording::testing {
namespace {

using navtune::testing::TempDir;

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : rng_(seed) {}
  double value() { return std::uniform_real_distribution<double>(-100.0, 100.0)(rng_); }
  Vector3 vec() { return {value(), value(), value()}; }
  Quaternion quat() { return {value(), value(), value(), value()}; }
  template <std::size_t N>
  std::array<double, N> cov() {
    std::array<double, N> c;
    for (auto& v : c) v = value();
    return c;
  }
  Header header(std::int64_t ns, const std::string& frame) {
    Header h;
    h.stamp_ns = ns;
    h.stamp_sec = static_cast<double>(ns / 1'000'000'000) + 1e-9 * static_cast<double>(ns % 1'000'000'000);
    h.frame_id = frame;
    return h;
  }

  Payload make(MessageType type, std::int64_t ns, int step) {
    const std::string frame = "frame_" + std::to_string(step % 7);
    switch (type) {
      case MessageType::Imu: {
        Imu m{header(ns, frame), quat(), cov<9>(), vec(), cov<9>(), vec(), cov<9>()};
        if (step == 3) m.linear_acceleration.y = std::nan("");  // NaN is data, not an error
        return m;
      }
      case MessageType::Odometry:
        return Odometry{header(ns, "odom"),
                        "base_link_" + std::to_string(step),
                        {{vec(), quat()}, cov<36>()},
                        {{vec(), vec()}, cov<36>()}};
      case MessageType::TwistWithCovarianceStamped:
        return TwistWithCovarianceStamped{header(ns, frame), {{vec(), vec()}, cov<36>()}};
      case MessageType::TwistStamped:
        return TwistStamped{header(ns, frame), {vec(), vec()}};
      case MessageType::PoseWithCovarianceStamped:
        return PoseWithCovarianceStamped{header(ns, frame), {{vec(), quat()}, cov<36>()}};
      case MessageType::FluidPressure:
        return FluidPressure{header(ns, frame), value(), value()};
      case MessageType::NavSatFix:
        return NavSatFix{header(ns, "gps"),
                         {static_cast<std::int8_t>(step % 4 - 1), static_cast<std::uint16_t>(1 << (step % 4))},
                         value(),
                         value(),
                         value(),
                         cov<9>(),
                         static_cast<std::uint8_t>(step % 4)};
      case MessageType::TFMessage: {
        TFMessage tf;
        for (int i = 0; i < step % 4; ++i) {  // 0 to 3 transforms
          tf.transforms.push_back({header(ns + i, "parent"), "child_" + std::to_string(i), vec(), quat()});
        }
        return tf;
      }
      case MessageType::Unknown:
        break;
    }
    return {};
  }

 private:
  std::mt19937_64 rng_;
};

const std::vector<MessageType> kTypes = {MessageType::Imu,
                                         MessageType::Odometry,
                                         MessageType::TwistWithCovarianceStamped,
                                         MessageType::TwistStamped,
                                         MessageType::PoseWithCovarianceStamped,
                                         MessageType::FluidPressure,
                                         MessageType::NavSatFix,
                                         MessageType::TFMessage};

std::vector<BagMessage> sample_messages(int steps) {
  Sampler s(42);
  std::vector<BagMessage> out;
  for (int step = 0; step < steps; ++step) {
    for (std::size_t k = 0; k < kTypes.size(); ++k) {
      // Receive times interleave the topics; stamps lag them a little.
      const std::int64_t t = 1'700'000'000'000'000'000 + step * 10'000'000 + static_cast<std::int64_t>(k) * 1000;
      out.push_back({std::string("/t/") + type_name(kTypes[k]), t, s.make(kTypes[k], t - 123'456, step)});
    }
  }
  return out;
}

// Equal field for field, NaN equal to NaN.
bool same_value(const Value& a, const Value& b) {
  if (const auto* x = std::get_if<double>(&a)) {
    const auto* y = std::get_if<double>(&b);
    return y && (std::memcmp(x, y, sizeof(double)) == 0 || *x == *y);
  }
  return a == b;
}

class WrittenBags : public ::testing::TestWithParam<BagCompression> {};

TEST_P(WrittenBags, EveryTypeReadsBackFieldForField) {
  TempDir dir("recording-written");
  const auto path = dir / "sample.bag";
  const auto messages = sample_messages(60);
  write_bag(path, GetParam(), messages, 2048);

  // The chunks really are compressed as asked.
  const std::string bytes = navtune::testing::read_file(path);
  const char* kind = GetParam() == BagCompression::Bz2   ? "compression=bz2"
                     : GetParam() == BagCompression::Lz4 ? "compression=lz4"
                                                         : "compression=none";
  EXPECT_NE(bytes.find(kind), std::string::npos);

  Reader r(path);
  ASSERT_EQ(r.topics().size(), kTypes.size());
  for (const auto type : kTypes) {
    const TopicInfo* t = r.find_topic(std::string("/t/") + type_name(type));
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->type, type_name(type));
    EXPECT_EQ(t->decoded_as, type);
    EXPECT_EQ(t->message_count, 60u);
  }
  Message m;
  std::size_t i = 0;
  while (r.next(m)) {
    ASSERT_LT(i, messages.size());
    const auto& want = messages[i];
    EXPECT_EQ(m.topic->name, want.topic);
    EXPECT_EQ(m.receive_time_ns, want.time_ns);
    EXPECT_EQ(m.index, i / kTypes.size());
    const Fields got = flatten(m.data);
    const Fields expect = flatten(want.data);
    ASSERT_EQ(got.size(), expect.size()) << want.topic << " " << i;
    for (std::size_t f = 0; f < got.size(); ++f) {
      EXPECT_EQ(got[f].first, expect[f].first);
      EXPECT_TRUE(same_value(got[f].second, expect[f].second))
          << want.topic << " " << i << " " << got[f].first << ": " << to_text(got[f].second) << " vs "
          << to_text(expect[f].second);
    }
    ++i;
  }
  EXPECT_EQ(i, messages.size());
  // The NaN written at step 3 came through as NaN.
  const auto all = of_topic(read_all(path), "/t/sensor_msgs/Imu");
  EXPECT_TRUE(std::isnan(std::get<Imu>(all.at(3).data).linear_acceleration.y));
}

INSTANTIATE_TEST_SUITE_P(Compression, WrittenBags,
                         ::testing::Values(BagCompression::None, BagCompression::Bz2, BagCompression::Lz4),
                         [](const auto& info) {
                           return info.param == BagCompression::Bz2   ? std::string("bz2")
                                  : info.param == BagCompression::Lz4 ? std::string("lz4")
                                                                      : std::string("none");
                         });

TEST(WrittenBags, StampSecondsAsRos1ToSec) {
  TempDir dir("recording-stamp");
  Imu imu;
  imu.header.stamp_ns = 1'432'235'497'988'949'113;
  write_bag(dir / "s.bag", BagCompression::None, {{"/imu", 1, imu}});
  const auto all = read_all(dir / "s.bag");
  ASSERT_EQ(all.size(), 1u);
  const auto& h = std::get<Imu>(all[0].data).header;
  EXPECT_EQ(h.stamp_ns, 1'432'235'497'988'949'113);
  EXPECT_EQ(h.stamp_sec, 1432235497.0 + 1e-9 * 988949113.0);
}

TEST(WrittenBags, ShortPayloadNamesFileTopicAndIndex) {
  TempDir dir("recording-short");
  Imu imu;
  imu.header.frame_id = "imu";
  std::vector<std::uint8_t> good = serialize_ros1(imu);
  std::vector<std::uint8_t> cut(good.begin(), good.begin() + 40);
  const auto path = dir / "short.bag";
  write_raw_imu_bag(path, "/imu", {good, good, cut, good});
  Reader r(path);
  Message m;
  ASSERT_TRUE(r.next(m));
  ASSERT_TRUE(r.next(m));
  EXPECT_EQ(std::get<Imu>(m.data).header.frame_id, "imu");
  try {
    r.next(m);
    FAIL() << "a 40-byte Imu was decoded";
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.topic(), "/imu");
    ASSERT_TRUE(e.message_index().has_value());
    EXPECT_EQ(*e.message_index(), 2u);
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("topic '/imu' message 2"), std::string::npos) << what;
    EXPECT_NE(what.find("40 bytes"), std::string::npos) << what;
  }
}

TEST(WrittenBags, AnotherDefinitionOfAKnownTypeIsNotDecoded) {
  TempDir dir("recording-md5");
  const auto path = dir / "md5.bag";
  write_raw_imu_bag(path, "/imu", {{1, 2, 3}}, /*imu_md5sum=*/false);
  Reader r(path);
  ASSERT_EQ(r.topics().size(), 1u);
  EXPECT_EQ(r.topics()[0].type, "sensor_msgs/Imu");
  EXPECT_EQ(r.topics()[0].decoded_as, MessageType::Unknown);
  Message m;
  ASSERT_TRUE(r.next(m));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(m.data));
}

TEST(WrittenBags, ImpossibleTransformCountIsAnErrorNotAnAllocation) {
  // A TFMessage's count of 2^30 transforms in 4 bytes: roscpp would resize the vector first.
  TempDir dir("recording-tf");
  const auto path = dir / "tf.bag";
  write_bag(path, BagCompression::None, {{"/tf", 1, TFMessage{{TransformStamped{}}}}});
  std::string bytes = navtune::testing::read_file(path);
  // Find the message's bytes (roscpp's serialisation of it) and raise the count.
  const std::vector<std::uint8_t> payload = serialize_ros1(TFMessage{{TransformStamped{}}});
  const auto at = bytes.find(std::string(payload.begin(), payload.end()));
  ASSERT_NE(at, std::string::npos);
  bytes[at + 3] = 0x40;
  navtune::testing::write_file(path, bytes);
  Reader r(path);
  Message m;
  try {
    r.next(m);
    FAIL() << "decoded 2^30 transforms";
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.topic(), "/tf");
    EXPECT_NE(std::string(e.what()).find("transforms"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navtune::recording::testing
