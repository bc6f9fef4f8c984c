#include "navtune/eval/consistency.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace navtune::eval {
namespace {

constexpr double kEpsilon = 1e-16;
constexpr int kMaxTerms = 1000000;  // the series and fraction take O(sqrt(a)) terms; a <= 5e5 here
constexpr double kTiny = 1e-300;
// Whiteness needs this many lagged pairs at every lag: Ljung-Box's chi-square law is asymptotic.
constexpr std::uint64_t kMinWhitenessPairs = 20;

// log of x^a e^-x / Gamma(a), the prefactor of both P and Q.
double log_prefactor(double a, double x) { return a * std::log(x) - x - std::lgamma(a); }

double gamma_series(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < kMaxTerms; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEpsilon) break;
  }
  return sum * std::exp(log_prefactor(a, x));
}

// Q(a, x) by the modified Lentz evaluation of its continued fraction.
double gamma_fraction(double a, double x) {
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < kMaxTerms; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEpsilon) break;
  }
  return std::exp(log_prefactor(a, x)) * h;
}

void check_gamma_domain(double a, double x) {
  if (!(a > 0.0) || !std::isfinite(a) || !(x >= 0.0))
    throw InvalidArgument("incomplete gamma: needs a > 0 and x >= 0 (a = " + shortest(a) + ", x = " + shortest(x) +
                          ")");
}

double z975() {
  static const double z = normal_quantile(0.975);
  return z;
}

bool failed(Verdict v) { return v == Verdict::Low || v == Verdict::High || v == Verdict::Fail; }

// Fail if any failed, Pass if every one passed, else Untested.
Verdict all_of(const std::vector<Verdict>& verdicts) {
  bool untested = verdicts.empty();
  for (Verdict v : verdicts) {
    if (failed(v)) return Verdict::Fail;
    untested = untested || v == Verdict::Untested;
  }
  return untested ? Verdict::Untested : Verdict::Pass;
}

// A component's sums over every run, in run order.
struct PooledComponent {
  std::uint64_t skipped = 0, samples = 0;
  double sum = 0.0, squares = 0.0;
  std::vector<double> products, first_sums, last_sums;  // per lag: sum u_k u_{k+l}, sum u_k, sum u_{k+l}
  std::vector<std::uint64_t> pairs;
};

ComponentResult assess_component(const std::string& name, const PooledComponent& p, int lags) {
  ComponentResult r;
  r.component = name;
  r.samples = p.samples;
  r.skipped = p.skipped;
  if (p.samples == 0) return r;
  const double k = static_cast<double>(p.samples), m = p.sum / k;
  r.mean_sigma = m;
  r.mean_limit = z975() / std::sqrt(k);
  r.mean = std::abs(m) <= r.mean_limit ? Verdict::Pass : m < 0.0 ? Verdict::Low : Verdict::High;
  // Centred on the pooled mean, so that a bias shared by the runs is the mean test's alone. Under
  // whiteness E[rho_l^2] = n_l / (K (K + 2)) (exact for a known mean, Ljung and Box's factor),
  // ~1 / K_l; with one run the statistic is Ljung-Box's K (K + 2) sum rho_l^2 / (K - l).
  const double centred = std::max(p.squares - m * p.sum, 0.0);
  bool enough = centred > 0.0;
  for (int l = 0; l < lags; ++l) enough = enough && p.pairs[l] >= kMinWhitenessPairs;
  if (!enough) return r;
  for (int l = 0; l < lags; ++l) {
    const double n = static_cast<double>(p.pairs[l]);
    const double c = p.products[l] - m * (p.first_sums[l] + p.last_sums[l]) + n * m * m;
    const double rho = c / centred, variance = n / (k * (k + 2.0));
    r.rho.push_back(rho);
    r.rho_limit.push_back(z975() * std::sqrt(variance));
    r.ljung_box += rho * rho / variance;
  }
  r.ljung_box_limit = chi2_quantile(lags, 0.95);
  r.whiteness = r.ljung_box <= r.ljung_box_limit ? Verdict::Pass : Verdict::Fail;
  return r;
}

void append_number(std::string& out, double v) {
  if (std::isfinite(v))
    append_shortest(out, v);
  else
    out += "null";
}

std::string json_list(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    append_number(out, v[i]);
  }
  return out + "]";
}

std::string json_band(const Band& b) { return json_list({b.lower, b.upper}); }

std::string json_verdict(Verdict v) { return double_quoted(verdict_name(v)); }

std::string nees_json(const NeesResult& n) {
  std::string o = "{\"dof\": " + std::to_string(n.dof) + ", \"runs\": " + std::to_string(n.runs) +
                  ", \"times\": " + std::to_string(n.times) + ", \"band\": " + json_band(n.band) + ", \"inside\": ";
  append_number(o, n.inside);
  o += ", \"below\": ";
  append_number(o, n.below);
  o += ", \"above\": ";
  append_number(o, n.above);
  return o + ", \"verdict\": " + json_verdict(n.verdict) + "}";
}

}  // namespace

double regularized_gamma_p(double a, double x) {
  check_gamma_domain(a, x);
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return x < a + 1.0 ? gamma_series(a, x) : 1.0 - gamma_fraction(a, x);
}

double regularized_gamma_q(double a, double x) {
  check_gamma_domain(a, x);
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  return x < a + 1.0 ? 1.0 - gamma_series(a, x) : gamma_fraction(a, x);
}

double chi2_cdf(double dof, double x) { return regularized_gamma_p(0.5 * dof, 0.5 * std::max(x, 0.0)); }

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw InvalidArgument("normal quantile: p must be in (0, 1), not " + shortest(p));
  // Acklam's rational approximation (relative error 1.2e-9), then one Halley step on erfc.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p > 1.0 - 0.02425) {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * M_PI) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double chi2_quantile_wilson_hilferty(double dof, double p) {
  const double h = 2.0 / (9.0 * dof), c = 1.0 - h + normal_quantile(p) * std::sqrt(h);
  return c > 0.0 ? dof * c * c * c : 0.0;
}

double chi2_quantile(double dof, double p) {
  if (!(dof > 0.0) || !std::isfinite(dof))
    throw InvalidArgument("chi-square quantile: dof must be positive and finite, not " + shortest(dof));
  if (!(p > 0.0 && p < 1.0)) throw InvalidArgument("chi-square quantile: p must be in (0, 1), not " + shortest(p));
  if (dof > kExactChi2DofLimit) return chi2_quantile_wilson_hilferty(dof, p);
  const double a = 0.5 * dof;
  // Solve for y = x / 2 on whichever tail is the smaller probability, so that the residual keeps
  // its relative accuracy: P(a, y) - p below the median, (1 - p) - Q(a, y) above (1 - p is exact).
  const bool upper = p > 0.5;
  const double target = upper ? 1.0 - p : p;
  const auto residual = [&](double y) {
    return upper ? target - regularized_gamma_q(a, y) : regularized_gamma_p(a, y) - target;
  };
  // Start: Wilson-Hilferty, or the series' leading term y^a / Gamma(a + 1) = p in the lower tail of
  // a small dof, where Wilson-Hilferty is far off or negative.
  double y = 0.5 * chi2_quantile_wilson_hilferty(dof, p);
  if (!(y > 0.0) || (!upper && dof < 10.0)) y = std::exp((std::log(p) + std::lgamma(a + 1.0)) / a);
  double lo = 0.0, hi = std::max(2.0 * y, 1.0);
  while (residual(hi) < 0.0) hi *= 2.0;
  for (int i = 0; i < 500; ++i) {
    const double f = residual(y);
    if (f == 0.0) return 2.0 * y;
    (f < 0.0 ? lo : hi) = y;
    const double density = std::exp(log_prefactor(a, y) - std::log(y));  // y^(a-1) e^-y / Gamma(a)
    double next = y - f / density;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (std::abs(next - y) <= 4.0 * std::numeric_limits<double>::epsilon() * y ||
        hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi)
      return 2.0 * next;
    y = next;
  }
  return 2.0 * y;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Untested:
      return "untested";
    case Verdict::Pass:
      return "pass";
    case Verdict::Low:
      return "low";
    case Verdict::High:
      return "high";
    case Verdict::Fail:
      return "fail";
  }
  return "untested";
}

std::optional<Verdict> verdict_from_name(const std::string& name) {
  for (Verdict v : {Verdict::Untested, Verdict::Pass, Verdict::Low, Verdict::High, Verdict::Fail})
    if (name == verdict_name(v)) return v;
  return std::nullopt;
}

Band chi2_mean_band(double dof_sum, double count) {
  if (!(dof_sum > 0.0) || !(count > 0.0))
    throw InvalidArgument("chi-square band: needs a positive dof and count (dof " + shortest(dof_sum) + ", count " +
                          shortest(count) + ")");
  return {chi2_quantile(dof_sum, 0.025) / count, chi2_quantile(dof_sum, 0.975) / count};
}

Verdict band_verdict(double value, const Band& band) {
  if (value < band.lower) return Verdict::Low;
  if (value > band.upper || std::isnan(value)) return Verdict::High;
  return Verdict::Pass;
}

// --- InnovationRecorder ---

InnovationRecorder::InnovationRecorder(const filter::MeasurementStream& stream, int lags, int burn_in)
    : stream_(stream), lags_(lags), burn_in_(burn_in) {
  if (lags < 1 || lags > 100) throw InvalidArgument("whiteness lags: expected 1 to 100, not " + std::to_string(lags));
  if (burn_in < 0) throw InvalidArgument("burn-in: expected a count >= 0, not " + std::to_string(burn_in));
  const auto l = static_cast<std::size_t>(lags);
  for (const filter::MeasurementPart& part : stream.parts) {
    std::array<int, kStateSize> of;
    of.fill(-1);
    std::vector<Series> series;
    for (int state : part.indices) {
      of[static_cast<std::size_t>(state)] = static_cast<int>(series.size());
      Series s;
      s.state = state;
      s.lag_products.assign(l, 0.0);
      s.head.assign(l, 0.0);
      s.ring.assign(l, 0.0);
      series.push_back(std::move(s));
    }
    component_of_.push_back(of);
    series_.push_back(std::move(series));
  }
}

void InnovationRecorder::corrected(std::size_t measurement, const filter::CorrectionResult& result) {
  add(stream_.part[measurement], result);
}

void InnovationRecorder::add(std::size_t part, const filter::CorrectionResult& r) {
  if (!r.accepted) return;  // as the NIS: the tests are over what the filter fused
  const auto l = static_cast<std::uint64_t>(lags_);
  for (int j = 0; j < r.measured_count; ++j) {
    const int c = component_of_[part][static_cast<std::size_t>(r.measured_indices[static_cast<std::size_t>(j)])];
    const double s = r.innovation_variance[j], u = r.innovation[j] / std::sqrt(s);
    if (c < 0 || !(s > 0.0) || !std::isfinite(u)) continue;
    Series& x = series_[part][static_cast<std::size_t>(c)];
    if (x.skipped < static_cast<std::uint64_t>(burn_in_)) {
      ++x.skipped;
      continue;
    }
    const std::uint64_t k = x.count;
    // The ring holds u_{k-L} .. u_{k-1} at their index mod L: products before u_{k-L} is overwritten.
    for (std::uint64_t lag = 1; lag <= l && lag <= k; ++lag) x.lag_products[lag - 1] += u * x.ring[(k - lag) % l];
    x.ring[k % l] = u;
    if (k < l) x.head[k] = u;
    x.sum += u;
    x.sum_squares += u * u;
    ++x.count;
  }
}

ComponentSums InnovationRecorder::sums_of(const Series& s) const {
  const auto l = static_cast<std::uint64_t>(lags_);
  ComponentSums c;
  c.state = s.state;
  c.skipped = s.skipped;
  c.samples = s.count;
  c.sum = s.sum;
  c.squares = s.sum_squares;
  c.lag_products = s.lag_products;
  c.lag_pairs.assign(l, 0);
  c.first_sums.assign(l, 0.0);
  c.last_sums.assign(l, 0.0);
  for (std::uint64_t lag = 1; lag <= l && lag < s.count; ++lag) {
    // sum_{k < K-l} u_k = total - the last l values; sum_{k >= l} u_k = total - the first l.
    double last = 0.0, first = 0.0;
    for (std::uint64_t j = s.count - lag; j < s.count; ++j) last += s.ring[j % l];
    for (std::uint64_t j = 0; j < lag; ++j) first += s.head[j];
    c.lag_pairs[lag - 1] = s.count - lag;
    c.first_sums[lag - 1] = s.sum - last;
    c.last_sums[lag - 1] = s.sum - first;
  }
  return c;
}

std::vector<PartSums> InnovationRecorder::finish(const std::vector<filter::PartStatistics>& nis) const {
  if (nis.size() != series_.size())
    throw InvalidArgument("innovation sums: " + std::to_string(nis.size()) + " NIS records for " +
                          std::to_string(series_.size()) + " parts");
  std::vector<PartSums> out;
  for (std::size_t p = 0; p < series_.size(); ++p) {
    PartSums ps;
    ps.name = stream_.parts[p].name;
    ps.nis = nis[p];
    ps.innovations = true;
    for (const Series& s : series_[p]) ps.components.push_back(sums_of(s));
    out.push_back(std::move(ps));
  }
  return out;
}

// --- Pooled assessment ---

Consistency assess_innovations(const std::vector<const std::vector<PartSums>*>& runs, int lags) {
  Consistency out;
  out.runs = runs.size();
  out.lags = lags;
  if (runs.empty()) return out;
  const std::vector<PartSums>& first = *runs.front();
  // A run without innovation sums (an estimate file's statistics) leaves mean and whiteness untested.
  out.innovations = !first.empty();
  for (const std::vector<PartSums>* run : runs)
    for (const PartSums& ps : *run) out.innovations = out.innovations && ps.innovations;
  const auto l = static_cast<std::size_t>(lags);
  for (std::size_t p = 0; p < first.size(); ++p) {
    filter::PartStatistics nis;
    std::vector<PooledComponent> pooled(first[p].components.size());
    for (PooledComponent& c : pooled) {
      c.products.assign(l, 0.0);
      c.first_sums.assign(l, 0.0);
      c.last_sums.assign(l, 0.0);
      c.pairs.assign(l, 0);
    }
    for (const std::vector<PartSums>* run : runs) {
      if (run->size() != first.size() || (*run)[p].name != first[p].name ||
          (out.innovations && (*run)[p].components.size() != first[p].components.size()))
        throw InvalidArgument("consistency: the runs fuse different measurement parts (" + first[p].name + ")");
      const PartSums& ps = (*run)[p];
      nis.updates += ps.nis.updates;
      nis.rejected += ps.nis.rejected;
      nis.nis_sum += ps.nis.nis_sum;
      nis.dof_sum += ps.nis.dof_sum;
      for (std::size_t c = 0; out.innovations && c < pooled.size(); ++c) {
        const ComponentSums& s = ps.components[c];
        if (s.lag_products.size() != l || s.state != first[p].components[c].state)
          throw InvalidArgument("consistency: the runs' innovation sums of " + ps.name + " differ in shape");
        PooledComponent& x = pooled[c];
        x.skipped += s.skipped;
        x.samples += s.samples;
        x.sum += s.sum;
        x.squares += s.squares;
        for (std::size_t j = 0; j < l; ++j) {
          x.products[j] += s.lag_products[j];
          x.first_sums[j] += s.first_sums[j];
          x.last_sums[j] += s.last_sums[j];
          x.pairs[j] += s.lag_pairs[j];
        }
      }
    }
    InputResult in;
    in.name = first[p].name;
    in.nis.updates = nis.updates;
    in.nis.rejected = nis.rejected;
    in.nis.dof_sum = nis.dof_sum;
    if (nis.accepted() > 0 && nis.dof_sum > 0) {
      in.nis.mean = nis.nis_sum / static_cast<double>(nis.accepted());
      in.nis.band = chi2_mean_band(static_cast<double>(nis.dof_sum), static_cast<double>(nis.accepted()));
      in.nis.verdict = band_verdict(in.nis.mean, in.nis.band);
      // The gate truncates the accepted updates' chi-square, which lowers their mean: above the
      // band is still overconfidence proven, within or below it proves nothing.
      if (nis.rejected > 0 && in.nis.verdict != Verdict::High) in.nis.verdict = Verdict::Untested;
    }
    std::vector<Verdict> verdicts{in.nis.verdict};
    for (std::size_t c = 0; c < pooled.size(); ++c) {
      if (!out.innovations) break;
      in.components.push_back(assess_component(
          std::string(kStateNames[static_cast<std::size_t>(first[p].components[c].state)]), pooled[c], lags));
      verdicts.push_back(in.components.back().mean);
      verdicts.push_back(in.components.back().whiteness);
    }
    if (!out.innovations) verdicts.push_back(Verdict::Untested);
    in.verdict = all_of(verdicts);
    out.inputs.push_back(std::move(in));
  }
  settle_verdict(out);
  return out;
}

NeesResult assess_nees(const std::vector<NeesSeries>& runs, int dof, std::string block) {
  NeesResult r;
  r.block = std::move(block);
  r.dof = dof;
  r.runs = runs.size();
  if (runs.empty() || dof < 1) return r;
  // Per time, the sum over the runs scored then, added in run order.
  std::map<double, std::pair<double, std::size_t>> at;
  for (const NeesSeries& s : runs)
    for (std::size_t i = 0; i < s.times->size(); ++i) {
      auto& [sum, n] = at[(*s.times)[i]];
      sum += (*s.nees)[i];
      ++n;
    }
  r.times = at.size();
  if (at.empty()) return r;
  std::map<std::size_t, Band> bands;  // per number of runs at a time
  const auto band_for = [&](std::size_t n) -> const Band& {
    auto it = bands.find(n);
    if (it == bands.end()) {
      Band b = chi2_mean_band(static_cast<double>(n) * dof, static_cast<double>(n));
      it = bands.emplace(n, b).first;
    }
    return it->second;
  };
  r.band = band_for(runs.size());
  std::size_t inside = 0, below = 0, above = 0;
  for (const auto& [t, sn] : at) {
    const Verdict v = band_verdict(sn.first / static_cast<double>(sn.second), band_for(sn.second));
    inside += v == Verdict::Pass;
    below += v == Verdict::Low;
    above += v == Verdict::High;
  }
  const double n = static_cast<double>(at.size());
  r.inside = static_cast<double>(inside) / n;
  r.below = static_cast<double>(below) / n;
  r.above = static_cast<double>(above) / n;
  r.verdict = r.inside >= kNeesInsideRequired ? Verdict::Pass : r.above >= r.below ? Verdict::High : Verdict::Low;
  return r;
}

void settle_verdict(Consistency& c) {
  std::vector<Verdict> tested;
  for (const InputResult& in : c.inputs)
    if (in.verdict != Verdict::Untested) tested.push_back(in.verdict);
  for (const auto* n : {&c.nees_horizontal, &c.nees_pose})
    if (*n && (*n)->verdict != Verdict::Untested) tested.push_back((*n)->verdict);
  // Inputs without enough data are reported untested and do not decide the filter's verdict.
  c.verdict = tested.empty() ? Verdict::Untested : all_of(tested);
}

std::string consistency_json(const Consistency& c, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::string o = "{\"verdict\": " + json_verdict(c.verdict) + ", \"runs\": " + std::to_string(c.runs) +
                  ", \"lags\": " + std::to_string(c.lags) + ", \"innovations\": " + (c.innovations ? "true" : "false") +
                  ",\n" + pad + "  \"inputs\": {";
  for (std::size_t i = 0; i < c.inputs.size(); ++i) {
    const InputResult& in = c.inputs[i];
    o += std::string(i ? "," : "") + "\n" + pad + "    " + double_quoted(in.name) +
         ": {\"verdict\": " + json_verdict(in.verdict) + ", \"nis\": {\"mean\": ";
    append_number(o, in.nis.mean);
    o += ", \"dof_sum\": " + std::to_string(in.nis.dof_sum) + ", \"updates\": " + std::to_string(in.nis.updates) +
         ", \"rejected\": " + std::to_string(in.nis.rejected) + ", \"band\": " + json_band(in.nis.band) +
         ", \"verdict\": " + json_verdict(in.nis.verdict) + "}, \"components\": {";
    for (std::size_t j = 0; j < in.components.size(); ++j) {
      const ComponentResult& x = in.components[j];
      o += std::string(j ? ", " : "") + double_quoted(x.component) + ": {\"samples\": " + std::to_string(x.samples) +
           ", \"skipped\": " + std::to_string(x.skipped) + ", \"mean_sigma\": ";
      append_number(o, x.mean_sigma);
      o += ", \"mean_limit\": ";
      append_number(o, x.mean_limit);
      o += ", \"mean\": " + json_verdict(x.mean) + ", \"rho\": " + json_list(x.rho) +
           ", \"rho_limit\": " + json_list(x.rho_limit) + ", \"ljung_box\": ";
      append_number(o, x.ljung_box);
      o += ", \"ljung_box_limit\": ";
      append_number(o, x.ljung_box_limit);
      o += ", \"whiteness\": " + json_verdict(x.whiteness) + "}";
    }
    o += "}}";
  }
  o += "\n" + pad + "  },\n" + pad + "  \"nees\": {";
  bool any = false;
  for (const auto* n : {&c.nees_horizontal, &c.nees_pose}) {
    if (!*n) continue;
    o += std::string(any ? ", " : "") + double_quoted((*n)->block) + ": " + nees_json(**n);
    any = true;
  }
  return o + "}}";
}

}  // namespace navtune::eval
