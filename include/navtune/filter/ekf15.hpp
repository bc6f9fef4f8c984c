#pragma once
// The 15-state EKF of robot_localization (FilterBase + Ekf), restated:
//
//   process(z):  first measurement: x_i = z_i, P_ij = R_ij for the measured i, j; no update.
//                later:  dt = t - t_last; dt > 0: predict(dt), then correct; dt <= 0: correct
//                        only (no retrodiction); t_last = t iff dt >= 0.
//   predict(dt): x = f(x, dt), P = J P J^T + dt Q'   (Q is a rate; see process_model.hpp)
//   correct(z):  H selects the finite measured entries; R_S = R[S, S] with its diagonal made
//                |.| and floored at 1e-9; S = H P H^T + R_S; nu = z_S - x_S (angles wrapped);
//                fused iff d^2 = nu^T S^-1 nu < threshold^2; then x += K nu with
//                K = P H^T S^-1 and P = (I - K H) P (I - K H)^T + K R_S K^T (Joseph form, not
//                re-symmetrised), angles wrapped.
//
// Two deliberate differences from robot_localization, both only for broken input: non-finite
// measured values are skipped when initialising too (robot_localization would copy a NaN into
// the state), and a NaN d^2 (NaN in P or R) rejects the update instead of fusing it.
//
// Everything is fixed-size: predict, correct and process never allocate.
#include "navtune/core/state.hpp"
#include "navtune/filter/measurement.hpp"

#include <Eigen/Core>

#include <array>

namespace navtune::filter {

/// robot_localization's FilterBase default Q (per-second variance rates).
StateMatrix default_process_noise_covariance();

struct Ekf15Params {
  /// Q, added as dt * Q at every predict (a rate, not a per-step variance).
  StateMatrix process_noise_covariance = default_process_noise_covariance();
  /// P before the first measurement; only the measured block is replaced by it.
  StateMatrix initial_estimate_covariance = 1e-9 * StateMatrix::Identity();
  StateVector initial_state = StateVector::Zero();
  /// Scale the pose block (x..yaw) of Q by s^2, s = |(vx, vy, vz, vroll, vpitch, vyaw)| of the
  /// pre-predict state; the other blocks of Q are used unchanged.
  bool dynamic_process_noise_covariance = false;
};

using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kStateSize, 1>;

/// What one correction did, for traces and consistency statistics.
struct CorrectionResult {
  bool accepted = false;             ///< passed the gate and was fused
  double mahalanobis_squared = 0.0;  ///< d^2 = nu^T S^-1 nu (the NIS)
  int measured_count = 0;            ///< m, the number of finite measured entries
  /// The measured state indices, in increasing order; the first measured_count are valid.
  std::array<int, kStateSize> measured_indices{};
  MeasurementVector innovation;           ///< nu (size m), angle entries wrapped
  MeasurementVector innovation_variance;  ///< diag(S) (size m)
};

struct ProcessResult {
  bool initialized_filter = false;  ///< this measurement initialised the filter; nothing fused
  bool predicted = false;           ///< a prediction over dt > 0 ran before the correction
  double dt = 0.0;                  ///< measurement time - previous t_last (0 when initialising)
  CorrectionResult correction;      ///< meaningful only when !initialized_filter
};

class Ekf15 {
 public:
  explicit Ekf15(const Ekf15Params& params = {});

  /// Back to the initial state and covariance, not initialised.
  void reset();
  /// Sets the whole estimate and marks the filter initialised at `time` (like set_pose).
  void initialize(const StateVector& state, const StateMatrix& covariance, double time);

  /// robot_localization's processMeasurement (see the file comment).
  ProcessResult process(const Measurement& measurement);
  /// The timer path: if initialised and time > last_time(), predicts to `time` and makes it the
  /// last time. Returns whether a prediction ran.
  bool predict_to(double time);

  /// One prediction over dt; leaves last_time() unchanged (process() and predict_to() set it).
  void predict(double dt);
  /// One correction at the current state, without prediction or time bookkeeping.
  CorrectionResult correct(const Measurement& measurement);

  const StateVector& state() const { return state_; }
  const StateMatrix& covariance() const { return covariance_; }
  double last_time() const { return last_time_; }
  bool initialized() const { return initialized_; }
  const Ekf15Params& params() const { return params_; }

 private:
  void initialize_from(const Measurement& measurement);
  void wrap_state_angles();

  Ekf15Params params_;
  StateVector state_;
  StateMatrix covariance_;
  double last_time_ = 0.0;
  bool initialized_ = false;
};

}  // namespace navtune::filter
