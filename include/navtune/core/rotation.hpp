#pragma once
// Rotations in robot_localization's convention (tf2 setRPY): R = Rz(yaw) * Ry(pitch) * Rx(roll)
// maps body vectors to world vectors.
#include "navtune/core/state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace navtune {

/// Wraps an angle to (-pi, pi], as angles::normalize_angle does.
inline double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  // Fast path for angles already in range, bitwise the same result (for 0 < a + pi < 2 pi,
  // fmod(a + pi, 2 pi) is exactly a + pi).
  const double shifted = a + std::numbers::pi;
  if (shifted > 0.0 && shifted < two_pi) return shifted - std::numbers::pi;
  double r = std::fmod(a + std::numbers::pi, two_pi);
  if (r <= 0.0) r += two_pi;
  return r - std::numbers::pi;
}

/// sin d and cos d, by Taylor polynomials below |d| = 2^-5 (their remainders, below |d|^9 / 9! and
/// d^10 / 10!, are under a tenth of an ulp; about an ulp in all), by the library's above: the
/// small deviations of sigma points from their centre, mostly without a call to sin and cos.
inline void small_angle_sin_cos(double d, double& sin_d, double& cos_d) {
  if (std::fabs(d) < 0x1p-5) {
    const double d2 = d * d;
    sin_d = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0))));
    cos_d = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
  } else {
    sin_d = std::sin(d);
    cos_d = std::cos(d);
  }
}

Mat3 rotation_from_rpy(double roll, double pitch, double yaw);
inline Mat3 rotation_from_rpy(const Vec3& rpy) { return rotation_from_rpy(rpy[0], rpy[1], rpy[2]); }

/// Inverse of rotation_from_rpy with pitch in [-pi/2, pi/2], roll and yaw in (-pi, pi].
Vec3 rpy_from_rotation(const Mat3& r);

/// tf2's Matrix3x3::getRPY, formula for formula (robot_localization reads every orientation
/// through it): pitch = -asin(R20), roll and yaw by atan2 of the rows divided by cos(pitch); at
/// |R20| >= 1, yaw = 0, pitch = -sign(R20) pi/2 and roll = atan2(R21, R22).
Vec3 rpy_as_tf2(const Mat3& r);

/// tf2's Matrix3x3::setRotation, term for term: the rotation of a quaternion (x, y, z, w)
/// normalised by s = 2 / |q|^2, so any non-zero quaternion gives a rotation.
Mat3 rotation_from_quaternion(double x, double y, double z, double w);

/// tf2's Quaternion::setRPY (what static_transform_publisher does with yaw pitch roll): the
/// quaternion (x, y, z, w) of Rz(yaw) Ry(pitch) Rx(roll).
std::array<double, 4> quaternion_from_rpy(double roll, double pitch, double yaw);

/// Rotation by a rotation vector (axis * angle), Rodrigues' formula.
Mat3 rotation_from_vector(const Vec3& v);

}  // namespace navtune
