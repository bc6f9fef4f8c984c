// The predict adjoint's building blocks against dense matrices and finite differences.

#include "navtune/filter/process_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace navtune::filter {
namespace {

StateVector some_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StateVector x;
  for (int i = 0; i < kStateSize; ++i) x[i] = u(rng);
  x[kPitch] = 0.4 * u(rng);  // away from the +-90 deg singularity
  x[kYaw] = 3.0 * u(rng);
  return x;
}

TEST(ProcessAdjoint, JacobianTransposeProductsMatchDense) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const StateVector x = some_state(rng);
    const double dt = 0.02 + 0.1 * trial;
    const filter::ProcessJacobianBlocks blocks = filter::process_step(x, dt).jacobian;
    const StateMatrix j = filter::to_dense(blocks);
    StateMatrix m;
    StateVector v;
    for (int i = 0; i < kStateSize; ++i) {
      v[i] = u(rng);
      for (int k = 0; k < kStateSize; ++k) m(i, k) = u(rng);
    }
    const StateMatrix expected = j.transpose() * m;
    filter::multiply_by_jacobian_transpose(blocks, m);
    EXPECT_LT((m - expected).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((filter::jacobian_transpose_times(blocks, v) - j.transpose() * v).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(ProcessAdjoint, ContractionGradientMatchesCentralDifferences) {
  // phi(x) = sum_ab W_ab J_ab(x, dt) over J's first six rows; J is smooth (no wrapping in it),
  // so central differences with h = 1e-6 are accurate to ~1e-9 relative.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const StateVector x = some_state(rng);
    const double dt = 0.05 + 0.2 * trial;
    filter::PoseRows w;
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < kStateSize; ++b) w(a, b) = u(rng);
    }
    auto phi = [&](const StateVector& y) {
      return (w.cwiseProduct(filter::process_jacobian(y, dt).topRows<6>())).sum();
    };
    const StateVector analytic = filter::jacobian_contraction_gradient(x, dt, w);
    for (int i = 0; i < kStateSize; ++i) {
      const double h = 1e-6;
      StateVector plus = x, minus = x;
      plus[i] += h;
      minus[i] -= h;
      const double numeric = (phi(plus) - phi(minus)) / (plus[i] - minus[i]);
      EXPECT_NEAR(analytic[i], numeric, 1e-7 * std::max(1.0, std::fabs(numeric)))
          << "state " << kStateNames[i] << ", trial " << trial;
    }
  }
}

}  // namespace
}  // namespace navtune::filter
