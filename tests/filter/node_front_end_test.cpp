// robot_localization's node front end (ros_filter.cpp's callbacks and prepare functions) against
// a plain reference: each expected value is computed here from the node's formulas with Eigen's
// own rotations (AngleAxis, matrix inverses), not with the library's helpers.
#include "navtune/filter/measurement_stream.hpp"

#include "navtune/core/error.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace navtune::filter {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;  // a handful of roundings in 3x3 products of unit-size entries

using Mat3d = Eigen::Matrix3d;
using Vec3d = Eigen::Vector3d;

// tf2's setRPY: Rz(yaw) Ry(pitch) Rx(roll).
Mat3d rot(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Vec3d::UnitZ()) * Eigen::AngleAxisd(p, Vec3d::UnitY()) *
          Eigen::AngleAxisd(r, Vec3d::UnitX()))
      .toRotationMatrix();
}

// tf2's getRPY (solution 1).
Vec3d rpy(const Mat3d& m) {
  if (std::abs(m(2, 0)) >= 1.0) {
    const double pitch = m(2, 0) < 0 ? kPi / 2 : -kPi / 2;
    return {std::atan2(m(2, 1), m(2, 2)), pitch, 0.0};
  }
  const double pitch = -std::asin(m(2, 0)), c = std::cos(pitch);
  return {std::atan2(m(2, 1) / c, m(2, 2) / c), pitch, std::atan2(m(1, 0) / c, m(0, 0) / c)};
}

double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

StateMask mask_of(std::initializer_list<int> states) {
  StateMask m{};
  for (int s : states) m[s] = true;
  return m;
}

log::FrameTransform transform(const std::string& parent, const std::string& child, Vec3d t, const Mat3d& r) {
  const Eigen::Quaterniond q(r);
  return {parent, child, {t.x(), t.y(), t.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

// A recording's sensor: data columns, then each block's upper triangle of `cov` (full matrices
// over the data columns), then the receive time.
class Recorded {
 public:
  Recorded(const std::string& name, log::SensorKind kind, const std::string& frame) {
    s_.info.name = name;
    s_.info.kind = kind;
    s_.info.frame = frame;
    s_.info.per_sample_covariance = true;
    s_.info.receive_times = true;
    s_.info.rate_hz = 10;
    s_.table.columns = log::table_columns(s_.info);
  }
  Recorded& child(const std::string& frame) {
    s_.info.child_frame = frame;
    return *this;
  }
  Recorded& add(double t, const std::vector<double>& data, const Eigen::MatrixXd& cov, double received = -1) {
    std::vector<double> row = data;
    for (const auto& block : log::covariance_blocks(s_.info.kind))
      for (std::size_t a = 0; a < block.size(); ++a)
        for (std::size_t b = a; b < block.size(); ++b) row.push_back(cov(block[a], block[b]));
    row.push_back(received < 0 ? t : received);
    s_.table.append(t, row.data());
    return *this;
  }
  const log::SensorSeries& series() const { return s_; }

 private:
  log::SensorSeries s_;
};

Eigen::MatrixXd diagonal(std::initializer_list<double> v) {
  Eigen::VectorXd d(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) d[i++] = x;
  return d.asDiagonal();
}

// A symmetric positive definite n x n covariance with distinct correlated entries.
Eigen::MatrixXd correlated(int n, double scale) {
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = std::sin(1.0 + i + 3.0 * j);
  return scale * (a * a.transpose() + Eigen::MatrixXd::Identity(n, n));
}

InputConfig input(const std::string& parameter, InputType type, const std::string& sensor, StateMask config) {
  InputConfig in;
  in.parameter = parameter;
  in.type = type;
  in.sensor = sensor;
  in.config = config;
  return in;
}

// The measurements of part `name`, in stream order, as a filter receives them.
std::vector<Measurement> of_part(const MeasurementStream& s, const std::string& name, MeasurementFeed& feed,
                                 const StateVector& state = StateVector::Zero(), const Vec3& alpha = Vec3::Zero()) {
  std::vector<Measurement> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.parts[s.part[i]].name != name) continue;
    feed.arrive(i, state, alpha);
    out.push_back(feed.at(i));
  }
  return out;
}

const StateMask kPoseAndTwist = mask_of({kX, kY, kZ, kRoll, kPitch, kYaw, kVx, kVy, kVz, kVroll, kVpitch, kVyaw});

TEST(NodeFrontEnd, OdometrySplitsIntoPoseAndTwistWithTheMessagesCovarianceScaled) {
  const Eigen::MatrixXd cov = correlated(12, 0.01);
  Recorded odom("wheels", log::SensorKind::Odometry, "odom");
  odom.child("base_link");
  odom.add(1.0, {1, 2, 0.5, 0.1, -0.2, 0.3, 0.4, 0.0, 0.1, 0.01, 0.02, 0.03}, cov);
  FilterConfig cfg;
  InputConfig in = input("odom0", InputType::Odom, "wheels", kPoseAndTwist);
  in.covariance_scale = 3.0;
  cfg.inputs = {in};
  const MeasurementStream s = prepare_measurements(cfg, {odom.series()});
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_EQ(s.parts[0].name, "odom0.pose");  // the node's pose callback runs first
  EXPECT_EQ(s.parts[1].name, "odom0.twist");
  MeasurementFeed feed(s);
  const Measurement pose = of_part(s, "odom0.pose", feed).at(0);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(pose.values[k], (std::vector<double>{1, 2, 0.5, 0.1, -0.2, 0.3})[k], kTol);
    for (int l = 0; l < 6; ++l) EXPECT_NEAR(pose.covariance(k, l), 3.0 * cov(k, l), kTol) << k << "," << l;
  }
  const Measurement twist = of_part(s, "odom0.twist", feed).at(0);
  for (int k = 6; k < 12; ++k)
    for (int l = 6; l < 12; ++l) EXPECT_NEAR(twist.covariance(k, l), 3.0 * cov(k, l), kTol);
  EXPECT_FALSE(twist.mask[kX]);
  EXPECT_FALSE(pose.mask[kVx]);
}

TEST(NodeFrontEnd, AccelerationBitsOfAnOdometryConfigLeakAsZeroMeasurements) {
  Recorded odom("wheels", log::SensorKind::Odometry, "odom");
  odom.child("base_link").add(1.0, std::vector<double>(12, 0.5), diagonal({1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2}));
  FilterConfig cfg;
  cfg.inputs = {input("odom0", InputType::Odom, "wheels", mask_of({kVx, kAx, kAy}))};
  const MeasurementStream s = prepare_measurements(cfg, {odom.series()});
  // Neither part clears ax..az: the pose part (x..yaw, nothing else enabled) still fuses ax, ay.
  ASSERT_EQ(s.parts.size(), 2u);
  MeasurementFeed feed(s);
  const std::vector<Measurement> pose = of_part(s, "odom0.pose", feed);
  const std::vector<Measurement> twist = of_part(s, "odom0.twist", feed);
  ASSERT_EQ(pose.size(), 1u);
  EXPECT_EQ(pose[0].mask, mask_of({kAx, kAy}));
  EXPECT_EQ(pose[0].values[kAy], 0.0);
  ASSERT_EQ(twist.size(), 1u);
  EXPECT_EQ(twist[0].mask, mask_of({kVx, kAx, kAy}));
  EXPECT_EQ(twist[0].values[kAx], 0.0);
  EXPECT_EQ(twist[0].covariance(kAx, kAx), 0.0);  // the filter floors it to 1e-9
}

TEST(NodeFrontEnd, DifferentialOdometryFusesThePoseChangeAsATwistInBaseLink) {
  const Eigen::MatrixXd c1 = correlated(12, 0.02), c2 = correlated(12, 0.05);
  const Vec3d p1(1.0, 2.0, 0.0), p2(1.6, 2.9, 0.1);
  const Vec3d a1(0.02, -0.01, 0.3), a2(0.05, 0.01, 0.9);
  Recorded odom("wheels", log::SensorKind::Odometry, "odom");
  odom.child("base_link");
  odom.add(1.0, {p1.x(), p1.y(), p1.z(), a1.x(), a1.y(), a1.z(), 0, 0, 0, 0, 0, 0}, c1);
  odom.add(1.5, {p2.x(), p2.y(), p2.z(), a2.x(), a2.y(), a2.z(), 0, 0, 0, 0, 0, 0}, c2);
  FilterConfig cfg;
  InputConfig in = input("odom0", InputType::Odom, "wheels", mask_of({kX, kY, kYaw}));
  in.differential = true;
  cfg.inputs = {in};
  const MeasurementStream s = prepare_measurements(cfg, {odom.series()});
  MeasurementFeed feed(s);
  const std::vector<Measurement> m = of_part(s, "odom0.pose", feed);
  ASSERT_EQ(m.size(), 1u);  // the first message only stores the pose
  // Delta = T1^-1 T2; v = Delta.t / dt, omega = rpy(Delta.R) / dt; R = (C1 + C2) dt on the twist
  // entries that take the pose entries' places.
  const Mat3d r1 = rot(a1.x(), a1.y(), a1.z()), r2 = rot(a2.x(), a2.y(), a2.z());
  const double dt = 0.5;
  const Vec3d v = r1.inverse() * (p2 - p1) / dt;
  const Vec3d w = rpy(r1.inverse() * r2) / dt;
  EXPECT_EQ(m[0].mask, mask_of({kVx, kVy, kVyaw}));
  EXPECT_NEAR(m[0].values[kVx], v.x(), kTol);
  EXPECT_NEAR(m[0].values[kVy], v.y(), kTol);
  EXPECT_NEAR(m[0].values[kVyaw], w.z(), kTol);
  const int pose_of[] = {kX, kY, kYaw};
  const int twist_of[] = {kVx, kVy, kVyaw};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(m[0].covariance(twist_of[a], twist_of[b]),
                  (c1(pose_of[a], pose_of[b]) + c2(pose_of[a], pose_of[b])) * dt, kTol);
  EXPECT_EQ(m[0].time, 1.5);
}

TEST(NodeFrontEnd, RelativePoseStartsAtTheIdentity) {
  Recorded pose("gps", log::SensorKind::Pose, "odom");
  pose.add(1.0, {5, 6, 0, 0, 0, 0.5}, diagonal({1, 1, 1, 1, 1, 1}));
  pose.add(2.0, {6, 7, 0, 0, 0, 0.7}, diagonal({1, 1, 1, 1, 1, 1}));
  FilterConfig cfg;
  InputConfig in = input("pose0", InputType::Pose, "gps", mask_of({kX, kY, kYaw}));
  in.relative = true;
  cfg.inputs = {in};
  const MeasurementStream s = prepare_measurements(cfg, {pose.series()});
  MeasurementFeed feed(s);
  const std::vector<Measurement> m = of_part(s, "pose0", feed);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].values[kX], 0.0, kTol);
  EXPECT_NEAR(m[0].values[kYaw], 0.0, kTol);
  const Vec3d d = rot(0, 0, 0.5).inverse() * Vec3d(1, 1, 0);
  EXPECT_NEAR(m[1].values[kX], d.x(), kTol);
  EXPECT_NEAR(m[1].values[kY], d.y(), kTol);
  EXPECT_NEAR(m[1].values[kYaw], 0.2, kTol);
}

TEST(NodeFrontEnd, PoseInAnotherFrameIsTransformedIntoTheWorldFrame) {
  // A position in frame "site" (rotated 30 degrees and offset from odom), as a launch file's
  // static transform states it.
  const Mat3d r = rot(0, 0, kPi / 6);
  const Vec3d t(10, -4, 1);
  const Eigen::MatrixXd cov = correlated(6, 0.1);
  Recorded pose("usbl", log::SensorKind::Pose, "site");
  pose.add(1.0, {2, 3, -1, 0, 0, 0.4}, cov);
  FilterConfig cfg;
  cfg.static_transforms = {transform("odom", "site", t, r)};
  cfg.inputs = {input("pose0", InputType::Pose, "usbl", mask_of({kX, kY, kZ, kYaw}))};
  const MeasurementStream s = prepare_measurements(cfg, {pose.series()});
  MeasurementFeed feed(s);
  const Measurement m = of_part(s, "pose0", feed).at(0);
  const Vec3d p = r * Vec3d(2, 3, -1) + t;
  EXPECT_NEAR(m.values[kX], p.x(), kTol);
  EXPECT_NEAR(m.values[kY], p.y(), kTol);
  EXPECT_NEAR(m.values[kZ], p.z(), kTol);
  EXPECT_NEAR(m.values[kYaw], 0.4 + kPi / 6, kTol);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(6, 6);
  b.topLeftCorner(3, 3) = r;
  b.bottomRightCorner(3, 3) = r;
  const Eigen::MatrixXd c2 = b * cov * b.transpose();
  EXPECT_NEAR(m.covariance(kX, kY), c2(0, 1), kTol);
  EXPECT_NEAR(m.covariance(kZ, kYaw), c2(2, 5), kTol);
  // Without the transform the node cannot use the message: navtune says which one is missing.
  cfg.static_transforms.clear();
  try {
    (void)prepare_measurements(cfg, {pose.series()});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("site"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pose0"), std::string::npos) << e.what();
  }
}

TEST(NodeFrontEnd, TwistOfAMountedSensorIsRotatedAndGetsTheLeverArmTerm) {
  const Mat3d r = rot(0, 0, kPi / 2);
  const Vec3d t(0.5, 0.1, -0.2);
  const Eigen::MatrixXd cov = diagonal({0.01, 0.02, 0.03, 1, 1, 1});
  Recorded dvl("dvl", log::SensorKind::Twist, "dvl_link");
  dvl.add(1.0, {0.3, -0.1, 0.05, 0, 0, 0}, cov);
  FilterConfig cfg;
  cfg.static_transforms = {transform("base_link", "dvl_link", t, r)};
  cfg.inputs = {input("twist0", InputType::Twist, "dvl", mask_of({kVx, kVy, kVz}))};
  const MeasurementStream s = prepare_measurements(cfg, {dvl.series()});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s.state_terms_of(0) & kTwistLeverArm);
  // The lever arm takes the filter's angular rate at the callback.
  StateVector x = StateVector::Zero();
  x[kVroll] = 0.1;
  x[kVpitch] = -0.2;
  x[kVyaw] = 0.4;
  MeasurementFeed feed(s);
  const Measurement m = of_part(s, "twist0", feed, x).at(0);
  const Vec3d v = r * Vec3d(0.3, -0.1, 0.05) + t.cross(Vec3d(0.1, -0.2, 0.4));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.values[kVx + k], v[k], kTol);
  const Mat3d c = r * cov.topLeftCorner(3, 3) * r.transpose();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(m.covariance(kVx + a, kVx + b), c(a, b), kTol);
}

// test1.bag's IMU: base_link -> imu_link, yaw -pi/2, pitch 0, roll +pi/2, at (0, -0.3, 0.52).
class RotatedImu : public ::testing::Test {
 protected:
  const Mat3d mount = rot(kPi / 2, 0, -kPi / 2);
  const Vec3d lever{0, -0.3, 0.52};
  const Vec3d base_rpy{0.1, -0.05, 0.7};
  const double g = 9.80665;
  Recorded imu{"imu", log::SensorKind::Imu, "imu_link"};
  Vec3d imu_rpy, rate{0.02, -0.03, 0.05}, accel;
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(9, 9);
  FilterConfig cfg;

  void SetUp() override {
    const Mat3d r_imu = rot(base_rpy.x(), base_rpy.y(), base_rpy.z()) * mount;
    imu_rpy = rpy(r_imu);
    accel = r_imu.transpose() * Vec3d(0, 0, g) + Vec3d(0.1, 0.2, -0.05);
    cov.topLeftCorner(3, 3) = correlated(3, 0.001);
    cov.block(3, 3, 3, 3) = correlated(3, 0.0001);
    cov.bottomRightCorner(3, 3) = correlated(3, 0.01);
    imu.add(1.0, {imu_rpy.x(), imu_rpy.y(), imu_rpy.z(), rate.x(), rate.y(), rate.z(), accel.x(), accel.y(), accel.z()},
            cov);
    cfg.static_transforms = {transform("base_link", "imu_link", lever, mount)};
    InputConfig in =
        input("imu0", InputType::Imu, "imu", mask_of({kRoll, kPitch, kYaw, kVroll, kVpitch, kVyaw, kAx, kAy, kAz}));
    in.remove_gravitational_acceleration = true;
    cfg.inputs = {in};
  }
};

TEST_F(RotatedImu, OrientationFollowsTheNodesYawOnlyHeuristic) {
  const MeasurementStream s = prepare_measurements(cfg, {imu.series()});
  MeasurementFeed feed(s);
  const Measurement m = of_part(s, "imu0.orientation", feed).at(0);
  const Vec3d mount_rpy = rpy(mount);
  const Vec3d a(wrap(imu_rpy.x() - mount_rpy.x()), wrap(imu_rpy.y() - mount_rpy.y()),
                wrap(imu_rpy.z() - mount_rpy.z()));
  const Mat3d rz = rot(0, 0, mount_rpy.z());
  const Vec3d rotated = rz * a;
  const Vec3d z = rpy(rot(rotated.x(), rotated.y(), rotated.z()));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.values[kRoll + k], z[k], 1e-10) << k;
  const Mat3d c = rz * cov.topLeftCorner(3, 3) * rz.transpose();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(m.covariance(kRoll + i, kRoll + j), c(i, j), kTol);
}

TEST_F(RotatedImu, AngularVelocityAndAccelerationAreRotatedIntoBaseLink) {
  const MeasurementStream s = prepare_measurements(cfg, {imu.series()});
  StateVector x = StateVector::Zero();
  x.segment<3>(kVroll) = Vec3(0.2, 0.1, -0.3);
  const Vec3 alpha(0.5, -0.4, 0.2);
  MeasurementFeed feed(s);
  const Measurement w = of_part(s, "imu0.angular_velocity", feed, x, alpha).at(0);
  const Vec3d wb = mount * rate;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(w.values[kVroll + k], wb[k], kTol);
  const Measurement acc = of_part(s, "imu0.linear_acceleration", feed, x, alpha).at(0);
  // g_s = R(q)^T g from the message's orientation; a_b = R_m (a_s - g_s) + t x alpha - (t x w) x w.
  const Mat3d r_imu = rot(imu_rpy.x(), imu_rpy.y(), imu_rpy.z());
  const Vec3d omega(0.2, 0.1, -0.3), alpha_d(0.5, -0.4, 0.2);
  const Vec3d ab =
      mount * (accel - r_imu.transpose() * Vec3d(0, 0, g)) + lever.cross(alpha_d) - lever.cross(omega).cross(omega);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(acc.values[kAx + k], ab[k], 1e-10) << k;
  const Mat3d c = mount * cov.bottomRightCorner(3, 3) * mount.transpose();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(acc.covariance(kAx + i, kAx + j), c(i, j), kTol);
}

TEST(NodeFrontEnd, ImuPartWhoseCovarianceSaysNotProvidedIsSkipped) {
  Eigen::MatrixXd cov = diagonal({0.01, 0.01, 0.01, 0.001, 0.001, 0.001, 0.1, 0.1, 0.1});
  cov(0, 0) = -1.0;  // sensor_msgs/Imu: orientation not provided
  Recorded imu("imu", log::SensorKind::Imu, "base_link");
  imu.add(1.0, {0, 0, 0.3, 0.01, 0.02, 0.03, 0, 0, 9.8}, cov);
  imu.add(1.1, {0, 0, 0.3, 0.01, 0.02, 0.03, 0, 0, 9.8}, cov);
  FilterConfig cfg;
  cfg.inputs = {input("imu0", InputType::Imu, "imu", mask_of({kYaw, kVyaw}))};
  const MeasurementStream s = prepare_measurements(cfg, {imu.series()});
  MeasurementFeed feed(s);
  EXPECT_TRUE(of_part(s, "imu0.orientation", feed).empty());
  EXPECT_EQ(of_part(s, "imu0.angular_velocity", feed).size(), 2u);
}

TEST(NodeFrontEnd, TwoDModeForcesItsSevenEntriesOnEveryPart) {
  Recorded odom("wheels", log::SensorKind::Odometry, "odom");
  odom.child("base_link").add(1.0, {1, 2, 3, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}, correlated(12, 0.01));
  FilterConfig cfg;
  cfg.two_d_mode = true;
  cfg.inputs = {input("odom0", InputType::Odom, "wheels", mask_of({kX, kY, kYaw, kVx}))};
  const MeasurementStream s = prepare_measurements(cfg, {odom.series()});
  MeasurementFeed feed(s);
  for (const char* part : {"odom0.pose", "odom0.twist"}) {
    const Measurement m = of_part(s, part, feed).at(0);
    for (int k : {kZ, kRoll, kPitch, kVz, kVroll, kVpitch, kAz}) {
      EXPECT_TRUE(m.mask[k]) << part << " " << k;
      EXPECT_EQ(m.values[k], 0.0) << part << " " << k;
      EXPECT_EQ(m.covariance(k, k), 1e-6) << part << " " << k;
    }
  }
}

TEST(NodeFrontEnd, RecordingsDropMessagesStampedAtTheSetPoseTimeZero) {
  Recorded dvl("dvl", log::SensorKind::Twist, "base_link");
  dvl.add(0.0, {1, 0, 0, 0, 0, 0}, diagonal({1, 1, 1, 1, 1, 1}), 0.3);
  dvl.add(0.5, {2, 0, 0, 0, 0, 0}, diagonal({1, 1, 1, 1, 1, 1}), 0.6);
  FilterConfig cfg;
  cfg.inputs = {input("twist0", InputType::Twist, "dvl", mask_of({kVx}))};
  const MeasurementStream s = prepare_measurements(cfg, {dvl.series()});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.time[0], 0.5);
  EXPECT_EQ(s.arrival_of(0), 0.6);
}

TEST(NodeFrontEnd, MeasurementsReachTheQueueInReceiveOrder) {
  Recorded a("a", log::SensorKind::Twist, "base_link"), b("b", log::SensorKind::Twist, "base_link");
  const Eigen::MatrixXd one = diagonal({1, 1, 1, 1, 1, 1});
  a.add(1.0, {1, 0, 0, 0, 0, 0}, one, 1.5).add(2.0, {1, 0, 0, 0, 0, 0}, one, 2.5);
  b.add(1.2, {0, 1, 0, 0, 0, 0}, one, 1.2).add(1.9, {0, 1, 0, 0, 0, 0}, one, 2.5);
  FilterConfig cfg;
  cfg.inputs = {input("twist0", InputType::Twist, "a", mask_of({kVx})),
                input("twist1", InputType::Twist, "b", mask_of({kVy}))};
  const MeasurementStream s = prepare_measurements(cfg, {a.series(), b.series()});
  // By receive time; equal receive times (2.5) in configuration order.
  EXPECT_EQ(s.time, (std::vector<double>{1.2, 1.0, 2.0, 1.9}));
  EXPECT_EQ(s.part, (std::vector<std::uint16_t>{1, 0, 0, 1}));
}

TEST(NodeFrontEnd, StateTermAdjointMatchesCentralDifferences) {
  MeasurementStream s;
  MeasurementPart part;
  part.lever_arm = Vec3(0.3, -0.2, 0.5);
  part.mount = rot(0.4, -0.3, 1.1);
  s.parts = {part};
  s.time = {1.0};
  s.part = {0};
  s.offset = {0};
  s.gravitational_acceleration = 9.8;
  const StateTermInputs at{Vec3(0.1, -0.2, 0.7), Vec3(0.3, -0.1, 0.4), Vec3(-0.5, 0.2, 0.6)};
  const Vec3 term_bar(0.7, -1.3, 0.4);
  const auto term = [&](const StateTermInputs& in) {
    StateVector x = StateVector::Zero();
    x.segment<3>(kRoll) = in.rpy;
    x.segment<3>(kVroll) = in.rate;
    return state_term(s, 0, x, in.angular_acceleration);
  };
  for (std::uint8_t terms :
       {std::uint8_t{kTwistLeverArm}, std::uint8_t{kAccelerationLeverArm}, std::uint8_t{kGravityFromState},
        std::uint8_t{kAccelerationLeverArm | kGravityFromState}}) {
    s.state_terms = {terms};
    const StateTermInputs bar = state_term_adjoint(s, 0, at, term_bar);
    const double h = 1e-6;  // central differences of smooth O(1) functions: error ~ h^2, rounding ~ 1e-16 / h
    for (int which = 0; which < 3; ++which) {
      for (int k = 0; k < 3; ++k) {
        StateTermInputs plus = at, minus = at;
        Vec3* p[] = {&plus.rpy, &plus.rate, &plus.angular_acceleration};
        Vec3* m[] = {&minus.rpy, &minus.rate, &minus.angular_acceleration};
        (*p[which])[k] += h;
        (*m[which])[k] -= h;
        const double numeric = term_bar.dot(term(plus) - term(minus)) / (2 * h);
        const Vec3* analytic[] = {&bar.rpy, &bar.rate, &bar.angular_acceleration};
        EXPECT_NEAR((*analytic[which])[k], numeric, 1e-8) << int(terms) << " input " << which << " entry " << k;
      }
    }
  }
}

}  // namespace
}  // namespace navtune::filter
