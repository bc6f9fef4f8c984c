#include "navtune/tuning/parameters.hpp"

#include "navtune/core/error.hpp"

#include <algorithm>
#include <string>

namespace navtune::tuning {

FilterParameters parameters_of(const filter::FilterConfig& config, const filter::MeasurementStream& stream) {
  FilterParameters p;
  p.process_noise_diagonal = config.base.process_noise_covariance.diagonal();
  p.initial_covariance_diagonal = config.base.initial_estimate_covariance.diagonal();
  p.measurement_scale.assign(stream.parts.size(), 1.0);
  p.sigma_points = {config.ukf.alpha, config.ukf.kappa, config.ukf.beta};
  return p;
}

std::size_t parameter_count(const FilterParameters& parameters) {
  return 2 * static_cast<std::size_t>(kStateSize) + parameters.measurement_scale.size() + 3;
}

std::vector<double> to_vector(const FilterParameters& parameters) {
  std::vector<double> v;
  v.reserve(parameter_count(parameters));
  for (int i = 0; i < kStateSize; ++i) v.push_back(parameters.process_noise_diagonal[i]);
  for (int i = 0; i < kStateSize; ++i) v.push_back(parameters.initial_covariance_diagonal[i]);
  v.insert(v.end(), parameters.measurement_scale.begin(), parameters.measurement_scale.end());
  v.insert(v.end(), parameters.sigma_points.begin(), parameters.sigma_points.end());
  return v;
}

FilterParameters from_vector(const std::vector<double>& values, const FilterParameters& layout) {
  if (values.size() != parameter_count(layout))
    throw InvalidArgument("filter parameters: expected " + std::to_string(parameter_count(layout)) + " values, found " +
                          std::to_string(values.size()));
  FilterParameters p;
  for (int i = 0; i < kStateSize; ++i) {
    p.process_noise_diagonal[i] = values[static_cast<std::size_t>(i)];
    p.initial_covariance_diagonal[i] = values[static_cast<std::size_t>(kStateSize + i)];
  }
  p.measurement_scale.assign(values.begin() + 2 * kStateSize, values.end() - 3);
  std::copy(values.end() - 3, values.end(), p.sigma_points.begin());
  return p;
}

}  // namespace navtune::tuning
