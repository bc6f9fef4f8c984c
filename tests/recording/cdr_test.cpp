// navtune's CDR decoder against eProsima Fast CDR (Debian's libfastcdr, the serialiser of ROS 2's
// Fast DDS middleware) as an independent writer: every decoded type, little and big endian,
// frame ids of every length modulo 8 (so that alignment after strings is exercised), and every
// truncation of each payload reported as a DecodeFailure naming the field.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <cmath>
#include <random>

#include "recording/cdr.hpp"
#include "recording/recording_test_support.hpp"

namespace navtune::recording::testing {
namespace {

using eprosima::fastcdr::Cdr;
using eprosima::fastcdr::FastBuffer;

void put(Cdr& c, const Header& h) {
  const auto sec = static_cast<std::int32_t>(h.stamp_ns / 1'000'000'000);
  const auto nsec = static_cast<std::uint32_t>(h.stamp_ns % 1'000'000'000);
  c << sec << nsec << h.frame_id;
}
void put(Cdr& c, const Vector3& v) { c << v.x << v.y << v.z; }
void put(Cdr& c, const Quaternion& q) { c << q.x << q.y << q.z << q.w; }
template <std::size_t N>
void put(Cdr& c, const std::array<double, N>& a) {
  c.serializeArray(a.data(), N);
}
void put(Cdr& c, const PoseWithCovariance& p) {
  put(c, p.pose.position);
  put(c, p.pose.orientation);
  put(c, p.covariance);
}
void put(Cdr& c, const Twist& t) {
  put(c, t.linear);
  put(c, t.angular);
}
void put(Cdr& c, const TwistWithCovariance& t) {
  put(c, t.twist);
  put(c, t.covariance);
}
void put(Cdr& c, const Imu& m) {
  put(c, m.header);
  put(c, m.orientation);
  put(c, m.orientation_covariance);
  put(c, m.angular_velocity);
  put(c, m.angular_velocity_covariance);
  put(c, m.linear_acceleration);
  put(c, m.linear_acceleration_covariance);
}
void put(Cdr& c, const Odometry& m) {
  put(c, m.header);
  c << m.child_frame_id;
  put(c, m.pose);
  put(c, m.twist);
}
void put(Cdr& c, const TwistWithCovarianceStamped& m) {
  put(c, m.header);
  put(c, m.twist);
}
void put(Cdr& c, const TwistStamped& m) {
  put(c, m.header);
  put(c, m.twist);
}
void put(Cdr& c, const PoseWithCovarianceStamped& m) {
  put(c, m.header);
  put(c, m.pose);
}
void put(Cdr& c, const FluidPressure& m) {
  put(c, m.header);
  c << m.fluid_pressure << m.variance;
}
void put(Cdr& c, const NavSatFix& m) {
  put(c, m.header);
  c << m.status.status << m.status.service << m.latitude << m.longitude << m.altitude;
  put(c, m.position_covariance);
  c << m.position_covariance_type;
}
void put(Cdr& c, const TFMessage& m) {
  c << static_cast<std::uint32_t>(m.transforms.size());
  for (const auto& t : m.transforms) {
    put(c, t.header);
    c << t.child_frame_id;
    put(c, t.translation);
    put(c, t.rotation);
  }
}

// The DDS encapsulation header, then the message, as Fast DDS writes a ROS 2 message.
std::vector<std::uint8_t> fastcdr_encode(const Payload& p, bool big_endian) {
  std::vector<char> buffer(1 << 16);
  FastBuffer fb(buffer.data(), buffer.size());
  Cdr cdr(fb, big_endian ? Cdr::BIG_ENDIANNESS : Cdr::LITTLE_ENDIANNESS, Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  std::visit(
      [&](const auto& m) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(m)>, std::monostate>) put(cdr, m);
      },
      p);
  return std::vector<std::uint8_t>(buffer.begin(), buffer.begin() + static_cast<long>(cdr.getSerializedDataLength()));
}

Header header(std::mt19937_64& rng, std::size_t frame_length) {
  Header h;
  h.stamp_ns = 1'700'000'000'000'000'000 + static_cast<std::int64_t>(rng() % 1'000'000'000'000);
  h.stamp_sec =
      static_cast<double>(h.stamp_ns / 1'000'000'000) + 1e-9 * static_cast<double>(h.stamp_ns % 1'000'000'000);
  h.frame_id = std::string(frame_length, 'f');
  return h;
}

std::vector<Payload> samples(std::size_t frame_length) {
  std::mt19937_64 rng(7 + frame_length);
  auto v = [&] { return std::ldexp(static_cast<double>(rng() >> 11), -40) - 4096.0; };
  auto vec = [&] { return Vector3{v(), v(), v()}; };
  auto quat = [&] { return Quaternion{v(), v(), v(), v()}; };
  auto cov9 = [&] {
    Covariance3 c;
    for (auto& x : c) x = v();
    return c;
  };
  auto cov36 = [&] {
    Covariance6 c;
    for (auto& x : c) x = v();
    return c;
  };
  std::vector<Payload> out;
  out.push_back(Imu{header(rng, frame_length), quat(), cov9(), vec(), cov9(), vec(), cov9()});
  out.push_back(Odometry{header(rng, frame_length),
                         std::string(frame_length + 1, 'c'),
                         {{vec(), quat()}, cov36()},
                         {{vec(), vec()}, cov36()}});
  out.push_back(TwistWithCovarianceStamped{header(rng, frame_length), {{vec(), vec()}, cov36()}});
  out.push_back(TwistStamped{header(rng, frame_length), {vec(), vec()}});
  out.push_back(PoseWithCovarianceStamped{header(rng, frame_length), {{vec(), quat()}, cov36()}});
  out.push_back(FluidPressure{header(rng, frame_length), v(), v()});
  out.push_back(NavSatFix{header(rng, frame_length), {-1, 0x8001}, v(), v(), v(), cov9(), 3});
  TFMessage tf;
  for (std::size_t i = 0; i < 3; ++i) {
    tf.transforms.push_back({header(rng, frame_length + i), std::string(i * 3 + 1, 'k'), vec(), quat()});
  }
  out.push_back(tf);
  out.push_back(TFMessage{});  // an empty sequence
  return out;
}

MessageType type_of(const Payload& p) { return static_cast<MessageType>(p.index()); }

TEST(Cdr, DecodesWhatFastCdrWrites) {
  std::size_t checked = 0;
  for (const bool big : {false, true}) {
    for (std::size_t frame_length = 0; frame_length < 9; ++frame_length) {
      for (const auto& sample : samples(frame_length)) {
        const auto bytes = fastcdr_encode(sample, big);
        ASSERT_EQ(bytes[1], big ? 0 : 1);  // the encapsulation says which
        Payload decoded;
        decode_cdr(type_of(sample), Bytes{bytes.data(), bytes.size()}, decoded);
        ASSERT_EQ(decoded.index(), sample.index());
        EXPECT_EQ(flatten(decoded), flatten(sample))
            << type_name(type_of(sample)) << " big=" << big << " frame_length=" << frame_length;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 2u * 9u * 9u);
}

TEST(Cdr, EveryTruncationIsADecodeFailureNamingTheField) {
  for (const auto& sample : samples(3)) {
    const auto bytes = fastcdr_encode(sample, false);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      Payload decoded;
      try {
        decode_cdr(type_of(sample), Bytes{bytes.data(), n}, decoded);
        // A TFMessage cut right after a whole transform still parses up to its count: never.
        ADD_FAILURE() << type_name(type_of(sample)) << " decoded from " << n << " of " << bytes.size() << " bytes";
      } catch (const DecodeFailure& e) {
        const std::string what = e.what();
        if (n >= 4) {
          EXPECT_TRUE(what.find("field '") != std::string::npos || what.find("sequence '") != std::string::npos)
              << what;
        }
      }
    }
  }
}

TEST(Cdr, TrailingBytesAreIgnoredAsCdrDoes) {
  const auto sample = samples(2)[5];
  auto bytes = fastcdr_encode(sample, false);
  bytes.insert(bytes.end(), {1, 2, 3, 4, 5, 6, 7, 8});
  Payload decoded;
  decode_cdr(MessageType::FluidPressure, Bytes{bytes.data(), bytes.size()}, decoded);
  EXPECT_EQ(flatten(decoded), flatten(sample));
}

TEST(Cdr, AlignmentIsRelativeToTheEndOfTheHeader) {
  // Hand-made FluidPressure, little endian: stamp 1 s + 2 ns, frame "ab" (length 3 with NUL) at
  // payload offsets 8..14, one byte of padding to payload offset 16 (file offset 20, not 24),
  // then two float64.
  std::vector<std::uint8_t> b = {0, 1, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 'a', 'b', 0, 0};
  const double p = 101325.5, var = 0.25;
  b.resize(b.size() + 16);
  std::memcpy(b.data() + 20, &p, 8);
  std::memcpy(b.data() + 28, &var, 8);
  Payload decoded;
  decode_cdr(MessageType::FluidPressure, Bytes{b.data(), b.size()}, decoded);
  const auto& m = std::get<FluidPressure>(decoded);
  EXPECT_EQ(m.header.stamp_ns, 1'000'000'002);
  EXPECT_EQ(m.header.stamp_sec, 1.0 + 1e-9 * 2.0);
  EXPECT_EQ(m.header.frame_id, "ab");
  EXPECT_EQ(m.fluid_pressure, p);
  EXPECT_EQ(m.variance, var);
}

TEST(Cdr, NegativeStampSecondsOfRos2) {
  std::vector<std::uint8_t> b = {0, 1, 0, 0, 0xff, 0xff, 0xff, 0xff, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
  b.resize(b.size() + 16, 0);
  Payload decoded;
  decode_cdr(MessageType::FluidPressure, Bytes{b.data(), b.size()}, decoded);
  EXPECT_EQ(std::get<FluidPressure>(decoded).header.stamp_ns, -1'000'000'000);
  EXPECT_EQ(std::get<FluidPressure>(decoded).header.stamp_sec, -1.0);
}

TEST(Cdr, UnsupportedEncapsulationsAreRefused) {
  const auto bytes = fastcdr_encode(samples(1)[0], false);
  for (const std::uint8_t kind : {0x02, 0x03, 0x06, 0x07, 0x0a}) {
    auto b = bytes;
    b[1] = kind;
    Payload decoded;
    try {
      decode_cdr(MessageType::Imu, Bytes{b.data(), b.size()}, decoded);
      ADD_FAILURE() << "accepted encapsulation kind " << int{kind};
    } catch (const DecodeFailure& e) {
      EXPECT_NE(std::string(e.what()).find("expected 0x0000 CDR_BE or 0x0001 CDR_LE"), std::string::npos) << e.what();
    }
  }
}

TEST(Cdr, ImpossibleSequenceCountIsRefusedBeforeAllocating) {
  std::vector<std::uint8_t> b = {0, 1, 0, 0, 0xff, 0xff, 0xff, 0x7f, 0, 0, 0, 0};
  Payload decoded;
  try {
    decode_cdr(MessageType::TFMessage, Bytes{b.data(), b.size()}, decoded);
    ADD_FAILURE() << "accepted 2^31 transforms in 8 bytes";
  } catch (const DecodeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("claims 2147483647 elements"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navtune::recording::testing
