#pragma once
// The one interface through which replay, the tuning objective and its gradient drive a filter:
// robot_localization's FilterBase seen from the node, without its clock. The schedule
// (filter/schedule.hpp) decides when to initialise, predict and correct; a filter only does the
// step it is told, and, given a Tape, records what its adjoint needs.
#include "navtune/core/state.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/measurement.hpp"
#include "navtune/filter/tape.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>

namespace navtune::filter {

using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kStateSize, 1>;

inline constexpr int kSigmaPoints = 2 * kStateSize + 1;
using SigmaPoints = Eigen::Matrix<double, kStateSize, kSigmaPoints>;

/// Everything a filter carries from one step to the next, so that a run restored from it goes on
/// bit-identically (checkpointed gradients re-run segments from these). The UKF's kept sigma
/// points belong to it: a correction after a restore may use the points a predict before it kept.
struct FilterSnapshot {
  StateVector state = StateVector::Zero();
  StateMatrix covariance = StateMatrix::Zero();
  bool symmetric = true;                           // the EKF's: P is exactly symmetric
  SigmaPoints sigma_points = SigmaPoints::Zero();  // the UKF's kept points
  StateVector kept_mean = StateVector::Zero();     // the UKF's: their mean and moments
  StateMatrix kept_covariance = StateMatrix::Zero();
  bool kept_moments_exact = false;
  bool uncorrected = true;  // the UKF's: no correction accepted since the last predict
  std::size_t failed_factorizations = 0;
};

/// What one correction did, for traces, consistency statistics and likelihood objectives.
struct CorrectionResult {
  bool accepted = false;                       ///< passed the gate and was fused
  double mahalanobis_squared = 0.0;            ///< d^2 = nu^T S^-1 nu (the NIS)
  double log_det_innovation_covariance = 0.0;  ///< log det S (NaN when det S <= 0)
  int measured_count = 0;                      ///< m, the number of finite measured entries
  /// The measured state indices, in increasing order; the first measured_count are valid.
  std::array<int, kStateSize> measured_indices{};
  MeasurementVector innovation;           ///< nu (size m), angle entries wrapped
  MeasurementVector innovation_variance;  ///< diag(S) (size m)
};

class StateFilter {
 public:
  virtual ~StateFilter() = default;

  /// Back to the initial state and covariance, as constructed.
  virtual void reset() = 0;
  /// FilterBase's first measurement: x_i = z_i and P_ij = R_ij for the measured (masked and
  /// finite) i, j, copied as they are; no update.
  virtual void initialize(const Measurement& measurement, Tape* tape = nullptr) = 0;
  /// One prediction over dt (dt >= 0).
  virtual void predict(double dt, Tape* tape = nullptr) = 0;
  /// One correction at the current state.
  virtual CorrectionResult correct(const Measurement& measurement, Tape* tape = nullptr) = 0;
  /// The filter's whole step-to-step state, and back to it.
  virtual FilterSnapshot save_state() const = 0;
  virtual void restore_state(const FilterSnapshot& snapshot) = 0;
  /// Replaces the whole estimate (tests and set_pose-like callers).
  virtual void set_estimate(const StateVector& state, const StateMatrix& covariance) = 0;

  virtual const StateVector& state() const = 0;
  virtual const StateMatrix& covariance() const = 0;
  /// Factorisations that failed since construction (the UKF's Cholesky of a P that is not
  /// numerically positive definite; robot_localization goes on with the partial factor).
  virtual std::size_t failed_factorizations() const { return 0; }
};

/// The filter a configuration asks for (its type, FilterBase parameters and UKF parameters).
std::unique_ptr<StateFilter> make_filter(const FilterConfig& config);

/// Bit mask of measured state indices, as tape records keep it, and back.
std::uint16_t index_mask(const int* indices, int count);
int indices_of(std::uint16_t mask, std::array<int, kStateSize>& indices);

}  // namespace navtune::filter
