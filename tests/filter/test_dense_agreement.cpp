// Ekf15 against the plain dense reference on long random streams, and long-run properties of the
// covariance.
//
// Tolerance, from rounding. Both filters evaluate the same formulas in a different order (block
// products against dense ones, closed-form or LU inverses of S, products grouped differently), so
// each step adds a relative discrepancy of at most about k eps per entry, for inner products of
// length k <= n = 15, and a step chains about c = 4 of them (J P, (J P) J^T, the gain, the Joseph
// update). Without assuming the filter damps old discrepancies (it does, on average), they add up
// linearly over N steps: N c n eps = 20000 * 4 * 15 * 2.2e-16 = 2.7e-10, relative to
// sqrt(P_ii P_jj) for covariances and max(|x_i|, sigma_i) for states (as in relative_difference).
// Accepted innovations are at most a few sigma (the gate) and the ungated outliers 10 sigma, so
// the state inherits the covariance's relative discrepancy times at most about 10: the state
// tolerance is 10 times the covariance's. The observed differences (recorded as test properties)
// are orders of magnitude below both.
#include "dense_reference_ekf.hpp"
#include "test_support.hpp"

#include "navtune/filter/ekf15.hpp"

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cstdio>
#include <limits>
#include <ostream>
#include <string>

namespace navtune::filter {
namespace {

using filter_test::RandomStream;
using filter_test::TestRng;

struct StreamCase {
  std::string name;
  std::uint64_t seed;
  bool dynamic_process_noise;
  bool full_process_noise;           // a dense random SPD Q instead of the diagonal default
  bool exactly_symmetric_r = false;  // R made bitwise symmetric, as real sensors' covariances are
  friend void PrintTo(const StreamCase& c, std::ostream* os) { *os << c.name; }
};

FilterBaseParams params_for(const StreamCase& c) {
  FilterBaseParams params;
  params.dynamic_process_noise_covariance = c.dynamic_process_noise;
  if (c.full_process_noise) {
    TestRng rng(c.seed ^ 0x5bd1e995ULL);
    const Eigen::MatrixXd q = filter_test::random_spd(rng, kStateSize, 0.02, 0.5);
    params.process_noise_covariance = c.exactly_symmetric_r ? Eigen::MatrixXd(0.5 * (q + q.transpose())) : q;
  }
  StateVector x0 = StateVector::Zero();
  x0[kYaw] = -3.0;
  x0[kVx] = 0.5;
  params.initial_state = x0;
  return params;
}

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

constexpr int kSteps = 20000;
constexpr double kCovarianceTolerance = kSteps * 4.0 * kStateSize * std::numeric_limits<double>::epsilon();  // 2.7e-10
constexpr double kStateTolerance = 10.0 * kCovarianceTolerance;

class DenseAgreement : public ::testing::TestWithParam<StreamCase> {};

TEST_P(DenseAgreement, StatesCovariancesAndDecisionsMatchAtEveryStep) {
  const StreamCase& c = GetParam();
  const FilterBaseParams params = params_for(c);
  filter_test::ClockedEkf fast(params);
  reference::DenseReferenceEkf dense(params.process_noise_covariance, params.initial_estimate_covariance,
                                     params.initial_state, params.dynamic_process_noise_covariance);
  RandomStream stream(c.seed, c.exactly_symmetric_r);
  int accepted = 0, rejected = 0, predicted = 0, negative_dt = 0, full_size = 0;
  double worst_state = 0.0, worst_covariance = 0.0;
  for (int step = 0; step < kSteps; ++step) {
    const Measurement m = stream.next();
    const filter::ProcessResult r = fast.process(m);
    const reference::DenseResult rr = dense.process(m);

    ASSERT_EQ(r.initialized_filter, rr.initialized_filter) << "step " << step;
    ASSERT_EQ(r.predicted, rr.predicted) << "step " << step;
    ASSERT_EQ(fast.last_time(), dense.last_time()) << "step " << step;
    if (!r.initialized_filter) {
      ASSERT_EQ(r.correction.accepted, rr.accepted) << "step " << step;
      ASSERT_EQ(r.correction.measured_count, rr.measured_count) << "step " << step;
      ASSERT_NEAR(r.correction.mahalanobis_squared, rr.mahalanobis_squared,
                  kCovarianceTolerance * std::max(1.0, rr.mahalanobis_squared))
          << "step " << step;
      (r.correction.accepted ? accepted : rejected) += 1;
      if (r.correction.measured_count == kStateSize) ++full_size;
    }
    predicted += r.predicted;
    negative_dt += r.dt < 0.0;

    const auto d = filter_test::relative_difference(fast.state(), fast.covariance(), dense.state(), dense.covariance());
    worst_state = std::max(worst_state, d.state);
    worst_covariance = std::max(worst_covariance, d.covariance);
    ASSERT_LE(d.state, kStateTolerance) << "state differs at step " << step;
    ASSERT_LE(d.covariance, kCovarianceTolerance) << "covariance differs at step " << step;
  }
  // The stream must actually exercise every path it claims to.
  EXPECT_GT(rejected, 200);
  EXPECT_GT(accepted, 10000);
  EXPECT_GT(predicted, 10000);
  EXPECT_GT(negative_dt, 1000);
  EXPECT_GT(full_size, 0);
  RecordProperty("worst_state_difference", scientific(worst_state));
  RecordProperty("worst_covariance_difference", scientific(worst_covariance));
  RecordProperty("accepted", accepted);
  RecordProperty("rejected", rejected);
  RecordProperty("full_size", full_size);
}

INSTANTIATE_TEST_SUITE_P(RandomStreams, DenseAgreement,
                         ::testing::Values(StreamCase{"DiagonalQ", 11, false, false},
                                           StreamCase{"DynamicProcessNoise", 12, true, false},
                                           StreamCase{"FullQDynamic", 13, true, true},
                                           StreamCase{"SymmetricRDiagonalQ", 31, false, false, true},
                                           StreamCase{"SymmetricRDynamicProcessNoise", 32, true, false, true},
                                           StreamCase{"SymmetricRFullQDynamic", 33, true, true, true}),
                         [](const ::testing::TestParamInfo<StreamCase>& info) { return info.param.name; });

TEST(Ekf15LongRun, CovarianceStaysSymmetricAndPositiveDefinite) {
  FilterBaseParams params;
  params.dynamic_process_noise_covariance = true;
  filter_test::ClockedEkf filter(params);
  RandomStream stream(21);
  double worst_asymmetry = 0.0, smallest_eigenvalue = 1e300;
  for (int step = 0; step < 20000; ++step) {
    filter.process(stream.next());
    if (step % 50 != 49) continue;
    const StateMatrix& p = filter.covariance();
    for (int i = 0; i < kStateSize; ++i) {
      for (int j = 0; j < i; ++j) {
        worst_asymmetry = std::max(worst_asymmetry, std::fabs(p(i, j) - p(j, i)) / std::sqrt(p(i, i) * p(j, j)));
      }
    }
    const StateMatrix symmetric = 0.5 * (p + p.transpose());
    ASSERT_EQ(Eigen::LLT<StateMatrix>(symmetric).info(), Eigen::Success) << "step " << step;
    const double min_eigenvalue = Eigen::SelfAdjointEigenSolver<StateMatrix>(symmetric).eigenvalues()[0];
    ASSERT_GT(min_eigenvalue, 0.0) << "step " << step;
    smallest_eigenvalue = std::min(smallest_eigenvalue, min_eigenvalue);
  }
  EXPECT_LE(worst_asymmetry, 1e-9);
  RecordProperty("worst_asymmetry", scientific(worst_asymmetry));
  RecordProperty("smallest_eigenvalue", scientific(smallest_eigenvalue));
}

}  // namespace
}  // namespace navtune::filter
