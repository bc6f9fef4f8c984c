#pragma once
// The conversions navtune import applies to message fields, each as robot_localization or the
// named library computes it (docs/recordings.md, "Importing" has the formulas).

#include <memory>

#include "navtune/recording/import.hpp"
#include "navtune/recording/messages.hpp"

namespace navtune::recording {

struct Rpy {
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
};

/// The angles robot_localization's preparePose takes from a message's quaternion: an all-zero
/// quaternion is the identity; one whose norm is off 1 by more than 0.01 is normalised as tf2
/// does (q * (1 / |q|)); then tf2's getRPY of tf2's rotation of q (core/rotation.hpp).
Rpy orientation_rpy(const Quaternion& q);

/// Depth (m, world up: negative below the surface) of a pressure reading in the mapping's unit:
/// z = -(p - p_surface) * pascals_per_unit / (rho g).
double depth_from_pressure(double pressure, const SensorMapping& mapping);
/// The variance of that depth from the reading's (in unit^2): var * pascals_per_unit^2 / (rho g)^2.
double depth_variance(double pressure_variance, const SensorMapping& mapping);

/// A local east-north-up frame about a WGS 84 datum (GeographicLib::LocalCartesian).
class LocalEnu {
 public:
  explicit LocalEnu(const GeodeticDatum& datum);
  ~LocalEnu();
  LocalEnu(LocalEnu&&) noexcept;
  LocalEnu& operator=(LocalEnu&&) noexcept;

  const GeodeticDatum& datum() const { return datum_; }
  /// East, north, up (m) of a point given in degrees and metres above the ellipsoid.
  Vector3 forward(double latitude, double longitude, double altitude) const;

 private:
  struct Impl;
  GeodeticDatum datum_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace navtune::recording
