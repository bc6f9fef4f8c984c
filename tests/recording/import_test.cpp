// import_recording: the shipped bags and ROS 2 fixtures with the committed mappings, each row
// checked against the independent decoder's values (expected_values.tsv); each conversion
// against a hand computation; bad input refused with the topic and message index.
#include <cmath>
#include <numbers>

#include "navtune/config/import_mapping_loader.hpp"
#include "navtune/recording/conversions.hpp"
#include "navtune/recording/import.hpp"
#include "recording/recording_test_support.hpp"
#include "recording/ros1_writer.hpp"

namespace navtune::recording::testing {
namespace {

using navtune::testing::source_path;
using navtune::testing::TempDir;
using navtune::testing::write_file;

ImportMapping mapping_file(const std::string& name) {
  return config::load_import_mapping(source_path("configs/recordings/" + name));
}

ImportMapping mapping_text(const TempDir& dir, const std::string& yaml) {
  write_file(dir / "mapping.yaml", yaml);
  return config::load_import_mapping(dir / "mapping.yaml");
}

// The independent decoder's value of a field of message `index` of a bag's topic.
double expected_number(const std::string& bag, const std::string& topic, std::uint64_t index,
                       const std::string& field) {
  for (const auto& [name, text] : expected().fields.at(bag).at(topic).at(index)) {
    if (name == field) return std::strtod(text.c_str(), nullptr);
  }
  throw std::runtime_error("no field " + field + " of " + bag + " " + topic + " message " + std::to_string(index));
}

const log::SensorSeries& sensor(const log::MeasurementLog& log, const std::string& name) {
  const log::SensorSeries* s = log.find(name);
  if (!s) throw std::runtime_error("no sensor " + name);
  return *s;
}

double column(const log::SensorSeries& s, std::size_t row, const std::string& name) {
  const auto it = std::find(s.table.columns.begin(), s.table.columns.end(), name);
  if (it == s.table.columns.end()) throw std::runtime_error("no column " + name + " in " + s.info.name);
  return s.table.at(row, static_cast<std::size_t>(it - s.table.columns.begin()));
}

// Roll, pitch, yaw of a unit quaternion by the textbook ZYX formulas (not tf2's route through
// the rotation matrix), away from gimbal lock.
Rpy textbook_rpy(double x, double y, double z, double w) {
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  x /= n, y /= n, z /= n, w /= n;
  return {std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y)), std::asin(2.0 * (w * y - z * x)),
          std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))};
}

// Message `index` of `topic` against row `row` of the sensor, field by field.
void expect_imu_row(const log::SensorSeries& s, std::size_t row, const std::string& bag, const std::string& topic,
                    std::uint64_t index) {
  const auto f = [&](const std::string& field) { return expected_number(bag, topic, index, field); };
  SCOPED_TRACE(bag + " " + topic + " message " + std::to_string(index));
  EXPECT_EQ(s.table.t[row], f("header.stamp_sec"));
  EXPECT_NEAR(column(s, row, "t_receive"), f("receive_time_ns") * 1e-9, 1e-6);
  const Rpy rpy = textbook_rpy(f("orientation.x"), f("orientation.y"), f("orientation.z"), f("orientation.w"));
  EXPECT_NEAR(column(s, row, "roll"), rpy.roll, 1e-12);
  EXPECT_NEAR(column(s, row, "pitch"), rpy.pitch, 1e-12);
  EXPECT_NEAR(column(s, row, "yaw"), rpy.yaw, 1e-12);
  EXPECT_EQ(column(s, row, "wx"), f("angular_velocity.x"));
  EXPECT_EQ(column(s, row, "wz"), f("angular_velocity.z"));
  EXPECT_EQ(column(s, row, "ay"), f("linear_acceleration.y"));
  EXPECT_EQ(column(s, row, "cov_roll_roll"), f("orientation_covariance.0"));
  EXPECT_EQ(column(s, row, "cov_roll_yaw"), f("orientation_covariance.2"));
  EXPECT_EQ(column(s, row, "cov_yaw_yaw"), f("orientation_covariance.8"));
  EXPECT_EQ(column(s, row, "cov_wy_wz"), f("angular_velocity_covariance.5"));
  EXPECT_EQ(column(s, row, "cov_az_az"), f("linear_acceleration_covariance.8"));
}

void expect_odometry_row(const log::SensorSeries& s, std::size_t row, const std::string& bag, const std::string& topic,
                         std::uint64_t index) {
  const auto f = [&](const std::string& field) { return expected_number(bag, topic, index, field); };
  SCOPED_TRACE(bag + " " + topic + " message " + std::to_string(index));
  EXPECT_EQ(s.table.t[row], f("header.stamp_sec"));
  EXPECT_EQ(column(s, row, "x"), f("pose.position.x"));
  EXPECT_EQ(column(s, row, "y"), f("pose.position.y"));
  const Rpy rpy =
      textbook_rpy(f("pose.orientation.x"), f("pose.orientation.y"), f("pose.orientation.z"), f("pose.orientation.w"));
  EXPECT_NEAR(column(s, row, "yaw"), rpy.yaw, 1e-12);
  EXPECT_EQ(column(s, row, "vx"), f("twist.linear.x"));
  EXPECT_EQ(column(s, row, "wz"), f("twist.angular.z"));
  EXPECT_EQ(column(s, row, "cov_x_x"), f("pose.covariance.0"));
  EXPECT_EQ(column(s, row, "cov_x_y"), f("pose.covariance.1"));
  EXPECT_EQ(column(s, row, "cov_yaw_yaw"), f("pose.covariance.35"));
  EXPECT_EQ(column(s, row, "cov_vx_vx"), f("twist.covariance.0"));
  EXPECT_EQ(column(s, row, "cov_wz_wz"), f("twist.covariance.35"));
}

// Rows = messages, first and last stamps, and rows 0, 1, n/2, n-1 against the decoder.
template <typename CheckRow>
void expect_topic(const log::SensorSeries& s, const std::string& bag, const std::string& topic, CheckRow check) {
  const std::uint64_t n = expected().topics.at(bag).at(topic).count;
  ASSERT_EQ(s.table.rows(), n) << bag << " " << topic;
  EXPECT_EQ(s.table.t.front(), expected_number(bag, topic, 0, "header.stamp_sec"));
  EXPECT_EQ(s.table.t.back(), expected_number(bag, topic, n - 1, "header.stamp_sec"));
  for (const std::uint64_t i : {std::uint64_t{0}, std::uint64_t{1}, n / 2, n - 1}) check(s, i, bag, topic, i);
}

TEST(Import, Test1BagImuOdometryAndGps) {
  const ImportResult r = import_recording(fixture("test1.bag"), mapping_file("test1.yaml"));
  expect_topic(sensor(r.log, "imu"), "test1.bag", "/imu/data", expect_imu_row);
  expect_topic(sensor(r.log, "odom"), "test1.bag", "/husky_velocity_controller/odom", expect_odometry_row);
  const auto& odom = sensor(r.log, "odom");
  EXPECT_EQ(odom.info.kind, log::SensorKind::Odometry);
  EXPECT_EQ(odom.info.frame, "odom");
  EXPECT_EQ(odom.info.child_frame, "base_link");

  const auto& gps = sensor(r.log, "gps");
  const std::string fix = "/fix";
  ASSERT_EQ(gps.table.rows(), expected().topics.at("test1.bag").at(fix).count);
  EXPECT_EQ(gps.info.kind, log::SensorKind::Position);
  EXPECT_EQ(gps.info.frame, "local_enu");
  EXPECT_EQ(gps.info.child_frame, "/gps");
  // datum: first_fix, so the first row is the origin and the datum is message 0's position.
  EXPECT_EQ(column(gps, 0, "x"), 0.0);
  EXPECT_EQ(column(gps, 0, "y"), 0.0);
  EXPECT_EQ(column(gps, 0, "z"), 0.0);
  EXPECT_EQ(gps.info.parameters.at("datum_latitude"), expected_number("test1.bag", fix, 0, "latitude"));
  EXPECT_EQ(gps.info.parameters.at("datum_longitude"), expected_number("test1.bag", fix, 0, "longitude"));
  EXPECT_EQ(column(gps, 0, "cov_x_x"), expected_number("test1.bag", fix, 0, "position_covariance.0"));
  EXPECT_EQ(column(gps, 0, "cov_z_z"), expected_number("test1.bag", fix, 0, "position_covariance.8"));
  // The last fix, a few tens of metres away: local ENU by the small-offset formulas, to the
  // flat-earth error (millimetres at this distance).
  const std::uint64_t last = gps.table.rows() - 1;
  const double lat0 = expected_number("test1.bag", fix, 0, "latitude") * std::numbers::pi / 180.0;
  const double dlat = expected_number("test1.bag", fix, last, "latitude") * std::numbers::pi / 180.0 - lat0;
  const double dlon =
      (expected_number("test1.bag", fix, last, "longitude") - expected_number("test1.bag", fix, 0, "longitude")) *
      std::numbers::pi / 180.0;
  const double a = 6378137.0, e2 = 6.69437999014e-3, s2 = std::sin(lat0) * std::sin(lat0);
  const double n = a / std::sqrt(1.0 - e2 * s2), m = a * (1.0 - e2) / std::pow(1.0 - e2 * s2, 1.5);
  EXPECT_NEAR(column(gps, last, "x"), dlon * n * std::cos(lat0), 0.01);
  EXPECT_NEAR(column(gps, last, "y"), dlat * m, 0.01);
  EXPECT_NEAR(column(gps, last, "z"),
              expected_number("test1.bag", fix, last, "altitude") - expected_number("test1.bag", fix, 0, "altitude"),
              0.01);
  EXPECT_EQ(r.report.sensors.size(), 3u);
  EXPECT_EQ(r.report.sensors[2].no_fix, 0u);
  EXPECT_TRUE(r.report.unmapped.empty());
  EXPECT_EQ(r.log.manifest.scenario, "robot_localization test1.bag (Husky outdoors)");
}

TEST(Import, Test2BagImuAndOdometry) {
  const ImportResult r = import_recording(fixture("test2.bag"), mapping_file("test2.yaml"));
  expect_topic(sensor(r.log, "imu"), "test2.bag", "/imu/data", expect_imu_row);
  expect_topic(sensor(r.log, "odom"), "test2.bag", "/jackal_velocity_controller/odom", expect_odometry_row);
  EXPECT_EQ(sensor(r.log, "imu").info.frame, "base_link");
  // The manifest's duration spans the first to the last stamp of all sensors.
  const double first = std::min(sensor(r.log, "imu").table.t.front(), sensor(r.log, "odom").table.t.front());
  const double last = std::max(sensor(r.log, "imu").table.t.back(), sensor(r.log, "odom").table.t.back());
  EXPECT_DOUBLE_EQ(r.log.manifest.duration, last - first);
}

void expect_dvl_row(const log::SensorSeries& s, std::size_t row, const std::string& bag, const std::string& topic,
                    std::uint64_t index) {
  const auto f = [&](const std::string& field) { return expected_number(bag, topic, index, field); };
  SCOPED_TRACE(bag + " " + topic + " message " + std::to_string(index));
  EXPECT_EQ(s.table.t[row], f("header.stamp_sec"));
  EXPECT_EQ(column(s, row, "vx"), f("twist.linear.x"));
  EXPECT_EQ(column(s, row, "vz"), f("twist.linear.z"));
  EXPECT_EQ(column(s, row, "wx"), f("twist.angular.x"));
  // TwistStamped has no covariance: the mapping's variances on the diagonal, zeros elsewhere.
  EXPECT_EQ(column(s, row, "cov_vx_vx"), 1e-4);
  EXPECT_EQ(column(s, row, "cov_vz_vz"), 1e-4);
  EXPECT_EQ(column(s, row, "cov_wz_wz"), 1e6);
  EXPECT_EQ(column(s, row, "cov_vx_vy"), 0.0);
}

void expect_depth_row(const log::SensorSeries& s, std::size_t row, const std::string& bag, const std::string& topic,
                      std::uint64_t index) {
  const auto f = [&](const std::string& field) { return expected_number(bag, topic, index, field); };
  SCOPED_TRACE(bag + " " + topic + " message " + std::to_string(index));
  EXPECT_EQ(s.table.t[row], f("header.stamp_sec"));
  // sonia-auv7.yaml: bar, gauge (surface 0), 997 kg/m^3: z = -p * 1e5 / (997 * 9.80665).
  EXPECT_NEAR(column(s, row, "z"), -f("fluid_pressure") * 1e5 / (997.0 * 9.80665), 1e-12);
  EXPECT_EQ(f("variance"), 0.0);               // "unknown" in the message ...
  EXPECT_EQ(column(s, row, "cov_z_z"), 1e-4);  // ... so the mapping's
}

TEST(Import, SoniaBagsImuDvlTwistAndDepth) {
  for (const std::string bag : {"x15_2017-11-18-22-17-01.bag", "y10_2017-11-18-22-52-01.bag"}) {
    const ImportResult r = import_recording(fixture(bag), mapping_file("sonia-auv7.yaml"));
    expect_topic(sensor(r.log, "imu"), bag, "/provider_imu/imu", expect_imu_row);
    expect_topic(sensor(r.log, "dvl"), bag, "/provider_dvl/dvl_twist", expect_dvl_row);
    expect_topic(sensor(r.log, "depth"), bag, "/provider_dvl/dvl_pressure", expect_depth_row);
    // Afloat at first: the DVL's pressure port about 0.7 m down.
    EXPECT_NEAR(column(sensor(r.log, "depth"), 0, "z"), -0.70, 0.02) << bag;
    // The custom and undecoded types are listed, with the decodable ones not mapped.
    std::vector<std::string> unmapped;
    for (const auto& u : r.report.unmapped) unmapped.push_back(u.topic + (u.decodable ? "+" : "-"));
    EXPECT_EQ(unmapped, (std::vector<std::string>{"/interface_rs485/dataRx-", "/provider_dvl/dvl_data-",
                                                  "/provider_imu/magnetic_field-", "/provider_imu/quat-",
                                                  "/provider_imu/twist+"}))
        << bag;
  }
}

// ---------------------------------------------------------------------------------------------
// The ROS 2 fixtures: every type, the same log from the four storages.

// The fixture joins recordings on three clocks: test2.bag's IMU and odometry (stamps from 0), its
// GPS fixes (epoch stamps, 1.43e9 s) and the x15 part (epoch stamps, 1.51e9 s), all received on
// test2's clock (its receive times from 47 s). The node's schedule runs over both stamps and
// receive times, so the GPS and x15 topics span more than the log loader allows, alone or with
// the others: import refuses them (below), and the test2 clock's topics import on their own.
const char* kRos2Test2Mapping = R"(sensors:
  - {topic: /imu/data, name: imu}
  - {topic: /jackal_velocity_controller/odom, name: odom}
  - {topic: /odom/twist, name: twist}
  - {topic: /odom/pose, name: pose}
transforms: /tf
)";
const char* kRos2GpsMapping = R"(sensors:
  - {topic: /fix, name: gps, datum: first_fix}
)";
const char* kRos2X15Mapping = R"(sensors:
  - {topic: /provider_dvl/dvl_twist, name: dvl, variances: [1e-4, 1e-4, 1e-4, 1e6, 1e6, 1e6]}
  - {topic: /provider_dvl/dvl_pressure, name: depth, pressure_unit: bar, surface_pressure: 0, water_density: 997,
     variances: [1e-4]}
)";

TEST(Import, Ros2FixturesGiveTheSameLogFromEveryStorage) {
  TempDir dir("import-ros2");
  const ImportMapping mapping = mapping_text(dir, kRos2Test2Mapping);
  const ImportResult db3 = import_recording(fixture("ros2_test2"), mapping);
  for (const auto& [name, topic] : std::map<std::string, std::string>{{"imu", "/imu/data"},
                                                                      {"odom", "/jackal_velocity_controller/odom"},
                                                                      {"twist", "/odom/twist"},
                                                                      {"pose", "/odom/pose"}})
    EXPECT_EQ(sensor(db3.log, name).table.rows(), expected().ros2.at(topic).count) << name;
  EXPECT_EQ(sensor(db3.log, "twist").info.kind, log::SensorKind::Twist);
  EXPECT_EQ(sensor(db3.log, "pose").info.kind, log::SensorKind::Pose);
  ASSERT_EQ(db3.report.unmapped.size(), 4u);  // /fix, /notes and the x15 topics
  EXPECT_EQ(db3.report.unmapped[1].topic, "/notes");
  EXPECT_FALSE(db3.report.unmapped[1].decodable);
  EXPECT_TRUE(db3.report.unmapped[0].decodable);

  // Messages of the same source: rows 0 and 1 of imu and odom are test2.bag's messages 0 and 1;
  // the pose and twist topics take every 5th odometry message.
  for (std::uint64_t i : {0u, 1u}) {
    expect_imu_row(sensor(db3.log, "imu"), i, "test2.bag", "/imu/data", i);
    expect_odometry_row(sensor(db3.log, "odom"), i, "test2.bag", "/jackal_velocity_controller/odom", i);
  }
  const std::string odom = "/jackal_velocity_controller/odom";
  EXPECT_EQ(column(sensor(db3.log, "pose"), 0, "x"), expected_number("test2.bag", odom, 0, "pose.position.x"));
  EXPECT_EQ(column(sensor(db3.log, "twist"), 0, "vx"), expected_number("test2.bag", odom, 0, "twist.linear.x"));
  EXPECT_EQ(column(sensor(db3.log, "twist"), 0, "cov_vx_vx"),
            expected_number("test2.bag", odom, 0, "twist.covariance.0"));
  // /tf: odom -> base_link from the pose (the last one kept, as tf2 would) and the fixed imu_link,
  // which the fixture script stamps with the odometry's header (parent odom).
  const auto& transforms = db3.log.manifest.transforms;
  ASSERT_EQ(transforms.size(), 2u);
  EXPECT_EQ(db3.report.transforms_topic, "/tf");
  EXPECT_EQ(transforms[0].parent, "odom");
  EXPECT_EQ(transforms[0].child, "base_link");
  const auto& pose = sensor(db3.log, "pose");  // the same odometry messages as /tf
  EXPECT_EQ(transforms[0].translation[0], column(pose, pose.table.rows() - 1, "x"));
  EXPECT_EQ(transforms[0].translation[1], column(pose, pose.table.rows() - 1, "y"));
  EXPECT_EQ(transforms[1].parent, "odom");
  EXPECT_EQ(transforms[1].child, "imu_link");
  EXPECT_EQ(transforms[1].translation, (std::array<double, 3>{0.0, -0.3, 0.52}));
  EXPECT_EQ(transforms[1].rotation, (std::array<double, 4>{0.5, -0.5, -0.5, 0.5}));

  for (const std::string file : {"ros2_test2_zstd.mcap", "ros2_test2_lz4.mcap", "ros2_test2_none.mcap"}) {
    const ImportResult other = import_recording(fixture(file), mapping);
    ASSERT_EQ(other.log.sensors.size(), db3.log.sensors.size()) << file;
    for (std::size_t s = 0; s < other.log.sensors.size(); ++s) {
      EXPECT_EQ(other.log.sensors[s].table.t, db3.log.sensors[s].table.t) << file << " " << s;
      EXPECT_EQ(other.log.sensors[s].table.data, db3.log.sensors[s].table.data) << file << " " << s;
    }
    EXPECT_EQ(other.log.manifest.transforms.size(), 2u) << file;
  }

  // Epoch stamps received on test2's clock, from every storage, and two clocks in one log:
  // refused, as the log loader would refuse the log, at the message that ends the span.
  const std::string both =
      "sensors:\n  - {topic: /imu/data, name: imu}\n"
      "  - {topic: /provider_dvl/dvl_pressure, name: depth, pressure_unit: bar, "
      "surface_pressure: 0, water_density: 997, variances: [1e-4]}\n";
  for (const std::string file : {"ros2_test2", "ros2_test2_zstd.mcap", "ros2_test2_lz4.mcap", "ros2_test2_none.mcap"})
    for (const auto& [text, topic] :
         std::vector<std::pair<std::string, std::string>>{{kRos2GpsMapping, "/fix"},
                                                          {kRos2X15Mapping, "/provider_dvl/dvl_pressure"},
                                                          {both, "/provider_dvl/dvl_pressure"}}) {
      try {
        import_recording(fixture(file), mapping_text(dir, text));
        ADD_FAILURE() << file << ": a log spanning two clocks imported (" << topic << ")";
      } catch (const RecordingError& e) {
        EXPECT_EQ(e.topic(), topic) << file;
        EXPECT_NE(std::string(e.what()).find("a log spans at most 1e+06 s"), std::string::npos) << e.what();
      }
    }
}

// ---------------------------------------------------------------------------------------------
// Conversions against hand computations.

TEST(Conversions, QuaternionToRollPitchYawAsTf2) {
  // roll 0.1, pitch -0.2, yaw 2.5 by the half-angle products (ZYX).
  const double cr = std::cos(0.05), sr = std::sin(0.05), cp = std::cos(-0.1), sp = std::sin(-0.1);
  const double cy = std::cos(1.25), sy = std::sin(1.25);
  const Quaternion q{sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
                     cr * cp * cy + sr * sp * sy};
  const Rpy a = orientation_rpy(q);
  EXPECT_NEAR(a.roll, 0.1, 1e-15);
  EXPECT_NEAR(a.pitch, -0.2, 1e-15);
  EXPECT_NEAR(a.yaw, 2.5, 1e-15);
  // A quarter turn about z.
  const Rpy quarter = orientation_rpy({0.0, 0.0, std::sqrt(0.5), std::sqrt(0.5)});
  EXPECT_NEAR(quarter.yaw, std::numbers::pi / 2.0, 1e-15);
  EXPECT_NEAR(quarter.roll, 0.0, 1e-15);
  // Twice as long: normalised first (tf2 does, beyond 1 +- 0.01), the same angles.
  const Rpy doubled = orientation_rpy({2.0 * q.x, 2.0 * q.y, 2.0 * q.z, 2.0 * q.w});
  EXPECT_NEAR(doubled.yaw, 2.5, 1e-15);
  // Gimbal lock, pitch +90 deg: tf2 puts yaw at 0 and the rest into roll.
  const Rpy lock = orientation_rpy({0.0, std::sqrt(0.5), 0.0, std::sqrt(0.5)});
  EXPECT_EQ(lock.yaw, 0.0);
  EXPECT_NEAR(lock.pitch, std::numbers::pi / 2.0, 1e-7);
  // All zeros (an unset orientation): the identity, as robot_localization takes it.
  const Rpy zero = orientation_rpy({0.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(zero.roll, 0.0);
  EXPECT_EQ(zero.pitch, 0.0);
  EXPECT_EQ(zero.yaw, 0.0);
}

TEST(Conversions, LocalEnuOfASmallOffset) {
  // 45 N: the WGS 84 radii there, N = a / sqrt(1 - e2 s2), M = a (1 - e2) / (1 - e2 s2)^1.5.
  const LocalEnu enu({45.0, 7.0, 100.0});
  const double a = 6378137.0, e2 = 6.69437999014e-3, s2 = 0.5;
  const double n = a / std::sqrt(1.0 - e2 * s2), m = a * (1.0 - e2) / std::pow(1.0 - e2 * s2, 1.5);
  const double d = 1e-5 * std::numbers::pi / 180.0;  // 1e-5 deg: about a metre
  const double h = 100.0;                            // the radii grow by the height
  const Vector3 north = enu.forward(45.0 + 1e-5, 7.0, 100.0);
  EXPECT_NEAR(north.x, 0.0, 1e-6);
  EXPECT_NEAR(north.y, (m + h) * d, 1e-6);
  const Vector3 east = enu.forward(45.0, 7.0 + 1e-5, 100.0);
  EXPECT_NEAR(east.x, (n + h) * std::sqrt(0.5) * d, 1e-6);
  EXPECT_NEAR(east.y, 0.0, 1e-4);  // the meridians converge: second order, 1e-7 m here
  const Vector3 up = enu.forward(45.0, 7.0, 102.5);
  EXPECT_NEAR(up.z, 2.5, 1e-9);
  EXPECT_NEAR(up.x, 0.0, 1e-9);
}

TEST(Conversions, DepthFromPressure) {
  SensorMapping m;
  m.water_density = 1000.0;
  m.gravity = 9.80665;
  m.surface_pressure = 1.0;  // bar
  m.pascals_per_unit = 1e5;
  // One bar over the surface: 10.1972 m of fresh water (1e5 / 9806.65).
  EXPECT_NEAR(depth_from_pressure(2.0, m), -10.19716, 1e-5);
  EXPECT_EQ(depth_from_pressure(1.0, m), 0.0);
  // 0.01 bar^2 = (0.1 bar)^2 -> (1.0197 m)^2.
  EXPECT_NEAR(depth_variance(0.01, m), 1.019716 * 1.019716, 1e-5);
}

// ---------------------------------------------------------------------------------------------
// Written bags: settings, skipped fixes, transforms and bad input.

Header header(std::int64_t ns, const std::string& frame) {
  Header h;
  h.stamp_ns = ns;
  h.stamp_sec = static_cast<double>(ns / 1'000'000'000) + 1e-9 * static_cast<double>(ns % 1'000'000'000);
  h.frame_id = frame;
  return h;
}

constexpr std::int64_t kT0 = 1'600'000'000'000'000'000;

std::vector<BagMessage> imu_messages(int count) {
  std::vector<BagMessage> out;
  for (int i = 0; i < count; ++i) {
    Imu imu;
    const std::int64_t t = kT0 + i * 10'000'000;
    imu.header = header(t, "imu_link");
    imu.angular_velocity = {0.01 * i, 0.0, 0.0};
    out.push_back({"/imu", t + 1000, imu});
  }
  return out;
}

const char* kImuMapping = "sensors:\n  - {topic: /imu, name: imu}\n";

// The RecordingError of importing `bag` with `mapping`.
RecordingError import_error(const std::filesystem::path& bag, const ImportMapping& mapping) {
  try {
    import_recording(bag, mapping);
  } catch (const RecordingError& e) {
    return e;
  }
  throw std::runtime_error("no RecordingError importing " + bag.string());
}

TEST(ImportErrors, NanFieldNamesTopicIndexAndField) {
  TempDir dir("import-nan");
  auto messages = imu_messages(5);
  std::get<Imu>(messages[3].data).linear_acceleration.y = std::nan("");
  write_bag(dir / "nan.bag", BagCompression::None, messages);
  const RecordingError e = import_error(dir / "nan.bag", mapping_text(dir, kImuMapping));
  EXPECT_EQ(e.topic(), "/imu");
  ASSERT_TRUE(e.message_index());
  EXPECT_EQ(*e.message_index(), 3u);
  EXPECT_NE(std::string(e.what()).find("linear_acceleration.y"), std::string::npos) << e.what();
}

TEST(ImportErrors, StampGoingBackwardsNamesTopicAndIndex) {
  TempDir dir("import-backwards");
  auto messages = imu_messages(6);
  std::get<Imu>(messages[4].data).header = header(kT0 + 5'000'000, "imu_link");  // before message 3's
  write_bag(dir / "back.bag", BagCompression::Lz4, messages);
  const RecordingError e = import_error(dir / "back.bag", mapping_text(dir, kImuMapping));
  EXPECT_EQ(e.topic(), "/imu");
  ASSERT_TRUE(e.message_index());
  EXPECT_EQ(*e.message_index(), 4u);
  EXPECT_NE(std::string(e.what()).find("backwards"), std::string::npos) << e.what();
  // Equal stamps are kept (robot_localization drops them later; the log allows them).
  std::get<Imu>(messages[4].data).header = std::get<Imu>(messages[3].data).header;
  write_bag(dir / "equal.bag", BagCompression::Lz4, messages);
  EXPECT_EQ(import_recording(dir / "equal.bag", mapping_text(dir, kImuMapping)).log.sensors[0].table.rows(), 6u);
}

TEST(ImportErrors, CorruptMessageNamesTopicAndIndex) {
  TempDir dir("import-corrupt");
  Imu imu;
  imu.header = header(kT0, "imu_link");
  const std::vector<std::uint8_t> good = serialize_ros1(imu);
  write_raw_imu_bag(dir / "short.bag", "/imu", {good, good, {good.begin(), good.begin() + 40}});
  const RecordingError e = import_error(dir / "short.bag", mapping_text(dir, kImuMapping));
  EXPECT_EQ(e.topic(), "/imu");
  ASSERT_TRUE(e.message_index());
  EXPECT_EQ(*e.message_index(), 2u);
}

TEST(ImportErrors, TruncatedBagIsARecordingError) {
  TempDir dir("import-truncated");
  std::string bytes = navtune::testing::read_file(fixture("test2.bag"));
  bytes.resize(bytes.size() / 2);
  write_file(dir / "cut.bag", bytes);
  const RecordingError e = import_error(dir / "cut.bag", mapping_file("test2.yaml"));
  EXPECT_NE(std::string(e.what()).find((dir / "cut.bag").string()), std::string::npos) << e.what();
}

// The ConfigError of importing `bag` with the mapping text.
ConfigError mapping_error(const TempDir& dir, const std::filesystem::path& bag, const std::string& yaml) {
  try {
    import_recording(bag, mapping_text(dir, yaml));
  } catch (const ConfigError& e) {
    return e;
  }
  throw std::runtime_error("no ConfigError importing " + bag.string());
}

TEST(ImportErrors, MappingAgainstTheRecording) {
  TempDir dir("import-mapping");
  const auto bag = fixture("test2.bag");
  const ConfigError missing =
      mapping_error(dir, bag, "sensors:\n  - {topic: /imu/data, name: imu}\n  - topic: /gps\n    name: gps\n");
  EXPECT_EQ(missing.key(), "sensors[1].topic");
  EXPECT_EQ(missing.line(), 3);
  EXPECT_EQ(missing.file(), (dir / "mapping.yaml").string());
  EXPECT_NE(std::string(missing.what()).find("/jackal_velocity_controller/odom"), std::string::npos)
      << "lists what the recording has: " << missing.what();

  const ConfigError wrong_type = mapping_error(
      dir, bag, "sensors:\n  - topic: /jackal_velocity_controller/odom\n    name: odom\n    type: sensor_msgs/Imu\n");
  EXPECT_EQ(wrong_type.key(), "sensors[0].type");
  EXPECT_EQ(wrong_type.line(), 4);
  EXPECT_NE(std::string(wrong_type.what()).find("nav_msgs/Odometry"), std::string::npos) << wrong_type.what();

  const ConfigError not_applicable =
      mapping_error(dir, bag, "sensors:\n  - topic: /imu/data\n    name: imu\n    datum: first_fix\n");
  EXPECT_EQ(not_applicable.key(), "sensors[0].datum");
  EXPECT_EQ(not_applicable.line(), 4);

  const ConfigError no_variances = mapping_error(dir, fixture("x15_2017-11-18-22-17-01.bag"),
                                                 "sensors:\n  - {topic: /provider_dvl/dvl_twist, name: dvl}\n");
  EXPECT_EQ(no_variances.key(), "sensors[0].variances");
  const ConfigError no_density =
      mapping_error(dir, fixture("x15_2017-11-18-22-17-01.bag"),
                    "sensors:\n  - {topic: /provider_dvl/dvl_pressure, name: depth, surface_pressure: 0}\n");
  EXPECT_EQ(no_density.key(), "sensors[0].water_density");
  const ConfigError no_tf =
      mapping_error(dir, bag, "sensors:\n  - {topic: /imu/data, name: imu}\ntransforms: /tf_static\n");
  EXPECT_EQ(no_tf.key(), "transforms");
}

TEST(Import, NoFixSkippedAndCountedTfStaticByDefaultPressureVariance) {
  TempDir dir("import-written");
  std::vector<BagMessage> messages;
  for (int i = 0; i < 4; ++i) {
    const std::int64_t t = kT0 + i * 1'000'000'000LL;
    NavSatFix fix;
    fix.header = header(t, "gps_link");
    fix.status.status = i == 1 ? -1 : 0;
    fix.latitude = i == 1 ? std::nan("") : 45.0 + 1e-5 * i;
    fix.longitude = 7.0;
    fix.altitude = 100.0;
    fix.position_covariance = {4, 0, 0, 0, 4, 0, 0, 0, 9};
    messages.push_back({"/fix", t + 100, fix});
    FluidPressure p;
    p.header = header(t + 5, "pressure_link");
    p.fluid_pressure = 101325.0 + 9806.65 * i;  // i m of water at 1000 kg/m^3
    p.variance = i == 0 ? 0.0 : 9806.65 * 9806.65 * 0.01;
    messages.push_back({"/pressure", t + 200, p});
  }
  TFMessage tf;
  tf.transforms.push_back({header(kT0, "base_link"), "gps_link", {0.1, 0.0, 0.5}, {0.0, 0.0, 0.0, 1.0}});
  tf.transforms.push_back({header(kT0, "base_link"), "pressure_link", {0.0, 0.2, -0.3}, {0.0, 0.0, 0.0, 1.0}});
  messages.insert(messages.begin(), BagMessage{"/tf_static", kT0, tf});
  write_bag(dir / "w.bag", BagCompression::None, messages);

  const ImportResult r = import_recording(dir / "w.bag", mapping_text(dir, R"(sensors:
  - topic: /fix
    name: gps
    datum: {latitude: 45.0, longitude: 7.0, altitude: 100.0}
  - {topic: /pressure, name: depth, water_density: 1000, surface_pressure: 101325, variances: [0.25]}
)"));
  const auto& gps = sensor(r.log, "gps");
  ASSERT_EQ(gps.table.rows(), 3u);            // the fix without a fix is skipped ...
  EXPECT_EQ(r.report.sensors[0].no_fix, 1u);  // ... and counted
  EXPECT_EQ(r.report.sensors[0].messages, 4u);
  EXPECT_EQ(gps.table.t[1], header(kT0 + 2'000'000'000LL, "").stamp_sec);
  EXPECT_NEAR(column(gps, 2, "y"), 3.33395, 1e-4);  // 3e-5 deg north of 45 N: 3e-5 pi / 180 M, M = 6367382 m
  EXPECT_EQ(column(gps, 2, "cov_z_z"), 9.0);
  const auto& depth = sensor(r.log, "depth");
  ASSERT_EQ(depth.table.rows(), 4u);
  EXPECT_NEAR(column(depth, 3, "z"), -3.0, 1e-12);
  EXPECT_EQ(column(depth, 0, "cov_z_z"), 0.25);           // variance 0: the mapping's
  EXPECT_NEAR(column(depth, 1, "cov_z_z"), 0.01, 1e-15);  // else the reading's, in m^2
  ASSERT_EQ(r.log.manifest.transforms.size(), 2u);
  EXPECT_EQ(r.report.transforms_topic, "/tf_static");
  EXPECT_EQ(r.log.manifest.transforms[1].child, "pressure_link");
  EXPECT_EQ(r.log.manifest.transforms[1].translation[2], -0.3);
  EXPECT_TRUE(r.report.unmapped.empty());
}

// What import writes, navtune can load: the log loader's span limit (limits::kMaxDuration, first to
// last stamp over all sensors) and geodetic ranges are applied at import, named at the message.
TEST(Import, RefusesASpanTheLogLoaderWouldRefuseAndALongitudeOutOfRange) {
  TempDir dir("import-limits");
  const auto pressure_at = [](std::int64_t t) {
    FluidPressure p;
    p.header = header(t, "pressure_link");
    p.fluid_pressure = 101325.0;
    p.variance = 1.0;
    return p;
  };
  const std::string depth =
      "sensors:\n  - {topic: /pressure, name: depth, water_density: 1000, surface_pressure: 101325}\n";
  for (const double span : {999'999.0, 1'000'001.0}) {
    const std::int64_t last = kT0 + static_cast<std::int64_t>(span * 1e9);
    std::vector<BagMessage> messages = {{"/pressure", kT0, pressure_at(kT0)},
                                        {"/pressure", kT0 + 1'000'000'000LL, pressure_at(kT0 + 1'000'000'000LL)},
                                        {"/pressure", last, pressure_at(last)}};
    write_bag(dir / "span.bag", BagCompression::None, messages);
    if (span < 1e6) {
      EXPECT_EQ(sensor(import_recording(dir / "span.bag", mapping_text(dir, depth)).log, "depth").table.rows(), 3u);
      continue;
    }
    try {
      import_recording(dir / "span.bag", mapping_text(dir, depth));
      ADD_FAILURE() << "a span of " << span << " s imported";
    } catch (const RecordingError& e) {
      EXPECT_EQ(e.topic(), "/pressure");
      EXPECT_EQ(e.message_index(), std::optional<std::uint64_t>{2});
      EXPECT_NE(std::string(e.what()).find("a log spans at most"), std::string::npos) << e.what();
    }
  }
  NavSatFix fix;
  fix.header = header(kT0, "gps_link");
  fix.latitude = 45.0;
  fix.longitude = 1e300;
  fix.altitude = 0.0;
  write_bag(dir / "fix.bag", BagCompression::None, {{"/fix", kT0, fix}});
  try {
    import_recording(dir / "fix.bag", mapping_text(dir, "sensors:\n  - {topic: /fix, name: gps}\n"));
    ADD_FAILURE() << "a longitude of 1e300 imported";
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.topic(), "/fix");
    EXPECT_NE(std::string(e.what()).find("longitude is 1e+300, outside [-180, 180]"), std::string::npos) << e.what();
  }
}

// /tf_static is held to a filter's static_transforms rule (one parent a frame, no loop): refused
// at the message and transform that breaks the tree; a broadcaster publishing a frame again from
// the same parent replaces it.
TEST(Import, RefusesTfStaticThatIsNotATree) {
  TempDir dir("import-tf-tree");
  FluidPressure p;
  p.header = header(kT0, "pressure_link");
  p.fluid_pressure = 101325.0;
  p.variance = 1.0;
  const auto transform = [](const std::string& parent, const std::string& child, double x) {
    return TransformStamped{header(kT0, parent), child, {x, 0.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
  };
  const std::string depth =
      "sensors:\n  - {topic: /pressure, name: depth, water_density: 1000, surface_pressure: 101325}\n";
  const auto bag_with = [&](const std::vector<TransformStamped>& second) {
    const TFMessage first{{transform("odom", "base_link", 0.0), transform("base_link", "pressure_link", 0.1)}};
    write_bag(dir / "tf.bag", BagCompression::None,
              {{"/tf_static", kT0, first}, {"/tf_static", kT0 + 1, TFMessage{second}}, {"/pressure", kT0 + 2, p}});
    return dir / "tf.bag";
  };
  const ImportResult again =
      import_recording(bag_with({transform("base_link", "pressure_link", 0.2)}), mapping_text(dir, depth));
  ASSERT_EQ(again.log.manifest.transforms.size(), 2u);
  EXPECT_EQ(again.log.manifest.transforms[1].translation[0], 0.2);
  const std::vector<std::pair<std::vector<TransformStamped>, std::string>> faults = {
      {{transform("pressure_link", "odom", 0.0)}, "transforms[0]: the transform pressure_link <- odom closes a loop"},
      {{transform("map", "odom", 0.0), transform("map", "pressure_link", 0.0)},
       "transforms[1]: frame 'pressure_link' already has the parent 'base_link'"}};
  for (const auto& [second, expected] : faults) {
    try {
      import_recording(bag_with(second), mapping_text(dir, depth));
      ADD_FAILURE() << "imported: " << expected;
    } catch (const RecordingError& e) {
      EXPECT_EQ(e.topic(), "/tf_static");
      EXPECT_EQ(e.message_index(), std::optional<std::uint64_t>{1});
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace navtune::recording::testing
