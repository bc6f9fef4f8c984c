#include "navtune/recording/conversions.hpp"

#include "navtune/core/rotation.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <numbers>

namespace navtune::recording {

Rpy orientation_rpy(const Quaternion& q) {
  if (q.x == 0.0 && q.y == 0.0 && q.z == 0.0 && q.w == 0.0) return {};
  Quaternion used = q;
  const double length = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::fabs(length - 1.0) > 0.01) {
    const double inverse = 1.0 / length;  // tf2's operator/= multiplies by the inverse
    used = {q.x * inverse, q.y * inverse, q.z * inverse, q.w * inverse};
  }
  const Vec3 a = rpy_as_tf2(rotation_from_quaternion(used.x, used.y, used.z, used.w));
  return {a[0], a[1], a[2]};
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
