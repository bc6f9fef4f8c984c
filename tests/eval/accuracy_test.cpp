// Horizontal accuracy statistics against values computed by hand on small error series.
#include "navtune/eval/accuracy.hpp"
#include "navtune/core/error.hpp"
#include "navtune/eval/experiment.hpp"
#include "navtune/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace navtune::eval {
namespace {

TEST(EmpiricalQuantile, IsTheOrderStatisticCeilPn) {
  const std::vector<double> v = {5, 1, 4, 2, 3};
  EXPECT_EQ(empirical_quantile(v, 0.5), 3.0);   // ceil(2.5) = 3rd smallest
  EXPECT_EQ(empirical_quantile(v, 0.95), 5.0);  // ceil(4.75) = 5th
  EXPECT_EQ(empirical_quantile(v, 0.2), 1.0);   // ceil(1) = 1st
  EXPECT_EQ(empirical_quantile(v, 0.21), 2.0);  // ceil(1.05) = 2nd
  EXPECT_EQ(empirical_quantile(v, 1.0), 5.0);
  EXPECT_THROW(empirical_quantile({}, 0.5), InvalidArgument);
  EXPECT_THROW(empirical_quantile(v, 0.0), InvalidArgument);
}

TEST(HorizontalAccuracy, OneRunByHand) {
  // Errors (3, 0), (0, 4), (0, 0), (3, 4): e = 3, 4, 0, 5. mean e^2 = 50 / 4 = 12.5.
  const HorizontalAccuracy a = horizontal_accuracy({3, 4, 0, 5});
  EXPECT_EQ(a.samples, 4u);
  EXPECT_NEAR(a.drms2, 2.0 * std::sqrt(12.5), 1e-12);
  EXPECT_EQ(a.cep50, 3.0);  // sorted 0 3 4 5: ceil(2) = 2nd
  EXPECT_EQ(a.cep95, 5.0);  // ceil(3.8) = 4th
  EXPECT_EQ(a.max, 5.0);
  EXPECT_EQ(a.final, 5.0);
  EXPECT_THROW(horizontal_accuracy({}), InvalidArgument);
}

TEST(HorizontalAccuracy, PooledOverRunsCountsEverySampleOnce) {
  // Pooled: 0 1 2 3 4 10 (n = 6); sum of squares 130; finals 2 and 0.
  const std::vector<double> a = {1, 2}, b = {3, 4, 10, 0};
  const HorizontalAccuracy p = pooled_horizontal_accuracy({&a, &b});
  EXPECT_EQ(p.samples, 6u);
  EXPECT_NEAR(p.drms2, 2.0 * std::sqrt(130.0 / 6.0), 1e-12);
  EXPECT_EQ(p.cep50, 2.0);   // ceil(3) = 3rd
  EXPECT_EQ(p.cep95, 10.0);  // ceil(5.7) = 6th
  EXPECT_EQ(p.max, 10.0);
  EXPECT_EQ(p.final, 2.0);  // the worst run's final error
}

TEST(AccuracyMetric, NamesRoundTripAndSelectTheValue) {
  const HorizontalAccuracy a{10, 1.0, 2.0, 3.0, 4.0, 5.0};
  for (const char* name : {"2drms", "cep50", "cep95", "max_error", "final_error"}) {
    const auto m = metric_from_name(name);
    ASSERT_TRUE(m) << name;
    EXPECT_STREQ(metric_name(*m), name);
  }
  EXPECT_FALSE(metric_from_name("cep90"));
  EXPECT_EQ(metric_value(a, AccuracyMetric::Drms2), 1.0);
  EXPECT_EQ(metric_value(a, AccuracyMetric::Cep95), 3.0);
  EXPECT_EQ(metric_value(a, AccuracyMetric::Final), 5.0);
}

log::Table still_truth() {
  log::Table t;
  t.columns.assign(kStateNames.begin(), kStateNames.end());
  for (int i = 0; i <= 10; ++i) {
    const StateVector x = StateVector::Zero();
    t.append(i, x.data());
  }
  return t;
}

TEST(Metrics, ScoreGivesHorizontalErrorsAndTheErrorAtEventTimes) {
  std::vector<filter::EstimateRow> est;
  for (int i = 0; i <= 10; i += 2) {
    filter::EstimateRow r;
    r.t = i;
    r.state = StateVector::Zero();
    r.state[kX] = 3.0;
    r.state[kY] = 0.5 * i;  // e = hypot(3, i / 2): 3, hypot(3, 1), ..., hypot(3, 5)
    r.variance = StateVector::Ones();
    r.pose_covariance = Eigen::Matrix<double, 6, 6>::Identity();
    est.push_back(r);
  }
  const Metrics m = score(est, still_truth());
  ASSERT_EQ(m.horizontal_errors.size(), 6u);
  EXPECT_DOUBLE_EQ(m.horizontal_errors[1], std::hypot(3.0, 1.0));
  EXPECT_DOUBLE_EQ(m.horizontal.max, std::hypot(3.0, 5.0));
  EXPECT_DOUBLE_EQ(m.horizontal.final, std::hypot(3.0, 5.0));
  EXPECT_DOUBLE_EQ(m.horizontal.cep50, std::hypot(3.0, 2.0));           // ceil(3) = 3rd of 6
  EXPECT_DOUBLE_EQ(horizontal_error_at(m, 5.0), std::hypot(3.0, 2.0));  // the estimate at t = 4
  EXPECT_DOUBLE_EQ(horizontal_error_at(m, 6.0), std::hypot(3.0, 3.0));
  EXPECT_THROW(horizontal_error_at(m, -1.0), InvalidArgument);
  const std::string json = to_json(m);
  EXPECT_NE(json.find("\"horizontal\": {\"2drms\": "), std::string::npos) << json;
  EXPECT_NE(json.find("\"cep95\": "), std::string::npos) << json;

  // Two seeds of the same run pool to twice the samples with the same quantiles.
  const RunSummary s = summarise("run", "", {m, m});
  EXPECT_EQ(s.horizontal.samples, 12u);
  EXPECT_DOUBLE_EQ(s.horizontal.cep50, m.horizontal.cep50);
  EXPECT_DOUBLE_EQ(s.horizontal.drms2, m.horizontal.drms2);
}

}  // namespace
}  // namespace navtune::eval
