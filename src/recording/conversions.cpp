#include "navtune/recording/conversions.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <numbers>

namespace navtune::recording {

Eigen::Matrix3d tf2_rotation_matrix(const Quaternion& q) {
  // Term for term as tf2 writes it, so that the angles match tf2's to the last bit.
  const double d = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  const double s = 2.0 / d;
  const double xs = q.x * s, ys = q.y * s, zs = q.z * s;
  const double wx = q.w * xs, wy = q.w * ys, wz = q.w * zs;
  const double xx = q.x * xs, xy = q.x * ys, xz = q.x * zs;
  const double yy = q.y * ys, yz = q.y * zs, zz = q.z * zs;
  Eigen::Matrix3d r;
  r << 1.0 - (yy + zz), xy - wz, xz + wy,  //
      xy + wz, 1.0 - (xx + zz), yz - wx,   //
      xz - wy, yz + wx, 1.0 - (xx + yy);
  return r;
}

Rpy tf2_get_rpy(const Eigen::Matrix3d& r) {
  const double r00 = r(0, 0), r10 = r(1, 0), r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
  Rpy out;
  if (std::fabs(r20) >= 1.0) {
    out.yaw = 0.0;
    out.pitch = r20 < 0.0 ? std::numbers::pi / 2.0 : -std::numbers::pi / 2.0;
    out.roll = std::atan2(r21, r22);
    return out;
  }
  out.pitch = -std::asin(r20);
  const double c = std::cos(out.pitch);
  out.roll = std::atan2(r21 / c, r22 / c);
  out.yaw = std::atan2(r10 / c, r00 / c);
  return out;
}

Rpy orientation_rpy(const Quaternion& q) {
  if (q.x == 0.0 && q.y == 0.0 && q.z == 0.0 && q.w == 0.0) return {};
  Quaternion used = q;
  const double length = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::fabs(length - 1.0) > 0.01) {
    const double inverse = 1.0 / length;  // tf2's operator/= multiplies by the inverse
    used = {q.x * inverse, q.y * inverse, q.z * inverse, q.w * inverse};
  }
  return tf2_get_rpy(tf2_rotation_matrix(used));
}

double depth_from_pressure(double pressure, const SensorMapping& mapping) {
  return -((pressure - mapping.surface_pressure) * mapping.pascals_per_unit) /
         (mapping.water_density * mapping.gravity);
}

double depth_variance(double pressure_variance, const SensorMapping& mapping) {
  const double metres_per_unit = mapping.pascals_per_unit / (mapping.water_density * mapping.gravity);
  return pressure_variance * metres_per_unit * metres_per_unit;
}

struct LocalEnu::Impl {
  GeographicLib::LocalCartesian frame;
};

LocalEnu::LocalEnu(const GeodeticDatum& datum)
    : datum_(datum),
      impl_(std::make_unique<Impl>(
          Impl{GeographicLib::LocalCartesian(datum.latitude, datum.longitude, datum.altitude)})) {}
LocalEnu::~LocalEnu() = default;
LocalEnu::LocalEnu(LocalEnu&&) noexcept = default;
LocalEnu& LocalEnu::operator=(LocalEnu&&) noexcept = default;

Vector3 LocalEnu::forward(double latitude, double longitude, double altitude) const {
  Vector3 enu;
  impl_->frame.Forward(latitude, longitude, altitude, enu.x, enu.y, enu.z);
  return enu;
}

}  // namespace navtune::recording
