#pragma once
// Accuracy as users state it: horizontal error statistics of an estimate against truth, over its
// time samples and pooled over seeds. e_i = hypot(x_est - x_true, y_est - y_true) at estimate i;
//   2DRMS = 2 sqrt(mean e_i^2);
//   CEP50, CEP95 = the empirical 50 % and 95 % quantiles of the e_i: the smallest e_i with at
//                  least that fraction of the samples at or below it (order statistic ceil(p n));
//   max = max e_i; final = e of the last estimate.
// Pooled over seeds, every time sample of every seed counts once; final is then the largest
// final error of the seeds (the worst run).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace navtune::eval {

struct HorizontalAccuracy {
  std::size_t samples = 0;
  double drms2 = 0.0;  // m
  double cep50 = 0.0;  // m
  double cep95 = 0.0;  // m
  double max = 0.0;    // m
  double final = 0.0;  // m
};

/// The smallest value v of `values` with at least a fraction p (0 < p <= 1) of them <= v.
/// Throws InvalidArgument on an empty list or p outside (0, 1].
double empirical_quantile(std::vector<double> values, double p);

/// Statistics of one run's horizontal errors, in time order (the last is the final error).
/// Throws InvalidArgument when empty.
HorizontalAccuracy horizontal_accuracy(const std::vector<double>& errors);

/// Pooled over runs (each a time series of horizontal errors). Throws InvalidArgument when empty.
HorizontalAccuracy pooled_horizontal_accuracy(const std::vector<const std::vector<double>*>& runs);

/// A bound on one of these statistics, as a selection target states it ({metric: cep95, max: 2}).
enum class AccuracyMetric { Drms2, Cep50, Cep95, Max, Final };
struct AccuracyBound {
  AccuracyMetric metric = AccuracyMetric::Cep95;
  double max = 0.0;  // m
};
const char* metric_name(AccuracyMetric m);  // "2drms", "cep50", "cep95", "max_error", "final_error"
std::optional<AccuracyMetric> metric_from_name(const std::string& name);
double metric_value(const HorizontalAccuracy& a, AccuracyMetric m);

}  // namespace navtune::eval
