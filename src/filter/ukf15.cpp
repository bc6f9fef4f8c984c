#include "navtune/filter/ukf15.hpp"

#include "navtune/core/rotation.hpp"
#include "navtune/filter/process_model.hpp"

#include "filter_base.hpp"
#include "sigma_means.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace navtune::filter {
namespace {

constexpr int kN = kStateSize;

}  // namespace

UkfWeights::UkfWeights(const UkfParams& params) {
  const double n = kStateSize;
  lambda = params.alpha * params.alpha * (n + params.kappa) - n;
  scale = n + lambda;
  mean[0] = lambda / scale;
  covariance[0] = mean[0] + (1.0 - params.alpha * params.alpha + params.beta);
  for (int i = 1; i < kSigmaPoints; ++i) mean[i] = covariance[i] = 1.0 / (2.0 * scale);
}

bool sigma_points(const StateVector& x, const StateMatrix& p, double scale, SigmaPoints& points, StateMatrix& factor) {
  const Eigen::LLT<StateMatrix> llt(scale * p);
  factor = llt.matrixL();
  points.col(0) = x;
  for (int i = 0; i < kN; ++i) {
    points.col(1 + i) = x + factor.col(i);
    points.col(1 + kN + i) = x - factor.col(i);
  }
  return llt.info() == Eigen::Success;
}

Ukf15::Ukf15(const FilterBaseParams& params, const UkfParams& ukf) : params_(params), weights_(ukf) { reset(); }

void Ukf15::reset() {
  state_ = params_.initial_state;
  covariance_ = params_.initial_estimate_covariance;
  sigma_.setZero();
  uncorrected_ = true;
  cholesky_failures_ = 0;
}

void Ukf15::set_estimate(const StateVector& state, const StateMatrix& covariance) {
  state_ = state;
  covariance_ = covariance;
}

FilterSnapshot Ukf15::save_state() const {
  FilterSnapshot s;
  s.state = state_;
  s.covariance = covariance_;
  s.sigma_points = sigma_;
  s.uncorrected = uncorrected_;
  s.failed_factorizations = cholesky_failures_;
  return s;
}

void Ukf15::restore_state(const FilterSnapshot& snapshot) {
  state_ = snapshot.state;
  covariance_ = snapshot.covariance;
  sigma_ = snapshot.sigma_points;
  uncorrected_ = snapshot.uncorrected;
  cholesky_failures_ = snapshot.failed_factorizations;
}

void Ukf15::initialize(const Measurement& measurement, Tape* tape) {
  // FilterBase's initialisation; the sigma points and their flag are left as they are.
  initialize_from(measurement, state_, covariance_, tape);
}

void Ukf15::predict(double dt, Tape* tape) {
  if (tape) {
    double* out = tape->append(TapeEntry::Predict, 0, kUkfPredictRecord);
    *out++ = dt;
    out = std::copy_n(state_.data(), kN, out);
    std::copy_n(covariance_.data(), kN * kN, out);
  }
  StateMatrix factor;
  if (!sigma_points(state_, covariance_, weights_.scale, sigma_, factor)) ++cholesky_failures_;
  for (int i = 0; i < kSigmaPoints; ++i) sigma_.col(i) = transition(sigma_.col(i), dt);

  state_ = weighted_mean(sigma_, weights_.mean, kStateAngles);
  covariance_.setZero();
  for (int i = 0; i < kSigmaPoints; ++i) {
    StateVector d = sigma_.col(i) - state_;
    wrap_state_angles(d);
    covariance_.noalias() += weights_.covariance[i] * (d * d.transpose());
  }
  // The UKF scales the pose block of Q by the predicted mean's speed.
  add_process_noise(params_, dt, state_.segment<6>(kVx).squaredNorm(), covariance_);
  wrap_state_angles(state_);
  uncorrected_ = true;
}

CorrectionResult Ukf15::correct(const Measurement& measurement, Tape* tape) {
  CorrectionResult result;
  const bool kept = uncorrected_;
  StateMatrix factor;
  if (!kept && !sigma_points(state_, covariance_, weights_.scale, sigma_, factor)) ++cholesky_failures_;

  const int* idx = result.measured_indices.data();
  const int m = measured_entries(measurement, result.measured_indices);
  result.measured_count = m;
  const double threshold_squared = measurement.rejection_threshold * measurement.rejection_threshold;
  if (m == 0) {
    // d^2 = 0 against the gate; x and P do not change, but the kept points are used up.
    result.accepted = 0.0 < threshold_squared;
    result.innovation.resize(0);
    result.innovation_variance.resize(0);
    if (result.accepted) {
      wrap_state_angles(state_);
      uncorrected_ = false;
    }
    if (tape) tape->append(TapeEntry::Unchanged, 0, 0);
    return result;
  }

  Square r(m, m);
  Vector slope(m), z(m);
  std::array<bool, kN> angle_rows{};
  MeasuredPoints points(m, kSigmaPoints);
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) r(k, l) = measurement.covariance(idx[k], idx[l]);
    r(k, k) = repaired_variance(r(k, k), slope[k]);
    z[k] = measurement.values[idx[k]];
    angle_rows[k] = is_angle_state(idx[k]);
    points.row(k) = sigma_.row(idx[k]);
  }
  const Vector predicted = weighted_mean(points, weights_.mean, angle_rows);

  Square pzz = Square::Zero(m, m);
  Columns pxz = Columns::Zero(kN, m);
  for (int i = 0; i < kSigmaPoints; ++i) {
    Vector dz = points.col(i) - predicted;
    StateVector dx = sigma_.col(i) - state_;
    for (int k = 0; k < m; ++k) {
      if (!angle_rows[k]) continue;
      dz[k] = wrap_angle(dz[k]);
      dx[k] = wrap_angle(dx[k]);  // robot_localization wraps position k, not state idx[k]
    }
    pzz.noalias() += weights_.covariance[i] * (dz * dz.transpose());
    pxz.noalias() += weights_.covariance[i] * (dx * dz.transpose());
  }
  const Square s = pzz + r;
  const Eigen::PartialPivLU<Square> lu(s);
  const Square s_inv = lu.inverse();
  Vector nu = z - predicted;
  for (int k = 0; k < m; ++k) {
    if (angle_rows[k]) nu[k] = wrap_angle(nu[k]);
  }
  const double det = lu.determinant();
  result.innovation = nu;
  result.innovation_variance = s.diagonal();
  result.mahalanobis_squared = nu.dot(s_inv * nu);
  result.log_det_innovation_covariance = det > 0.0 ? std::log(det) : std::numeric_limits<double>::quiet_NaN();
  if (!(result.mahalanobis_squared < threshold_squared)) {
    if (tape) tape->append(TapeEntry::Unchanged, 0, 0);
    return result;
  }
  result.accepted = true;

  if (tape) {
    double* out = tape->append(TapeEntry::Correct, index_mask(idx, m), ukf_correction_record(m, !kept));
    *out++ = kept ? 1.0 : 0.0;
    out = std::copy_n(state_.data(), kN, out);
    out = std::copy_n(sigma_.data(), kN * kSigmaPoints, out);
    out = std::copy_n(z.data(), m, out);
    out = std::copy_n(r.data(), m * m, out);
    out = std::copy_n(slope.data(), m, out);
    if (!kept) std::copy_n(factor.data(), kN * kN, out);
  }
  const Columns gain = pxz * s_inv;
  state_.noalias() += gain * nu;
  covariance_.noalias() -= gain * pzz * gain.transpose();
  wrap_state_angles(state_);
  uncorrected_ = false;
  return result;
}

}  // namespace navtune::filter
