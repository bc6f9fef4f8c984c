// The EKF's symmetric kernels: the SSE2 and the portable build of one source give the same bits,
// and both equal the full formulas they shortcut (propagate_covariance plus dt Q', the Joseph
// update P - K L + C K^T) but for rounding.
#include "filter/symmetric_kernels.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>

namespace navtune::filter {
namespace {

using filter_test::TestRng;

StateMatrix random_symmetric(TestRng& rng, double scale) {
  const Eigen::MatrixXd a = filter_test::random_spd(rng, kStateSize, scale, 0.7);
  return StateMatrix(0.5 * (a + a.transpose()));
}

double relative_difference(const StateMatrix& a, const StateMatrix& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(SymmetricKernels, PredictionBuildsAgreeAndMatchTheFullFormula) {
  TestRng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    StateVector x;
    for (int i = 0; i < kStateSize; ++i) x[i] = rng.uniform(-1.0, 1.0);
    const double dt = rng.uniform(0.001, 0.3), pose_scale = rng.uniform(0.0, 2.0) * dt;
    const ProcessJacobianBlocks j = process_step(x, dt).jacobian;
    const StateMatrix p = random_symmetric(rng, 0.1), q = random_symmetric(rng, 0.01);
    StateMatrix a = p, b = p;
    EXPECT_TRUE(kernels::sse2::propagate_symmetric(j, q, pose_scale, dt, a));
    EXPECT_TRUE(kernels::portable::propagate_symmetric(j, q, pose_scale, dt, b));
    EXPECT_EQ(a, b) << "trial " << trial;
    EXPECT_EQ(a, a.transpose()) << "the kernel keeps P exactly symmetric";
    StateMatrix full = p;
    propagate_covariance(j, full);
    StateMatrix noise = dt * q;
    noise.topLeftCorner<6, 6>() = pose_scale * q.topLeftCorner<6, 6>();
    full += noise;
    EXPECT_LT(relative_difference(a, full), 1e-14) << "trial " << trial;
    StateMatrix asymmetric_q = q;
    asymmetric_q(2, 9) += 1e-3;
    StateMatrix c = p;
    EXPECT_FALSE(kernels::active::propagate_symmetric(j, asymmetric_q, pose_scale, dt, c));
  }
}

TEST(SymmetricKernels, JosephBuildsAgreeAndMatchTheFullFormula) {
  TestRng rng(6);
  for (int m : {1, 2, 3, 4, 7, 15}) {
    for (int trial = 0; trial < 10; ++trial) {
      const StateMatrix p = random_symmetric(rng, 1.0);
      // A correction as Ekf15 forms it: entries idx, R_S diagonal, K = G S^-1, C = K R - (G - K HPH).
      std::vector<int> idx;
      for (int i = 0; i < kStateSize && static_cast<int>(idx.size()) < m; ++i) {
        if (rng.chance(static_cast<double>(m) / kStateSize) || kStateSize - i <= m - static_cast<int>(idx.size()))
          idx.push_back(i);
      }
      Eigen::MatrixXd g(kStateSize, m), hph(m, m), r = Eigen::MatrixXd::Zero(m, m);
      for (int k = 0; k < m; ++k) {
        g.col(k) = p.col(idx[k]);
        r(k, k) = rng.uniform(0.1, 1.0);
        for (int l = 0; l < m; ++l) hph(k, l) = p(idx[k], idx[l]);
      }
      const Eigen::MatrixXd gain = g * (hph + r).inverse();
      const Eigen::MatrixXd c = gain * r - (g - gain * hph);
      kernels::PaddedRows gain_rows{}, c_rows{}, l_rows{};
      for (int k = 0; k < m; ++k) {
        for (int i = 0; i < kStateSize; ++i) {
          gain_rows.v[k][i] = gain(i, k);
          c_rows.v[k][i] = c(i, k);
          l_rows.v[k][i] = g(i, k);
        }
      }
      StateMatrix a = p, b = p;
      kernels::sse2::joseph_symmetric(m, gain_rows, c_rows, l_rows, a);
      kernels::portable::joseph_symmetric(m, gain_rows, c_rows, l_rows, b);
      EXPECT_EQ(a, b) << "m " << m << " trial " << trial;
      EXPECT_EQ(a, a.transpose());
      const StateMatrix full = p - gain * g.transpose() + c * gain.transpose();
      EXPECT_LT(relative_difference(a, full), 1e-13) << "m " << m << " trial " << trial;
    }
  }
}

}  // namespace
}  // namespace navtune::filter
