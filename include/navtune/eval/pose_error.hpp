#pragma once
// The error statistics of estimated poses against truth, in one place for eval::score and the
// tuning objective: truth at an estimate's stamp, the wrapped pose error, and the sums behind the
// per-axis MSE, the maximum error and the NEES.
#include "navtune/core/state.hpp"
#include "navtune/log/measurement_log.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <limits>

namespace navtune::eval {

using Pose = Eigen::Matrix<double, 6, 1>;
using PoseMatrix = Eigen::Matrix<double, 6, 6>;

/// Truth at time t (a table with the 15 state columns): the exact row if there is one, else
/// cubic Hermite on position with the true world velocity at both ends and linear on wrapped
/// angles. Throws DataError when t is outside the table. `interpolated` (if given) says which.
StateVector truth_at(const log::Table& truth, double t, bool* interpolated = nullptr);

/// estimate - truth on x y z roll pitch yaw, the angle errors wrapped.
Pose pose_error(const Pose& estimate, const Pose& truth);

/// d2 = e^T P^-1 e by the Cholesky factor of P's lower triangle (never an explicit inverse), with
/// P^-1 e in `solution` when given. False (d2 infinite) when P is not positive definite.
template <int N>
bool mahalanobis_squared(const Eigen::Matrix<double, N, 1>& e, const Eigen::Matrix<double, N, N>& p, double& d2,
                         Eigen::Matrix<double, N, 1>* solution = nullptr) {
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(p);
  if (llt.info() != Eigen::Success) {
    if (solution) solution->setZero();
    d2 = std::numeric_limits<double>::infinity();
    return false;
  }
  const Eigen::Matrix<double, N, 1> u = llt.solve(e);
  if (solution) *solution = u;
  d2 = e.dot(u);
  return true;
}

/// Sums over estimate rows.
class PoseErrorSums {
 public:
  /// Adds a row's error to the squared and maximum errors.
  void add(const Pose& error);
  /// Adds the row's NEES (mahalanobis_squared on the pose) and, when given, stores it in `nees`;
  /// returns P^-1 e, or nothing (and an infinite NEES) when P is not positive definite.
  bool add_nees(const Pose& error, const PoseMatrix& covariance, Pose* solution = nullptr, double* nees = nullptr);

  std::size_t rows() const { return rows_; }
  double mse(int axis) const { return sum_squared_[axis] / static_cast<double>(rows_); }
  double max_abs(int axis) const { return max_abs_[axis]; }
  double nees_mean() const { return nees_sum_ / static_cast<double>(nees_rows_); }

 private:
  std::size_t rows_ = 0;
  std::size_t nees_rows_ = 0;
  std::array<double, 6> sum_squared_{};
  std::array<double, 6> max_abs_{};
  double nees_sum_ = 0.0;
};

}  // namespace navtune::eval
