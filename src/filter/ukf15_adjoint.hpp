#pragma once
// The adjoint of Ukf15's steps (private to the filter module; see adjoint.hpp and ukf15.hpp for
// the forward formulas). Each step is recomputed from its tape record, then taken back:
//
//   sigma points chi = x +- columns of L, L L^T = c P:  xbar += sum chibar_i;
//     Lbar_j = tril(chibar_{1+j} - chibar_{1+n+j});  Pbar += c sym(L^-T Phi(L^T Lbar) L^-1),
//     Phi = the lower triangle with its diagonal halved (Murray 2016, the Cholesky adjoint);
//   weighted mean m = sum w_i v_i:  vbar_i += w_i mbar; an angle's circular mean
//     m = atan2(S, C), S = sum w_i sin v_i, C = sum w_i cos v_i:
//     vbar_i += mbar w_i (C cos v_i + S sin v_i) / (S^2 + C^2);
//   P = sum Wc d_i d_i^T, d_i = chi_i - m:  dbar_i = 2 Wc_i Pbar d_i, chibar_i += dbar_i, mbar -= sum dbar_i;
//   the projection chi'_i = f(chi_i):  chibar_i = J(chi_i)^T chibar'_i;
//   correction: Kbar = a nu^T - 2 G+ K Pzz, nubar = K^T a (+ c w), Pzzbar = -K^T G+ K,
//     Pxzbar = Kbar S^-1, Sbar = -S^-1 Pxz^T Kbar S^-1 (+ 0.5 c (S^-1 - w w^T)), Pzzbar += Sbar,
//     Rbar = Sbar, zhatbar = -nubar, then back through the sums over the sigma points, or, where
//     the correction took the moments (z^ = mean_S, Pzz = M_SS, Pxz = M_:S), into the cotangents
//     of the mean and of sym(M): x and P for fresh points, the kept mean and sum for kept ones.
//
// A correction that used the points a predict kept hands their cotangent to that predict's
// adjoint (points kept before the first predict are constants: theirs is dropped).
#include "navtune/filter/adjoint.hpp"
#include "navtune/filter/ukf15.hpp"

namespace navtune::filter {

class Ukf15Adjoint final : public FilterAdjoint {
 public:
  Ukf15Adjoint(const FilterBaseParams& params, const UkfParams& ukf)
      : FilterAdjoint(params), ukf_(ukf), weights_(ukf) {}
  void predict(const Tape& tape, const TapeRecord& record) override;
  void correct(const Tape& tape, const TapeRecord& record, const LikelihoodWeights& likelihood,
               MeasurementMatrix& r_bar) override;
  /// Through the weights and the scale n + lambda: lambda = alpha^2 (n + kappa) - n,
  /// Wm_0 = lambda / (n + lambda), Wc_0 = Wm_0 + 1 - alpha^2 + beta, W_i = 1 / (2 (n + lambda)).
  std::array<double, 3> sigma_point_bar() const override;

 private:
  // xbar and Pbar of chi = x +- L_j, L L^T = c P, given chibar (and cbar += <Abar, P>).
  void sigma_points_adjoint(const StateMatrix& factor, const StateMatrix& p, const SigmaPoints& sigma_bar);

  UkfParams ukf_;
  UkfWeights weights_;
  SigmaPoints kept_points_bar_ = SigmaPoints::Zero();  // of the points the last predict kept
  // Of their mean and sum Wc d d^T, where a correction took those as its moments.
  StateVector kept_mean_bar_ = StateVector::Zero();
  StateMatrix kept_moments_bar_ = StateMatrix::Zero();
  // Cotangents of the weights (mean and covariance, each point) and of the scale n + lambda.
  std::array<double, kSigmaPoints> mean_weights_bar_{}, covariance_weights_bar_{};
  double scale_bar_ = 0.0;
};

}  // namespace navtune::filter
