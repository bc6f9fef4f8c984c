// Consistency tests: chi-square quantiles against values computed independently (mpmath, 40
// digits), and the NIS, mean and whiteness tests on a scalar random walk filtered by a textbook
// Kalman filter whose Q and R are right or deliberately wrong.
#include "navtune/eval/consistency.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace navtune::eval {
namespace {

TEST(ChiSquare, KnownQuantiles) {
  struct Case {
    double dof, p, quantile;
  };
  // The brief's rounded values (5.0239, 0.0506, 74.22, 129.56, 16.27) to more digits (mpmath).
  const Case cases[] = {{1, 0.975, 5.02388618731488742},   {2, 0.025, 0.0506356159685797537},
                        {100, 0.025, 74.2219274749237263}, {100, 0.975, 129.561197185836586},
                        {3, 0.999, 16.266236196238129},    {1, 0.025, 0.000982069117175256021},
                        {5, 0.95, 11.0704976935163519},    {1e4, 0.025, 9724.71837738979823}};
  for (const Case& c : cases) {
    const double q = chi2_quantile(c.dof, c.p);
    EXPECT_NEAR(q, c.quantile, 1e-4 * c.quantile) << c.dof << " " << c.p;
    // The inversion is exact to rounding, far inside the 1e-4 the tests of the bands need.
    EXPECT_NEAR(q, c.quantile, 1e-11 * c.quantile) << c.dof << " " << c.p;
  }
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-12);
}

TEST(ChiSquare, QuantileInvertsTheCdf) {
  for (double dof : {1.0, 2.0, 3.0, 7.0, 30.0, 100.0, 1e3, 1e4, 1e5, 1e6})
    for (double p : {1e-8, 1e-3, 0.025, 0.3, 0.5, 0.7, 0.975, 0.999, 1 - 1e-8}) {
      const double x = chi2_quantile(dof, p);
      // Each tail to its own relative accuracy: Q for the upper one (1 - p is exact there). The
      // prefactor x^a e^-x / Gamma(a) is formed from terms of size ~a log a, so its rounding grows
      // like 1e-16 a log a: 1e-9 covers a = 5e5.
      if (p <= 0.5)
        EXPECT_NEAR(chi2_cdf(dof, x), p, 1e-9 * p) << dof << " " << p;
      else
        EXPECT_NEAR(regularized_gamma_q(0.5 * dof, 0.5 * x), 1 - p, 1e-9 * (1 - p)) << dof << " " << p;
    }
}

TEST(ChiSquare, WilsonHilfertyTakesOverWhereItIsExactEnough) {
  // At the switch the approximation agrees with the exact inversion to 1e-9 relative, and above
  // it (up to 1e8, the largest summed dof a pooled NIS reaches) it is what is used.
  for (double p : {0.0005, 0.025, 0.5, 0.975, 0.9995}) {
    const double exact = chi2_quantile(kExactChi2DofLimit, p);
    EXPECT_NEAR(chi2_quantile_wilson_hilferty(kExactChi2DofLimit, p), exact, 1e-9 * exact) << p;
  }
  const double q = chi2_quantile(1e8, 0.975);
  EXPECT_NEAR(q, 1e8 + 1.959963984540054 * std::sqrt(2e8), 1e-6 * 1e8);  // the normal limit
  EXPECT_THROW(chi2_quantile(0.0, 0.5), InvalidArgument);
  EXPECT_THROW(chi2_quantile(3.0, 1.0), InvalidArgument);
  EXPECT_THROW(regularized_gamma_p(-1.0, 1.0), InvalidArgument);
}

TEST(ChiSquare, MeanBands) {
  // The reference's table: N = 50 runs of a 2-dof NIS, [74.22 / 50, 129.56 / 50].
  const Band b = chi2_mean_band(100, 50);
  EXPECT_NEAR(b.lower, 1.4844, 1e-4);
  EXPECT_NEAR(b.upper, 2.5912, 1e-4);
  EXPECT_EQ(band_verdict(1.0, b), Verdict::Low);
  EXPECT_EQ(band_verdict(2.0, b), Verdict::Pass);
  EXPECT_EQ(band_verdict(3.0, b), Verdict::High);
}

// --- A scalar random walk x_{k+1} = x_k + w, w ~ N(0, q), observed as z = x + v + bias, v ~ N(0, r),
// filtered by a Kalman filter that assumes (q_f, r_f). Its innovations feed the recorder as the
// replay's corrections do (part "pose0", state x). With `pair`, a second sensor ("pose1", unbiased,
// same r) corrects after each first one: a bias of one sensor of a pair is observable (of a lone
// sensor of a random walk it is not: the estimate absorbs it).

struct Truth {
  double q = 1.0, r = 1.0, bias = 0.0;
  bool pair = false;
};
struct Assumed {
  double q = 1.0, r = 1.0;
};

filter::MeasurementStream two_part_stream() {
  filter::MeasurementStream s;
  for (const char* name : {"pose0", "pose1"}) {
    filter::MeasurementPart part;
    part.name = name;
    part.indices = {0};
    s.parts.push_back(part);
  }
  return s;
}

filter::CorrectionResult scalar_correction(double nu, double s) {
  filter::CorrectionResult c;
  c.accepted = true;
  c.measured_count = 1;
  c.measured_indices[0] = 0;
  c.innovation = filter::MeasurementVector::Constant(1, nu);
  c.innovation_variance = filter::MeasurementVector::Constant(1, s);
  c.mahalanobis_squared = nu * nu / s;
  return c;
}

// One run of `samples` steps; returns its sums.
std::vector<PartSums> run_walk(const Truth& truth, const Assumed& f, std::size_t samples, std::uint64_t seed) {
  static const filter::MeasurementStream stream = two_part_stream();
  RngStream rng(seed, "walk");
  InnovationRecorder recorder(stream);
  std::vector<filter::PartStatistics> nis(2);
  double x = 0.0, estimate = 0.0, p = f.r;  // started from the first measurement's variance
  const auto correct = [&](std::size_t part, double z) {
    const double nu = z - estimate, s = p + f.r, gain = p / s;
    const filter::CorrectionResult c = scalar_correction(nu, s);
    recorder.add(part, c);
    ++nis[part].updates;
    nis[part].nis_sum += c.mahalanobis_squared;
    nis[part].dof_sum += 1;
    estimate += gain * nu;
    p *= 1.0 - gain;
  };
  for (std::size_t k = 0; k < samples; ++k) {
    x += rng.normal(std::sqrt(truth.q));
    p += f.q;
    correct(0, x + rng.normal(std::sqrt(truth.r)) + truth.bias);
    if (truth.pair) correct(1, x + rng.normal(std::sqrt(truth.r)));
  }
  return recorder.finish(nis);
}

// `runs` runs from seed `first` on, pooled.
Consistency pooled_walk(const Truth& truth, const Assumed& f, std::size_t runs, std::size_t samples,
                        std::uint64_t first) {
  std::vector<std::vector<PartSums>> sums;
  for (std::size_t i = 0; i < runs; ++i) sums.push_back(run_walk(truth, f, samples, first + i));
  std::vector<const std::vector<PartSums>*> pointers;
  for (const auto& s : sums) pointers.push_back(&s);
  return assess_innovations(pointers);
}

// The first sensor's component (the second, unused, is untested and decides nothing).
const ComponentResult& only_component(const Consistency& c) {
  EXPECT_EQ(c.inputs.size(), 2u);
  EXPECT_EQ(c.inputs[0].components.size(), 1u);
  return c.inputs[0].components[0];
}

constexpr std::size_t kSamples = 5000;  // per run; 4 runs pooled: K = 20000

TEST(Consistency, TheTrueQAndRPass) {
  // Each of the three tests is at the 95 % level, so a consistent filter fails each on 5 % of
  // seeds by construction. Over 20 fixed seeds the count of failures of one test is
  // Binomial(20, 0.05): P(count >= 5) = 0.0026, so "at most 4 of 20" checks calibration without
  // picking lucky seeds. (The first transient samples, p from r, are a negligible 1e-3 of K.)
  int nis_fail = 0, mean_fail = 0, white_fail = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Consistency c = pooled_walk({}, {}, 4, kSamples, 100 * seed);
    nis_fail += c.inputs[0].nis.verdict != Verdict::Pass;
    mean_fail += only_component(c).mean != Verdict::Pass;
    white_fail += only_component(c).whiteness != Verdict::Pass;
    // And at the 99.9 % level every seed's NIS is inside: P(any of 20 outside) = 2 %.
    const double d = static_cast<double>(c.inputs[0].nis.dof_sum), k = static_cast<double>(c.inputs[0].nis.updates);
    EXPECT_GT(c.inputs[0].nis.mean, chi2_quantile(d, 0.0005) / k) << seed;
    EXPECT_LT(c.inputs[0].nis.mean, chi2_quantile(d, 0.9995) / k) << seed;
  }
  EXPECT_LE(nis_fail, 4);
  EXPECT_LE(mean_fail, 4);
  EXPECT_LE(white_fail, 4);
  const Consistency c = pooled_walk({}, {}, 4, kSamples, 7);
  EXPECT_EQ(c.runs, 4u);
  EXPECT_EQ(c.inputs[0].nis.updates, 4 * kSamples);
  EXPECT_EQ(only_component(c).samples, 4 * (kSamples - kDefaultBurnIn));  // each run's first 10 skipped
  EXPECT_EQ(only_component(c).skipped, 4u * kDefaultBurnIn);
  ASSERT_EQ(only_component(c).rho.size(), static_cast<std::size_t>(kDefaultLags));
  EXPECT_NEAR(only_component(c).ljung_box_limit, 11.0704976935163519, 1e-9);  // chi2_5(0.95)
}

TEST(Consistency, RTooLargeGivesLowNisAndTooSmallHigh) {
  // With R ten times too large the steady-state S is far above the innovations' variance: the
  // mean NIS is ~0.3, against a band of 1 +- 0.02 at K = 20000, dozens of standard deviations out.
  const Consistency low = pooled_walk({}, {1.0, 10.0}, 4, kSamples, 11);
  EXPECT_EQ(low.inputs[0].nis.verdict, Verdict::Low);
  EXPECT_LT(low.inputs[0].nis.mean, chi2_quantile(20000, 0.0005) / 20000);
  EXPECT_EQ(low.inputs[0].verdict, Verdict::Fail);
  EXPECT_EQ(low.verdict, Verdict::Fail);
  const Consistency high = pooled_walk({}, {1.0, 0.1}, 4, kSamples, 11);
  EXPECT_EQ(high.inputs[0].nis.verdict, Verdict::High);
  EXPECT_GT(high.inputs[0].nis.mean, chi2_quantile(20000, 0.9995) / 20000);
}

TEST(Consistency, ABiasedSensorFailsTheMeanTest) {
  // Two sensors (q = r = 1; at steady state P- = 1.37, gains 0.58 and 0.37), the first biased by
  // b = 0.5: the estimate settles b / 2 above the truth before the first sensor and 0.79 b after
  // it, so the first sensor's u has a mean of 0.5 b / sqrt(2.37) = 0.16 and the second's
  // -0.79 b / sqrt(1.58) = -0.31: 11 and 22 times the 95 % limit 1.96 / sqrt(20000) = 0.014.
  const Consistency c = pooled_walk({1.0, 1.0, 0.5, true}, {}, 4, kSamples, 21);
  const ComponentResult& x = c.inputs[0].components[0];
  const ComponentResult& y = c.inputs[1].components[0];
  EXPECT_EQ(x.mean, Verdict::High);
  EXPECT_EQ(y.mean, Verdict::Low);
  EXPECT_GT(x.mean_sigma, 3.29 / std::sqrt(20000.0));  // outside the 99.9 % limit as well
  EXPECT_LT(y.mean_sigma, -3.29 / std::sqrt(20000.0));
  EXPECT_NEAR(x.mean_limit, 1.959963984540054 / std::sqrt(4.0 * (kSamples - kDefaultBurnIn)), 1e-15);
  EXPECT_EQ(c.inputs[0].verdict, Verdict::Fail);
  EXPECT_EQ(c.verdict, Verdict::Fail);
  // The bias is the mean test's alone: whiteness is centred on the pooled mean, and a constant
  // offset leaves the innovations white (checked at the 99.9 % point, clear of 5 % chance).
  EXPECT_LT(x.ljung_box, chi2_quantile(kDefaultLags, 0.999));
  // The unbiased pair passes the mean test (at 99.9 %: |mean| < 3.29 / sqrt(K)).
  const Consistency ok = pooled_walk({1.0, 1.0, 0.0, true}, {}, 4, kSamples, 21);
  EXPECT_LT(std::abs(ok.inputs[0].components[0].mean_sigma), 3.29 / std::sqrt(20000.0));
  EXPECT_LT(std::abs(ok.inputs[1].components[0].mean_sigma), 3.29 / std::sqrt(20000.0));
}

TEST(Consistency, TooSmallAGainLeavesPositiveCorrelation) {
  // Q assumed 100 times too small: the gain is ~0.1 instead of 0.62, the innovations carry the
  // unfollowed walk and their lag-1 correlation is strongly positive (Mehra: M H^T - K C_0 > 0).
  const Consistency c = pooled_walk({}, {0.01, 1.0}, 4, kSamples, 31);
  const ComponentResult& x = only_component(c);
  EXPECT_EQ(x.whiteness, Verdict::Fail);
  ASSERT_FALSE(x.rho.empty());
  EXPECT_GT(x.rho[0], 0.3);
  EXPECT_GT(x.rho[0], 3.29 / 1.96 * x.rho_limit[0]);  // beyond the 99.9 % limit of one lag too
  // Too large a gain (R assumed 100 times too small) gives negative lag-1 correlation.
  const Consistency big = pooled_walk({}, {1.0, 0.01}, 4, kSamples, 31);
  EXPECT_LT(only_component(big).rho[0], -3.29 / 1.96 * only_component(big).rho_limit[0]);
}

// A direct evaluation of the pooled statistics from the stored series, to hold the recorder's
// streaming sums (ring buffer, lags within a run only) to the definition.
TEST(Consistency, StreamingSumsMatchTheDefinition) {
  const filter::MeasurementStream stream = two_part_stream();
  RngStream rng(5, "series");
  std::vector<std::vector<double>> series = {{}, {}, {}};
  std::vector<std::vector<PartSums>> sums;
  for (std::size_t run = 0; run < series.size(); ++run) {
    InnovationRecorder recorder(stream, 3, 0);
    const std::size_t n = 40 + 17 * run;
    for (std::size_t k = 0; k < n; ++k) {
      // A correlated series with a mean, so that the centring and every lag matter.
      const double u = 0.5 + rng.normal() + (k ? 0.6 * series[run].back() : 0.0);
      series[run].push_back(u);
      recorder.add(0, scalar_correction(2.0 * u, 4.0));  // u = nu / sqrt(4)
    }
    std::vector<filter::PartStatistics> nis(2);
    nis[0].updates = n;
    nis[0].dof_sum = n;
    nis[0].nis_sum = static_cast<double>(n);
    sums.push_back(recorder.finish(nis));
  }
  std::vector<const std::vector<PartSums>*> pointers;
  for (const auto& s : sums) pointers.push_back(&s);
  const ComponentResult x = only_component(assess_innovations(pointers, 3));
  double total = 0.0, count = 0.0;
  for (const auto& s : series)
    for (double u : s) {
      total += u;
      count += 1.0;
    }
  const double m = total / count;
  double squares = 0.0;
  for (const auto& s : series)
    for (double u : s) squares += (u - m) * (u - m);
  EXPECT_NEAR(x.mean_sigma, m, 1e-12);
  for (std::size_t l = 1; l <= 3; ++l) {
    double c = 0.0, pairs = 0.0;
    for (const auto& s : series)
      for (std::size_t k = 0; k + l < s.size(); ++k) {
        c += (s[k] - m) * (s[k + l] - m);
        pairs += 1.0;
      }
    EXPECT_NEAR(x.rho[l - 1], c / squares, 1e-12) << l;
    EXPECT_NEAR(x.rho_limit[l - 1], 1.959963984540054 * std::sqrt(pairs / (count * (count + 2))), 1e-12) << l;
  }
}

// Gated updates are counted apart: the NIS and the component tests are over what the filter fused
// (a rejected update's d^2 can be infinite).
TEST(Consistency, GatedUpdatesCountApartAndTooFewSamplesAreUntested) {
  const filter::MeasurementStream stream = two_part_stream();
  InnovationRecorder recorder(stream, kDefaultLags, 0);
  filter::PartStatistics statistics;
  filter::CorrectionResult gated = scalar_correction(1e200, 1.0);  // d^2 = inf
  gated.accepted = false;
  const filter::CorrectionResult fused = scalar_correction(1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const filter::CorrectionResult& c = k % 2 ? fused : gated;
    recorder.add(0, c);
    statistics.add(c.accepted, c.mahalanobis_squared, c.measured_count);
  }
  EXPECT_EQ(statistics.rejected, 10u);
  EXPECT_EQ(statistics.nis_sum, 10.0);
  std::vector<filter::PartStatistics> nis(2);
  nis[0] = statistics;
  const auto sums = recorder.finish(nis);
  const Consistency r = assess_innovations({&sums});
  EXPECT_EQ(r.inputs[0].nis.updates, 20u);
  EXPECT_EQ(r.inputs[0].nis.rejected, 10u);
  EXPECT_EQ(r.inputs[0].nis.mean, 1.0);
  EXPECT_EQ(r.inputs[0].nis.band.lower, chi2_mean_band(10.0, 10.0).lower);
  EXPECT_EQ(r.inputs[0].components[0].samples, 10u);
  EXPECT_EQ(r.inputs[0].components[0].whiteness, Verdict::Untested);  // 5 to 9 lagged pairs
  EXPECT_EQ(r.inputs[0].components[0].mean, Verdict::High);           // u = 1 throughout
  EXPECT_EQ(r.inputs[0].verdict, Verdict::Fail);
  EXPECT_EQ(r.inputs[1].verdict, Verdict::Untested);  // no updates at all
  EXPECT_THROW(InnovationRecorder(stream, 0), InvalidArgument);
}

TEST(Consistency, TheBurnInKeepsAStartUpOutlierFromHidingCorrelation) {
  // u_k = (e_k - e_{k-1}) / sqrt(2), as the innovations of a filter whose gain is too large, has
  // a lag-1 correlation of -1/2. A first sample of 30 sd (P0 far too small) adds 900 to the sum of
  // squares of the other 2000 (~2000): without the burn-in rho_1 reads -0.5 / (1 + 900 / 2000).
  const filter::MeasurementStream stream = two_part_stream();
  const auto lag1 = [&](int burn_in) {
    InnovationRecorder recorder(stream, kDefaultLags, burn_in);
    RngStream rng(3, "burn-in");
    double previous = rng.normal();
    recorder.add(0, scalar_correction(30.0, 1.0));
    for (int k = 0; k < 2000; ++k) {
      const double e = rng.normal();
      recorder.add(0, scalar_correction((e - previous) / std::sqrt(2.0), 1.0));
      previous = e;
    }
    std::vector<filter::PartStatistics> nis(2);
    const auto sums = recorder.finish(nis);
    return assess_innovations({&sums}).inputs[0].components[0].rho[0];
  };
  // Sampling sd of rho_1 here ~ 1 / sqrt(2000) = 0.022; the tolerances are ~4 sd.
  EXPECT_NEAR(lag1(kDefaultBurnIn), -0.5, 0.09);
  EXPECT_NEAR(lag1(0), -0.5 / (1.0 + 900.0 / 2000.0), 0.09);
}

TEST(Nees, EnsembleBandPerTime) {
  // N = 10 runs of independent chi2_2 draws at 2000 shared times (scaled by s): consistent, the
  // fraction inside is Binomial(2000, 0.95) / 2000 = 0.95 +- 0.005, far above the 0.90 rule.
  RngStream rng(9, "nees");
  std::vector<double> times(2000);
  for (std::size_t i = 0; i < times.size(); ++i) times[i] = 0.1 * static_cast<double>(i);
  const auto runs_scaled = [&](double s, std::vector<std::vector<double>>& values) {
    values.assign(10, std::vector<double>(times.size()));
    for (auto& v : values)
      for (double& e : v) {
        const double a = rng.normal(), b = rng.normal();
        e = s * (a * a + b * b);
      }
    std::vector<NeesSeries> series;
    for (const auto& v : values) series.push_back({&times, &v});
    return assess_nees(series, 2, "horizontal");
  };
  std::vector<std::vector<double>> storage;
  const NeesResult ok = runs_scaled(1.0, storage);
  EXPECT_EQ(ok.runs, 10u);
  EXPECT_EQ(ok.times, times.size());
  EXPECT_NEAR(ok.band.lower, chi2_quantile(20, 0.025) / 10, 1e-12);
  EXPECT_NEAR(ok.inside, 0.95, 4 * std::sqrt(0.95 * 0.05 / 2000));
  EXPECT_EQ(ok.verdict, Verdict::Pass);
  EXPECT_EQ(runs_scaled(3.0, storage).verdict, Verdict::High);  // P too small
  EXPECT_EQ(runs_scaled(0.3, storage).verdict, Verdict::Low);   // P too large
}

}  // namespace
}  // namespace navtune::eval
