#pragma once
// What robot_localization's FilterBase does the same way for the EKF and the UKF (private to the
// filter module): which entries a measurement fuses, the repair of R's diagonal, dt Q', and the
// first measurement's initialisation.
#include "navtune/filter/state_filter.hpp"

namespace navtune::filter {

/// The masked entries with a finite value, increasing; returns their number (robot_localization
/// drops NaN/Inf entries one by one).
int measured_entries(const Measurement& measurement, std::array<int, kStateSize>& indices);

/// R's diagonal as the filters use it: |v|, raised to 1e-9 so that S stays invertible where P is
/// also (near) zero. slope = d result / d v (-1, 1, or 0 where the floor holds).
double repaired_variance(double variance, double& slope);

/// p += dt Q', Q' = Q with its pose block (x..yaw) scaled by speed_squared when
/// dynamic_process_noise_covariance is set.
void add_process_noise(const FilterBaseParams& params, double dt, double speed_squared, StateMatrix& p);

/// m == m^T exactly (false with a NaN off the diagonal).
template <class Matrix>
bool exactly_symmetric(const Matrix& m) {
  for (int j = 1; j < m.cols(); ++j) {
    for (int i = 0; i < j; ++i) {
      if (!(m(i, j) == m(j, i))) return false;
    }
  }
  return true;
}

/// Copies the upper triangle onto the lower one.
inline void mirror_upper_triangle(StateMatrix& p) {
  for (int j = 0; j < kStateSize; ++j) {
    for (int i = j + 1; i < kStateSize; ++i) p(i, j) = p(j, i);
  }
}

/// Wraps roll, pitch and yaw to (-pi, pi] (FilterBase::wrapStateAngles).
void wrap_state_angles(StateVector& x);

/// FilterBase's first measurement: the measured values and their block of R, copied as they are
/// (no repair, no wrapping); every other entry keeps its value.
void initialize_from(const Measurement& measurement, StateVector& x, StateMatrix& p, Tape* tape);

}  // namespace navtune::filter
