#include "navtune/core/rotation.hpp"

namespace navtune {

Mat3 rotation_from_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Mat3 r;
  // clang-format off
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp,     cp * sr,                cp * cr;
  // clang-format on
  return r;
}

Vec3 rpy_from_rotation(const Mat3& r) {
  // Clamp against rounding just outside [-1, 1] so asin never returns NaN.
  const double s = std::clamp(-r(2, 0), -1.0, 1.0);
  const double pitch = std::asin(s);
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {wrap_angle(roll), pitch, wrap_angle(yaw)};
}

Vec3 rpy_as_tf2(const Mat3& r) {
  if (std::fabs(r(2, 0)) >= 1.0) {
    const double roll = std::atan2(r(2, 1), r(2, 2));
    return {roll, r(2, 0) < 0.0 ? std::numbers::pi / 2.0 : -std::numbers::pi / 2.0, 0.0};
  }
  const double pitch = -std::asin(r(2, 0));
  const double c = std::cos(pitch);
  return {std::atan2(r(2, 1) / c, r(2, 2) / c), pitch, std::atan2(r(1, 0) / c, r(0, 0) / c)};
}

std::array<double, 4> quaternion_from_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(0.5 * roll), sr = std::sin(0.5 * roll);
  const double cp = std::cos(0.5 * pitch), sp = std::sin(0.5 * pitch);
  const double cy = std::cos(0.5 * yaw), sy = std::sin(0.5 * yaw);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

Mat3 rotation_from_quaternion(double x, double y, double z, double w) {
  const double d = x * x + y * y + z * z + w * w;
  const double s = 2.0 / d;
  const double xs = x * s, ys = y * s, zs = z * s;
  const double wx = w * xs, wy = w * ys, wz = w * zs;
  const double xx = x * xs, xy = x * ys, xz = x * zs;
  const double yy = y * ys, yz = y * zs, zz = z * zs;
  Mat3 r;
  // clang-format off
  r << 1.0 - (yy + zz), xy - wz,         xz + wy,
       xy + wz,         1.0 - (xx + zz), yz - wx,
       xz - wy,         yz + wx,         1.0 - (xx + yy);
  // clang-format on
  return r;
}

Mat3 rotation_from_vector(const Vec3& v) {
  const double angle = v.norm();
  if (angle < 1e-12) {
    Mat3 k;
    k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return Mat3::Identity() + k;
  }
  const Vec3 axis = v / angle;
  Mat3 k;
  k << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  return Mat3::Identity() + std::sin(angle) * k + (1.0 - std::cos(angle)) * k * k;
}

}  // namespace navtune
