#include "navtune/eval/pose_error.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/rotation.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace navtune::eval {
namespace {

StateVector truth_row(const log::Table& truth, std::size_t i) { return Eigen::Map<const StateVector>(truth.row(i)); }

Vec3 world_velocity(const StateVector& x) {
  return rotation_from_rpy(x[kRoll], x[kPitch], x[kYaw]) * Vec3(x[kVx], x[kVy], x[kVz]);
}

}  // namespace

StateVector truth_at(const log::Table& truth, double t, bool* interpolated) {
  const auto& times = truth.t;
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it != times.end() && *it == t) {
    if (interpolated) *interpolated = false;
    return truth_row(truth, static_cast<std::size_t>(it - times.begin()));
  }
  if (it == times.begin() || it == times.end())
    throw DataError("truth", 0,
                    "no truth around t = " + std::to_string(t) +
                        (times.empty() ? std::string(" (truth is empty)")
                                       : " (truth covers [" + std::to_string(times.front()) + ", " +
                                             std::to_string(times.back()) + "])"));
  if (interpolated) *interpolated = true;
  const std::size_t hi = static_cast<std::size_t>(it - times.begin()), lo = hi - 1;
  const StateVector a = truth_row(truth, lo), b = truth_row(truth, hi);
  const double h = times[hi] - times[lo], s = (t - times[lo]) / h;
  StateVector x = a + s * (b - a);
  for (int k = kRoll; k <= kYaw; ++k) x[k] = wrap_angle(a[k] + s * wrap_angle(b[k] - a[k]));
  const Vec3 va = world_velocity(a), vb = world_velocity(b);
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  for (int k = 0; k < 3; ++k) x[k] = h00 * a[k] + h10 * h * va[k] + h01 * b[k] + h11 * h * vb[k];
  return x;
}

Pose pose_error(const Pose& estimate, const Pose& truth) {
  Pose e;
  for (int k = 0; k < 6; ++k) {
    e[k] = estimate[k] - truth[k];
    if (k >= kRoll) e[k] = wrap_angle(e[k]);
  }
  return e;
}

void PoseErrorSums::add(const Pose& error) {
  ++rows_;
  for (int k = 0; k < 6; ++k) {
    sum_squared_[k] += error[k] * error[k];
    max_abs_[k] = std::max(max_abs_[k], std::abs(error[k]));
  }
}

bool PoseErrorSums::add_nees(const Pose& error, const PoseMatrix& covariance, Pose* solution, double* nees) {
  ++nees_rows_;
  double d2 = 0.0;
  const bool ok = mahalanobis_squared<6>(error, covariance, d2, solution);
  if (nees) *nees = d2;
  nees_sum_ = ok ? nees_sum_ + d2 : std::numeric_limits<double>::infinity();
  return ok;
}

}  // namespace navtune::eval
