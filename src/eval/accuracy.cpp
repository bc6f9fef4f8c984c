#include "navtune/eval/accuracy.hpp"

#include "navtune/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace navtune::eval {
namespace {

constexpr std::array<const char*, 5> kMetricNames = {"2drms", "cep50", "cep95", "max_error", "final_error"};

HorizontalAccuracy accumulate(const std::vector<const std::vector<double>*>& runs) {
  HorizontalAccuracy a;
  std::vector<double> all;
  double sum_squared = 0.0;
  for (const std::vector<double>* r : runs) {
    if (r->empty()) continue;
    all.insert(all.end(), r->begin(), r->end());
    for (double e : *r) sum_squared += e * e;
    a.final = std::max(a.final, r->back());
  }
  if (all.empty()) throw InvalidArgument("horizontal accuracy: no error samples");
  a.samples = all.size();
  a.drms2 = 2.0 * std::sqrt(sum_squared / static_cast<double>(all.size()));
  a.max = *std::max_element(all.begin(), all.end());
  std::sort(all.begin(), all.end());
  // Order statistics from the sorted list, as empirical_quantile defines them.
  const auto at = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(all.size())));
    return all[std::max<std::size_t>(k, 1) - 1];
  };
  a.cep50 = at(0.5);
  a.cep95 = at(0.95);
  return a;
}

}  // namespace

double empirical_quantile(std::vector<double> values, double p) {
  if (values.empty()) throw InvalidArgument("quantile of an empty list");
  if (!(p > 0.0 && p <= 1.0)) throw InvalidArgument("quantile: p must be in (0, 1]");
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
  const std::size_t index = std::max<std::size_t>(k, 1) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
  return values[index];
}

HorizontalAccuracy horizontal_accuracy(const std::vector<double>& errors) { return accumulate({&errors}); }

HorizontalAccuracy pooled_horizontal_accuracy(const std::vector<const std::vector<double>*>& runs) {
  return accumulate(runs);
}

const char* metric_name(AccuracyMetric m) { return kMetricNames[static_cast<std::size_t>(m)]; }

std::optional<AccuracyMetric> metric_from_name(const std::string& name) {
  for (std::size_t i = 0; i < kMetricNames.size(); ++i)
    if (name == kMetricNames[i]) return static_cast<AccuracyMetric>(i);
  return std::nullopt;
}

double metric_value(const HorizontalAccuracy& a, AccuracyMetric m) {
  switch (m) {
    case AccuracyMetric::Drms2:
      return a.drms2;
    case AccuracyMetric::Cep50:
      return a.cep50;
    case AccuracyMetric::Cep95:
      return a.cep95;
    case AccuracyMetric::Max:
      return a.max;
    case AccuracyMetric::Final:
      return a.final;
  }
  return a.cep95;
}

}  // namespace navtune::eval
