#include "filter_base.hpp"

#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/ukf15.hpp"

#include "navtune/core/rotation.hpp"

#include <cmath>

namespace navtune::filter {

StateMatrix default_process_noise_covariance() {
  StateVector diag;
  diag << 0.05, 0.05, 0.06, 0.03, 0.03, 0.06, 0.025, 0.025, 0.04, 0.01, 0.01, 0.02, 0.01, 0.01, 0.015;
  return diag.asDiagonal();
}

int measured_entries(const Measurement& measurement, std::array<int, kStateSize>& indices) {
  int count = 0;
  for (int i = 0; i < kStateSize; ++i) {
    if (measurement.mask[i] && std::isfinite(measurement.values[i])) indices[count++] = i;
  }
  return count;
}

double repaired_variance(double variance, double& slope) {
  slope = variance < 0.0 ? -1.0 : 1.0;
  variance = std::fabs(variance);
  if (variance < 1e-9) {
    variance = 1e-9;
    slope = 0.0;
  }
  return variance;
}

void add_process_noise(const FilterBaseParams& params, double dt, double speed_squared, StateMatrix& p) {
  const StateMatrix& q = params.process_noise_covariance;
  const double pose_rate = params.dynamic_process_noise_covariance ? dt * speed_squared : dt;
  p.topLeftCorner<6, 6>() += pose_rate * q.topLeftCorner<6, 6>();
  p.topRightCorner<6, 9>() += dt * q.topRightCorner<6, 9>();
  p.bottomRows<9>() += dt * q.bottomRows<9>();
}

void wrap_state_angles(StateVector& x) {
  for (int i = kRoll; i <= kYaw; ++i) x[i] = wrap_angle(x[i]);
}

void initialize_from(const Measurement& measurement, StateVector& x, StateMatrix& p, Tape* tape) {
  std::array<int, kStateSize> idx;
  const int m = measured_entries(measurement, idx);
  for (int k = 0; k < m; ++k) {
    x[idx[k]] = measurement.values[idx[k]];
    for (int l = 0; l < m; ++l) p(idx[k], idx[l]) = measurement.covariance(idx[k], idx[l]);
  }
  if (tape) tape->append(TapeEntry::Initialize, index_mask(idx.data(), m), 0);
}

std::uint16_t index_mask(const int* indices, int count) {
  std::uint16_t mask = 0;
  for (int k = 0; k < count; ++k) mask = static_cast<std::uint16_t>(mask | (1u << indices[k]));
  return mask;
}

int indices_of(std::uint16_t mask, std::array<int, kStateSize>& indices) {
  int count = 0;
  for (int i = 0; i < kStateSize; ++i) {
    if (mask & (1u << i)) indices[count++] = i;
  }
  return count;
}

std::unique_ptr<StateFilter> make_filter(const FilterConfig& config) {
  if (config.type == FilterType::Ukf) return std::make_unique<Ukf15>(config.base, config.ukf);
  return std::make_unique<Ekf15>(config.base);
}

}  // namespace navtune::filter
