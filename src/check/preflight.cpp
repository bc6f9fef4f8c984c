#include "navtune/check/preflight.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/rotation.hpp"
#include "navtune/core/state.hpp"
#include "navtune/filter/measurement_stream.hpp"
#include "navtune/filter/replay.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>

namespace navtune::check {
namespace {

using log::SensorKind;
constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

// --- Thresholds (docs/recordings.md, "Pre-flight checks", gives the reasons) ---
// Still window: accelerometer and gyro scatter (total sd over the axes). The gyro's is loose
// enough to hold in deg/s too (a MEMS gyro's noise is ~0.3 deg/s), so that a gyro in the wrong
// unit still gets its window; a constant rate (a bias) is no motion.
constexpr double kStillAccelSd = 0.5;  // m/s^2
constexpr double kStillGyroSd = 0.5;   // rad/s (or deg/s)
// Gravity: a MEMS accelerometer's bias and a vehicle's tilt at rest, per horizontal axis.
constexpr double kTiltAllowance = 0.2;  // m/s^2
constexpr double kLocalGravityLow = 9.78, kLocalGravityHigh = 9.83;
// What the filter fuses at rest after its gravity removal, per entry.
constexpr double kResidualWarn = 0.3, kResidualFail = 1.0;  // m/s^2
// Gyro bias at rest: a MEMS gyro's is below 0.01 rad/s; 0.5 rad/s (29 deg/s) is no bias.
constexpr double kGyroBiasWarn = 0.02, kGyroBiasFail = 0.5;  // rad/s
// Orientation against the tilt the accelerometer shows at rest.
constexpr double kTiltDisagreeWarn = 0.1, kTiltDisagreeFail = 0.35;  // rad
// Innovation means: significant (3 standard errors) and practically large (half a sigma).
constexpr double kInnovationSignificance = 3.0, kInnovationLarge = 0.5;

std::string num(double v, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

// An entry that is NaN (not fused) is shown as "-": no output holds a "nan".
std::string vec(const Vec3& v, int digits = 3) {
  const auto entry = [digits](double x) { return std::isnan(x) ? std::string("-") : num(x, digits); };
  return "(" + entry(v[0]) + ", " + entry(v[1]) + ", " + entry(v[2]) + ")";
}

// An angle as a launch file would write it when it is a multiple of pi/2, else in radians.
std::string angle_text(double a) {
  const double quarters = a / (kPi / 2.0);
  const double q = std::round(quarters);
  if (std::abs(quarters - q) < 1e-6) {
    switch (static_cast<int>(q)) {
      case 0:
        return "0";
      case 1:
        return "pi/2";
      case -1:
        return "-pi/2";
      case 2:
      case -2:
        return "pi";
    }
  }
  return num(a, 6);
}

std::string rpy_text(const Vec3& rpy) {
  return "[" + angle_text(rpy[0]) + ", " + angle_text(rpy[1]) + ", " + angle_text(rpy[2]) + "]";
}

Severity worst(Severity a, Severity b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

// A finding's severity where the filter does not fuse what the check is about: a warning at most.
Severity unless_unfused(Severity s, bool fused) { return fused ? s : std::min(s, Severity::Warn); }

bool any_of(const filter::StateMask& mask, int first, int last) {
  for (int k = first; k <= last; ++k)
    if (mask[k]) return true;
  return false;
}

// One part of a prepared stream over time: the values on its mask (NaN elsewhere).
struct PartSeries {
  std::vector<double> t;
  std::vector<StateVector> z;
  bool empty() const { return t.empty(); }
};

PartSeries series_of(const filter::MeasurementStream& stream, const std::string& name) {
  PartSeries out;
  const auto it = std::find_if(stream.parts.begin(), stream.parts.end(), [&](const auto& p) { return p.name == name; });
  if (it == stream.parts.end()) return out;
  const auto p = static_cast<std::uint16_t>(it - stream.parts.begin());
  for (std::size_t i = 0; i < stream.size(); ++i) {
    if (stream.part[i] != p) continue;
    StateVector z = StateVector::Constant(std::numeric_limits<double>::quiet_NaN());
    const double* v = stream.values_of(i);
    for (std::size_t j = 0; j < it->indices.size(); ++j) z[it->indices[j]] = v[j];
    out.t.push_back(stream.time[i]);
    out.z.push_back(z);
  }
  return out;
}

// The mean of entries [first, first + 3) over the samples stamped in [from, to].
std::optional<Vec3> window_mean(const PartSeries& s, int first, double from, double to) {
  Vec3 sum = Vec3::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < from || s.t[i] > to) continue;
    sum += s.z[i].segment<3>(first);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return Vec3(sum / static_cast<double>(n));
}

// --- The still window of an IMU ---

struct StillWindow {
  double from = 0.0, to = 0.0;
  bool still = false;                              // met both criteria; otherwise the log's first seconds
  double accel_sd = 0.0;                           // total sd of the three axes, m/s^2
  double gyro_sd = 0.0;                            // total sd of the three axes, in the file's unit
  Vec3 accel = Vec3::Zero(), gyro = Vec3::Zero();  // means, sensor frame
  std::size_t samples = 0;
};

// The quietest window of at least `seconds` among those that are still (low accelerometer
// scatter and gyro rate); the first `seconds` when none is. Prefix sums of values centred on the
// log's mean keep the variances free of cancellation.
StillWindow find_still_window(const log::Table& table, double seconds) {
  constexpr int kW = 3, kA = 6;  // first gyro and accelerometer columns of an imu file
  const std::size_t n = table.rows();
  StillWindow w;
  if (n == 0) return w;
  Vec3 centre = Vec3::Zero();
  for (std::size_t r = 0; r < n; ++r) centre += Vec3(table.row(r) + kA);
  centre /= static_cast<double>(n);
  Vec3 centre_w = Vec3::Zero();
  for (std::size_t r = 0; r < n; ++r) centre_w += Vec3(table.row(r) + kW);
  centre_w /= static_cast<double>(n);
  std::vector<Vec3> sa(n + 1, Vec3::Zero()), sa2(n + 1, Vec3::Zero()), sw(n + 1, Vec3::Zero()),
      sw2(n + 1, Vec3::Zero());
  for (std::size_t r = 0; r < n; ++r) {
    const Vec3 a = Vec3(table.row(r) + kA) - centre;
    const Vec3 g = Vec3(table.row(r) + kW) - centre_w;
    sa[r + 1] = sa[r] + a;
    sa2[r + 1] = sa2[r] + a.cwiseProduct(a);
    sw[r + 1] = sw[r] + g;
    sw2[r + 1] = sw2[r] + g.cwiseProduct(g);
  }
  const auto measure = [&](std::size_t i, std::size_t j) {  // rows [i, j]
    StillWindow m;
    const double count = static_cast<double>(j - i + 1);
    const Vec3 mean = (sa[j + 1] - sa[i]) / count;
    const Vec3 var = ((sa2[j + 1] - sa2[i]) / count - mean.cwiseProduct(mean)).cwiseMax(0.0);
    m.from = table.t[i];
    m.to = table.t[j];
    m.accel_sd = std::sqrt(var.sum());
    const Vec3 mean_w = (sw[j + 1] - sw[i]) / count;
    m.gyro_sd = std::sqrt(((sw2[j + 1] - sw2[i]) / count - mean_w.cwiseProduct(mean_w)).cwiseMax(0.0).sum());
    m.accel = mean + centre;
    m.gyro = mean_w + centre_w;
    m.samples = j - i + 1;
    m.still = m.accel_sd <= kStillAccelSd && m.gyro_sd <= kStillGyroSd;
    return m;
  };
  std::optional<StillWindow> best;
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (j < n && table.t[j] - table.t[i] < seconds) ++j;
    if (j == n) break;
    const StillWindow m = measure(i, j);
    if (m.still && (!best || m.accel_sd < best->accel_sd)) best = m;
  }
  if (best) return *best;
  // No still window: the first seconds (or the whole log when it is shorter).
  std::size_t last = 0;
  while (last + 1 < n && table.t[last + 1] - table.t[0] < std::max(seconds, 2.0)) ++last;
  StillWindow first = measure(0, last);
  first.still = false;
  return first;
}

std::string window_text(const StillWindow& w, double t0) {
  return (w.still ? "at rest (still window " : "in the first seconds (no still window found; ") + num(w.from - t0) +
         " to " + num(w.to - t0) + " s, " + std::to_string(w.samples) + " samples, accelerometer sd " +
         num(w.accel_sd, 2) + " m/s^2, gyro sd " + num(w.gyro_sd, 2) + ")";
}

// The rotation that brings the measured specific force onto base_link's +z, composed with the
// mount: the static transform base_link -> sensor that would make the accelerometer read +g up.
// A z-down reading gets a roll of pi (the FRD/NED convention), anything else the shortest turn;
// angles within 0.15 rad of a multiple of pi/2 are snapped to it (a mount is rarely skewed).
Vec3 suggested_mount_rpy(const Mat3& mount, const Vec3& in_base) {
  const Vec3 u = in_base.normalized();
  Mat3 fix;
  if (u.z() < -0.9)
    fix = rotation_from_rpy(kPi, 0.0, 0.0);
  else
    fix = Eigen::Quaterniond::FromTwoVectors(u, Vec3::UnitZ()).toRotationMatrix();
  Vec3 rpy = rpy_as_tf2(fix * mount);
  for (int k = 0; k < 3; ++k) {
    const double q = std::round(rpy[k] / (kPi / 2.0)) * (kPi / 2.0);
    if (std::abs(rpy[k] - q) < 0.15) rpy[k] = std::abs(q) > kPi - 1e-9 ? kPi : q;
  }
  return rpy;
}

std::string axis_name(const Vec3& u) {
  int k = 0;
  u.cwiseAbs().maxCoeff(&k);
  return std::string(u[k] >= 0 ? "+" : "-") + "xyz"[k];
}

// --- Checks ---

struct InputContext {
  const filter::FilterConfig& config;
  const filter::InputConfig& in;
  const log::SensorSeries& sensor;
  const std::vector<log::FrameTransform>& transforms;
  const filter::MeasurementStream& stream;  // the filter as given
  double t0 = 0.0;                          // the log's first stamp (times are reported from it)
};

Finding finding(const InputContext& c, std::string check) {
  Finding f;
  f.check = std::move(check);
  f.input = c.sensor.info.name;
  f.parameter = c.in.parameter;
  return f;
}

std::string frame_of(const InputContext& c) {
  return c.sensor.info.frame.empty() ? c.config.frames.base_link : c.sensor.info.frame;
}

// The IMU as the node would take every field of it into base_link (all nine entries, no gravity
// removal, absolute orientation): the conventions, independent of what the filter fuses.
filter::MeasurementStream imu_probe(const InputContext& c) {
  filter::FilterConfig probe = c.config;
  filter::InputConfig in = c.in;
  in.config.fill(false);
  for (int k = kRoll; k <= kYaw; ++k) in.config[k] = true;
  for (int k = kVroll; k <= kAz; ++k) in.config[k] = true;
  in.remove_gravitational_acceleration = false;
  in.differential = in.relative = false;
  in.pose_rejection = in.twist_rejection = in.linear_acceleration_rejection = filter::kNoRejection;
  probe.two_d_mode = false;
  probe.inputs = {in};
  return filter::prepare_measurements(probe, {c.sensor}, c.transforms);
}

struct ImuFacts {
  StillWindow window;
  Vec3 in_base = Vec3::Zero();  // mean specific force at rest in base_link
  Mat3 mount = Mat3::Identity();
  bool has_base = false;
};

void check_accelerometer(const InputContext& c, const filter::MeasurementStream& probe, ImuFacts& facts,
                         std::vector<Finding>& out) {
  const filter::InputConfig& in = c.in;
  const bool fused = any_of(in.config, kAx, kAz);
  const double g = c.config.gravitational_acceleration;
  const StillWindow& w = facts.window;
  const std::string frame = frame_of(c);
  Finding f = finding(c, "accelerometer");
  const PartSeries acc = series_of(probe, in.parameter + ".linear_acceleration");
  const std::optional<Vec3> base = window_mean(acc, kAx, w.from, w.to);
  if (!base) {
    f.severity = Severity::Warn;
    f.evidence = "no accelerometer samples in the window";
    out.push_back(f);
    return;
  }
  facts.in_base = *base;
  facts.has_base = true;
  const auto it = std::find_if(probe.parts.begin(), probe.parts.end(),
                               [&](const auto& p) { return p.name == in.parameter + ".linear_acceleration"; });
  facts.mount = it->mount;
  const Vec3& a = *base;
  const double norm = a.norm();
  std::string evidence = "the accelerometer reads " + vec(w.accel) + " m/s^2 in frame '" + frame + "' " +
                         window_text(w, c.t0) + "; " + vec(a) + " in " + c.config.frames.base_link +
                         " through the static transforms, |a| = " + num(norm, 4);
  if (!fused) evidence += "; " + in.parameter + "_config fuses no acceleration";
  const std::string transform =
      frame == c.config.frames.base_link
          ? "a frame of its own for the sensor (its data is stamped in " + frame + ") and its static transform"
          : "the " + c.config.frames.base_link + " -> " + frame + " static transform";
  Severity s = Severity::Pass;
  std::string fix;
  if (norm < 0.5) {
    // Gravity already taken out by the driver: removing it again fuses -g.
    if (in.remove_gravitational_acceleration) {
      s = Severity::Fail;
      fix = "gravity is already removed from these readings (|a| ~ 0 at rest): set " + in.parameter +
            "_remove_gravitational_acceleration: false";
    } else {
      evidence += " (gravity already removed by the driver, and the filter does not remove it again)";
    }
  } else if (std::abs(norm - 1.0) < 0.2) {
    s = Severity::Fail;
    fix = "|a| ~ 1 at rest: the unit is g, not m/s^2; convert (x " + num(g, 6) + ") in the driver or before the import";
  } else if (a.z() < -0.9 * norm) {
    s = Severity::Fail;
    evidence += ": z ~ -g, the frame is z-down (FRD/NED)";
    fix = "the sensor frame is z-down (FRD/NED): add rpy [pi, 0, 0] to " + transform + " (rpy " +
          rpy_text(suggested_mount_rpy(facts.mount, a)) + " in all)";
  } else if (a.z() < 0.9 * norm) {
    s = Severity::Fail;
    const Vec3 u = a / norm;
    evidence += ": g is on " + c.config.frames.base_link + "'s " + axis_name(u) + " axis, not +z";
    fix = "the mounting transform is missing or wrong: give " + transform + " the rotation rpy " +
          rpy_text(suggested_mount_rpy(facts.mount, a)) + ", which takes the sensor's reading of g onto " +
          c.config.frames.base_link + "'s +z";
  } else if (norm < 8.8 || norm > 10.8) {
    s = w.still ? Severity::Fail : Severity::Warn;
    fix = "|a| = " + num(norm, 4) + " at rest is no local gravity (" + num(kLocalGravityLow, 3) + " to " +
          num(kLocalGravityHigh, 3) + "): a scale or unit error in the accelerometer";
  } else {
    if (norm < kLocalGravityLow - 0.35 || norm > kLocalGravityHigh + 0.35) {
      s = Severity::Warn;
      fix = "|a| is off local gravity by more than a MEMS bias: check the accelerometer's scale";
    }
    if (std::abs(a.x()) > kTiltAllowance || std::abs(a.y()) > kTiltAllowance) {
      s = Severity::Warn;
      const double tilt = std::acos(std::clamp(a.z() / norm, -1.0, 1.0));
      evidence += "; tilted " + num(tilt / kDegree, 2) + " deg from " + c.config.frames.base_link + "'s +z";
      if (fix.empty())
        fix = "more than the " + num(kTiltAllowance) +
              " m/s^2 tilt/bias allowance on x or y: the vehicle was not level at rest, or " + transform +
              " lacks a tilt";
    }
  }
  f.severity = unless_unfused(s, fused);
  f.evidence = evidence;
  f.fix = fix;
  out.push_back(f);

  // What the filter itself fuses at rest, after its own gravity removal.
  if (!fused) return;
  const PartSeries real = series_of(c.stream, in.parameter + ".linear_acceleration");
  const std::optional<Vec3> fused_mean = window_mean(real, kAx, w.from, w.to);
  if (!fused_mean) return;
  Finding r = finding(c, "gravity-removal");
  Vec3 shown = *fused_mean;
  double worst_entry = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (std::isnan(shown[k])) continue;
    worst_entry = std::max(worst_entry, std::abs(shown[k]));
  }
  const bool from_state = !c.stream.state_terms.empty() && in.remove_gravitational_acceleration;
  r.evidence = "the filter fuses " + vec(shown) + " m/s^2 of acceleration (" + c.config.frames.base_link +
               ", - : not fused) at rest, gravity " +
               (in.remove_gravitational_acceleration ? "removed" : "not removed") + " by " + in.parameter;
  if (from_state) r.evidence += " (from the filter's own orientation where the message has none)";
  if (worst_entry > kResidualFail) {
    r.severity = Severity::Fail;
  } else if (worst_entry > kResidualWarn) {
    r.severity = Severity::Warn;
  }
  if (r.severity != Severity::Pass) {
    if (f.severity == Severity::Fail)
      r.fix = "see the accelerometer finding: fix the frame first";
    else if (!in.remove_gravitational_acceleration)
      r.fix = "the readings include gravity: set " + in.parameter + "_remove_gravitational_acceleration: true";
    else
      r.fix =
          "gravity is removed as g R(q)^T z with the message's orientation q, which does not match the "
          "accelerometer (see the orientation-gravity finding): convert the orientation to ENU upstream; for a q "
          "relative to a z-down (NED) world, gravitational_acceleration: -9.80665 removes it right; or do not fuse "
          "the acceleration";
  }
  out.push_back(r);
}

void check_gyro(const InputContext& c, const StillWindow& w, std::vector<Finding>& out) {
  const bool fused = any_of(c.in.config, kVroll, kVyaw);
  Finding f = finding(c, "gyro");
  const double bias = w.gyro.norm();
  double peak = 0.0;
  for (std::size_t r = 0; r < c.sensor.table.rows(); ++r) peak = std::max(peak, Vec3(c.sensor.table.row(r) + 3).norm());
  f.evidence = "mean rate " + vec(w.gyro) + ", |mean| " + num(bias) + " rad/s (" + num(bias / kDegree) + " deg/s) " +
               window_text(w, c.t0) + "; largest |rate| in the log " + num(peak) + " rad/s";
  Severity s = Severity::Pass;
  if (bias > kGyroBiasFail) {
    // A warning only: a slow turn looks alike; orientation-rate tells deg/s for sure.
    s = Severity::Warn;
    f.fix = "a bias of " + num(bias) +
            " rad/s is no MEMS bias (< 0.01 rad/s); values ~57x too large are deg/s: convert the rates to rad/s (or "
            "the vehicle was turning: see orientation-rate)";
  } else if (bias > kGyroBiasWarn) {
    s = Severity::Warn;
    f.fix =
        "a large gyro bias (a MEMS gyro's is below 0.01 rad/s): calibrate it out, or expect the fused rates "
        "to carry it";
  }
  if (peak > 10.0) {
    s = worst(s, Severity::Warn);
    if (f.fix.empty()) f.fix = "rates above 10 rad/s (573 deg/s) are implausible for a vehicle: deg/s?";
  }
  f.severity = unless_unfused(s, fused);
  out.push_back(f);
}

// Orientation: the values (radians, not all zero), against the tilt the accelerometer shows at
// rest, and its rate against the gyro's (both as the node takes them into base_link).
void check_orientation(const InputContext& c, const filter::MeasurementStream& probe, const ImuFacts& facts,
                       std::vector<Finding>& out) {
  const filter::InputConfig& in = c.in;
  const bool fused = any_of(in.config, kRoll, kYaw);
  const log::Table& table = c.sensor.table;
  const std::size_t cols = log::columns_for(SensorKind::Imu).size();
  Finding f = finding(c, "orientation");
  // -1 in the orientation covariance's first entry: the message has no orientation.
  std::size_t absent = 0, zero = 0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double* row = table.row(r);
    if (c.sensor.info.per_sample_covariance && std::abs(row[cols] + 1.0) < 1e-9) ++absent;
    const Vec3 rpy(row);
    lo = lo.cwiseMin(rpy);
    hi = hi.cwiseMax(rpy);
    zero += rpy.isZero(0.0);
  }
  const std::size_t n = table.rows();
  if (n == 0) return;
  f.evidence = "roll " + num(lo[0]) + " to " + num(hi[0]) + ", pitch " + num(lo[1]) + " to " + num(hi[1]) + ", yaw " +
               num(lo[2]) + " to " + num(hi[2]) + " rad";
  if (absent == n) {
    f.evidence += "; every message marks the orientation absent (covariance -1)";
    if (fused) {
      f.severity = Severity::Warn;
      f.fix = "nothing of the orientation is fused: switch " + in.parameter + "_config's roll, pitch, yaw off";
    }
    out.push_back(f);
    return;
  }
  const double limit = kPi + 1e-9;
  if (lo.minCoeff() < -limit || hi.maxCoeff() > limit || std::max(std::abs(lo[1]), std::abs(hi[1])) > kPi / 2 + 1e-9) {
    f.severity = unless_unfused(Severity::Fail, fused);
    f.fix = "angles beyond +-pi (pitch +-pi/2) are not radians: convert degrees to radians";
  } else if (zero == n) {
    f.severity = unless_unfused(Severity::Fail, fused);
    f.evidence += "; every orientation is exactly 0 (a zero quaternion) and its covariance is not -1";
    f.fix = "the driver sends no orientation: its covariance[0] must be -1, or switch " + in.parameter +
            "_config's roll, pitch, yaw off";
  }
  out.push_back(f);
  if (f.severity == Severity::Fail) return;

  const PartSeries orient = series_of(probe, in.parameter + ".orientation");
  const PartSeries rate = series_of(probe, in.parameter + ".angular_velocity");
  if (orient.empty()) return;

  // At rest: roll and pitch against the tilt of gravity in base_link (the node's own numbers).
  if (facts.has_base) {
    const StillWindow& w = facts.window;
    const Vec3 a = facts.in_base;
    Finding t = finding(c, "orientation-gravity");
    Vec3 s = Vec3::Zero(), cs = Vec3::Zero();
    std::size_t m = 0;
    for (std::size_t i = 0; i < orient.t.size(); ++i) {
      if (orient.t[i] < w.from || orient.t[i] > w.to) continue;
      for (int k = 0; k < 3; ++k) {
        s[k] += std::sin(orient.z[i][kRoll + k]);
        cs[k] += std::cos(orient.z[i][kRoll + k]);
      }
      ++m;
    }
    if (m > 0 && a.norm() > 5.0) {
      const double roll = std::atan2(s[0], cs[0]), pitch = std::atan2(s[1], cs[1]);
      // The tilt gravity shows: +g on z upright; +g on y rolled +90 deg, -g on x pitched +90 deg.
      const double roll_g = std::atan2(a.y(), a.z()), pitch_g = std::atan2(-a.x(), std::hypot(a.y(), a.z()));
      const double d = std::max(std::abs(wrap_angle(roll - roll_g)), std::abs(wrap_angle(pitch - pitch_g)));
      t.evidence = "at rest the orientation gives roll " + num(roll) + ", pitch " + num(pitch) + " rad in " +
                   c.config.frames.base_link + "; gravity on the accelerometer gives roll " + num(roll_g) + ", pitch " +
                   num(pitch_g) + " rad (off by " + num(d) + " rad)";
      // Gravity removal with this orientation is judged by what it leaves (gravity-removal).
      const bool matters = any_of(in.config, kRoll, kPitch);
      if (!matters) t.evidence += "; " + in.parameter + "_config fuses neither roll nor pitch";
      if (d > kTiltDisagreeFail) {
        t.severity = unless_unfused(Severity::Fail, matters);
        t.fix =
            "the orientation and the accelerometer disagree on which way is up: the quaternion is in another "
            "convention than the accelerometer (NED/FRD orientation with an ENU mount, or the reverse; "
            "robot_localization assumes ENU and no static transform converts it). Convert the quaternion to ENU "
            "upstream, or do not fuse the orientation";
      } else if (d > kTiltDisagreeWarn) {
        t.severity = Severity::Warn;
        t.fix = "the orientation's roll/pitch differ from gravity's by more than " + num(kTiltDisagreeWarn) +
                " rad at rest: a tilted mount or a poorly levelled AHRS";
      }
      out.push_back(t);
    }
  }

  // In motion: the orientation's change over ~0.5 s against the gyro's rates integrated over the
  // same time through the Euler-angle kinematics. A slope of +1 agrees; -1 is a sign flip (a NED
  // yaw against an ENU gyro); 1/57.3 is a gyro in deg/s.
  if (rate.t.size() != orient.t.size() || orient.t.size() < 3) return;
  Vec3 sxy = Vec3::Zero(), sxx = Vec3::Zero(), syy = Vec3::Zero();
  std::size_t intervals = 0;
  std::size_t start = 0;
  Vec3 integrated = Vec3::Zero();
  for (std::size_t i = 1; i < orient.t.size(); ++i) {
    const double dt = orient.t[i] - orient.t[i - 1];
    if (!(dt > 0.0) || dt > 0.5 || rate.t[i] != orient.t[i]) {
      start = i;
      integrated.setZero();
      continue;
    }
    const Vec3 rpy = orient.z[i - 1].segment<3>(kRoll);
    const Vec3 w = 0.5 * (rate.z[i - 1].segment<3>(kVroll) + rate.z[i].segment<3>(kVroll));
    const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]), cp = std::cos(rpy[1]), tp = std::tan(rpy[1]);
    if (std::abs(cp) < 0.2) {  // near gimbal lock the Euler rates are meaningless
      start = i;
      integrated.setZero();
      continue;
    }
    integrated +=
        dt * Vec3(w[0] + sr * tp * w[1] + cr * tp * w[2], cr * w[1] - sr * w[2], (sr * w[1] + cr * w[2]) / cp);
    if (orient.t[i] - orient.t[start] >= 0.5) {
      Vec3 change;
      for (int k = 0; k < 3; ++k) change[k] = wrap_angle(orient.z[i][kRoll + k] - orient.z[start][kRoll + k]);
      sxy += change.cwiseProduct(integrated);
      sxx += integrated.cwiseProduct(integrated);
      syy += change.cwiseProduct(change);
      ++intervals;
      start = i;
      integrated.setZero();
    }
  }
  if (intervals < 4) return;
  Finding r = finding(c, "orientation-rate");
  const char* names[3] = {"roll", "pitch", "yaw"};
  const bool both_fused = fused && any_of(in.config, kVroll, kVyaw);
  std::string evidence = "over " + std::to_string(intervals) +
                         " intervals of 0.5 s, the orientation's change / the "
                         "gyro's integrated rate:";
  for (int k = 0; k < 3; ++k) {
    const double rms = std::sqrt(sxx[k] / static_cast<double>(intervals)) / 0.5;
    evidence += std::string(" ") + names[k];
    if (rms < 0.02 || syy[k] == 0.0) {  // too little rotation about this axis to tell
      evidence += " (too little rotation, " + num(rms, 2) + " rad/s rms)";
      continue;
    }
    const double slope = sxy[k] / sxx[k];
    const double corr = sxy[k] / std::sqrt(sxx[k] * syy[k]);
    evidence += " slope " + num(slope, 3) + " (r " + num(corr, 2) + ")";
    if (std::abs(corr) < 0.5) continue;
    if (slope < -0.5) {
      r.severity = worst(r.severity, unless_unfused(Severity::Fail, both_fused));
      r.fix += std::string(r.fix.empty() ? "" : "; ") + names[k] +
               " turns against the gyro: the orientation is in another convention than the rates (a NED yaw, "
               "psi_ENU = pi/2 - psi_NED, against ENU/FLU rates, or a mount that fixes one and not the other); "
               "convert the orientation to ENU upstream, or fuse only one of them";
    } else if (slope > 0.005 && slope < 0.035) {
      r.severity = worst(r.severity, unless_unfused(Severity::Fail, any_of(in.config, kVroll, kVyaw)));
      r.fix += std::string(r.fix.empty() ? "" : "; ") + names[k] +
               ": the gyro's rates are ~57x the orientation's change: the gyro is in deg/s; convert to rad/s";
    } else if (slope < 0.7 || slope > 1.4) {
      r.severity = worst(r.severity, Severity::Warn);
      r.fix += std::string(r.fix.empty() ? "" : "; ") + names[k] + ": the orientation and the gyro disagree in scale";
    }
  }
  r.evidence = evidence;
  out.push_back(r);
}

void check_depth(const InputContext& c, std::vector<Finding>& out) {
  const log::Table& table = c.sensor.table;
  if (table.rows() == 0) return;
  Finding f = finding(c, "depth");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    lo = std::min(lo, table.at(r, 0));
    hi = std::max(hi, table.at(r, 0));
  }
  const double first = table.at(0, 0);
  f.evidence = "z (world up, m) from " + num(lo, 4) + " to " + num(hi, 4) + ", first " + num(first, 4);
  if (std::max(std::abs(lo), std::abs(hi)) > 11000.0) {
    f.severity = Severity::Fail;
    f.fix =
        "deeper than any ocean: the pressure unit is wrong (a reading in Pa taken as bar is x1e5, hPa/mbar "
        "x1e3): set the mapping's pressure_unit";
  } else if (lo > 0.5) {
    f.severity = Severity::Fail;
    f.fix = "every depth is above the surface: z is world up (negative below the surface); the sign is flipped";
  } else if (first < -9.9 && first > -10.6 && hi - lo < 9.0) {
    f.severity = Severity::Fail;
    f.fix =
        "the first reading is one atmosphere of water (~10.3 m): the pressure is absolute and the surface "
        "pressure was taken as 0; set the mapping's surface_pressure (1.013 bar, 101325 Pa)";
  } else if (first < -2.0) {
    f.severity = Severity::Warn;
    f.fix = "the log starts " + num(-first) +
            " m deep: a run usually starts at the surface; check the surface pressure (gauge vs absolute) and the "
            "water density";
  } else if (hi > 1.0) {
    f.severity = Severity::Warn;
    f.fix = "readings " + num(hi) +
            " m above the surface: a surface pressure set too high, or waves in a shallow "
            "reading";
  }
  out.push_back(f);
}

// The diagonal covariance column of each data column, for a sensor with per-sample covariance.
std::vector<std::size_t> variance_columns(SensorKind kind) {
  const std::size_t data = log::columns_for(kind).size();
  std::vector<std::size_t> out(data, 0);
  std::size_t offset = data;
  for (const auto& block : log::covariance_blocks(kind)) {
    const std::size_t m = block.size();
    for (std::size_t a = 0; a < m; ++a) out[static_cast<std::size_t>(block[a])] = offset + a * m - a * (a - 1) / 2;
    offset += m * (m + 1) / 2;
  }
  return out;
}

void check_covariance(const InputContext& c, std::vector<Finding>& out) {
  const log::SensorSeries& s = c.sensor;
  Finding f = finding(c, "covariance");
  const filter::CovarianceSource source = c.in.covariance_source;
  const bool from_messages = source == filter::CovarianceSource::Message ||
                             (source == filter::CovarianceSource::Automatic && s.info.per_sample_covariance);
  if (!from_messages || !s.info.per_sample_covariance) {
    f.evidence = "R is the configuration's or the manifest's, not each message's";
    out.push_back(f);
    return;
  }
  const std::vector<int> states = filter::column_states(s.info.kind);
  const std::vector<std::size_t> var = variance_columns(s.info.kind);
  const auto& data_columns = log::columns_for(s.info.kind);
  const std::size_t n = s.table.rows();
  std::vector<std::string> zero_all, zero_some, constant, absent, negative;
  for (std::size_t col = 0; col < states.size(); ++col) {
    if (!c.in.config[states[col]]) continue;
    // An IMU block whose first entry is -1 is absent: robot_localization skips it.
    std::size_t zeros = 0, absents = 0, negatives = 0;
    double first = std::numeric_limits<double>::quiet_NaN();
    bool same = true;
    for (std::size_t r = 0; r < n; ++r) {
      const double v = s.table.at(r, var[col]);
      if (s.info.kind == SensorKind::Imu) {
        const std::size_t block_first = var[col - col % 3];
        if (std::abs(s.table.at(r, block_first) + 1.0) < 1e-9) {
          ++absents;
          continue;
        }
      }
      zeros += v == 0.0;
      negatives += v < 0.0;
      if (std::isnan(first)) first = v;
      same = same && v == first;
    }
    const std::string name = data_columns[col];
    if (absents == n) {
      absent.push_back(name);
      continue;
    }
    if (zeros == n - absents)
      zero_all.push_back(name);
    else if (zeros > 0)
      zero_some.push_back(name + " (" + std::to_string(zeros) + " of " + std::to_string(n) + ")");
    if (negatives > 0) negative.push_back(name);
    if (same && first > 0.0 && n > 1) constant.push_back(name + " " + num(first, 4));
  }
  const auto join = [](const std::vector<std::string>& v) {
    std::string t;
    for (const auto& x : v) t += (t.empty() ? "" : ", ") + x;
    return t;
  };
  std::vector<std::string> evidence, fixes;
  if (!zero_all.empty()) {
    f.severity = Severity::Fail;
    evidence.push_back("variance 0 on every sample of fused " + join(zero_all));
    fixes.push_back(
        "robot_localization floors a variance of 0 to 1e-9, fusing it as nearly exact: give a variance "
        "(the mapping's variances, or " +
        c.in.parameter + "_covariance_source: variances)");
  }
  if (!zero_some.empty()) {
    f.severity = worst(f.severity, Severity::Warn);
    evidence.push_back("variance 0 on some samples of fused " + join(zero_some));
    fixes.push_back("those samples are fused as nearly exact (1e-9)");
  }
  if (!absent.empty()) {
    f.severity = worst(f.severity, Severity::Warn);
    evidence.push_back("fused " + join(absent) + " marked absent (-1) on every message");
    fixes.push_back("nothing of them is fused: switch those entries of " + c.in.parameter + "_config off");
  }
  if (!negative.empty()) {
    f.severity = worst(f.severity, Severity::Warn);
    evidence.push_back("negative variances on " + join(negative));
    fixes.push_back("robot_localization takes |R_ii|: fix the driver's covariance");
  }
  if (!constant.empty()) {
    f.severity = worst(f.severity, Severity::Warn);
    evidence.push_back("constant over all " + std::to_string(n) + " samples: " + join(constant));
    fixes.push_back(
        "a constant is a placeholder (the driver's or the mapping's), not a measured value: compare it "
        "with the data's scatter and the datasheet");
  }
  if (evidence.empty()) evidence.push_back("every fused variance positive and varying");
  f.evidence = join(evidence);
  for (const auto& x : fixes) f.fix += (f.fix.empty() ? "" : "; ") + x;
  out.push_back(f);
}

void check_stamps(const InputContext& c, std::vector<Finding>& out) {
  const log::Table& table = c.sensor.table;
  Finding f = finding(c, "stamps");
  const std::size_t n = table.rows();
  if (n == 0) {
    f.severity = Severity::Fail;
    f.evidence = "no samples";
    f.fix = "the sensor has no data: check the topic";
    out.push_back(f);
    return;
  }
  std::size_t zeros = 0, backwards = 0, duplicates = 0;
  std::vector<double> dt;
  // The node drops data stamped at or before 0; as the front end, only a recording is held to it
  // (a simulated log's clock starts at 0 with the mission).
  const bool recorded = c.sensor.info.receive_times;
  for (std::size_t r = 0; r < n; ++r) {
    zeros += recorded && !(table.t[r] > 0.0);
    if (r == 0) continue;
    const double d = table.t[r] - table.t[r - 1];
    backwards += d < 0.0;
    duplicates += d == 0.0;
    if (d > 0.0) dt.push_back(d);
  }
  std::vector<std::string> evidence{std::to_string(n) + " samples over " + num(table.t.back() - table.t.front(), 4) +
                                    " s"};
  std::vector<std::string> fixes;
  if (!dt.empty()) {
    std::vector<double> sorted = dt;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double largest = *std::max_element(dt.begin(), dt.end());
    const double gap = std::max(10.0 * median, 0.5);
    const auto gaps = std::count_if(dt.begin(), dt.end(), [&](double d) { return d > gap; });
    evidence.push_back("rate " + num(1.0 / median, 4) + " Hz (median step " + num(median, 3) + " s), largest step " +
                       num(largest, 3) + " s");
    if (c.sensor.info.rate_hz > 0.0 && std::abs(1.0 / median / c.sensor.info.rate_hz - 1.0) > 0.2) {
      f.severity = worst(f.severity, Severity::Warn);
      fixes.push_back("the manifest declares " + num(c.sensor.info.rate_hz, 4) + " Hz");
    }
    if (gaps > 0) {
      f.severity = worst(f.severity, Severity::Warn);
      evidence.push_back(std::to_string(gaps) + " gaps longer than " + num(gap, 3) + " s");
      fixes.push_back("gaps: the filter predicts through them unaided");
    }
  }
  if (backwards > 0) {
    f.severity = Severity::Fail;
    evidence.push_back(std::to_string(backwards) + " steps backwards");
    fixes.push_back("stamps must not go backwards: the recorder or driver reorders messages");
  }
  if (duplicates > 0) {
    f.severity = worst(f.severity, Severity::Warn);
    evidence.push_back(std::to_string(duplicates) + " duplicate stamps");
    fixes.push_back("duplicates: the driver stamps several messages alike");
  }
  if (zeros > 0) {
    f.severity = worst(f.severity, zeros == n ? Severity::Fail : Severity::Warn);
    evidence.push_back(std::to_string(zeros) + " stamped 0");
    fixes.push_back("robot_localization drops messages stamped 0: the driver does not set header.stamp");
  }
  if (c.sensor.info.receive_times) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
    const std::size_t col = table.cols() - 1;
    for (std::size_t r = 0; r < n; ++r) {
      const double latency = table.at(r, col) - table.t[r];
      lo = std::min(lo, latency);
      hi = std::max(hi, latency);
      sum += latency;
    }
    evidence.push_back("receive - stamp " + num(sum / static_cast<double>(n), 3) + " s mean (" + num(lo, 3) + " to " +
                       num(hi, 3) + ")");
    if (lo < -0.01 || hi > 1.0) {
      f.severity = worst(f.severity, Severity::Warn);
      fixes.push_back(
          "a stamp far from its receive time: clocks of different machines, or a latency the filter "
          "does not model");
    }
  }
  const auto join = [](const std::vector<std::string>& v) {
    std::string t;
    for (const auto& x : v) t += (t.empty() ? "" : ", ") + x;
    return t;
  };
  f.evidence = join(evidence);
  for (const auto& x : fixes) f.fix += (f.fix.empty() ? "" : "; ") + x;
  out.push_back(f);
}

// The innovation means of the filter as given over the log's first seconds, per part and entry,
// in units of each innovation's own sigma (nu_j / sqrt(S_jj)): under a consistent filter their
// mean over K samples has standard error 1/sqrt(K).
void check_innovations(const filter::FilterConfig& config, const log::MeasurementLog& log, double t_end, double t0,
                       const std::vector<std::string>& sensor_of_part, std::vector<Finding>& out) {
  const log::MeasurementLog first = log::truncate_log(log, t_end);
  const filter::MeasurementStream stream = filter::prepare_measurements(config, first.sensors, log.manifest.transforms);
  filter::ReplayResult replay;
  try {
    replay = filter::replay(config, stream, true);
  } catch (const filter::FilterDivergence& e) {
    Finding f;
    f.check = "innovation";
    f.severity = Severity::Warn;
    f.evidence = std::string("the filter as given diverges within the first ") + num(t_end - t0) + " s: " + e.what();
    f.fix = "look at the other findings first; then Q and P0";
    out.push_back(f);
    return;
  }
  const std::size_t parts = stream.parts.size();
  std::vector<StateVector> sum_u(parts, StateVector::Zero()), sum_nu(parts, StateVector::Zero());
  std::vector<Eigen::Matrix<double, kStateSize, 1>> count(parts, Eigen::Matrix<double, kStateSize, 1>::Zero());
  for (const filter::TraceRow& row : replay.trace) {
    if (row.initialized_filter) continue;
    const auto p = static_cast<std::size_t>(row.part);
    for (int k : stream.parts[p].indices) {
      if (!(row.innovation_variance[k] > 0.0)) continue;  // not measured (NaN) in this sample
      sum_u[p][k] += row.innovation[k] / std::sqrt(row.innovation_variance[k]);
      sum_nu[p][k] += row.innovation[k];
      count[p][k] += 1.0;
    }
  }
  for (std::size_t p = 0; p < parts; ++p) {
    const filter::MeasurementPart& part = stream.parts[p];
    Finding f;
    f.check = "innovation";
    f.input = sensor_of_part[static_cast<std::size_t>(part.input)];
    f.parameter = part.name;
    std::string flagged, shown;
    for (int k : part.indices) {
      if (part.forced[k]) continue;  // two_d_mode's zeros say nothing of the sensor
      const double K = count[p][k];
      if (K < 2) continue;
      const double mean_u = sum_u[p][k] / K, mean_nu = sum_nu[p][k] / K;
      const std::string entry = std::string(kStateNames[k]) + " " + num(mean_nu, 3) + " (" + num(mean_u, 3) + " sigma)";
      shown += (shown.empty() ? "" : ", ") + entry;
      if (std::abs(mean_u) > kInnovationSignificance / std::sqrt(K) && std::abs(mean_u) > kInnovationLarge)
        flagged += (flagged.empty() ? "" : ", ") + std::string(kStateNames[k]);
    }
    if (shown.empty()) continue;
    const auto K = static_cast<std::uint64_t>(count[p].maxCoeff());
    f.evidence = "mean innovation over the first " + num(t_end - t0, 3) + " s (" + std::to_string(K) +
                 " corrections, the filter as given): " + shown;
    if (!flagged.empty()) {
      f.severity = Severity::Warn;
      f.evidence += "; biased: " + flagged;
      f.fix = "a mean beyond " + num(kInnovationSignificance) + "/sqrt(K) standard errors and " +
              num(kInnovationLarge) +
              " sigma: a sensor bias, a sign, frame or unit error, or a lagging untuned filter; look at the other "
              "findings of this input before tuning Q";
    }
    out.push_back(f);
  }
}

}  // namespace

std::string_view to_string(Severity severity) {
  switch (severity) {
    case Severity::Pass:
      return "pass";
    case Severity::Warn:
      return "warn";
    case Severity::Fail:
      return "fail";
  }
  return "?";
}

bool Report::failed() const {
  return std::any_of(findings.begin(), findings.end(), [](const Finding& f) { return f.severity == Severity::Fail; });
}

std::vector<Finding> Report::failures() const {
  std::vector<Finding> out;
  for (const auto& f : findings)
    if (f.severity == Severity::Fail) out.push_back(f);
  return out;
}

Report check_log(const filter::FilterConfig& config, const log::MeasurementLog& log, const Options& options) {
  if (!(options.still_seconds > 0.0 && options.still_seconds <= 3600.0))
    throw InvalidArgument("still window: expected seconds in (0, 3600], found " + num(options.still_seconds));
  if (!(options.replay_seconds > 0.0 && options.replay_seconds <= 1e6))
    throw InvalidArgument("replay: expected seconds in (0, 1e+06], found " + num(options.replay_seconds));
  // The filter as given, over the whole log: what it fuses (and the front end's refusals).
  const filter::MeasurementStream stream = filter::prepare_measurements(config, log.sensors, log.manifest.transforms);
  double t0 = std::numeric_limits<double>::infinity();
  for (const auto& s : log.sensors)
    if (s.table.rows() > 0) t0 = std::min(t0, s.table.t.front());
  if (!std::isfinite(t0)) t0 = 0.0;
  Report report;
  std::vector<std::string> sensor_of_input;
  for (const filter::InputConfig& in : config.inputs) {
    const log::SensorSeries& sensor = *log.find(in.sensor);  // prepare_measurements checked it exists
    sensor_of_input.push_back(sensor.info.name);
    const InputContext c{config, in, sensor, log.manifest.transforms, stream, t0};
    check_stamps(c, report.findings);
    check_covariance(c, report.findings);
    if (sensor.info.kind == SensorKind::Imu && sensor.table.rows() > 0) {
      const filter::MeasurementStream probe = imu_probe(c);
      ImuFacts facts;
      facts.window = find_still_window(sensor.table, options.still_seconds);
      check_accelerometer(c, probe, facts, report.findings);
      check_gyro(c, facts.window, report.findings);
      check_orientation(c, probe, facts, report.findings);
    }
    if (sensor.info.kind == SensorKind::Depth) check_depth(c, report.findings);
  }
  check_innovations(config, log, t0 + options.replay_seconds, t0, sensor_of_input, report.findings);
  return report;
}

}  // namespace navtune::check
