#include "navtune/filter/ekf15.hpp"

#include "navtune/core/rotation.hpp"
#include "navtune/filter/process_model.hpp"

#include "filter_base.hpp"
#include "symmetric_kernels.hpp"

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace navtune::filter {
namespace {

constexpr int kN = kStateSize;

// A correction with M measured entries: M = 1, 2, 3 fixed at compile time (the IMU, DVL, depth
// and USBL parts), Eigen::Dynamic (at most 15) otherwise. H selects the entries idx, so
//   G = P H^T (columns idx of P), L = H P (rows idx), H P H^T = L[:, idx],
// and with K = G S^-1 the Joseph form, with A = (I - K H) P = P - K L, is
//   (I - K H) P (I - K H)^T + K R_S K^T = A + C K^T,   C = K R_S - A H^T = K R_S - (G - K H P H^T),
// one pass over P (O(n^2 m)). C is zero but for rounding; it is formed from its two parts, both
// about K R_S, rather than as the equal K S - G, which cancels at the (often much larger) size of
// G and drifts from the dense formulas by ~1e-13 instead of ~1e-14.
// `symmetric`: P is exactly symmetric; on return, whether it still is.
template <int M>
void correct_entries(const Measurement& z, int m, const int* idx, StateVector& x, StateMatrix& p, bool& symmetric,
                     CorrectionResult& result, Tape* tape) {
  constexpr int kMax = M == Eigen::Dynamic ? kN : M;  // fixed sizes are their own maximum
  using Square = Eigen::Matrix<double, M, M, 0, kMax, kMax>;
  using Vector = Eigen::Matrix<double, M, 1, 0, kMax, 1>;
  // G, K and C as columns of 16 (15 padded with a zero): Eigen vectorises whole columns then, and
  // they are the rows the symmetric kernel takes.
  using Columns =
      Eigen::Map<Eigen::Matrix<double, kernels::kPaddedRow, M, 0, kernels::kPaddedRow, kMax>, Eigen::Aligned16>;
  using Rows = Eigen::Matrix<double, M, kN, Eigen::RowMajor, kMax, kN>;

  Square r(m, m);  // R_S, its diagonal repaired
  Vector slope(m);
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) r(k, l) = z.covariance(idx[k], idx[l]);
    r(k, k) = repaired_variance(r(k, k), slope[k]);
  }
  kernels::PaddedRows g_rows, gain_rows, c_rows;
  Columns g(g_rows.v[0], kernels::kPaddedRow, m), gain(gain_rows.v[0], kernels::kPaddedRow, m),
      c(c_rows.v[0], kernels::kPaddedRow, m);
  Vector nu(m);
  for (int k = 0; k < m; ++k) {
    g.col(k).template head<kN>() = p.col(idx[k]);
    g(kN, k) = 0.0;
    nu[k] = z.values[idx[k]] - x[idx[k]];
    if (is_angle_state(idx[k])) nu[k] = wrap_angle(nu[k]);
  }
  Square hph(m, m);  // P[idx, idx], read from G's columns
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j < m; ++j) hph(k, j) = g(idx[k], j);
  }
  const Square s = hph + r;

  // robot_localization forms S^-1 with MatrixXd::inverse(), a partial-pivot LU at every size. Here
  // m <= 3 takes Eigen's fixed-size closed form (cofactors) instead, equal to rounding (the
  // exactness tests against the LU reference hold it to 1e-14); larger m takes the same LU.
  Square s_inv(m, m);
  double det = 0.0;
  if constexpr (M != Eigen::Dynamic) {
    s_inv = s.inverse();
    det = s.determinant();
  } else {
    const Eigen::PartialPivLU<Square> lu(s);
    s_inv = lu.inverse();
    det = lu.determinant();
  }
  const Vector w = s_inv * nu;  // S^-1 nu
  result.innovation = nu;
  result.innovation_variance = s.diagonal();
  result.mahalanobis_squared = nu.dot(w);
  result.log_det_innovation_covariance = det > 0.0 ? std::log(det) : std::numeric_limits<double>::quiet_NaN();
  // Written so that a NaN d^2 is rejected (see the header).
  const double threshold_squared = z.rejection_threshold * z.rejection_threshold;
  if (!(result.mahalanobis_squared < threshold_squared)) {
    if (tape) tape->append(TapeEntry::Unchanged, 0, 0);
    return;
  }
  result.accepted = true;

  gain.noalias() = g.lazyProduct(s_inv);
  for (int k = 0; k < m; ++k) x += nu[k] * gain.col(k).template head<kN>();  // x += K nu, summed in k order
  for (int j = 0; j < m; ++j) {  // C = K R_S - (G - K H P H^T), each column summed in k order
    c.col(j) = g.col(j);
    for (int k = 0; k < m; ++k) c.col(j) -= hph(k, j) * gain.col(k);
    c.col(j) = -c.col(j);
    for (int k = 0; k < m; ++k) c.col(j) += r(k, j) * gain.col(k);
  }
  symmetric = symmetric && exactly_symmetric(r);
  if (symmetric) {  // then L = G^T, and the update is symmetric
    kernels::active::joseph_symmetric(m, gain_rows, c_rows, g_rows, p);
  } else {
    Rows l(m, kN);  // L = H P, the rows idx of P (not G^T when P is not exactly symmetric)
    for (int k = 0; k < m; ++k) l.row(k) = p.row(idx[k]);
    p.noalias() -= gain.template topRows<kN>().lazyProduct(l);
    p.noalias() += c.template topRows<kN>().lazyProduct(gain.template topRows<kN>().transpose());
  }
  wrap_state_angles(x);

  if (tape) {
    double* out = tape->append(TapeEntry::Correct, index_mask(idx, m), ekf_correction_record(m));
    for (int k = 0; k < m; ++k) out = std::copy_n(gain_rows.v[k], kN, out);
    out = std::copy_n(w.data(), m, out);
    out = std::copy_n(s_inv.data(), m * m, out);
    std::copy_n(slope.data(), m, out);
  }
}

}  // namespace

Ekf15::Ekf15(const FilterBaseParams& params) : params_(params) { reset(); }

void Ekf15::reset() { set_estimate(params_.initial_state, params_.initial_estimate_covariance); }

void Ekf15::set_estimate(const StateVector& state, const StateMatrix& covariance) {
  state_ = state;
  covariance_ = covariance;
  symmetric_ = exactly_symmetric(covariance_);
}

FilterSnapshot Ekf15::save_state() const {
  FilterSnapshot s;
  s.state = state_;
  s.covariance = covariance_;
  s.symmetric = symmetric_;
  return s;
}

void Ekf15::restore_state(const FilterSnapshot& snapshot) {
  state_ = snapshot.state;
  covariance_ = snapshot.covariance;
  symmetric_ = snapshot.symmetric;
}

void Ekf15::initialize(const Measurement& measurement, Tape* tape) {
  initialize_from(measurement, state_, covariance_, tape);
  symmetric_ = exactly_symmetric(covariance_);
}

void Ekf15::predict(double dt, Tape* tape) {
  if (tape) {
    double* out = tape->append(TapeEntry::Predict, 0, kEkfPredictRecord);
    *out++ = dt;
    out = std::copy_n(state_.data(), kN, out);
    std::copy_n(covariance_.data(), kN * kN, out);
  }
  const ProcessStep step = process_step(state_, dt);
  // The EKF scales the pose block of Q by the speed before the predict.
  const double speed_squared = state_.segment<6>(kVx).squaredNorm();
  if (symmetric_) {
    const double pose_rate = params_.dynamic_process_noise_covariance ? dt * speed_squared : dt;
    symmetric_ = kernels::active::propagate_symmetric(step.jacobian, params_.process_noise_covariance, pose_rate, dt,
                                                      covariance_);
  } else {
    propagate_covariance(step.jacobian, covariance_);
    add_process_noise(params_, dt, speed_squared, covariance_);
  }
  state_ = step.next_state;
}

CorrectionResult Ekf15::correct(const Measurement& measurement, Tape* tape) {
  CorrectionResult result;
  int* idx = result.measured_indices.data();
  const int m = measured_entries(measurement, result.measured_indices);
  result.measured_count = m;
  switch (m) {
    case 0:
      // Nothing to fuse: d^2 = 0 against the gate; an accepted empty update only re-wraps the
      // angles, as any accepted update does.
      result.accepted = 0.0 < measurement.rejection_threshold * measurement.rejection_threshold;
      result.innovation.resize(0);
      result.innovation_variance.resize(0);
      if (result.accepted) wrap_state_angles(state_);
      if (tape) tape->append(TapeEntry::Unchanged, 0, 0);
      break;
    case 1:
      correct_entries<1>(measurement, m, idx, state_, covariance_, symmetric_, result, tape);
      break;
    case 2:
      correct_entries<2>(measurement, m, idx, state_, covariance_, symmetric_, result, tape);
      break;
    case 3:
      correct_entries<3>(measurement, m, idx, state_, covariance_, symmetric_, result, tape);
      break;
    default:
      correct_entries<Eigen::Dynamic>(measurement, m, idx, state_, covariance_, symmetric_, result, tape);
      break;
  }
  return result;
}

}  // namespace navtune::filter
