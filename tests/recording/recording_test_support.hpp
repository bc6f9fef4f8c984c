#pragma once
// Shared helpers of the recording tests: fixture paths, the expected values the fixture script
// decoded with independent tooling, and messages flattened to (field, value) lists.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "navtune/recording/reader.hpp"
#include "support/test_paths.hpp"

namespace navtune::recording::testing {

inline std::filesystem::path fixture(const std::string& name) {
  return navtune::testing::source_path("tests/data/recordings/" + name);
}

using Value = std::variant<std::int64_t, double, std::string>;
using Fields = std::vector<std::pair<std::string, Value>>;

namespace detail {
inline void add(Fields& f, const std::string& prefix, const Header& h) {
  f.emplace_back(prefix + "stamp_ns", h.stamp_ns);
  f.emplace_back(prefix + "stamp_sec", h.stamp_sec);
  f.emplace_back(prefix + "frame_id", h.frame_id);
}
inline void add(Fields& f, const std::string& prefix, const Vector3& v) {
  f.emplace_back(prefix + "x", v.x);
  f.emplace_back(prefix + "y", v.y);
  f.emplace_back(prefix + "z", v.z);
}
inline void add(Fields& f, const std::string& prefix, const Quaternion& q) {
  f.emplace_back(prefix + "x", q.x);
  f.emplace_back(prefix + "y", q.y);
  f.emplace_back(prefix + "z", q.z);
  f.emplace_back(prefix + "w", q.w);
}
template <std::size_t N>
void add(Fields& f, const std::string& prefix, const std::array<double, N>& c) {
  for (std::size_t i = 0; i < N; ++i) f.emplace_back(prefix + std::to_string(i), c[i]);
}
inline void add(Fields& f, const std::string& prefix, const PoseWithCovariance& p) {
  add(f, prefix + "position.", p.pose.position);
  add(f, prefix + "orientation.", p.pose.orientation);
  add(f, prefix + "covariance.", p.covariance);
}
inline void add(Fields& f, const std::string& prefix, const Twist& t) {
  add(f, prefix + "linear.", t.linear);
  add(f, prefix + "angular.", t.angular);
}
}  // namespace detail

/// Field names as the fixture script writes them ("header.stamp_ns", "pose.covariance.14", ...).
inline Fields flatten(const Payload& payload) {
  using namespace detail;
  Fields f;
  if (const auto* m = std::get_if<Imu>(&payload)) {
    add(f, "header.", m->header);
    add(f, "orientation.", m->orientation);
    add(f, "orientation_covariance.", m->orientation_covariance);
    add(f, "angular_velocity.", m->angular_velocity);
    add(f, "angular_velocity_covariance.", m->angular_velocity_covariance);
    add(f, "linear_acceleration.", m->linear_acceleration);
    add(f, "linear_acceleration_covariance.", m->linear_acceleration_covariance);
  } else if (const auto* m = std::get_if<Odometry>(&payload)) {
    add(f, "header.", m->header);
    f.emplace_back("child_frame_id", m->child_frame_id);
    add(f, "pose.", m->pose);
    add(f, "twist.", m->twist.twist);
    add(f, "twist.covariance.", m->twist.covariance);
  } else if (const auto* m = std::get_if<TwistWithCovarianceStamped>(&payload)) {
    add(f, "header.", m->header);
    add(f, "twist.", m->twist.twist);
    add(f, "twist.covariance.", m->twist.covariance);
  } else if (const auto* m = std::get_if<TwistStamped>(&payload)) {
    add(f, "header.", m->header);
    add(f, "twist.", m->twist);
  } else if (const auto* m = std::get_if<PoseWithCovarianceStamped>(&payload)) {
    add(f, "header.", m->header);
    add(f, "pose.", m->pose);
  } else if (const auto* m = std::get_if<FluidPressure>(&payload)) {
    add(f, "header.", m->header);
    f.emplace_back("fluid_pressure", m->fluid_pressure);
    f.emplace_back("variance", m->variance);
  } else if (const auto* m = std::get_if<NavSatFix>(&payload)) {
    add(f, "header.", m->header);
    f.emplace_back("status.status", std::int64_t{m->status.status});
    f.emplace_back("status.service", std::int64_t{m->status.service});
    f.emplace_back("latitude", m->latitude);
    f.emplace_back("longitude", m->longitude);
    f.emplace_back("altitude", m->altitude);
    add(f, "position_covariance.", m->position_covariance);
    f.emplace_back("position_covariance_type", std::int64_t{m->position_covariance_type});
  } else if (const auto* m = std::get_if<TFMessage>(&payload)) {
    for (std::size_t i = 0; i < m->transforms.size(); ++i) {
      const auto& t = m->transforms[i];
      const std::string p = "transforms." + std::to_string(i) + ".";
      add(f, p + "header.", t.header);
      f.emplace_back(p + "child_frame_id", t.child_frame_id);
      add(f, p + "translation.", t.translation);
      add(f, p + "rotation.", t.rotation);
    }
  }
  return f;
}

inline std::string to_text(const Value& v) {
  std::ostringstream s;
  s.precision(17);
  std::visit([&](const auto& x) { s << x; }, v);
  return s.str();
}

/// Expected text (as JavaScript printed it) against a decoded value: bit-identical doubles,
/// equal integers and strings.
inline ::testing::AssertionResult matches(const std::string& expected, const Value& actual) {
  bool ok = false;
  if (const auto* d = std::get_if<double>(&actual)) {
    ok = expected == "NaN" ? std::isnan(*d) : std::strtod(expected.c_str(), nullptr) == *d;
  } else if (const auto* i = std::get_if<std::int64_t>(&actual)) {
    ok = std::to_string(*i) == expected;
  } else {
    ok = std::get<std::string>(actual) == expected;
  }
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected " << expected << ", decoded " << to_text(actual);
}

struct ExpectedTopic {
  std::string type;
  std::uint64_t count = 0;
};

struct Ros2Topic {
  std::string type;
  std::uint64_t count = 0;
  std::string source_bag, source_topic;
  bool same = false;  // same type as the source; else derived from it
  std::int64_t offset_ns = 0;
  std::uint64_t stride = 1;
};

/// expected_values.tsv, written by make_ros2_fixtures.mjs.
struct Expected {
  std::map<std::string, std::map<std::string, ExpectedTopic>> topics;  // bag -> topic
  // bag -> topic -> index -> (field, value text)
  std::map<std::string,
           std::map<std::string, std::map<std::uint64_t, std::vector<std::pair<std::string, std::string>>>>>
      fields;
  std::map<std::string, Ros2Topic> ros2;  // ros2 topic
};

inline const Expected& expected() {
  static const Expected e = [] {
    Expected out;
    std::ifstream in(fixture("expected_values.tsv"));
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> c;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, '\t')) c.push_back(cell);
      if (c[0] == "topic") {
        out.topics[c[1]][c[2]] = {c[3], std::stoull(c[4])};
      } else if (c[0] == "field") {
        out.fields[c[1]][c[2]][std::stoull(c[3])].emplace_back(c[4], c.size() > 5 ? c[5] : "");
      } else if (c[0] == "ros2_topic") {
        out.ros2[c[1]] = {c[2], std::stoull(c[3]), c[4], c[5], c[6] == "same", std::stoll(c[7]), std::stoull(c[8])};
      }
    }
    return out;
  }();
  return e;
}

struct Decoded {
  std::string topic;
  std::int64_t receive_time_ns;
  std::uint64_t index;
  Payload data;
};

/// Every message of a recording, in the reader's order.
inline std::vector<Decoded> read_all(const std::filesystem::path& path) {
  Reader reader(path);
  std::vector<Decoded> out;
  Message m;
  while (reader.next(m)) out.push_back({m.topic->name, m.receive_time_ns, m.index, m.data});
  return out;
}

/// The messages of one topic, in order.
inline std::vector<Decoded> of_topic(const std::vector<Decoded>& all, const std::string& topic) {
  std::vector<Decoded> out;
  for (const auto& d : all) {
    if (d.topic == topic) out.push_back(d);
  }
  return out;
}

}  // namespace navtune::recording::testing
