#include "navtune/filter/ekf15.hpp"

#include "navtune/core/rotation.hpp"
#include "navtune/filter/process_model.hpp"

#include <Eigen/LU>

#include <cmath>

namespace navtune::filter {
namespace {

// Bounded-size types: m <= 15 lives on the stack, so correct() never allocates.
using SubMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kStateSize, kStateSize>;
// m x 15, row-major so that each row (one measured entry's gain or covariance row) is contiguous.
using RowsMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, kStateSize, Eigen::RowMajor, kStateSize, kStateSize>;
using Lu = Eigen::PartialPivLU<SubMatrix>;

// Solves A X = B in place given the LU factors of A (P A = L U), row by row. Eigen's blocked
// triangular solver is tuned for large matrices; for m <= 15 rows of 15 right-hand sides plain
// substitution on whole contiguous rows is several times faster.
template <class Rows>
void solve_in_place(const Lu& lu, Rows& rows) {
  const SubMatrix& factors = lu.matrixLU();
  const int m = static_cast<int>(factors.rows());
  rows = lu.permutationP() * rows;
  for (int i = 1; i < m; ++i) {  // L y = P b, unit diagonal
    for (int k = 0; k < i; ++k) rows.row(i) -= factors(i, k) * rows.row(k);
  }
  for (int i = m - 1; i >= 0; --i) {  // U x = y
    for (int k = i + 1; k < m; ++k) rows.row(i) -= factors(i, k) * rows.row(k);
    rows.row(i) /= factors(i, i);
  }
}

// robot_localization fuses only masked entries whose value is finite; NaN/Inf are dropped.
int finite_measured_indices(const Measurement& measurement, std::array<int, kStateSize>& indices) {
  int count = 0;
  for (int i = 0; i < kStateSize; ++i) {
    if (measurement.mask[i] && std::isfinite(measurement.values[i])) indices[count++] = i;
  }
  return count;
}

// A negative variance is taken as its magnitude, and a (near-)zero one is raised to 1e-9 so
// that S stays invertible when P is also (near-)zero there.
double repaired_variance(double variance) {
  if (variance < 0.0) variance = std::fabs(variance);
  if (variance < 1e-9) variance = 1e-9;
  return variance;
}

}  // namespace

StateMatrix default_process_noise_covariance() {
  StateVector diag;
  diag << 0.05, 0.05, 0.06, 0.03, 0.03, 0.06, 0.025, 0.025, 0.04, 0.01, 0.01, 0.02, 0.01, 0.01,
      0.015;
  return diag.asDiagonal();
}

Ekf15::Ekf15(const Ekf15Params& params) : params_(params) { reset(); }

void Ekf15::reset() {
  state_ = params_.initial_state;
  covariance_ = params_.initial_estimate_covariance;
  last_time_ = 0.0;
  initialized_ = false;
}

void Ekf15::initialize(const StateVector& state, const StateMatrix& covariance, double time) {
  state_ = state;
  covariance_ = covariance;
  last_time_ = time;
  initialized_ = true;
}

void Ekf15::initialize_from(const Measurement& measurement) {
  // Copies the measured values and the measured block of R as they are (no variance repair, no
  // angle wrapping), like robot_localization; other entries keep their initial values.
  std::array<int, kStateSize> indices;
  const int count = finite_measured_indices(measurement, indices);
  for (int k = 0; k < count; ++k) {
    state_[indices[k]] = measurement.values[indices[k]];
    for (int l = 0; l < count; ++l) {
      covariance_(indices[k], indices[l]) = measurement.covariance(indices[k], indices[l]);
    }
  }
  last_time_ = measurement.time;
  initialized_ = true;
}

ProcessResult Ekf15::process(const Measurement& measurement) {
  ProcessResult result;
  if (!initialized_) {
    initialize_from(measurement);
    result.initialized_filter = true;
    return result;
  }
  result.dt = measurement.time - last_time_;
  if (result.dt > 0.0) {
    predict(result.dt);
    result.predicted = true;
  }
  result.correction = correct(measurement);
  // An out-of-order measurement is fused against the current state but does not move time back.
  if (result.dt >= 0.0) last_time_ = measurement.time;
  return result;
}

bool Ekf15::predict_to(double time) {
  if (!initialized_ || !(time > last_time_)) return false;
  predict(time - last_time_);
  last_time_ = time;
  return true;
}

void Ekf15::predict(double dt) {
  const ProcessStep step = process_step(state_, dt);
  propagate_covariance(step.jacobian, covariance_);

  const StateMatrix& q = params_.process_noise_covariance;
  if (params_.dynamic_process_noise_covariance) {
    // Speed of the pre-predict state: a vehicle at rest gets no pose process noise.
    const double speed_squared = state_.segment<6>(kVx).squaredNorm();
    covariance_.topLeftCorner<6, 6>() += (dt * speed_squared) * q.topLeftCorner<6, 6>();
    covariance_.topRightCorner<6, 9>() += dt * q.topRightCorner<6, 9>();
    covariance_.bottomRows<9>() += dt * q.bottomRows<9>();
  } else {
    covariance_ += dt * q;
  }
  state_ = step.next_state;
}

CorrectionResult Ekf15::correct(const Measurement& measurement) {
  CorrectionResult result;
  const std::array<int, kStateSize>& idx = result.measured_indices;
  const int m = finite_measured_indices(measurement, result.measured_indices);
  result.measured_count = m;
  const double threshold_squared = measurement.rejection_threshold * measurement.rejection_threshold;
  if (m == 0) {
    // Nothing to fuse: d^2 = 0 against the gate; an accepted empty update only re-wraps the
    // angles, as any accepted update does.
    result.accepted = 0.0 < threshold_squared;
    if (result.accepted) wrap_state_angles();
    return result;
  }

  SubMatrix r_sub(m, m);
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) r_sub(k, l) = measurement.covariance(idx[k], idx[l]);
    r_sub(k, k) = repaired_variance(r_sub(k, k));
  }
  // S^T = (H P H^T + R_S)^T. Factoring the transpose gives K^T = S^-T (P H^T)^T directly.
  // P and R are only nearly symmetric, so S is treated as a general matrix (LU, like the
  // inverse robot_localization takes).
  SubMatrix s_transposed(m, m);
  result.innovation.resize(m);
  result.innovation_variance.resize(m);
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) s_transposed(k, l) = covariance_(idx[l], idx[k]) + r_sub(l, k);
    double nu = measurement.values[idx[k]] - state_[idx[k]];
    if (is_angle_state(idx[k])) nu = wrap_angle(nu);
    result.innovation[k] = nu;
    result.innovation_variance[k] = s_transposed(k, k);
  }
  const Lu lu(s_transposed);

  // nu^T S^-1 nu is a scalar, so it equals nu^T S^-T nu.
  MeasurementVector weighted_innovation = result.innovation;
  solve_in_place(lu, weighted_innovation);
  result.mahalanobis_squared = result.innovation.dot(weighted_innovation);
  // Written so that a NaN d^2 is rejected (see the header).
  if (!(result.mahalanobis_squared < threshold_squared)) return result;
  result.accepted = true;

  // Row k of K^T solves S^T K^T = (P H^T)^T, whose row k is column idx[k] of P.
  RowsMatrix gain_t(m, kStateSize);
  RowsMatrix rows_of_p(m, kStateSize);  // H P
  for (int k = 0; k < m; ++k) {
    gain_t.row(k) = covariance_.col(idx[k]).transpose();
    rows_of_p.row(k) = covariance_.row(idx[k]);
  }
  solve_in_place(lu, gain_t);

  for (int k = 0; k < m; ++k) state_ += result.innovation[k] * gain_t.row(k).transpose();

  // Joseph form with H a selection, as sums of m outer products (O(n^2 m) in all):
  //   A = (I - K H) P = P - K (H P),
  //   (I - K H) P (I - K H)^T + K R_S K^T = A + (K R_S - A H^T) K^T.
  for (int k = 0; k < m; ++k) {
    covariance_.noalias() -= gain_t.row(k).transpose() * rows_of_p.row(k);
  }
  RowsMatrix correction_t(m, kStateSize);  // (K R_S - A H^T)^T
  for (int l = 0; l < m; ++l) {
    correction_t.row(l) = -covariance_.col(idx[l]).transpose();
    for (int k = 0; k < m; ++k) correction_t.row(l) += r_sub(k, l) * gain_t.row(k);
  }
  for (int l = 0; l < m; ++l) {
    covariance_.noalias() += correction_t.row(l).transpose() * gain_t.row(l);
  }

  wrap_state_angles();
  return result;
}

void Ekf15::wrap_state_angles() {
  for (int i = kRoll; i <= kYaw; ++i) state_[i] = wrap_angle(state_[i]);
}

}  // namespace navtune::filter
