#pragma once
// The 15-state UKF of robot_localization (Ukf::predict, Ukf::correct), restated with its quirks
// (docs/filter.md lists them; robot_localization's noetic ukf.cpp is the reference):
//
//   weights:  lambda = alpha^2 (n + kappa) - n;  Wm_0 = lambda / (n + lambda);
//             Wc_0 = Wm_0 + 1 - alpha^2 + beta;  Wm_i = Wc_i = 1 / (2 (n + lambda)), n = 15.
//   sigma points: L = lower Cholesky factor of (n + lambda) P (Eigen's LLT, success not checked,
//             as robot_localization does); chi_0 = x, chi_i = x + L_i, chi_{i+n} = x - L_i.
//   predict(dt): fresh sigma points, each moved by the EKF's kinematic model without wrapping;
//             x = sum Wm chi (angles: atan2 of the weighted sin and cos sums);
//             P = sum Wc d d^T, d = chi - x (angle entries wrapped), + dt Q' (the dynamic Q uses
//             the predicted mean's speed); the moved points are kept.
//   correct(z): the kept points when no correction was accepted since the last predict (so the
//             first correction after a predict ignores that step's dt Q), fresh ones otherwise;
//             Z = chi[S]; z^ = sum Wm Z (angle rows by atan2 means); dz = Z - z^ (angle rows
//             wrapped), dx = chi - x wrapped at the positions k < m whose state S_k is an angle
//             (robot_localization wraps the subset index on the 15-vector); Pzz = sum Wc dz dz^T,
//             Pxz = sum Wc dx dz^T; S = Pzz + R_S (R's diagonal repaired as in the EKF), K = Pxz S^-1;
//             nu = z_S - z^ (angles wrapped); fused iff d^2 = nu^T S^-1 nu < threshold^2:
//             x += K nu, P -= K Pzz K^T (Pzz, not S), angles wrapped.
//   Before the first predict the kept points are all zero, so corrections then have K = 0.
//
// As in the EKF, a NaN d^2 rejects the update (robot_localization would fuse it). A Cholesky
// factorisation that fails (P not numerically positive definite) is used as Eigen leaves it, as
// robot_localization does, and counted (failed_factorizations()).
//
// Where no wrap can act on a deviation (every one below 3 in size) and each measured angle's
// circular mean has a positive resultant, z^, Pzz and Pxz are, in exact arithmetic, the moments
// the points carry: x and P's blocks for fresh points, the predict's mean and sum Wc d d^T (before
// Q) for the kept ones. The correction takes those (docs/filter.md), the sums otherwise.
//
// Tape records (filter/adjoint.hpp): Predict: dt, x and P before it; Correct: its kind
// (ukf_correction_kind: kept or fresh points, moments or sums), x, then for moments their mean
// and matrix, for sums the 31 sigma points; z_S, R_S, the repair's slopes and, for sums over
// fresh points, L.
#include "navtune/filter/state_filter.hpp"

#include <array>

namespace navtune::filter {

/// The UKF's weights and sigma-point scale for given alpha, kappa, beta.
struct UkfWeights {
  explicit UkfWeights(const UkfParams& params);
  double lambda;
  double scale;  // n + lambda
  std::array<double, kSigmaPoints> mean;
  std::array<double, kSigmaPoints> covariance;
};

/// chi = x +- columns of the lower Cholesky factor of scale * P (into `points`); returns the
/// factor and whether the factorisation succeeded.
bool sigma_points(const StateVector& x, const StateMatrix& p, double scale, SigmaPoints& points, StateMatrix& factor);

class Ukf15 final : public StateFilter {
 public:
  explicit Ukf15(const FilterBaseParams& params = {}, const UkfParams& ukf = {});

  void reset() override;
  void initialize(const Measurement& measurement, Tape* tape = nullptr) override;
  void predict(double dt, Tape* tape = nullptr) override;
  CorrectionResult correct(const Measurement& measurement, Tape* tape = nullptr) override;
  void set_estimate(const StateVector& state, const StateMatrix& covariance) override;
  FilterSnapshot save_state() const override;
  void restore_state(const FilterSnapshot& snapshot) override;

  const StateVector& state() const override { return state_; }
  const StateMatrix& covariance() const override { return covariance_; }
  const FilterBaseParams& params() const { return params_; }
  const UkfWeights& weights() const { return weights_; }
  /// The sigma points the next correction would use if no correction is accepted before it.
  const SigmaPoints& kept_sigma_points() const { return sigma_; }
  bool uses_kept_sigma_points() const { return uncorrected_; }
  std::size_t failed_factorizations() const override { return cholesky_failures_; }

 private:
  // correct() past the gathering of the measured entries, for m known at compile time (or not).
  template <int M>
  CorrectionResult fuse(const Measurement& measurement, Tape* tape, CorrectionResult result, bool kept,
                        const StateMatrix& factor, bool factored);

  FilterBaseParams params_;
  UkfWeights weights_;
  StateVector state_;
  StateMatrix covariance_;
  SigmaPoints sigma_;
  // The kept points' weighted mean and sum Wc d d^T (the predict's x and P before wrapping and Q),
  // and whether every deviation of a kept point from that mean is too small for a wrap to act.
  StateVector kept_mean_;
  StateMatrix kept_covariance_;
  bool kept_moments_exact_ = false;
  bool uncorrected_ = true;
  std::size_t cholesky_failures_ = 0;
};

/// Doubles of a Ukf15 tape record.
inline constexpr std::size_t kUkfPredictRecord = 1 + kStateSize + kStateSize * kStateSize;
constexpr std::size_t ukf_correction_record(int m, bool fresh_points, bool moments = false) {
  const std::size_t measured = static_cast<std::size_t>(m) * (2 + m);
  if (moments) return 1 + 2 * kStateSize + kStateSize * kStateSize + measured;
  return 1 + kStateSize + kStateSize * kSigmaPoints + measured + (fresh_points ? kStateSize * kStateSize : 0);
}
/// The first double of a correction record: 1 for the kept points (0 fresh), plus 2 where the
/// moments stood in for the sums.
constexpr double ukf_correction_kind(bool kept, bool moments) { return (kept ? 1.0 : 0.0) + (moments ? 2.0 : 0.0); }

}  // namespace navtune::filter
