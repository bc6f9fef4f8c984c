#pragma once
// The continuous parameters of a filter configuration that tuning varies: the diagonals of Q and
// P0 and one multiplier per measurement part on that part's R. Plain data, no optimiser types.
#include "navtune/core/state.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/measurement_stream.hpp"

#include <cstddef>
#include <vector>

namespace navtune::tuning {

struct FilterParameters {
  StateVector process_noise_diagonal = StateVector::Zero();       ///< diag of Q (a rate, per s)
  StateVector initial_covariance_diagonal = StateVector::Zero();  ///< diag of P0
  /// One per MeasurementStream part: R_part = scale * diag(part.variance).
  std::vector<double> measurement_scale;
};

/// The configuration's own values: diag(Q), diag(P0), every scale 1.
FilterParameters parameters_of(const filter::FilterConfig& config, const filter::MeasurementStream& stream);

/// Number of scalars: 15 + 15 + one per part.
std::size_t parameter_count(const FilterParameters& parameters);

/// Flattened in the order Q diagonal, P0 diagonal, scales (the layout optimisers work in).
std::vector<double> to_vector(const FilterParameters& parameters);

/// The inverse of to_vector; `layout` gives the number of scales. Throws InvalidArgument when
/// `values` has the wrong length.
FilterParameters from_vector(const std::vector<double>& values, const FilterParameters& layout);

}  // namespace navtune::tuning
