#pragma once
// The continuous parameters of a filter configuration that tuning varies: the diagonals of Q and
// P0, one multiplier per measurement part on that part's R, and the UKF's sigma-point parameters.
// Plain data, no optimiser types.
#include "navtune/core/state.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/measurement_stream.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace navtune::tuning {

struct FilterParameters {
  StateVector process_noise_diagonal = StateVector::Zero();       ///< diag of Q (a rate, per s)
  StateVector initial_covariance_diagonal = StateVector::Zero();  ///< diag of P0
  /// One per MeasurementStream part: R_part = scale * diag(part.variance).
  std::vector<double> measurement_scale;
  /// The UKF's alpha, kappa, beta (ukf_localization_node's names); the EKF does not use them.
  std::array<double, 3> sigma_points = {0.001, 0.0, 2.0};
};

inline constexpr std::array<const char*, 3> kSigmaPointParameters = {"alpha", "kappa", "beta"};

/// The configuration's own values: diag(Q), diag(P0), every scale 1.
FilterParameters parameters_of(const filter::FilterConfig& config, const filter::MeasurementStream& stream);

/// Number of scalars: 15 + 15 + one per part + 3.
std::size_t parameter_count(const FilterParameters& parameters);

/// Flattened in the order Q diagonal, P0 diagonal, scales, alpha kappa beta (the layout
/// optimisers work in).
std::vector<double> to_vector(const FilterParameters& parameters);

/// The inverse of to_vector; `layout` gives the number of scales. Throws InvalidArgument when
/// `values` has the wrong length.
FilterParameters from_vector(const std::vector<double>& values, const FilterParameters& layout);

}  // namespace navtune::tuning
