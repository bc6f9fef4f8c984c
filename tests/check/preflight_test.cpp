// The pre-flight checks on small synthetic logs (built with the log module), one check at a time,
// each with a case that must fail (or warn) and one that must pass; then the SONIA AUV7 bags with
// the unfixed filter (tests/data/filters/sonia-auv7-ekf-unfixed.yaml) and the committed one.
#include "navtune/check/preflight.hpp"

#include "navtune/config/filter_loader.hpp"
#include "navtune/config/import_mapping_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/rotation.hpp"
#include "navtune/recording/import.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

namespace navtune::check {
namespace {

using filter::FilterConfig;
using filter::InputConfig;
using filter::InputType;
constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.80665;

// One sample of an IMU: orientation (rpy), rates, specific force.
struct ImuSample {
  Vec3 rpy = Vec3::Zero(), rate = Vec3::Zero(), accel = Vec3(0.0, 0.0, kG);
};

// A recorded sensor (per-sample covariance, receive times) filled row by row; `variance(column)`
// gives each data column's variance.
log::SensorSeries recorded(const std::string& name, log::SensorKind kind, const std::string& frame,
                           const std::vector<double>& t, const std::function<std::vector<double>(std::size_t)>& row,
                           const std::function<double(std::size_t, std::size_t)>& variance) {
  log::SensorSeries s;
  s.info.name = name;
  s.info.kind = kind;
  s.info.file = name + ".csv";
  s.info.frame = frame;
  s.info.per_sample_covariance = true;
  s.info.receive_times = true;
  s.table.columns = log::table_columns(s.info);
  const auto& data = log::columns_for(kind);
  for (std::size_t r = 0; r < t.size(); ++r) {
    std::vector<double> values = row(r);
    for (const auto& block : log::covariance_blocks(kind))
      for (std::size_t a = 0; a < block.size(); ++a)
        for (std::size_t b = a; b < block.size(); ++b)
          values.push_back(a == b ? variance(r, static_cast<std::size_t>(block[a])) : 0.0);
    values.push_back(t[r] + 1e-4);  // t_receive
    EXPECT_EQ(values.size(), s.table.cols()) << name << " " << data.size();
    s.table.append(t[r], values.data());
  }
  return s;
}

std::vector<double> stamps(std::size_t n, double rate, double t0 = 100.0) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = t0 + static_cast<double>(i) / rate;
  return t;
}

log::SensorSeries imu(const std::function<ImuSample(double)>& at, double seconds = 4.0,
                      const std::string& frame = "imu") {
  const std::vector<double> t = stamps(static_cast<std::size_t>(seconds * 100.0), 100.0);
  return recorded(
      "imu", log::SensorKind::Imu, frame, t,
      [&](std::size_t r) {
        const ImuSample s = at(t[r] - t.front());
        return std::vector<double>{s.rpy[0],  s.rpy[1],   s.rpy[2],   s.rate[0], s.rate[1],
                                   s.rate[2], s.accel[0], s.accel[1], s.accel[2]};
      },
      [&](std::size_t r, std::size_t c) {
        return (c < 3 ? 1e-3 : c < 6 ? 1e-4 : 1e-2) * (1.0 + 1e-3 * double(r % 7));
      });
}

log::FrameTransform mount(const std::string& child, const Vec3& rpy) {
  log::FrameTransform t;
  t.parent = "base_link";
  t.child = child;
  t.rotation = quaternion_from_rpy(rpy[0], rpy[1], rpy[2]);
  return t;
}

InputConfig imu_input(bool orientation = true, bool acceleration = true, bool remove_gravity = true) {
  InputConfig in;
  in.parameter = "imu0";
  in.type = InputType::Imu;
  in.sensor = "imu";
  for (int k = kRoll; k <= kYaw; ++k) in.config[k] = orientation;
  for (int k = kVroll; k <= kVyaw; ++k) in.config[k] = true;
  for (int k = kAx; k <= kAz; ++k) in.config[k] = acceleration;
  in.remove_gravitational_acceleration = remove_gravity;
  return in;
}

FilterConfig filter_with(std::vector<InputConfig> inputs,
                         std::vector<log::FrameTransform> transforms = {mount("imu", Vec3::Zero())}) {
  FilterConfig c;
  c.name = "synthetic";
  c.frequency = 30.0;
  c.sensor_timeout = 0.1;
  c.inputs = std::move(inputs);
  c.static_transforms = std::move(transforms);
  return c;
}

log::MeasurementLog log_of(std::vector<log::SensorSeries> sensors) {
  log::MeasurementLog l;
  l.manifest.scenario = "synthetic";
  l.sensors = std::move(sensors);
  return l;
}

const Finding* find(const Report& r, const std::string& check, const std::string& parameter = "imu0") {
  for (const auto& f : r.findings)
    if (f.check == check && f.parameter == parameter) return &f;
  return nullptr;
}

Severity severity_of(const Report& r, const std::string& check, const std::string& parameter = "imu0") {
  const Finding* f = find(r, check, parameter);
  EXPECT_NE(f, nullptr) << check;
  return f ? f->severity : Severity::Pass;
}

// A small wobble, so that the rates and the orientation agree and the window is still.
ImuSample level(double t) {
  ImuSample s;
  s.rpy = Vec3(0.01 * std::sin(t), 0.0, 0.3);
  s.rate = Vec3(0.01 * std::cos(t), 0.0, 0.0);
  return s;
}

// --- Accelerometer at rest ---

TEST(Accelerometer, UprightFluImuPasses) {
  const Report r = check_log(filter_with({imu_input()}, {mount("imu", Vec3::Zero())}), log_of({imu(level)}));
  EXPECT_EQ(severity_of(r, "accelerometer"), Severity::Pass) << find(r, "accelerometer")->evidence;
  EXPECT_EQ(severity_of(r, "gravity-removal"), Severity::Pass) << find(r, "gravity-removal")->evidence;
  EXPECT_EQ(severity_of(r, "orientation-gravity"), Severity::Pass);
  EXPECT_FALSE(r.failed());
}

// A z-down sensor (FRD) whose orientation is ENU-consistent (roll pi when the vehicle is level):
// the accelerometer reads -g on z; the roll of pi on the mount fixes it.
ImuSample z_down(double t) {
  ImuSample s = level(t);
  s.rpy[0] = kPi - s.rpy[0];
  s.rate = Vec3(s.rate[0], 0.0, 0.0);
  s.accel = Vec3(0.0, 0.0, -kG);
  return s;
}

TEST(Accelerometer, ZDownSensorFailsWithTheRollOfPiAsTheFix) {
  const Report r = check_log(filter_with({imu_input(false)}, {mount("imu", Vec3::Zero())}), log_of({imu(z_down)}));
  const Finding* f = find(r, "accelerometer");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Fail);
  EXPECT_EQ(f->input, "imu");
  EXPECT_NE(f->evidence.find("-9.81) m/s^2 in frame 'imu'"), std::string::npos) << f->evidence;
  EXPECT_NE(f->fix.find("add rpy [pi, 0, 0] to the base_link -> imu static transform"), std::string::npos) << f->fix;
  EXPECT_TRUE(r.failed());
  // Mounted with that roll, it passes.
  const Report fixed =
      check_log(filter_with({imu_input(false)}, {mount("imu", Vec3(kPi, 0, 0))}), log_of({imu(z_down)}));
  EXPECT_EQ(severity_of(fixed, "accelerometer"), Severity::Pass) << find(fixed, "accelerometer")->evidence;
  EXPECT_EQ(severity_of(fixed, "gravity-removal"), Severity::Pass) << find(fixed, "gravity-removal")->evidence;
  EXPECT_FALSE(fixed.failed());
}

TEST(Accelerometer, NotFusedIsAWarningOnly) {
  const Report r = check_log(filter_with({imu_input(false, false, false)}), log_of({imu(z_down, 4.0)}));
  EXPECT_EQ(severity_of(r, "accelerometer"), Severity::Warn);
  EXPECT_EQ(find(r, "gravity-removal"), nullptr);  // nothing fused, nothing to judge
}

TEST(Accelerometer, GravityOnYNeedsAMountingTransform) {
  const auto on_y = [](double t) {
    ImuSample s = level(t);
    s.rpy = Vec3(kPi / 2, 0.0, 0.0);  // the sensor's frame rolled +90 deg
    s.accel = Vec3(0.0, kG, 0.0);
    return s;
  };
  const Report r = check_log(filter_with({imu_input(false)}), log_of({imu(on_y)}));
  const Finding* f = find(r, "accelerometer");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Fail);
  EXPECT_NE(f->evidence.find("+y axis"), std::string::npos) << f->evidence;
  EXPECT_NE(f->fix.find("rpy [pi/2, 0, 0]"), std::string::npos) << f->fix;
  const Report fixed =
      check_log(filter_with({imu_input(false)}, {mount("imu", Vec3(kPi / 2, 0, 0))}), log_of({imu(on_y)}));
  EXPECT_EQ(severity_of(fixed, "accelerometer"), Severity::Pass) << find(fixed, "accelerometer")->evidence;
}

TEST(Accelerometer, UnitOfGFails) {
  const auto in_g = [](double t) {
    ImuSample s = level(t);
    s.accel = Vec3(0.0, 0.0, 1.0);
    return s;
  };
  const Report r = check_log(filter_with({imu_input()}), log_of({imu(in_g)}));
  const Finding* f = find(r, "accelerometer");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Fail);
  EXPECT_NE(f->fix.find("the unit is g"), std::string::npos) << f->fix;
}

TEST(Accelerometer, GravityAlreadyRemovedMustNotBeRemovedAgain) {
  const auto removed = [](double t) {
    ImuSample s = level(t);
    s.accel = Vec3::Zero();
    return s;
  };
  const Report twice = check_log(filter_with({imu_input(true, true, true)}), log_of({imu(removed)}));
  const Finding* f = find(twice, "accelerometer");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Fail);
  EXPECT_NE(f->fix.find("imu0_remove_gravitational_acceleration: false"), std::string::npos) << f->fix;
  const Report once = check_log(filter_with({imu_input(true, true, false)}), log_of({imu(removed)}));
  EXPECT_EQ(severity_of(once, "accelerometer"), Severity::Pass);
  EXPECT_EQ(severity_of(once, "gravity-removal"), Severity::Pass);
}

TEST(Accelerometer, TiltBeyondTheAllowanceWarns) {
  const auto tilted = [](double t) {
    ImuSample s = level(t);
    s.rpy = Vec3(0.0, 0.1, 0.0);
    s.accel = Vec3(-kG * std::sin(0.1), 0.0, kG * std::cos(0.1));
    return s;
  };
  const Report r = check_log(filter_with({imu_input()}), log_of({imu(tilted)}));
  EXPECT_EQ(severity_of(r, "accelerometer"), Severity::Warn);
  // Its orientation says the same tilt: gravity is removed right and the two agree.
  EXPECT_EQ(severity_of(r, "gravity-removal"), Severity::Pass) << find(r, "gravity-removal")->evidence;
  EXPECT_EQ(severity_of(r, "orientation-gravity"), Severity::Pass) << find(r, "orientation-gravity")->evidence;
}

// An NED orientation (level: roll 0) on a z-down sensor mounted with the roll of pi: the
// accelerometer is right, the orientation says base_link is upside down, and gravity removed
// through it leaves 2g.
TEST(Orientation, NedOrientationAgainstAnEnuMountFails) {
  const auto ned = [](double t) {
    ImuSample s = level(t);
    s.accel = Vec3(0.0, 0.0, -kG);
    return s;
  };
  const Report r = check_log(filter_with({imu_input(true)}, {mount("imu", Vec3(kPi, 0, 0))}), log_of({imu(ned)}));
  EXPECT_EQ(severity_of(r, "accelerometer"), Severity::Pass);
  EXPECT_EQ(severity_of(r, "orientation-gravity"), Severity::Fail) << find(r, "orientation-gravity")->evidence;
  const Finding* g = find(r, "gravity-removal");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->severity, Severity::Fail);
  EXPECT_NE(g->evidence.find("19.6"), std::string::npos) << g->evidence;
  // Not fused, and gravity removed with g < 0 (the NED world's specific force): both pass.
  FilterConfig c = filter_with({imu_input(false)}, {mount("imu", Vec3(kPi, 0, 0))});
  c.gravitational_acceleration = -kG;
  const Report fixed = check_log(c, log_of({imu(ned)}));
  EXPECT_EQ(severity_of(fixed, "gravity-removal"), Severity::Pass) << find(fixed, "gravity-removal")->evidence;
  EXPECT_EQ(severity_of(fixed, "orientation-gravity"), Severity::Warn);
  EXPECT_FALSE(fixed.failed());
}

// Turning: the yaw the orientation reports against the gyro's rate.
ImuSample turning(double t, double yaw_sign, double rate_scale) {
  ImuSample s;
  s.rpy = Vec3(0.0, 0.0, wrap_angle(yaw_sign * 0.3 * std::sin(t)));
  s.rate = Vec3(0.0, 0.0, rate_scale * 0.3 * std::cos(t));
  return s;
}

TEST(Orientation, YawTurningAgainstTheGyroFailsAndAgreeingPasses) {
  const FilterConfig c = filter_with({imu_input()});
  const Report agree = check_log(c, log_of({imu([](double t) { return turning(t, 1.0, 1.0); }, 12.0)}));
  EXPECT_EQ(severity_of(agree, "orientation-rate"), Severity::Pass) << find(agree, "orientation-rate")->evidence;
  const Report flipped = check_log(c, log_of({imu([](double t) { return turning(t, -1.0, 1.0); }, 12.0)}));
  const Finding* f = find(flipped, "orientation-rate");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Fail) << f->evidence;
  EXPECT_NE(f->fix.find("yaw turns against the gyro"), std::string::npos) << f->fix;
}

TEST(Gyro, DegreesPerSecondAreCaughtByTheOrientationsRate) {
  const Report r =
      check_log(filter_with({imu_input()}), log_of({imu([](double t) { return turning(t, 1.0, 180.0 / kPi); }, 12.0)}));
  const Finding* f = find(r, "orientation-rate");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Fail) << f->evidence;
  EXPECT_NE(f->fix.find("deg/s"), std::string::npos) << f->fix;
}

TEST(Gyro, BiasAtRest) {
  const auto biased = [](double bias) {
    return [bias](double t) {
      ImuSample s = level(t);
      s.rate[2] += bias;
      return s;
    };
  };
  const FilterConfig c = filter_with({imu_input(false)});
  EXPECT_EQ(severity_of(check_log(c, log_of({imu(biased(0.002))})), "gyro"), Severity::Pass);
  EXPECT_EQ(severity_of(check_log(c, log_of({imu(biased(0.1))})), "gyro"), Severity::Warn);
  const Report deg = check_log(c, log_of({imu(biased(0.1 * 180.0 / kPi))}));
  EXPECT_EQ(severity_of(deg, "gyro"), Severity::Warn);
  EXPECT_NE(find(deg, "gyro")->fix.find("deg/s"), std::string::npos);
}

TEST(Orientation, DegreesAndZeroQuaternionsFail) {
  const auto degrees = [](double t) {
    ImuSample s = level(t);
    s.rpy = Vec3(0.5, 1.0, 170.0);
    return s;
  };
  const Report d = check_log(filter_with({imu_input()}), log_of({imu(degrees)}));
  EXPECT_EQ(severity_of(d, "orientation"), Severity::Fail);
  EXPECT_NE(find(d, "orientation")->fix.find("degrees"), std::string::npos);
  const auto zero = [](double t) {
    ImuSample s = level(t);
    s.rpy = Vec3::Zero();
    s.rate = Vec3::Zero();
    return s;
  };
  const Report z = check_log(filter_with({imu_input()}), log_of({imu(zero)}));
  EXPECT_EQ(severity_of(z, "orientation"), Severity::Fail);
  EXPECT_EQ(severity_of(check_log(filter_with({imu_input()}), log_of({imu(level)})), "orientation"), Severity::Pass);
}

// --- Depth ---

log::SensorSeries depth(const std::function<double(double)>& z) {
  const std::vector<double> t = stamps(40, 8.0);
  return recorded(
      "depth", log::SensorKind::Depth, "odom", t, [&](std::size_t r) { return std::vector<double>{z(t[r] - t[0])}; },
      [](std::size_t r, std::size_t) { return 1e-4 * (1.0 + 1e-3 * double(r % 5)); });
}

InputConfig depth_input() {
  InputConfig in;
  in.parameter = "pose0";
  in.type = InputType::Pose;
  in.sensor = "depth";
  in.config[kZ] = true;
  return in;
}

TEST(Depth, UnitsSignAndSurface) {
  const FilterConfig c = filter_with({depth_input()});
  const auto severity = [&](const std::function<double(double)>& z) {
    return severity_of(check_log(c, log_of({depth(z)})), "depth", "pose0");
  };
  EXPECT_EQ(severity([](double t) { return -0.7 - 0.05 * t; }), Severity::Pass);
  EXPECT_EQ(severity([](double t) { return -0.7e5 - 1e3 * t; }), Severity::Fail);   // Pa taken as bar
  EXPECT_EQ(severity([](double t) { return 0.7 + 0.05 * t; }), Severity::Fail);     // depth positive down
  EXPECT_EQ(severity([](double t) { return -10.33 - 0.05 * t; }), Severity::Fail);  // absolute, surface 0
  EXPECT_EQ(severity([](double t) { return -4.0 - 0.05 * t; }), Severity::Warn);    // starts deep
}

// --- Covariances ---

TEST(Covariance, ZeroOnAFusedEntryFailsMinusOneAndConstantsWarn) {
  const std::vector<double> t = stamps(40, 8.0);
  const auto twist = [&](const std::function<double(std::size_t, std::size_t)>& variance) {
    return recorded(
        "dvl", log::SensorKind::Twist, "base_link", t,
        [](std::size_t) { return std::vector<double>{0.1, 0.0, 0.0, 0.0, 0.0, 0.0}; }, variance);
  };
  InputConfig in;
  in.parameter = "twist0";
  in.type = InputType::Twist;
  in.sensor = "dvl";
  for (int k = kVx; k <= kVz; ++k) in.config[k] = true;
  const FilterConfig c = filter_with({in});
  const Report zero = check_log(c, log_of({twist([](std::size_t, std::size_t col) { return col == 2 ? 0.0 : 1e-4; })}));
  const Finding* f = find(zero, "covariance", "twist0");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Fail);
  EXPECT_NE(f->evidence.find("variance 0 on every sample of fused vz"), std::string::npos) << f->evidence;
  EXPECT_NE(f->fix.find("1e-9"), std::string::npos);
  const Report constant = check_log(c, log_of({twist([](std::size_t, std::size_t) { return 1e-4; })}));
  EXPECT_EQ(severity_of(constant, "covariance", "twist0"), Severity::Warn);
  const Report varying =
      check_log(c, log_of({twist([](std::size_t r, std::size_t) { return 1e-4 * (1.0 + 0.01 * double(r)); })}));
  EXPECT_EQ(severity_of(varying, "covariance", "twist0"), Severity::Pass);
  // An IMU whose orientation is marked absent (-1) while the filter fuses it: nothing is fused.
  log::SensorSeries s = imu(level);
  for (std::size_t r = 0; r < s.table.rows(); ++r) s.table.data[r * s.table.cols() + 9] = -1.0;
  const Report absent = check_log(filter_with({imu_input()}), log_of({s}));
  EXPECT_EQ(severity_of(absent, "covariance"), Severity::Warn);
  EXPECT_NE(find(absent, "covariance")->evidence.find("marked absent (-1)"), std::string::npos);
}

// --- Stamps ---

TEST(Stamps, DuplicatesZerosAndGapsWarnRegularPasses) {
  const FilterConfig c = filter_with({depth_input()});
  const auto with_stamps = [&](std::vector<double> t) {
    log::SensorSeries s = depth([](double) { return -1.0; });
    s.table.t = std::move(t);
    return check_log(c, log_of({s}));
  };
  std::vector<double> t = stamps(40, 8.0);
  EXPECT_EQ(severity_of(with_stamps(t), "stamps", "pose0"), Severity::Pass);
  std::vector<double> dup = t;
  dup[5] = dup[4];
  EXPECT_EQ(severity_of(with_stamps(dup), "stamps", "pose0"), Severity::Warn);
  std::vector<double> gap = t;
  for (std::size_t i = 20; i < gap.size(); ++i) gap[i] += 30.0;
  const Report g = with_stamps(gap);
  EXPECT_EQ(severity_of(g, "stamps", "pose0"), Severity::Warn);
  EXPECT_NE(find(g, "stamps", "pose0")->evidence.find("1 gaps"), std::string::npos);
  std::vector<double> zeros = t;
  zeros[0] = 0.0;
  EXPECT_EQ(severity_of(with_stamps(zeros), "stamps", "pose0"), Severity::Warn);
}

// --- Innovations ---

TEST(Innovation, ADvlDisagreeingWithTheDepthIsFlaggedAConsistentOneIsNot) {
  const std::vector<double> t = stamps(80, 8.0);
  const auto run = [&](double dvl_vz) {
    InputConfig dvl;
    dvl.parameter = "twist0";
    dvl.type = InputType::Twist;
    dvl.sensor = "dvl";
    for (int k = kVx; k <= kVz; ++k) dvl.config[k] = true;
    const log::SensorSeries v = recorded(
        "dvl", log::SensorKind::Twist, "base_link", t,
        [&](std::size_t r) {
          return std::vector<double>{0.0, 0.0, dvl_vz + 0.01 * std::sin(3.0 * double(r)), 0, 0, 0};
        },
        [](std::size_t, std::size_t) { return 1e-4; });
    const log::SensorSeries z = depth([](double s) { return -1.0 - 0.1 * s + 0.01 * std::cos(5.0 * s); });
    return check_log(filter_with({dvl, depth_input()}), log_of({v, z}));
  };
  const Report consistent = run(-0.1);
  EXPECT_EQ(severity_of(consistent, "innovation", "twist0"), Severity::Pass)
      << find(consistent, "innovation", "twist0")->evidence;
  const Report biased = run(+0.4);
  const Finding* f = find(biased, "innovation", "pose0");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Warn) << f->evidence;
  EXPECT_NE(f->evidence.find("biased: z"), std::string::npos) << f->evidence;
  EXPECT_EQ(f->input, "depth");
}

TEST(Options, OutOfRangeIsAnError) {
  const FilterConfig c = filter_with({depth_input()});
  const log::MeasurementLog l = log_of({depth([](double) { return -1.0; })});
  Options o;
  o.replay_seconds = 0.0;
  EXPECT_THROW(check_log(c, l, o), InvalidArgument);
  o = Options{};
  o.still_seconds = -1.0;
  EXPECT_THROW(check_log(c, l, o), InvalidArgument);
}

// --- SONIA AUV7 ---

log::MeasurementLog sonia(const std::string& bag) {
  const auto mapping = config::load_import_mapping(testing::source_path("configs/recordings/sonia-auv7.yaml"));
  return recording::import_recording(testing::source_path("tests/data/recordings/" + bag), mapping).log;
}

TEST(Sonia, TheUnfixedFilterFailsOnTheImuFrameAndTheFixedOnePasses) {
  const FilterConfig unfixed =
      config::load_filter(testing::source_path("tests/data/filters/sonia-auv7-ekf-unfixed.yaml"));
  const FilterConfig fixed = config::load_filter(testing::source_path("configs/filters/sonia-auv7-ekf.yaml"));
  for (const char* bag : {"y10_2017-11-18-22-52-01.bag", "x15_2017-11-18-22-17-01.bag"}) {
    const log::MeasurementLog l = sonia(bag);
    const Report before = check_log(unfixed, l);
    const Finding* f = find(before, "accelerometer");
    ASSERT_NE(f, nullptr) << bag;
    EXPECT_EQ(f->severity, Severity::Fail) << bag;
    EXPECT_EQ(f->input, "imu");
    EXPECT_TRUE(f->evidence.find(", -9.8") != std::string::npos || f->evidence.find(", -9.7") != std::string::npos)
        << f->evidence;
    EXPECT_NE(f->evidence.find("the frame is z-down (FRD/NED)"), std::string::npos) << f->evidence;
    EXPECT_NE(f->fix.find("add rpy [pi, 0, 0] to the base_link -> imu static transform"), std::string::npos) << f->fix;
    const Finding* g = find(before, "gravity-removal");
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->severity, Severity::Fail);
    EXPECT_NE(g->evidence.find("-19.6)"), std::string::npos) << g->evidence;

    const Report after = check_log(fixed, l);
    EXPECT_EQ(severity_of(after, "accelerometer"), Severity::Pass)
        << bag << ": " << find(after, "accelerometer")->evidence;
    EXPECT_EQ(severity_of(after, "gravity-removal"), Severity::Pass) << find(after, "gravity-removal")->evidence;
    EXPECT_FALSE(after.failed()) << bag << ": " << after.failures().front().evidence;
    // The DVL's vertical innovation is no longer biased.
    const Finding* dvl = find(after, "innovation", "twist0");
    ASSERT_NE(dvl, nullptr);
    EXPECT_EQ(dvl->severity, Severity::Pass) << dvl->evidence;
  }
}

// robot_localization's bags with their own configurations pass; test1 without its IMU's
// static transform fails (g on y).
TEST(RobotLocalizationBags, PassWithTheirStaticTransforms) {
  for (int n : {1, 2}) {
    const auto mapping =
        config::load_import_mapping(testing::source_path("configs/recordings/test" + std::to_string(n) + ".yaml"));
    const log::MeasurementLog l =
        recording::import_recording(testing::source_path("tests/data/recordings/test" + std::to_string(n) + ".bag"),
                                    mapping)
            .log;
    for (const char* kind : {"ekf", "ukf"}) {
      const FilterConfig c = config::load_filter(
          testing::source_path("configs/filters/rl-bag" + std::to_string(n) + "-" + kind + ".yaml"));
      const Report r = check_log(c, l);
      EXPECT_FALSE(r.failed()) << "test" << n << " " << kind << ": " << r.failures().front().evidence;
      if (n == 1) {
        FilterConfig unmounted = c;
        unmounted.static_transforms.clear();
        unmounted.static_transforms.push_back(mount("imu_link", Vec3::Zero()));
        const Report u = check_log(unmounted, l);
        EXPECT_EQ(severity_of(u, "accelerometer"), Severity::Fail);
        EXPECT_NE(find(u, "accelerometer")->evidence.find("+y axis"), std::string::npos);
      }
    }
  }
}

}  // namespace
}  // namespace navtune::check
