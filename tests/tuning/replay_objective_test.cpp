// ReplayObjective: its value against filter::replay + eval::score, its reverse-mode gradient
// against central differences (gate inactive and active, Mse, InnovationNll, NEES, dynamic Q),
// determinism and argument checks.
#include "tuning_test_support.hpp"

#include "navtune/core/error.hpp"
#include "navtune/eval/metrics.hpp"
#include "navtune/eval/pose_error.hpp"
#include "navtune/filter/ekf15.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace navtune::tuning_test {
namespace {

using tuning::FilterParameters;
using tuning::Measure;
using tuning::ObjectiveOptions;
using tuning::ReplayObjective;
using tuning::ReplayOutputs;

constexpr double kGradientTolerance = 1e-5;

// A 30 s piece of a short mission with a turn (about 5000 measurements): enough for every
// sensor and the turn's attitude and rate terms, quick enough for 72 evaluations per check.
const LogFixture& short_log() {
  static const LogFixture f = make_log({{0, 0}, {8, 0}, {8, 6}}, 3, 30.0);
  return f;
}

const LogFixture& paper_log() {
  static const LogFixture f = make_log({}, 1, 0.0);
  return f;
}

double weighted_mse(const eval::Metrics& m, const std::array<double, 6>& w) {
  double v = 0.0;
  for (int k = 0; k < 6; ++k) v += w[static_cast<std::size_t>(k)] * m.mse[static_cast<std::size_t>(k)];
  return v;
}

// Puts the threshold of each part in `parts` into the middle (geometrically) of the gap between
// that part's d^2 values around its current threshold. The d^2 values are those of the replay
// with the current thresholds; moving a threshold inside its gap changes no decision, so the
// trajectory and its d^2 stay the same and the result is self-consistent. Returns the smallest
// relative distance between a threshold^2 and any d^2 of its part.
double centre_thresholds_in_gaps(LogFixture& f, const std::vector<std::size_t>& parts) {
  const filter::ReplayResult r = filter::replay(f.config, f.stream, true);
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t p : parts) {
    const double t2 = f.stream.parts[p].rejection_threshold * f.stream.parts[p].rejection_threshold;
    double below = 0.0, above = std::numeric_limits<double>::infinity();
    for (const filter::TraceRow& row : r.trace) {
      if (row.part != static_cast<int>(p) || row.initialized_filter) continue;
      const double d2 = row.mahalanobis_squared;
      if (d2 < t2)
        below = std::max(below, d2);
      else
        above = std::min(above, d2);
    }
    const double centre = std::sqrt(below * above);
    f.stream.parts[p].rejection_threshold = std::sqrt(centre);
    margin = std::min(margin, std::min(centre / below - 1.0, 1.0 - centre / above));
  }
  return margin;
}

// The short log with the USBL (pose1) gated at about 2 sigma and the DVL (twist0) at about 2.5,
// thresholds centred in gaps of their d^2 so that small parameter steps flip no decision.
struct GatedLog {
  LogFixture log;
  double margin = 0.0;  // smallest relative distance of a threshold^2 from a d^2 of its part
};

const GatedLog& gated() {
  static const GatedLog g = [] {
    GatedLog result{short_log(), 0.0};
    LogFixture& f = result.log;
    const std::size_t usbl = part_index(f.stream, "pose1"), dvl = part_index(f.stream, "twist0");
    f.stream.parts[usbl].rejection_threshold = 2.0;
    f.stream.parts[dvl].rejection_threshold = 2.5;
    result.margin = centre_thresholds_in_gaps(f, {usbl, dvl});
    return result;
  }();
  return g;
}

const LogFixture& gated_short_log() { return gated().log; }

std::size_t rejected_count(const std::vector<bool>& decisions) {
  std::size_t n = 0;
  for (bool d : decisions) n += !d;
  return n;
}

// The parameter points of the gradient checks.
struct NamedPoint {
  std::string name;
  FilterParameters parameters;
};

std::vector<NamedPoint> parameter_points(const LogFixture& f) {
  const FilterParameters own = tuning::parameters_of(f.config, f.stream);
  std::vector<NamedPoint> points;
  points.push_back({"paper Q, P0 1e-9", own});
  // P0 = 0.1 so that the initial covariance has a visible effect on the objective.
  FilterParameters p = own;
  p.initial_covariance_diagonal.setConstant(0.1);
  points.push_back({"paper Q, P0 0.1", p});
  FilterParameters up = p;
  up.process_noise_diagonal *= 10.0;
  points.push_back({"Q x 10", up});
  FilterParameters down = p;
  down.process_noise_diagonal *= 0.1;
  points.push_back({"Q x 0.1", down});
  FilterParameters scaled = p;
  const double scales[] = {0.5, 2.0, 1.5, 0.7, 3.0, 0.3, 1.2, 0.8};
  for (std::size_t i = 0; i < scaled.measurement_scale.size(); ++i) scaled.measurement_scale[i] = scales[i % 8];
  points.push_back({"R scales != 1", scaled});
  return points;
}

void expect_gradient_matches(const ReplayObjective& objective, const NamedPoint& point,
                             const filter::MeasurementStream& stream, bool hold_decisions, const std::string& what,
                             double evaluation_noise = kEvaluationNoise, int measure = -1) {
  const GradientCheck c =
      check_gradient(objective, point.parameters, stream, hold_decisions, evaluation_noise, measure);
  std::printf("  [%s | %s] worst error %.3g (%s), worst relative %.3g; %d checked, %d of them absolutely; %d skipped\n",
              what.c_str(), point.name.c_str(), c.worst_error, c.worst_parameter.c_str(), c.worst_relative_error,
              c.checked, c.below_floor, c.skipped);
  EXPECT_LT(c.worst_error, kGradientTolerance) << what << " at " << point.name << ": " << c.worst_parameter;
  EXPECT_EQ(c.skipped, 0) << what << " at " << point.name;
  for (std::size_t i = 0; i < c.analytic.size(); ++i) {
    EXPECT_TRUE(std::isfinite(c.analytic[i])) << parameter_name(point.parameters, stream, i);
  }
}

TEST(ReplayObjective, MseEqualsReplayAndScoreOnThePaperLog) {
  const LogFixture& f = paper_log();
  ASSERT_GT(f.stream.size(), 30000u);
  const filter::ReplayResult r = filter::replay(f.config, f.stream);
  const eval::Metrics m = eval::score(r.estimate, f.truth);
  const FilterParameters own = tuning::parameters_of(f.config, f.stream);
  for (const std::array<double, 6>& w :
       {std::array<double, 6>{1, 1, 0, 0, 0, 0}, std::array<double, 6>{1, 2, 3, 4, 5, 6}}) {
    ObjectiveOptions options;
    options.axis_weights = w;
    const ReplayObjective objective(f.config, f.stream, f.truth, options);
    EXPECT_EQ(objective.estimate_row_count(), r.estimate.size());
    EXPECT_EQ(objective.measurement_count(), f.stream.size());
    // The same steps through the same filter, the same error sums: bitwise equal.
    EXPECT_EQ(objective.value(own), weighted_mse(m, w));
  }
  // The NEES penalty against eval::score's mean NEES.
  ObjectiveOptions options;
  options.nees_weight = 0.7;
  const ReplayObjective objective(f.config, f.stream, f.truth, options);
  EXPECT_EQ(objective.value(own),
            weighted_mse(m, options.axis_weights) + 0.7 * std::pow(std::log(m.nees_mean / 6.0), 2));
}

TEST(ReplayObjective, MseEqualsReplayWithGatesAndOtherParameters) {
  // Parameters other than the configuration's: the same filter written into the configuration
  // (Q, P0) and into the parts' variances (R scales) must give the same value.
  LogFixture f = short_log();
  f.stream.parts[part_index(f.stream, "pose1")].rejection_threshold = 2.0;
  f.stream.parts[part_index(f.stream, "twist0")].rejection_threshold = 2.5;
  FilterParameters p = tuning::parameters_of(f.config, f.stream);
  p.process_noise_diagonal *= 3.0;
  p.initial_covariance_diagonal.setConstant(0.2);
  for (std::size_t i = 0; i < p.measurement_scale.size(); ++i)
    p.measurement_scale[i] = 0.5 + 0.3 * static_cast<double>(i);

  filter::FilterConfig config = f.config;
  config.base.process_noise_covariance = p.process_noise_diagonal.asDiagonal();
  config.base.initial_estimate_covariance = p.initial_covariance_diagonal.asDiagonal();
  filter::MeasurementStream scaled = f.stream;
  for (std::size_t i = 0; i < scaled.parts.size(); ++i) scaled.parts[i].variance *= p.measurement_scale[i];
  const filter::ReplayResult r = filter::replay(config, scaled, true);
  const eval::Metrics m = eval::score(r.estimate, f.truth);

  ObjectiveOptions options;
  options.axis_weights = {1, 1, 1, 1, 1, 1};
  const ReplayObjective objective(f.config, f.stream, f.truth, options);
  EXPECT_EQ(objective.value(p), weighted_mse(m, options.axis_weights));

  // Same decisions as the filter's trace.
  std::vector<bool> trace_decisions;
  for (const filter::TraceRow& row : r.trace) {
    if (!row.initialized_filter) trace_decisions.push_back(row.accepted);
  }
  EXPECT_EQ(objective.gate_decisions(p), trace_decisions);
  EXPECT_GT(rejected_count(trace_decisions), 0u);
}

// The innovation NLL computed independently of the objective's sums: the schedule's steps through
// a plain Ekf15, with S = H P H^T + R_S formed densely from the filter's covariance before each
// correction and log det S from Eigen's determinant.
double reference_innovation_nll(const filter::FilterConfig& config, const filter::MeasurementStream& stream) {
  filter::Ekf15 ekf(config.base);
  filter::MeasurementFeed feed(stream);
  const filter::Schedule schedule = filter::make_schedule(stream.time, config.frequency, config.sensor_timeout);
  double sum = 0.0;
  std::size_t accepted = 0;
  for (const filter::Step& step : schedule.steps) {
    if (step.kind == filter::StepKind::Initialize) ekf.initialize(feed.at(step.index));
    if (step.kind == filter::StepKind::Predict) ekf.predict(step.dt);
    if (step.kind != filter::StepKind::Correct) continue;
    const filter::Measurement& m = feed.at(step.index);
    const std::vector<int>& idx = stream.parts[stream.part[step.index]].indices;
    const int size = static_cast<int>(idx.size());
    Eigen::MatrixXd s(size, size);
    for (int a = 0; a < size; ++a) {
      for (int b = 0; b < size; ++b) s(a, b) = ekf.covariance()(idx[a], idx[b]) + m.covariance(idx[a], idx[b]);
    }
    const filter::CorrectionResult c = ekf.correct(m);
    if (c.accepted) {
      sum += 0.5 * (std::log(s.determinant()) + c.mahalanobis_squared);
      ++accepted;
    }
  }
  return sum / static_cast<double>(accepted);
}

TEST(ReplayObjective, InnovationNllEqualsAnIndependentReplay) {
  ObjectiveOptions options;
  options.kind = ObjectiveOptions::Kind::InnovationNll;
  for (const LogFixture* f : {&short_log(), &gated_short_log()}) {
    const ReplayObjective objective(f->config, f->stream, log::Table{}, options);  // needs no truth
    const double expected = reference_innovation_nll(f->config, f->stream);
    EXPECT_NEAR(objective.value(tuning::parameters_of(f->config, f->stream)), expected, 1e-12 * std::fabs(expected));
  }
}

TEST(ReplayObjective, MseGradientMatchesCentralDifferencesWithoutGate) {
  const LogFixture& f = short_log();
  const ReplayObjective objective(f.config, f.stream, f.truth, ObjectiveOptions{});
  EXPECT_EQ(rejected_count(objective.gate_decisions(tuning::parameters_of(f.config, f.stream))), 0u);
  for (const NamedPoint& point : parameter_points(f)) expect_gradient_matches(objective, point, f.stream, false, "mse");
}

TEST(ReplayObjective, GradientFollowsTheStateTermsOfMountedSensors) {
  const LogFixture& f = lever_arm_log();
  ASSERT_FALSE(f.stream.state_terms.empty());
  std::size_t twist_terms = 0, acceleration_terms = 0;
  for (std::size_t i = 0; i < f.stream.size(); ++i) {
    twist_terms += (f.stream.state_terms_of(i) & filter::kTwistLeverArm) != 0;
    acceleration_terms += (f.stream.state_terms_of(i) & filter::kAccelerationLeverArm) != 0;
  }
  ASSERT_GT(twist_terms, 50u);
  ASSERT_GT(acceleration_terms, 500u);  // 15 s of a 50 Hz IMU
  const std::vector<NamedPoint> points = parameter_points(f);
  const ReplayObjective mse(f.config, f.stream, f.truth, ObjectiveOptions{});
  expect_gradient_matches(mse, points[1], f.stream, false, "mse lever arms");
  expect_gradient_matches(mse, points[4], f.stream, false, "mse lever arms");
  ObjectiveOptions nll;
  nll.kind = ObjectiveOptions::Kind::InnovationNll;
  const ReplayObjective likelihood(f.config, f.stream, log::Table{}, nll);
  expect_gradient_matches(likelihood, points[2], f.stream, false, "nll lever arms");
}

TEST(ReplayObjective, MseGradientOnAllAxesMatchesCentralDifferences) {
  const LogFixture& f = short_log();
  ObjectiveOptions options;
  options.axis_weights = {1, 1, 4, 100, 100, 30};
  const ReplayObjective objective(f.config, f.stream, f.truth, options);
  const std::vector<NamedPoint> points = parameter_points(f);
  expect_gradient_matches(objective, points[1], f.stream, false, "mse all axes");
  expect_gradient_matches(objective, points[4], f.stream, false, "mse all axes");
}

TEST(ReplayObjective, MseGradientMatchesCentralDifferencesWithGate) {
  // The margin keeps decision flips rare; check_gradient verifies the decisions at every point it
  // evaluates and shrinks the step when one flips.
  std::printf("  gate margin %.3g (relative distance of a threshold^2 from the nearest d^2)\n", gated().margin);
  EXPECT_GT(gated().margin, 1e-3);
  const LogFixture& f = gated_short_log();
  const ReplayObjective objective(f.config, f.stream, f.truth, ObjectiveOptions{});
  for (const NamedPoint& point : parameter_points(f)) {
    const std::vector<bool> decisions = objective.gate_decisions(point.parameters);
    ASSERT_GT(rejected_count(decisions), 3u) << point.name;
    expect_gradient_matches(objective, point, f.stream, true, "mse gated");
  }
}

TEST(ReplayObjective, InnovationNllGradientMatchesCentralDifferences) {
  ObjectiveOptions options;
  options.kind = ObjectiveOptions::Kind::InnovationNll;
  {
    const LogFixture& f = short_log();
    const ReplayObjective objective(f.config, f.stream, log::Table{}, options);
    for (const NamedPoint& point : parameter_points(f))
      expect_gradient_matches(objective, point, f.stream, false, "nll");
  }
  {
    const LogFixture& f = gated_short_log();
    const ReplayObjective objective(f.config, f.stream, log::Table{}, options);
    for (const NamedPoint& point : parameter_points(f)) {
      ASSERT_GT(rejected_count(objective.gate_decisions(point.parameters)), 3u) << point.name;
      expect_gradient_matches(objective, point, f.stream, true, "nll gated");
    }
  }
}

TEST(ReplayObjective, NeesPenaltyGradientMatchesCentralDifferences) {
  const LogFixture& f = gated_short_log();
  const std::vector<NamedPoint> points = parameter_points(f);
  ObjectiveOptions mse;
  mse.nees_weight = 0.5;
  const ReplayObjective with_mse(f.config, f.stream, f.truth, mse);
  expect_gradient_matches(with_mse, points[1], f.stream, true, "mse + nees");
  expect_gradient_matches(with_mse, points[4], f.stream, true, "mse + nees");
  ObjectiveOptions nll;
  nll.kind = ObjectiveOptions::Kind::InnovationNll;
  nll.nees_weight = 2.0;
  const ReplayObjective with_nll(f.config, f.stream, f.truth, nll);
  expect_gradient_matches(with_nll, points[2], f.stream, true, "nll + nees");
}

// The consistency measures' gradients (their own backward sweeps on the objective's tape), on the
// gated log so that rejected updates are in the run, at points where P moves the NEES both ways.
TEST(ReplayObjective, ConsistencyMeasureGradientsMatchCentralDifferences) {
  const LogFixture& f = gated_short_log();
  const std::vector<NamedPoint> points = parameter_points(f);
  ObjectiveOptions options;
  options.measures = {Measure::nees_horizontal(), Measure::nees_pose()};
  const ReplayObjective objective(f.config, f.stream, f.truth, options);
  for (std::size_t k : {1u, 2u, 4u}) {
    expect_gradient_matches(objective, points[k], f.stream, true, "nees horizontal", kEvaluationNoise, 0);
    expect_gradient_matches(objective, points[k], f.stream, true, "nees pose", kEvaluationNoise, 1);
  }
}

// A measure is the mean over rows of e_B^T P_B^-1 e_B / dof: recomputed here from a replay's
// estimates (an LU solve per row, not the Cholesky the objective uses), it must agree to rounding; and computing
// measures leaves the objective and its gradient bit for bit as they are without them.
TEST(ReplayObjective, ConsistencyMeasuresAreTheMeanNeesPerDofAndLeaveTheObjectiveAlone) {
  const LogFixture& f = short_log();
  const FilterParameters p = parameter_points(f)[1].parameters;
  ObjectiveOptions plain;
  ObjectiveOptions measured = plain;
  measured.measures = {Measure::nees_pose(), Measure::nees_horizontal()};
  const ReplayObjective without(f.config, f.stream, f.truth, plain);
  const ReplayObjective with(f.config, f.stream, f.truth, measured);
  FilterParameters g_without;
  const double v_without = without.value_and_gradient(p, g_without);
  const ReplayOutputs out = with.evaluate(p, true);
  EXPECT_EQ(out.value, v_without);
  EXPECT_EQ(to_vector(out.gradient), to_vector(g_without));
  ASSERT_EQ(out.measures.size(), 2u);
  EXPECT_EQ(with.evaluate(p, false).measures, out.measures);

  filter::FilterConfig config = f.config;
  config.base.process_noise_covariance = p.process_noise_diagonal.asDiagonal();
  config.base.initial_estimate_covariance.diagonal() = p.initial_covariance_diagonal;
  const filter::ReplayResult replay = filter::replay(config, f.stream);
  double pose = 0.0, horizontal = 0.0;
  for (const filter::EstimateRow& row : replay.estimate) {
    const eval::Pose e = eval::pose_error(row.state.head<6>(), eval::truth_at(f.truth, row.t).head<6>());
    pose += e.dot(row.pose_covariance.partialPivLu().solve(e));
    const Eigen::Vector2d e2 = e.head<2>();
    horizontal += e2.dot(Eigen::Matrix2d(row.pose_covariance.topLeftCorner<2, 2>()).partialPivLu().solve(e2));
  }
  const double rows = static_cast<double>(replay.estimate.size());
  EXPECT_NEAR(out.measures[0], pose / (6.0 * rows), 1e-9 * out.measures[0]);
  EXPECT_NEAR(out.measures[1], horizontal / (2.0 * rows), 1e-9 * out.measures[1]);
}

// A part's NIS per dof (its own sweep: the d^2 terms of that part's corrections, no log det): the
// gradient against central differences (gated: rejected updates do not count), with the
// likelihood objective and no truth.
TEST(ReplayObjective, NisMeasureGradientsMatchCentralDifferences) {
  ObjectiveOptions options;
  options.kind = ObjectiveOptions::Kind::InnovationNll;
  options.measures = {Measure::nis("pose1"), Measure::nis("twist0"), Measure::nis("imu0.linear_acceleration")};
  {
    const LogFixture& f = gated_short_log();
    const ReplayObjective objective(f.config, f.stream, log::Table{}, options);
    const std::vector<NamedPoint> points = parameter_points(f);
    for (std::size_t k : {1u, 4u})
      for (int m = 0; m < 3; ++m)
        expect_gradient_matches(objective, points[k], f.stream, true, "nis " + options.measures[m].part,
                                kEvaluationNoise, m);
  }
}

// Without a gate every attempted correction is accepted, so a part's NIS per dof is the replay's
// own per-part statistics, sum d^2 / sum m; an unknown part is refused by name.
TEST(ReplayObjective, NisMeasureIsThePartsNisPerDof) {
  const LogFixture& f = short_log();
  ObjectiveOptions options;
  options.kind = ObjectiveOptions::Kind::InnovationNll;
  options.measures = {Measure::nis("pose1"), Measure::nis("twist0")};
  const ReplayObjective objective(f.config, f.stream, log::Table{}, options);
  const std::vector<double> measures = objective.evaluate(tuning::parameters_of(f.config, f.stream), false).measures;
  const filter::ReplayResult replay = filter::replay(f.config, f.stream);
  for (std::size_t m = 0; m < 2; ++m) {
    const filter::PartStatistics& s = replay.statistics[part_index(f.stream, options.measures[m].part)];
    ASSERT_EQ(s.rejected, 0u);
    ASSERT_GT(s.dof_sum, 0u);
    EXPECT_NEAR(measures[m], s.nis_sum / static_cast<double>(s.dof_sum), 1e-12 * measures[m]) << m;
  }
  options.measures = {Measure::nis("sonar")};
  try {
    ReplayObjective(f.config, f.stream, log::Table{}, options);
    ADD_FAILURE() << "an unknown part was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("no measurement part 'sonar' for its NIS (the filter has "), std::string::npos)
        << e.what();
  }
}

TEST(ReplayObjective, DynamicProcessNoiseGradientMatchesCentralDifferences) {
  LogFixture f = short_log();
  f.config.base.dynamic_process_noise_covariance = true;
  ObjectiveOptions options;
  options.axis_weights = {1, 1, 1, 10, 10, 10};
  const ReplayObjective objective(f.config, f.stream, f.truth, options);
  const std::vector<NamedPoint> points = parameter_points(f);
  expect_gradient_matches(objective, points[2], f.stream, false, "dynamic Q");

  // And its value against the filter.
  filter::FilterConfig config = f.config;
  config.base.process_noise_covariance = points[2].parameters.process_noise_diagonal.asDiagonal();
  config.base.initial_estimate_covariance = points[2].parameters.initial_covariance_diagonal.asDiagonal();
  const eval::Metrics m = eval::score(filter::replay(config, f.stream).estimate, f.truth);
  const double expected = weighted_mse(m, options.axis_weights);
  EXPECT_NEAR(objective.value(points[2].parameters), expected, 1e-12 * expected);
}

// The UKF through the same objective: value against its replay, gradient (reverse mode through
// the sigma points, their Cholesky factor, the circular means and the kept points) against central
// differences, alpha, kappa and beta included. ukf_localization_node's default alpha = 1e-3 makes
// the weights about 1e6 in size, so every evaluation carries rounding noise of about 1e6 eps
// relative; alpha = 0.3 keeps them of order 1 and the check nearly as tight as the EKF's.
LogFixture ukf_log(double alpha) {
  LogFixture f = short_log();
  f.config.type = filter::FilterType::Ukf;
  f.config.ukf.alpha = alpha;
  return f;
}

TEST(ReplayObjective, UkfValueEqualsItsReplay) {
  const LogFixture f = ukf_log(1e-3);
  const ReplayObjective objective(f.config, f.stream, f.truth, ObjectiveOptions{});
  const eval::Metrics m = eval::score(filter::replay(f.config, f.stream).estimate, f.truth);
  EXPECT_EQ(objective.value(tuning::parameters_of(f.config, f.stream)),
            weighted_mse(m, ObjectiveOptions{}.axis_weights));
}

TEST(ReplayObjective, UkfMseGradientMatchesCentralDifferences) {
  const LogFixture f = ukf_log(0.3);
  ObjectiveOptions options;
  options.axis_weights = {1, 1, 1, 10, 10, 10};
  const ReplayObjective objective(f.config, f.stream, f.truth, options);
  const std::vector<NamedPoint> points = parameter_points(f);
  for (const int k : {1, 4}) {
    const double noise = measured_noise(objective, points[k].parameters);
    std::printf("  ukf at alpha 0.3: measured evaluation noise %.3g\n", noise);
    expect_gradient_matches(objective, points[k], f.stream, false, "ukf mse", 2.0 * noise);
  }
}

TEST(ReplayObjective, UkfDefaultAlphaGradientMatchesWhereDifferencesCanTell) {
  // At alpha = 1e-3 one evaluation's rounding noise is about 1e-8 relative (measured_noise: the
  // departure of f from its tangent over tiny steps), so finite differences resolve only the
  // strongest parameters to 1e-5; the others are checked absolutely (see check_gradient). The
  // tight checks are those at alpha = 0.3, through the same code; both take twice the noise measured.
  const LogFixture f = ukf_log(1e-3);
  const ReplayObjective objective(f.config, f.stream, f.truth, ObjectiveOptions{});
  const std::vector<NamedPoint> points = parameter_points(f);
  const double noise = measured_noise(objective, points[1].parameters);
  std::printf("  ukf at alpha 1e-3: measured evaluation noise %.3g\n", noise);
  expect_gradient_matches(objective, points[1], f.stream, false, "ukf mse alpha 1e-3", 2.0 * noise);
}

TEST(ReplayObjective, UkfDynamicProcessNoiseGradientMatchesCentralDifferences) {
  LogFixture f = ukf_log(0.3);
  f.config.base.dynamic_process_noise_covariance = true;
  ObjectiveOptions options;
  options.axis_weights = {1, 1, 1, 10, 10, 10};
  const ReplayObjective objective(f.config, f.stream, f.truth, options);
  const std::vector<NamedPoint> points = parameter_points(f);
  expect_gradient_matches(objective, points[2], f.stream, false, "ukf dynamic Q",
                          2.0 * measured_noise(objective, points[2].parameters));
}

TEST(ReplayObjective, UkfInnovationNllGradientMatchesCentralDifferences) {
  const LogFixture f = ukf_log(0.3);
  ObjectiveOptions options;
  options.kind = ObjectiveOptions::Kind::InnovationNll;
  const ReplayObjective objective(f.config, f.stream, log::Table{}, options);
  const std::vector<NamedPoint> points = parameter_points(f);
  expect_gradient_matches(objective, points[2], f.stream, false, "ukf nll",
                          2.0 * measured_noise(objective, points[2].parameters));
}

// The UKF's NIS measures: its adjoint weighs the d^2 terms alone as the EKF's does.
TEST(ReplayObjective, UkfNisMeasureGradientsMatchCentralDifferences) {
  const LogFixture f = ukf_log(0.3);
  ObjectiveOptions options;
  options.kind = ObjectiveOptions::Kind::InnovationNll;
  options.measures = {Measure::nis("pose1"), Measure::nis("twist0")};
  const ReplayObjective objective(f.config, f.stream, log::Table{}, options);
  const std::vector<NamedPoint> points = parameter_points(f);
  const double noise = 2.0 * measured_noise(objective, points[2].parameters);
  for (int m = 0; m < 2; ++m)
    expect_gradient_matches(objective, points[2], f.stream, false, "ukf nis " + options.measures[m].part, noise, m);
}

TEST(ReplayObjective, DirectionalDerivativeAlongAllParametersAtOnce) {
  // All parameters moved together, p_i (1 + t u_i): d/dt at t = 0 is sum_i g_i p_i u_i.
  const LogFixture& f = gated_short_log();
  const ReplayObjective objective(f.config, f.stream, f.truth, ObjectiveOptions{});
  const FilterParameters p = parameter_points(f)[4].parameters;
  FilterParameters gradient;
  objective.value_and_gradient(p, gradient);
  const std::vector<double> x = tuning::to_vector(p), g = tuning::to_vector(gradient);
  std::vector<double> u(x.size());
  double analytic = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    u[i] = std::sin(1.0 + 3.0 * static_cast<double>(i));  // fixed, mixed signs
    analytic += g[i] * x[i] * u[i];
  }
  const double t = 1e-5;
  std::vector<double> plus = x, minus = x;
  for (std::size_t i = 0; i < x.size(); ++i) {
    plus[i] = x[i] * (1.0 + t * u[i]);
    minus[i] = x[i] * (1.0 - t * u[i]);
  }
  const FilterParameters pp = tuning::from_vector(plus, p), pm = tuning::from_vector(minus, p);
  ASSERT_EQ(objective.gate_decisions(pp), objective.gate_decisions(p));
  ASSERT_EQ(objective.gate_decisions(pm), objective.gate_decisions(p));
  const double numeric = (objective.value(pp) - objective.value(pm)) / (2.0 * t);
  EXPECT_NEAR(analytic, numeric, 1e-6 * std::fabs(numeric));
}

TEST(ReplayObjective, DeterministicAndConsistentWithValue) {
  const LogFixture& f = gated_short_log();
  ObjectiveOptions options;
  options.nees_weight = 0.3;
  const ReplayObjective a(f.config, f.stream, f.truth, options);
  const ReplayObjective b(f.config, f.stream, f.truth, options);
  const FilterParameters p = parameter_points(f)[4].parameters;
  FilterParameters ga, ga2, gb;
  const double va = a.value_and_gradient(p, ga);
  const double va2 = a.value_and_gradient(p, ga2);
  const double vb = b.value_and_gradient(p, gb);
  const double value = a.value(p);
  EXPECT_EQ(std::memcmp(&va, &value, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&va, &va2, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&va, &vb, sizeof(double)), 0);
  const std::vector<double> x1 = tuning::to_vector(ga), x2 = tuning::to_vector(ga2), x3 = tuning::to_vector(gb);
  ASSERT_EQ(x1.size(), x3.size());
  EXPECT_EQ(std::memcmp(x1.data(), x2.data(), x1.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(x1.data(), x3.data(), x1.size() * sizeof(double)), 0);
}

TEST(ReplayObjective, ADivergingFilterIsInfinitelyBadNotAnError) {
  // The optimiser must be able to step into a region where the filter diverges and back out.
  const LogFixture& f = short_log();
  const ReplayObjective objective(f.config, f.stream, f.truth, ObjectiveOptions{});
  FilterParameters p = tuning::parameters_of(f.config, f.stream);
  p.process_noise_diagonal.setConstant(1e300);
  EXPECT_EQ(objective.value(p), std::numeric_limits<double>::infinity());
  FilterParameters gradient;
  EXPECT_EQ(objective.value_and_gradient(p, gradient), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(gradient.process_noise_diagonal[0]));
}

TEST(ReplayObjective, ParameterVectorRoundTrip) {
  const LogFixture& f = short_log();
  const FilterParameters p = parameter_points(f)[4].parameters;
  const std::vector<double> v = tuning::to_vector(p);
  EXPECT_EQ(v.size(), tuning::parameter_count(p));
  EXPECT_EQ(v.size(), 30 + f.stream.parts.size() + 3);  // Q, P0, scales, alpha kappa beta
  EXPECT_EQ(tuning::to_vector(tuning::from_vector(v, p)), v);
  EXPECT_THROW(tuning::from_vector(std::vector<double>(3, 1.0), p), InvalidArgument);
}

TEST(ReplayObjective, RejectsWhatItCannotTune) {
  const LogFixture& f = short_log();
  filter::FilterConfig correlated = f.config;
  correlated.base.process_noise_covariance(kX, kY) = 1e-4;
  correlated.base.process_noise_covariance(kY, kX) = 1e-4;
  EXPECT_THROW(ReplayObjective(correlated, f.stream, f.truth, ObjectiveOptions{}), InvalidArgument);
  EXPECT_THROW(ReplayObjective(f.config, f.stream, log::Table{}, ObjectiveOptions{}), InvalidArgument);
  ObjectiveOptions nees;
  nees.kind = ObjectiveOptions::Kind::InnovationNll;
  nees.nees_weight = 1.0;
  EXPECT_THROW(ReplayObjective(f.config, f.stream, log::Table{}, nees), InvalidArgument);
  nees.nees_weight = -1.0;
  EXPECT_THROW(ReplayObjective(f.config, f.stream, f.truth, nees), InvalidArgument);
  EXPECT_THROW(ReplayObjective(f.config, filter::MeasurementStream{}, f.truth, ObjectiveOptions{}), InvalidArgument);

  const ReplayObjective objective(f.config, f.stream, f.truth, ObjectiveOptions{});
  FilterParameters p = tuning::parameters_of(f.config, f.stream);
  p.measurement_scale.pop_back();
  EXPECT_THROW(objective.value(p), InvalidArgument);
  p = tuning::parameters_of(f.config, f.stream);
  p.process_noise_diagonal[kX] = std::numeric_limits<double>::quiet_NaN();
  FilterParameters gradient;
  EXPECT_THROW(objective.value_and_gradient(p, gradient), InvalidArgument);
}

}  // namespace
}  // namespace navtune::tuning_test
