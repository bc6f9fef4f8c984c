#include "navtune/filter/ukf15.hpp"

#include "navtune/core/rotation.hpp"
#include "navtune/filter/process_model.hpp"

#include "filter_base.hpp"
#include "sigma_means.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <utility>

namespace navtune::filter {
namespace {

constexpr int kN = kStateSize;

// A deviation of a sigma point below this size is left alone by every wrap robot_localization
// applies to one (|v| < pi), so its sums reduce to the moments they estimate.
constexpr double kUnwrapped = 3.0;

// Column K of the lower Cholesky factor, in place, given columns 0..K-1; false where Eigen::LLT
// (robot_localization's) fails: x = a_KK - |L_K,0:K|^2 <= 0 (a NaN goes on, as there).
template <int K>
bool cholesky_column(StateMatrix& a) {
  constexpr int below = kN - K;  // rows K..n-1
  Eigen::Matrix<double, below, 1> column = a.col(K).template tail<below>();
  for (int j = 0; j < K; ++j) column.noalias() -= a(K, j) * a.col(j).template tail<below>();
  const double x = column[0];
  if (x <= 0.0) return false;
  const double root = std::sqrt(x);
  a(K, K) = root;
  if constexpr (below > 1) a.col(K).template tail<below - 1>() = column.template tail<below - 1>() / root;
  return true;
}

// The lower Cholesky factor of a in place, upper triangle zeroed; whether it succeeded. Eigen::LLT's
// algorithm (left-looking, column by column) on fixed-size columns, so equal to it up to the order
// of the sums; where it fails, columns from the failing one on keep a's entries, as Eigen leaves
// them.
template <int... K>
bool cholesky_columns(StateMatrix& a, std::integer_sequence<int, K...>) {
  return (cholesky_column<K>(a) && ...);
}

bool cholesky_in_place(StateMatrix& a) {
  const bool ok = cholesky_columns(a, std::make_integer_sequence<int, kN>{});
  a.triangularView<Eigen::StrictlyUpper>().setZero();
  return ok;
}

// sum_i d_i d_i^T over the points 1..2n (one shared weight), on the lower triangle and mirrored,
// so exactly symmetric. Column B accumulates rows from B rounded down to even, in 16-row padded
// columns, so that each sum runs on whole packets.
using PaddedSpread = Eigen::Matrix<double, 16, kSigmaPoints - 1>;

template <int B>
void spread_column(const PaddedSpread& d, StateMatrix& out) {
  constexpr int start = B & ~1, length = 16 - start;
  Eigen::Matrix<double, length, 1> sum = Eigen::Matrix<double, length, 1>::Zero();
  for (int i = 0; i < kSigmaPoints - 1; ++i) sum.noalias() += d(B, i) * d.col(i).template segment<length>(start);
  out.col(B).template segment<kN - B>(B) = sum.template segment<kN - B>(B - start);
}

template <int... B>
StateMatrix spread_products(const PaddedSpread& d, std::integer_sequence<int, B...>) {
  StateMatrix out;
  (spread_column<B>(d, out), ...);
  out.triangularView<Eigen::StrictlyUpper>() = out.transpose();
  return out;
}

void fill_sigma_points(const StateVector& x, const StateMatrix& factor, SigmaPoints& points) {
  points.col(0) = x;
  for (int i = 0; i < kN; ++i) {
    points.col(1 + i) = x + factor.col(i);
    points.col(1 + kN + i) = x - factor.col(i);
  }
}

// Whether the sums over fresh points x +- L_j reduce to P's own blocks: every |L_kj| <=
// sqrt(c P_kk) stays below kUnwrapped, and each measured angle's circular mean keeps a positive
// resultant, sum_i W_i cos(L_ki) >= 1 - P_kk / 2 (from 1 - cos u <= u^2 / 2), so that it is x_k.
// A NaN fails every comparison.
bool fresh_points_reduce(const StateMatrix& p, double scale, const int* idx, int m) {
  for (int i = 0; i < kN; ++i)
    if (!(scale * p(i, i) < kUnwrapped * kUnwrapped)) return false;
  for (int k = 0; k < m; ++k)
    if (is_angle_state(idx[k]) && !(p(idx[k], idx[k]) < 1.5)) return false;
  return true;
}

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
  factor = scale * p;
  const bool ok = cholesky_in_place(factor);
  fill_sigma_points(x, factor, points);
  return ok;
}

Ukf15::Ukf15(const FilterBaseParams& params, const UkfParams& ukf) : params_(params), weights_(ukf) { reset(); }

void Ukf15::reset() {
  state_ = params_.initial_state;
  covariance_ = params_.initial_estimate_covariance;
  sigma_.setZero();
  kept_mean_.setZero();
  kept_covariance_.setZero();
  kept_moments_exact_ = false;
  uncorrected_ = true;
  cholesky_failures_ = 0;
}

void Ukf15::set_estimate(const StateVector& state, const StateMatrix& covariance) {
  state_ = state;
  covariance_ = covariance;
  kept_moments_exact_ = false;  // the kept points' deviations are now taken from another mean
}

FilterSnapshot Ukf15::save_state() const {
  FilterSnapshot s;
  s.state = state_;
  s.covariance = covariance_;
  s.sigma_points = sigma_;
  s.kept_mean = kept_mean_;
  s.kept_covariance = kept_covariance_;
  s.kept_moments_exact = kept_moments_exact_;
  s.uncorrected = uncorrected_;
  s.failed_factorizations = cholesky_failures_;
  return s;
}

void Ukf15::restore_state(const FilterSnapshot& snapshot) {
  state_ = snapshot.state;
  covariance_ = snapshot.covariance;
  sigma_ = snapshot.sigma_points;
  kept_mean_ = snapshot.kept_mean;
  kept_covariance_ = snapshot.kept_covariance;
  kept_moments_exact_ = snapshot.kept_moments_exact;
  uncorrected_ = snapshot.uncorrected;
  cholesky_failures_ = snapshot.failed_factorizations;
}

void Ukf15::initialize(const Measurement& measurement, Tape* tape) {
  // FilterBase's initialisation; the sigma points and their flag are left as they are.
  initialize_from(measurement, state_, covariance_, tape);
  kept_moments_exact_ = false;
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
  transition_columns(sigma_, dt);

  kept_mean_ = weighted_mean(sigma_, weights_.mean, kStateAngles);
  SigmaPoints d = sigma_.colwise() - kept_mean_;
  kept_moments_exact_ = (d.array().abs() < kUnwrapped).all();
  for (int a = kRoll; a <= kYaw; ++a)
    for (int i = 0; i < kSigmaPoints; ++i) d(a, i) = wrap_angle(d(a, i));
  // sum_i Wc_i d_i d_i^T: the points 1..2n share one weight, so one product of them, exactly
  // symmetric, and the centre's term.
  PaddedSpread spread;
  spread.topRows<kN>() = d.rightCols<kSigmaPoints - 1>();
  spread.row(kN).setZero();
  kept_covariance_ = spread_products(spread, std::make_integer_sequence<int, kN>{});
  kept_covariance_ *= weights_.covariance[1];
  kept_covariance_.noalias() += weights_.covariance[0] * (d.col(0) * d.col(0).transpose());

  state_ = kept_mean_;
  covariance_ = kept_covariance_;
  // The UKF scales the pose block of Q by the predicted mean's speed.
  add_process_noise(params_, dt, state_.segment<6>(kVx).squaredNorm(), covariance_);
  wrap_state_angles(state_);
  uncorrected_ = true;
}

CorrectionResult Ukf15::correct(const Measurement& measurement, Tape* tape) {
  CorrectionResult result;
  const bool kept = uncorrected_;
  StateMatrix factor;
  bool factored = true;
  if (!kept) {
    factor = weights_.scale * covariance_;
    factored = cholesky_in_place(factor);
    if (!factored) ++cholesky_failures_;
  }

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

  // Sized at compile time for the common m (a depth, a USBL fix, an IMU or DVL triple).
  switch (m) {
    case 1:
      return fuse<1>(measurement, tape, result, kept, factor, factored);
    case 2:
      return fuse<2>(measurement, tape, result, kept, factor, factored);
    case 3:
      return fuse<3>(measurement, tape, result, kept, factor, factored);
    default:
      return fuse<Eigen::Dynamic>(measurement, tape, result, kept, factor, factored);
  }
}

template <int M>
CorrectionResult Ukf15::fuse(const Measurement& measurement, Tape* tape, CorrectionResult result, bool kept,
                             const StateMatrix& factor, bool factored) {
  constexpr int kMax = M == Eigen::Dynamic ? kN : M;
  using SquareM = Eigen::Matrix<double, M, M, 0, kMax, kMax>;
  using VectorM = Eigen::Matrix<double, M, 1, 0, kMax, 1>;
  using ColumnsM = Eigen::Matrix<double, kN, M, 0, kN, kMax>;
  using PointsM =
      Eigen::Matrix<double, M, kSigmaPoints, M == 1 ? Eigen::RowMajor : Eigen::ColMajor, kMax, kSigmaPoints>;
  const int m = result.measured_count;
  const int* idx = result.measured_indices.data();
  const double threshold_squared = measurement.rejection_threshold * measurement.rejection_threshold;
  SquareM r, pzz;
  VectorM slope, z, predicted;
  ColumnsM pxz;
  // Zeros, not resize: every entry is written below, but GCC cannot see it for fixed sizes.
  r.setZero(m, m);
  slope.setZero(m);
  z.setZero(m);
  pzz.setZero(m, m);
  predicted.setZero(m);
  pxz.setZero(kN, m);
  std::array<bool, kN> angle_rows{};
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) r(k, l) = measurement.covariance(idx[k], idx[l]);
    r(k, k) = repaired_variance(r(k, k), slope[k]);
    z[k] = measurement.values[idx[k]];
    angle_rows[k] = is_angle_state(idx[k]);
  }

  // z^, Pzz and Pxz. Where no wrap can act, robot_localization's sums over the points are the
  // moments they were drawn from (to rounding; docs/filter.md derives it): the kept
  // points' mean and sum_i Wc d d^T from the predict, or fresh points' x and P. Otherwise (points
  // across +-pi, a failed factorisation) the sums themselves.
  const bool reduces =
      kept ? kept_moments_exact_ : factored && fresh_points_reduce(covariance_, weights_.scale, idx, m);
  if (!kept && !reduces) fill_sigma_points(state_, factor, sigma_);
  if (reduces) {
    measured_moments(kept ? kept_mean_ : state_, kept ? kept_covariance_ : covariance_, idx, m, predicted, pzz, pxz);
  } else {
    PointsM points, dz;
    points.resize(m, kSigmaPoints);
    dz.resize(m, kSigmaPoints);
    SigmaPoints dx;
    sigma_point_sums(sigma_, state_, idx, m, weights_, angle_rows, points, predicted, dz, dx, pzz, pxz);
  }

  const SquareM s = pzz + r;
  const Eigen::PartialPivLU<SquareM> lu(s);
  const SquareM s_inv = lu.inverse();
  VectorM nu = z - predicted;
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
    double* out = tape->append(TapeEntry::Correct, index_mask(idx, m), ukf_correction_record(m, !kept, reduces));
    *out++ = ukf_correction_kind(kept, reduces);
    out = std::copy_n(state_.data(), kN, out);
    if (reduces) {
      out = std::copy_n((kept ? kept_mean_ : state_).data(), kN, out);
      out = std::copy_n((kept ? kept_covariance_ : covariance_).data(), kN * kN, out);
    } else {
      out = std::copy_n(sigma_.data(), kN * kSigmaPoints, out);
    }
    out = std::copy_n(z.data(), m, out);
    out = std::copy_n(r.data(), m * m, out);
    out = std::copy_n(slope.data(), m, out);
    if (!kept && !reduces) std::copy_n(factor.data(), kN * kN, out);
  }
  // K = Pxz S^-1, x += K nu, P -= (K Pzz) K^T, column by column on fixed-size 15-vectors (the
  // blocked kernels cost more than they save at m <= 15).
  ColumnsM gain;
  gain.resize(kN, m);
  for (int l = 0; l < m; ++l) {
    StateVector g = StateVector::Zero();
    for (int k = 0; k < m; ++k) g.noalias() += s_inv(k, l) * pxz.col(k);
    gain.col(l) = g;
  }
  for (int l = 0; l < m; ++l) {
    StateVector g = StateVector::Zero();
    for (int k = 0; k < m; ++k) g.noalias() += pzz(k, l) * gain.col(k);
    state_.noalias() += nu[l] * gain.col(l);
    covariance_.noalias() -= g * gain.col(l).transpose();
  }
  wrap_state_angles(state_);
  uncorrected_ = false;
  return result;
}

}  // namespace navtune::filter
