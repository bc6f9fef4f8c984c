#include "ukf15_adjoint.hpp"

#include "navtune/core/rotation.hpp"
#include "navtune/filter/process_model.hpp"

#include "filter_base.hpp"
#include "sigma_means.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace navtune::filter {
namespace {

constexpr int kN = kStateSize;

// d/dA (A = L L^T, read as symmetric) of an objective with cotangent Lbar of the lower factor:
// sym(L^-T Phi(L^T tril(Lbar)) L^-1), Phi = lower triangle with the diagonal halved.
StateMatrix cholesky_adjoint(const StateMatrix& factor, const StateMatrix& factor_bar) {
  const auto lower = factor.triangularView<Eigen::Lower>();
  StateMatrix phi = factor.transpose() * StateMatrix(factor_bar.triangularView<Eigen::Lower>());
  phi.triangularView<Eigen::StrictlyUpper>().setZero();
  phi.diagonal() *= 0.5;
  lower.solveInPlace<Eigen::OnTheRight>(phi);             // Phi L^-1
  lower.transpose().solveInPlace<Eigen::OnTheLeft>(phi);  // L^-T Phi L^-1
  return 0.5 * (phi + phi.transpose());
}

}  // namespace

void Ukf15Adjoint::sigma_points_adjoint(const StateMatrix& factor, const StateMatrix& p, const SigmaPoints& sigma_bar) {
  state_bar_ += sigma_bar.rowwise().sum();
  StateMatrix factor_bar;
  for (int j = 0; j < kN; ++j) factor_bar.col(j) = sigma_bar.col(1 + j) - sigma_bar.col(1 + kN + j);
  const StateMatrix a_bar = cholesky_adjoint(factor, factor_bar);  // d / d (c P)
  covariance_bar_ += weights_.scale * a_bar;
  // d/dc of A = c P: <Abar, P>.
  scale_bar_ += a_bar.cwiseProduct(p).sum();
}

std::array<double, 3> Ukf15Adjoint::sigma_point_bar() const {
  const double n = kStateSize, alpha = ukf_.alpha, kappa = ukf_.kappa, c = weights_.scale;
  double rest = 0.0;  // the points 1..2n share one weight, in both sums
  for (int i = 1; i < kSigmaPoints; ++i) rest += mean_weights_bar_[i] + covariance_weights_bar_[i];
  // d/dc of Wm_0 = 1 - n / c, Wc_0 = Wm_0 + 1 - alpha^2 + beta and W_i = 1 / (2 c).
  const double c_bar =
      scale_bar_ + (mean_weights_bar_[0] + covariance_weights_bar_[0]) * n / (c * c) - rest / (2.0 * c * c);
  // c = alpha^2 (n + kappa); Wc_0 also holds -alpha^2 + beta.
  return {c_bar * 2.0 * alpha * (n + kappa) - 2.0 * alpha * covariance_weights_bar_[0], c_bar * alpha * alpha,
          covariance_weights_bar_[0]};
}

void Ukf15Adjoint::predict(const Tape& tape, const TapeRecord& record) {
  const double* data = tape.payload(record);
  const double dt = data[0];
  const Eigen::Map<const StateVector> x(data + 1);
  const Eigen::Map<const StateMatrix> p(data + 1 + kN);

  // The forward step again: fresh points, projected, their mean.
  SigmaPoints sigma, projected;
  StateMatrix factor;
  sigma_points(x, p, weights_.scale, sigma, factor);
  projected = sigma;
  transition_columns(projected, dt);
  const StateVector mean = weighted_mean(projected, weights_.mean, kStateAngles);

  // Cotangents of the projected points (those the next correction used, if it did) and of the
  // mean before wrapping (wrapping has derivative 1).
  SigmaPoints projected_bar = kept_points_bar_;
  kept_points_bar_.setZero();
  // The mean and sum Wc d d^T a correction took as its moments are this predict's x (before
  // wrapping) and P (before Q).
  StateVector mean_bar = state_bar_ + kept_mean_bar_;
  kept_mean_bar_.setZero();

  // + dt Q', the pose block scaled by the predicted mean's speed squared when dynamic.
  const double speed_squared_bar = add_process_noise_bar(dt, mean.segment<6>(kVx).squaredNorm());
  mean_bar.segment<6>(kVx) += (2.0 * speed_squared_bar) * mean.segment<6>(kVx);
  const StateMatrix g = covariance_bar_ + kept_moments_bar_;
  kept_moments_bar_.setZero();
  // P = sum Wc d d^T.
  for (int i = 0; i < kSigmaPoints; ++i) {
    StateVector d = projected.col(i) - mean;
    wrap_state_angles(d);
    const StateVector g_d = g * d;
    covariance_weights_bar_[i] += d.dot(g_d);
    const StateVector d_bar = (2.0 * weights_.covariance[i]) * g_d;
    projected_bar.col(i) += d_bar;
    mean_bar -= d_bar;
  }
  weighted_mean_adjoint(projected, weights_.mean, kStateAngles, mean_bar, projected_bar, &mean_weights_bar_);

  // Back through the projection, then the sigma points: P enters only through L.
  SigmaPoints sigma_bar = projected_bar;
  jacobian_transpose_times_columns(sigma, dt, sigma_bar);
  state_bar_.setZero();
  covariance_bar_.setZero();
  sigma_points_adjoint(factor, p, sigma_bar);
}

void Ukf15Adjoint::correct(const Tape& tape, const TapeRecord& record, const LikelihoodWeights& likelihood,
                           MeasurementMatrix& r_bar) {
  std::array<int, kN> idx;
  const int m = indices_of(record.measured, idx);
  const double* data = tape.payload(record);
  const int kind = static_cast<int>(data[0]);
  const bool kept = (kind & 1) != 0, moments = (kind & 2) != 0;
  const Eigen::Map<const StateVector> x(data + 1);
  // Moments: their mean and matrix; sums: the sigma points (and, for fresh ones, L after z, R, slopes).
  const Eigen::Map<const StateVector> mean(data + 1 + kN);
  const Eigen::Map<const StateMatrix> moment_matrix(data + 1 + 2 * kN);
  const Eigen::Map<const SigmaPoints> sigma(data + 1 + kN);
  const double* rest = data + 1 + kN + (moments ? kN + kN * kN : kN * kSigmaPoints);
  const Eigen::Map<const Vector> z(rest, m);
  const Eigen::Map<const Eigen::MatrixXd> r(rest + m, m, m);
  const double* slope = rest + m + m * m;
  const Eigen::Map<const StateMatrix> factor(slope + m);  // valid for sums over fresh points only
  const double c = likelihood.mahalanobis, c_det = likelihood.log_det;

  // The forward correction again.
  std::array<bool, kN> angle_rows{};
  for (int k = 0; k < m; ++k) angle_rows[k] = is_angle_state(idx[k]);
  Vector predicted(m);
  Square pzz(m, m);
  Columns pxz(kN, m);
  MeasuredPoints points(m, kSigmaPoints), dz(m, kSigmaPoints);
  SigmaPoints dx;
  if (moments) {
    measured_moments(mean, moment_matrix, idx.data(), m, predicted, pzz, pxz);
  } else {
    pzz.setZero();
    pxz.setZero();
    sigma_point_sums(sigma, x, idx.data(), m, weights_, angle_rows, points, predicted, dz, dx, pzz, pxz);
  }
  const Square s_inv = (pzz + Square(r)).partialPivLu().inverse();
  const Columns gain = pxz * s_inv;
  Vector nu = z - predicted;
  for (int k = 0; k < m; ++k) {
    if (angle_rows[k]) nu[k] = wrap_angle(nu[k]);
  }
  const Vector w = s_inv * nu;

  // x+ = x + K nu, P+ = P - K Pzz K^T (and the likelihood term).
  const StateVector a = state_bar_;
  const StateMatrix& g = covariance_bar_;
  const Columns g_gain = g * gain;
  const Columns gain_bar = a * nu.transpose() - 2.0 * g_gain * pzz;
  const Vector nu_bar = gain.transpose() * a + c * w;
  measurement_bar_ = nu_bar;  // nu = z - z_predicted
  Square pzz_bar = -gain.transpose() * g_gain;
  const Columns pxz_bar = gain_bar * s_inv.transpose();
  Square s_bar = -s_inv.transpose() * (pxz.transpose() * gain_bar) * s_inv.transpose();
  // As the EKF's: the likelihood's terms with one weight, then a different log-det weight's share.
  if (c != 0.0) s_bar += 0.5 * c * (s_inv - w * w.transpose());
  if (c_det != c) s_bar += 0.5 * (c_det - c) * s_inv;
  s_bar = 0.5 * (s_bar + s_bar.transpose()).eval();
  pzz_bar += s_bar;
  r_bar = s_bar;
  for (int k = 0; k < m; ++k) r_bar(k, k) *= slope[k];

  Vector predicted_bar = -nu_bar;
  if (moments) {
    // z^ = mean_S, Pzz = M_SS, Pxz = M_:S, with M symmetric: its cotangent symmetrised.
    StateMatrix m_bar = StateMatrix::Zero();
    StateVector mean_bar = StateVector::Zero();
    for (int l = 0; l < m; ++l) {
      mean_bar[idx[l]] += predicted_bar[l];
      m_bar.col(idx[l]) += pxz_bar.col(l);
      for (int k = 0; k < m; ++k) m_bar(idx[k], idx[l]) += pzz_bar(k, l);
    }
    const StateMatrix m_bar_sym = 0.5 * (m_bar + m_bar.transpose());
    if (kept) {
      kept_mean_bar_ += mean_bar;
      kept_moments_bar_ += m_bar_sym;
    } else {
      state_bar_ += mean_bar;
      covariance_bar_ += m_bar_sym;
    }
    return;
  }

  // Back through the sums over the sigma points.
  SigmaPoints sigma_bar = SigmaPoints::Zero();
  MeasuredPoints points_bar(m, kSigmaPoints);
  const Square pzz_bar_sym = pzz_bar + pzz_bar.transpose();
  for (int i = 0; i < kSigmaPoints; ++i) {
    const double wc = weights_.covariance[i];
    const StateVector pxz_bar_dz = pxz_bar * dz.col(i);
    covariance_weights_bar_[i] += dz.col(i).dot(pzz_bar * dz.col(i)) + dx.col(i).dot(pxz_bar_dz);
    const Vector dz_bar = wc * (pzz_bar_sym * dz.col(i) + pxz_bar.transpose() * dx.col(i));
    const StateVector dx_bar = wc * pxz_bar_dz;
    sigma_bar.col(i) += dx_bar;
    state_bar_ -= dx_bar;
    points_bar.col(i) = dz_bar;
    predicted_bar -= dz_bar;
  }
  weighted_mean_adjoint(points, weights_.mean, angle_rows, predicted_bar, points_bar, &mean_weights_bar_);
  for (int k = 0; k < m; ++k) sigma_bar.row(idx[k]) += points_bar.row(k);

  if (kept) {
    kept_points_bar_ += sigma_bar;
  } else {
    // The record holds L, not P: P = L L^T / c.
    const StateMatrix p = (factor * factor.transpose()) / weights_.scale;
    sigma_points_adjoint(factor, p, sigma_bar);
  }
}

}  // namespace navtune::filter
