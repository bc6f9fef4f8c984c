#pragma once
#include <vector>

namespace navtune::eval {

struct MeanCi {
  double mean = 0.0;
  double half_width = 0.0;  // of the 95 % confidence interval of the mean (Student t)
  double stddev = 0.0;      // sample standard deviation
  std::size_t n = 0;
};

/// Mean and 95 % confidence interval of the mean, mean +- t_{0.975, n-1} s / sqrt(n).
/// With n < 2 the half-width is infinite.
MeanCi mean_ci95(const std::vector<double>& values);

/// The upper bound of the 95 % confidence interval of the mean.
inline double upper_bound(const MeanCi& m) { return m.mean + m.half_width; }

/// The 0.975 quantile of Student's t with `dof` degrees of freedom.
double student_t_975(std::size_t dof);

}  // namespace navtune::eval
