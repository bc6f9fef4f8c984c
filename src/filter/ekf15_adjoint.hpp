#pragma once
// The adjoint of Ekf15's steps (private to the filter module; see adjoint.hpp).
//
// Predict (x+ = f(x), P+ = J(x) P J(x)^T + dt Q', J = df/dx):
//   Qbar += dt G+ (the pose block: dt |v|^2 G+ with the dynamic Q, which also adds
//   2 dt <Q_pose, G+_pose> v to vbar)
//   xbar = J^T xbar+ + d/dx <2 G+ J P, J(x)>   (the second term: J depends on x)
//   G = J^T G+ J
// Correction (accepted; S = H P H^T + R_S, K = P H^T S^-1, nu = z - H x, w = S^-1 nu,
// x+ = x + K nu, P+ = (I-KH) P (I-KH)^T + K R_S K^T):
//   Joseph form: dP+ = B dP B^T + K dR_S K^T + (terms in dK with factor K S - P H^T = 0), B = I-KH:
//     G = B^T G+ B = G+ - M H - H^T M^T + H^T K^T M H,  M = G+ K;   Rbar = K^T M
//   x+ = x + K nu:  a = K^T xbar+, nubar = a, xbar = xbar+ - H^T nubar,
//   K = P H^T S^-1: Pbar[:, S] += xbar+ w^T,  Sbar = -a w^T
//   log-likelihood term c 0.5 (log det S + nu^T S^-1 nu): Sbar += 0.5 c (S^-1 - w w^T), nubar += c w
//   S = H P H^T + R_S:  G_SS += sym(Sbar),  Rbar += Sbar; the repair's slope on Rbar's diagonal.
#include "navtune/filter/adjoint.hpp"

namespace navtune::filter {

class Ekf15Adjoint final : public FilterAdjoint {
 public:
  explicit Ekf15Adjoint(const FilterBaseParams& params) : FilterAdjoint(params) {}
  void predict(const Tape& tape, const TapeRecord& record) override;
  void correct(const Tape& tape, const TapeRecord& record, const LikelihoodWeights& likelihood,
               MeasurementMatrix& r_bar) override;
};

}  // namespace navtune::filter
