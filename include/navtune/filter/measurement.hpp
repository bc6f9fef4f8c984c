#pragma once
// A measurement in state coordinates, the only input the EKF core understands (robot_localization
// prepares every sensor message into this form before fusing it). The measurement model is a
// selection of state entries: h(x) = x[measured indices].
#include "navtune/core/state.hpp"

#include <array>
#include <limits>
#include <string>

namespace navtune::filter {

/// Which of the 15 states a measurement observes (robot_localization's update vector).
using StateMask = std::array<bool, kStateSize>;

/// Default Mahalanobis threshold: no gating (robot_localization's default is DBL_MAX).
inline constexpr double kNoRejection = std::numeric_limits<double>::infinity();

struct Measurement {
  double time = 0.0;                         ///< stamp, s
  StateMask mask{};                          ///< entries this measurement observes
  StateVector values = StateVector::Zero();  ///< z in state units; unmasked entries unused
  /// R in state coordinates (variances, state units squared). Only the masked block is read,
  /// off-diagonal entries included.
  StateMatrix covariance = StateMatrix::Zero();
  /// Mahalanobis gate in "sigmas": the update is fused iff d^2 < threshold^2, whatever the number
  /// of measured entries.
  double rejection_threshold = kNoRejection;
  int source_id = -1;       ///< caller-defined input index, for traces
  std::string source_name;  ///< caller-defined input name, for traces

  /// Marks `index` as measured with the given value and variance (diagonal of R).
  Measurement& set(int index, double value, double variance) {
    mask[index] = true;
    values[index] = value;
    covariance(index, index) = variance;
    return *this;
  }
};

}  // namespace navtune::filter
