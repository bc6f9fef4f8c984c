#pragma once
// Consistency of a filter (docs/consistency.md): does it believe its own covariances? Per
// measurement part ("input" below) the NIS against its chi-square band, the mean of the
// standardised innovations, their whiteness (autocorrelation and a Ljung-Box portmanteau), and
// with truth the NEES on well-observed blocks against the ensemble band; pooled over runs (seeds)
// and samples, every sum in run order so that the result does not depend on the thread count.
//
// Standardisation is per component, u_j = nu_j / sqrt(S_jj): the filter reports diag(S) only
// (CorrectionResult), so the components of one update are each N(0, 1) under consistency but
// may be correlated with each other; every per-component test holds marginally.
#include "navtune/filter/measurement_stream.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/filter/state_filter.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace navtune::eval {

// --- Chi-square quantiles ---

/// The regularised lower incomplete gamma function P(a, x) (a > 0, x >= 0): its series below
/// x = a + 1, 1 - the Lentz continued fraction of Q above. Throws InvalidArgument outside the domain.
double regularized_gamma_p(double a, double x);
/// Q(a, x) = 1 - P(a, x), computed directly (accurate where P is close to 1).
double regularized_gamma_q(double a, double x);

/// The chi-square distribution with `dof` degrees of freedom: P(dof / 2, x / 2).
double chi2_cdf(double dof, double x);
/// Above this many degrees of freedom chi2_quantile uses Wilson-Hilferty: its relative error is
/// below 1e-9 there (tested against the exact inversion at 1e6), while the exact inversion's
/// series and continued fraction take O(sqrt(dof)) terms each.
inline constexpr double kExactChi2DofLimit = 1e6;
/// The p-quantile of chi2_dof (0 < p < 1, dof > 0): the exact inversion of chi2_cdf by Newton
/// steps safeguarded by bisection (better than 1e-11 relative), Wilson-Hilferty above
/// kExactChi2DofLimit. Throws InvalidArgument outside the domain.
double chi2_quantile(double dof, double p);
/// Wilson-Hilferty: dof (1 - 2 / (9 dof) + z_p sqrt(2 / (9 dof)))^3, floored at 0.
double chi2_quantile_wilson_hilferty(double dof, double p);
/// The standard normal p-quantile (0 < p < 1).
double normal_quantile(double p);

// --- Verdicts ---

enum class Verdict {
  Untested,  // not enough data (or the data to test it was not kept)
  Pass,
  Low,   // below its band (NIS, NEES), or a negative mean
  High,  // above its band, or a positive mean
  Fail,  // a test with one side (whiteness) or an overall verdict
};
const char* verdict_name(Verdict v);  // "untested", "pass", "low", "high", "fail"
std::optional<Verdict> verdict_from_name(const std::string& name);

/// An acceptance band [lower, upper].
struct Band {
  double lower = 0.0, upper = 0.0;
};
/// The two-sided 95 % band of a mean of `count` values whose sum is chi2 with `dof_sum` degrees
/// of freedom: [chi2_D(0.025) / K, chi2_D(0.975) / K]. Throws InvalidArgument unless both > 0.
Band chi2_mean_band(double dof_sum, double count);
/// Pass inside the band, Low below, High above.
Verdict band_verdict(double value, const Band& band);

// --- What one run keeps ---

inline constexpr int kDefaultLags = 5;
/// The first samples of each entry in each run that the mean and whiteness tests skip: the
/// start-up transient, where the innovations reflect P0 and the initialising measurement rather
/// than the running filter. One such sample can be 30 sd out and, squared, dominate the variance
/// that normalises the autocorrelation (a lag-1 rho of -0.49 read as -0.005). The NIS test keeps
/// every attempted update.
inline constexpr int kDefaultBurnIn = 10;

/// One innovation component of one part over one run: sufficient statistics of its standardised
/// innovations u, in samples of that part (a sample where the entry was not finite is skipped).
/// Raw sums, so that runs pool by adding them and the centring uses the pooled mean (a mean
/// |m| / sd beyond ~1e6 would cost the centred sums their digits; the mean test fails long before).
struct ComponentSums {
  int state = 0;                         // the state index it measures
  std::uint64_t skipped = 0;             // the burn-in samples, in none of the sums
  std::uint64_t samples = 0;             // K
  double sum = 0.0, squares = 0.0;       // sum of u, of u^2
  std::vector<double> lag_products;      // lag l = 1..L: sum over k of u_k u_{k+l}, within the run
  std::vector<double> first_sums;        // lag l: sum of u_k over k < K - l
  std::vector<double> last_sums;         // lag l: sum of u_k over k >= l
  std::vector<std::uint64_t> lag_pairs;  // lag l: K - l pairs (0 when K <= l)
};

/// One part over one run: its NIS sums (replay's PartStatistics: over the accepted updates, the
/// gated ones counted apart) and its components (over the accepted updates too).
struct PartSums {
  std::string name;
  filter::PartStatistics nis;
  bool innovations = false;               // the components were recorded (not from an estimate file)
  std::vector<ComponentSums> components;  // the part's measured states, in state order
};

/// Gathers the standardised innovations of every accepted correction of a run, per part and component,
/// as a replay observer (or fed by `add` from an observer that picks the corrections itself).
/// Memory O(L) per component: lagged products are summed on the fly.
class InnovationRecorder final : public filter::ScheduleObserver {
 public:
  /// Throws InvalidArgument unless 1 <= lags <= 100 and burn_in >= 0.
  InnovationRecorder(const filter::MeasurementStream& stream, int lags = kDefaultLags, int burn_in = kDefaultBurnIn);
  void corrected(std::size_t measurement, const filter::CorrectionResult& result) override;
  /// One attempted correction of `part` (accepted or gated: both count).
  void add(std::size_t part, const filter::CorrectionResult& result);
  /// The run's sums, with each part's NIS sums as the caller kept them (one entry per part).
  std::vector<PartSums> finish(const std::vector<filter::PartStatistics>& nis) const;

 private:
  struct Series {
    int state = 0;
    std::uint64_t skipped = 0, count = 0;
    double sum = 0.0, sum_squares = 0.0;
    std::vector<double> lag_products;  // sum of u_k u_{k+l}
    std::vector<double> head, ring;    // the first L values; the last L (u_k at k mod L)
  };
  ComponentSums sums_of(const Series& s) const;

  const filter::MeasurementStream& stream_;
  int lags_, burn_in_;
  std::vector<std::vector<Series>> series_;                // per part, per component
  std::vector<std::array<int, kStateSize>> component_of_;  // per part: state -> component (-1: none)
};

// --- Pooled results ---

struct NisResult {
  // K = updates - rejected: the NIS of the updates the gate accepted. A gate truncates their
  // distribution and lowers their mean, so where it rejected any the verdict is `high` above the
  // band and untested otherwise.
  std::uint64_t updates = 0, rejected = 0, dof_sum = 0;  // attempted, gated, D (over the K accepted)
  double mean = 0.0;                                     // sum of NIS / K
  Band band;                                             // chi2_D(0.025) / K .. chi2_D(0.975) / K
  Verdict verdict = Verdict::Untested;
};

struct ComponentResult {
  std::string component;      // the state's name
  std::uint64_t samples = 0;  // K over every run
  std::uint64_t skipped = 0;  // burn-in samples left out, over every run
  double mean_sigma = 0.0;    // mean of u (in standard deviations)
  double mean_limit = 0.0;    // 1.96 / sqrt(K)
  Verdict mean = Verdict::Untested;
  std::vector<double> rho;        // pooled autocorrelation at lags 1..L
  std::vector<double> rho_limit;  // 1.96 times its standard deviation under whiteness (~1.96 / sqrt(K))
  double ljung_box = 0.0;         // sum over l of rho_l^2 / var(rho_l)
  double ljung_box_limit = 0.0;   // chi2_L(0.95)
  Verdict whiteness = Verdict::Untested;
};

struct InputResult {
  std::string name;
  NisResult nis;
  std::vector<ComponentResult> components;
  Verdict verdict = Verdict::Untested;  // Pass: NIS in band, every mean and whiteness test passed
};

/// NEES on one block against the per-time ensemble band.
struct NeesResult {
  std::string block;      // "horizontal" (x, y) or "pose" (x..yaw)
  int dof = 0;            // n
  std::size_t runs = 0;   // N
  std::size_t times = 0;  // distinct scored times
  Band band;              // chi2_{N n}(0.025) / N .. chi2_{N n}(0.975) / N, for a time every run scored
  double inside = 0.0, below = 0.0, above = 0.0;  // fractions of the times
  Verdict verdict = Verdict::Untested;            // Pass when inside >= kNeesInsideRequired
};
/// The NEES verdict's rule: the time samples are correlated, so the fraction inside has no
/// binomial band; a consistent filter puts 95 % inside on average, and a verdict passes at 90 %.
inline constexpr double kNeesInsideRequired = 0.90;

struct Consistency {
  std::size_t runs = 0;
  int lags = kDefaultLags;
  bool innovations = false;  // mean and whiteness were computed (not from an estimate file)
  std::vector<InputResult> inputs;
  std::optional<NeesResult> nees_horizontal, nees_pose;  // with truth only
  Verdict verdict = Verdict::Untested;                   // Pass: every tested input and NEES block passed
};

/// The innovation tests pooled over runs, given in run (seed) order, each one's parts in the same
/// order. Throws InvalidArgument when the runs' parts differ.
Consistency assess_innovations(const std::vector<const std::vector<PartSums>*>& runs, int lags = kDefaultLags);

/// One run's NEES of one block at its scored times (increasing).
struct NeesSeries {
  const std::vector<double>* times = nullptr;
  const std::vector<double>* nees = nullptr;
};
/// The ensemble test: at every time some run scored, the mean NEES of the N_t runs scored then
/// against chi2_{N_t n}(0.025) / N_t .. chi2_{N_t n}(0.975) / N_t. With one run this is the
/// single-sample test (a time average of NEES has no valid band: its errors are correlated).
NeesResult assess_nees(const std::vector<NeesSeries>& runs, int dof, std::string block);

/// The filter's verdict from its inputs' and NEES blocks' (sets consistency.verdict).
void settle_verdict(Consistency& consistency);

/// As a JSON object (one line per input, indented by `indent` spaces after the first line).
std::string consistency_json(const Consistency& c, int indent);

}  // namespace navtune::eval
