// The symmetric fast path of Ekf15 against the dense reference over long streams whose R is
// exactly symmetric (as real sensors' covariances are). The streams of test_dense_agreement.cpp
// have R symmetric only to rounding, so there the fast filter leaves its symmetric path at the
// first correlated R and never comes back; here it must stay on it for every step.
//
// Tolerance, from rounding. Both filters evaluate the same formulas in a different order (one
// triangle mirrored against every entry computed, closed-form or LU inverses of S, products
// grouped differently), so each step adds a relative discrepancy of at most about k eps per entry,
// for inner products of length k <= n = 15, and a step chains about c = 4 of them (J P, (J P) J^T,
// the gain, the Joseph update). Without assuming the filter damps old discrepancies (it does, on
// average), they add up linearly over N steps: N c n eps = 20000 * 4 * 15 * 2.2e-16 = 2.7e-10,
// relative to sqrt(P_ii P_jj) for covariances and max(|x_i|, sigma_i) for states (as in
// relative_difference). Accepted innovations are at most a few sigma (the gate) and the ungated
// outliers 10 sigma, so the state inherits the covariance's relative discrepancy times at most
// about 10: the state tolerance is 10 times the covariance's. The observed differences
// (recorded as test properties) are orders of magnitude below both.
#include "dense_reference_ekf.hpp"
#include "test_support.hpp"

#include "navtune/filter/ekf15.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <ostream>
#include <string>

namespace navtune::filter {
namespace {

using filter_test::RandomStream;
using filter_test::TestRng;

constexpr int kSteps = 20000;
constexpr double kCovarianceTolerance = kSteps * 4.0 * kStateSize * std::numeric_limits<double>::epsilon();  // 2.7e-10
constexpr double kStateTolerance = 10.0 * kCovarianceTolerance;

bool bitwise_symmetric(const StateMatrix& p) {
  for (int j = 0; j < kStateSize; ++j)
    for (int i = 0; i < j; ++i)
      if (!(p(i, j) == p(j, i))) return false;
  return true;
}

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

struct SymmetricCase {
  std::string name;
  std::uint64_t seed;
  bool dynamic_process_noise;
  bool full_process_noise;  // a dense random Q, made exactly symmetric
  friend void PrintTo(const SymmetricCase& c, std::ostream* os) { *os << c.name; }
};

class SymmetricFastPath : public ::testing::TestWithParam<SymmetricCase> {};

TEST_P(SymmetricFastPath, StaysExactlySymmetricAndMatchesTheDenseReference) {
  const SymmetricCase& c = GetParam();
  Ekf15Params params;
  params.dynamic_process_noise_covariance = c.dynamic_process_noise;
  if (c.full_process_noise) {
    TestRng rng(c.seed ^ 0x5bd1e995ULL);
    const Eigen::MatrixXd q = filter_test::random_spd(rng, kStateSize, 0.02, 0.5);
    params.process_noise_covariance = 0.5 * (q + q.transpose());
  }
  StateVector x0 = StateVector::Zero();
  x0[kYaw] = -3.0;
  x0[kVx] = 0.5;
  params.initial_state = x0;
  ASSERT_TRUE(bitwise_symmetric(params.process_noise_covariance));

  Ekf15 fast(params);
  reference::DenseReferenceEkf dense(params.process_noise_covariance, params.initial_estimate_covariance,
                                     params.initial_state, params.dynamic_process_noise_covariance);
  RandomStream stream(c.seed, /*exactly_symmetric_r=*/true);
  int accepted = 0, rejected = 0, correlated = 0, full_size = 0, dense_asymmetric = 0;
  double worst_state = 0.0, worst_covariance = 0.0;
  for (int step = 0; step < kSteps; ++step) {
    const Measurement m = stream.next();
    const ProcessResult r = fast.process(m);
    const reference::DenseResult rr = dense.process(m);
    ASSERT_EQ(r.initialized_filter, rr.initialized_filter) << "step " << step;
    ASSERT_EQ(r.predicted, rr.predicted) << "step " << step;
    if (!r.initialized_filter) {
      ASSERT_EQ(r.correction.accepted, rr.accepted) << "step " << step;
      ASSERT_EQ(r.correction.measured_count, rr.measured_count) << "step " << step;
      if (r.correction.accepted) {
        ++accepted;
        const int n = r.correction.measured_count;
        bool off_diagonal = false;
        for (int k = 0; k < n; ++k)
          for (int l = 0; l < k; ++l)
            off_diagonal |= m.covariance(r.correction.measured_indices[k], r.correction.measured_indices[l]) != 0.0;
        correlated += off_diagonal;
        full_size += n == kStateSize;
      } else {
        ++rejected;
      }
    }
    // The fast path mirrors one triangle, so P stays bitwise symmetric; the full path (taken for
    // any asymmetric input) would not.
    ASSERT_TRUE(bitwise_symmetric(fast.covariance())) << "the fast filter left its symmetric path at step " << step;
    dense_asymmetric += !bitwise_symmetric(dense.covariance());

    const auto d = filter_test::relative_difference(fast.state(), fast.covariance(), dense.state(), dense.covariance());
    worst_state = std::max(worst_state, d.state);
    worst_covariance = std::max(worst_covariance, d.covariance);
    ASSERT_LE(d.state, kStateTolerance) << "state differs at step " << step;
    ASSERT_LE(d.covariance, kCovarianceTolerance) << "covariance differs at step " << step;
  }
  // The stream exercises the symmetric path with correlated R (closed-form small inverses and the
  // general LU path for m = 15), rejections, and the reference's own rounding asymmetry.
  EXPECT_GT(accepted, 10000);
  EXPECT_GT(rejected, 200);
  EXPECT_GT(correlated, 2000);
  EXPECT_GT(full_size, 0);
  EXPECT_GT(dense_asymmetric, kSteps / 2) << "the comparison would be trivial if the dense P stayed symmetric too";
  RecordProperty("worst_state_difference", scientific(worst_state));
  RecordProperty("worst_covariance_difference", scientific(worst_covariance));
  RecordProperty("covariance_tolerance", scientific(kCovarianceTolerance));
  RecordProperty("correlated_corrections", correlated);
}

INSTANTIATE_TEST_SUITE_P(ExactlySymmetricR, SymmetricFastPath,
                         ::testing::Values(SymmetricCase{"DiagonalQ", 31, false, false},
                                           SymmetricCase{"DynamicProcessNoise", 32, true, false},
                                           SymmetricCase{"FullQDynamic", 33, true, true}),
                         [](const ::testing::TestParamInfo<SymmetricCase>& info) { return info.param.name; });

}  // namespace
}  // namespace navtune::filter
