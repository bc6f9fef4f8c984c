#include "navtune/eval/statistics.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace navtune::eval {

double student_t_975(std::size_t dof) {
  // Exact table to 30 degrees of freedom; beyond, the Cornish-Fisher expansion around the
  // normal quantile 1.959964 (error < 1e-5 for dof > 30).
  static constexpr std::array<double, 31> table = {std::numeric_limits<double>::infinity(),
                                                   12.7062,
                                                   4.30265,
                                                   3.18245,
                                                   2.77645,
                                                   2.57058,
                                                   2.44691,
                                                   2.36462,
                                                   2.30600,
                                                   2.26216,
                                                   2.22814,
                                                   2.20099,
                                                   2.17881,
                                                   2.16037,
                                                   2.14479,
                                                   2.13145,
                                                   2.11991,
                                                   2.10982,
                                                   2.10092,
                                                   2.09302,
                                                   2.08596,
                                                   2.07961,
                                                   2.07387,
                                                   2.06866,
                                                   2.06390,
                                                   2.05954,
                                                   2.05553,
                                                   2.05183,
                                                   2.04841,
                                                   2.04523,
                                                   2.04227};
  if (dof < table.size()) return table[dof];
  const double z = 1.959963984540054, n = static_cast<double>(dof);
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

MeanCi mean_ci95(const std::vector<double>& values) {
  MeanCi r;
  r.n = values.size();
  if (r.n == 0) return r;
  double sum = 0.0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(r.n);
  if (r.n < 2) {
    r.half_width = std::numeric_limits<double>::infinity();
    return r;
  }
  double sq = 0.0;
  for (double v : values) sq += (v - r.mean) * (v - r.mean);
  r.stddev = std::sqrt(sq / static_cast<double>(r.n - 1));
  r.half_width = student_t_975(r.n - 1) * r.stddev / std::sqrt(static_cast<double>(r.n));
  return r;
}

}  // namespace navtune::eval
