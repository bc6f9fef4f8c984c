#pragma once
// The 15-state EKF of robot_localization (Ekf::predict, Ekf::correct), restated:
//
//   initialize(z): x_i = z_i, P_ij = R_ij for the measured i, j (masked and finite); no update.
//   predict(dt):   x = f(x, dt), P = J P J^T + dt Q'   (Q is a rate; see process_model.hpp)
//   correct(z):    H selects the finite measured entries S; R_S = R[S, S] with its diagonal made
//                  |.| and floored at 1e-9; S = H P H^T + R_S (inverted in closed form for
//                  m <= 3, as Eigen's inverse() does, by LU otherwise); nu = z_S - x_S (angles
//                  wrapped); fused iff d^2 = nu^T S^-1 nu < threshold^2; then x += K nu with
//                  K = P H^T S^-1 and P = (I - K H) P (I - K H)^T + K R_S K^T (Joseph form, not
//                  re-symmetrised), angles wrapped.
//
// Two deliberate differences from robot_localization, both only for broken input: non-finite
// measured values are skipped when initialising too (robot_localization would copy a NaN into
// the state), and a NaN d^2 (NaN in P or R) rejects the update instead of fusing it.
//
// H is a selection and J the identity plus a few 3 x 3 blocks, so a predict costs O(n^2) and a
// correction O(n^2 m); everything is fixed-size and nothing allocates. While P is exactly
// symmetric (P0, Q and every R_S exactly symmetric, as they normally are) only one triangle of
// each update is computed and mirrored, which halves the work and keeps P exactly symmetric; that
// differs from robot_localization's full arithmetic (never re-symmetrised) only by rounding. An
// asymmetric input gets every entry computed, so its asymmetry propagates as the formulas say.
//
// Tape records (filter/adjoint.hpp reads them): Predict: dt, x and P before it (1 + 15 + 225
// doubles); Correct: K (15 x m, column-major), w = S^-1 nu (m), S^-1 (m x m), d R_S,kk / d R_kk
// (m: the repair's slope, -1, 0 or 1); Initialize and Unchanged: nothing.
#include "navtune/filter/state_filter.hpp"

namespace navtune::filter {

class Ekf15 final : public StateFilter {
 public:
  explicit Ekf15(const FilterBaseParams& params = {});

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

 private:
  FilterBaseParams params_;
  StateVector state_;
  StateMatrix covariance_;
  bool symmetric_ = true;  // P is exactly symmetric (then only one triangle of each update is computed)
};

/// Doubles of an Ekf15 tape record.
inline constexpr std::size_t kEkfPredictRecord = 1 + kStateSize + kStateSize * kStateSize;
constexpr std::size_t ekf_correction_record(int m) {
  return static_cast<std::size_t>(m) * (kStateSize + 2) + static_cast<std::size_t>(m * m);
}

}  // namespace navtune::filter
