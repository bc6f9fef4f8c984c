// The checkpointed gradient (filter/checkpoint.hpp) against the one from a whole tape: the same
// bits, for the EKF and the UKF, with lever-arm state terms and likelihood objectives, under bounds
// small enough to cut the run into many segments; and the tape stays within its bound.
#include "tuning_test_support.hpp"

#include "navtune/core/error.hpp"
#include "navtune/filter/checkpoint.hpp"
#include "navtune/filter/ekf15.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

namespace navtune::tuning_test {
namespace {

using tuning::FilterParameters;
using tuning::GradientMemory;
using tuning::GradientOptions;
using tuning::ObjectiveOptions;
using tuning::ReplayObjective;

constexpr std::size_t kWholeTape = 0;   // no bound
constexpr std::size_t kOneStep = 1;     // every recording step a segment of its own
constexpr std::size_t kSmall = 40'000;  // segments of a few dozen steps

const LogFixture& short_ekf_log() {
  static const LogFixture f = make_log({{0, 0}, {8, 0}, {8, 6}}, 3, 20.0);
  return f;
}

LogFixture with_ukf(LogFixture f) {
  f.config.type = filter::FilterType::Ukf;
  f.config.ukf.alpha = 0.3;
  return f;
}

FilterParameters perturbed(const LogFixture& f) {
  FilterParameters p = tuning::parameters_of(f.config, f.stream);
  p.initial_covariance_diagonal.setConstant(0.1);
  for (std::size_t i = 0; i < p.measurement_scale.size(); ++i) p.measurement_scale[i] = i % 2 ? 0.7 : 1.5;
  return p;
}

ReplayObjective objective(const LogFixture& f, ObjectiveOptions options, std::size_t tape_bytes) {
  const bool nll_only = options.kind == ObjectiveOptions::Kind::InnovationNll && options.nees_weight == 0.0;
  return ReplayObjective(f.config, f.stream, nll_only ? log::Table{} : f.truth, options, GradientOptions{tape_bytes});
}

void expect_same_bits(double a, double b, const std::string& what) {
  EXPECT_EQ(a, b) << what;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << what;
}

// The checkpointed objective under each bound gives the whole tape's value and gradient bit for bit.
void expect_bit_identical(const LogFixture& f, ObjectiveOptions options, const std::string& what) {
  const FilterParameters p = perturbed(f);
  const ReplayObjective whole = objective(f, options, kWholeTape);
  FilterParameters expected;
  const double expected_value = whole.value_and_gradient(p, expected);
  ASSERT_TRUE(std::isfinite(expected_value)) << what;
  ASSERT_EQ(whole.gradient_memory().segments, 1u);
  const std::vector<double> want = tuning::to_vector(expected);
  for (std::size_t bound : {kOneStep, kSmall}) {
    const ReplayObjective cut = objective(f, options, bound);
    FilterParameters gradient;
    const double value = cut.value_and_gradient(p, gradient);
    const GradientMemory memory = cut.gradient_memory();
    const std::string at =
        what + " at a bound of " + std::to_string(bound) + " B (" + std::to_string(memory.segments) + " segments)";
    EXPECT_GT(memory.segments, 20u) << at;
    expect_same_bits(value, expected_value, at + ": value");
    const std::vector<double> got = tuning::to_vector(gradient);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      expect_same_bits(got[i], want[i], at + ": d/d " + parameter_name(p, f.stream, i));
  }
}

TEST(CheckpointedGradient, EkfMseWithNeesIsBitIdentical) {
  ObjectiveOptions options;
  options.nees_weight = 0.5;
  expect_bit_identical(short_ekf_log(), options, "ekf mse + nees");
}

// Each consistency measure's sweep re-runs the segments again: the same bits as from the whole tape.
TEST(CheckpointedGradient, ConsistencyMeasureGradientsAreBitIdentical) {
  ObjectiveOptions options;
  options.measures = {tuning::Measure::nees_horizontal(), tuning::Measure::nees_pose()};
  for (const LogFixture& f : {short_ekf_log(), with_ukf(lever_arm_log())}) {
    const FilterParameters p = perturbed(f);
    const tuning::ReplayOutputs want = objective(f, options, kWholeTape).evaluate(p, true);
    const tuning::ReplayOutputs got = objective(f, options, kSmall).evaluate(p, true);
    ASSERT_EQ(got.measures.size(), 2u);
    expect_same_bits(got.value, want.value, "objective");
    for (std::size_t k = 0; k < 2; ++k) {
      expect_same_bits(got.measures[k], want.measures[k], "measure " + std::to_string(k));
      const std::vector<double> a = tuning::to_vector(got.measure_gradients[k]);
      const std::vector<double> b = tuning::to_vector(want.measure_gradients[k]);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i)
        expect_same_bits(a[i], b[i], "measure " + std::to_string(k) + ": d/d " + parameter_name(p, f.stream, i));
    }
  }
}

TEST(CheckpointedGradient, EkfWithLeverArmsIsBitIdentical) {
  expect_bit_identical(lever_arm_log(), ObjectiveOptions{}, "ekf lever arms mse");
  ObjectiveOptions nll;
  nll.kind = ObjectiveOptions::Kind::InnovationNll;
  expect_bit_identical(lever_arm_log(), nll, "ekf lever arms nll");
}

TEST(CheckpointedGradient, UkfWithLeverArmsIsBitIdentical) {
  const LogFixture f = with_ukf(lever_arm_log());
  expect_bit_identical(f, ObjectiveOptions{}, "ukf lever arms mse");
  ObjectiveOptions nll;
  nll.kind = ObjectiveOptions::Kind::InnovationNll;
  expect_bit_identical(f, nll, "ukf lever arms nll");
}

// The one-step plan that the tests above use cuts where the couplings across steps are: right
// after a UKF correction that used the points the predict before it kept (the next correction of
// that tick then sees the restored flag), between a predict and the correction that uses its
// kept points, and between the Differentiate steps whose difference is the angular acceleration.
TEST(CheckpointedGradient, TheOneStepPlanCutsAtEveryCoupling) {
  const LogFixture& f = lever_arm_log();
  const filter::Schedule schedule = filter::make_schedule(f.stream, f.config.frequency, f.config.sensor_timeout);
  const filter::SegmentPlan plan = filter::plan_segments(schedule, f.stream, filter::FilterType::Ukf, kOneStep);
  std::vector<int> segment_of(schedule.steps.size());
  for (std::size_t k = 0; k < plan.segments(); ++k)
    for (std::size_t s = plan.starts[k]; s < plan.end_of(k); ++s) segment_of[s] = static_cast<int>(k);
  using filter::StepKind;
  std::size_t after_kept = 0, before_kept = 0, between_differentiations = 0;
  std::size_t last_predict = 0, last_differentiate = schedule.steps.size();
  bool corrected_since_predict = true;
  for (std::size_t s = 0; s < schedule.steps.size(); ++s) {
    const StepKind kind = schedule.steps[s].kind;
    if (kind == StepKind::Predict) {
      last_predict = s;
      corrected_since_predict = false;
    } else if (kind == StepKind::Correct && !corrected_since_predict) {  // uses the kept points
      corrected_since_predict = true;
      before_kept += segment_of[last_predict] != segment_of[s];
      for (std::size_t n = s + 1; n < schedule.steps.size(); ++n) {
        if (schedule.steps[n].kind != StepKind::Correct) continue;
        after_kept += segment_of[n] != segment_of[s];  // the next correction starts a segment
        break;
      }
    } else if (kind == StepKind::Differentiate) {
      if (last_differentiate < s) between_differentiations += segment_of[last_differentiate] != segment_of[s];
      last_differentiate = s;
    }
  }
  EXPECT_GT(after_kept, 100u);
  EXPECT_GT(before_kept, 100u);
  EXPECT_GT(between_differentiations, 100u);
}

TEST(CheckpointedGradient, TheTapeStaysWithinItsBound) {
  const LogFixture f = with_ukf(lever_arm_log());
  const FilterParameters p = perturbed(f);
  const ReplayObjective whole = objective(f, ObjectiveOptions{}, kWholeTape);
  FilterParameters g;
  whole.value_and_gradient(p, g);
  const std::size_t whole_bytes = whole.gradient_memory().peak_tape_bytes;
  const filter::Schedule schedule = filter::make_schedule(f.stream, f.config.frequency, f.config.sensor_timeout);
  for (std::size_t bound : {kSmall, std::size_t{1'000'000}}) {
    ASSERT_LT(bound, whole_bytes) << "the log must need more tape than the bound";
    const ReplayObjective cut = objective(f, ObjectiveOptions{}, bound);
    cut.value_and_gradient(p, g);
    const GradientMemory m = cut.gradient_memory();
    EXPECT_EQ(m.bound_bytes, bound);
    EXPECT_GT(m.segments, whole_bytes / bound);
    // Segments are planned for the largest record a step can write (a UKF correction's sums over
    // fresh points); most write less (its moments), so the tape used can stay well below.
    const filter::SegmentPlan planned = filter::plan_segments(schedule, f.stream, f.config.type, bound);
    EXPECT_GT(planned.tape_bytes(), bound / 2) << "segments as long as the bound allows";
    EXPECT_LE(m.peak_tape_bytes, planned.tape_bytes());
    EXPECT_LE(m.peak_tape_bytes, bound);
    EXPECT_EQ(m.checkpoint_bytes, m.segments * sizeof(filter::Checkpoint));
    EXPECT_EQ(cut.tape_bytes(), m.peak_tape_bytes);
  }
  // What the tape allocates, not only what it uses, stays within the bound.
  const filter::SegmentPlan plan = filter::plan_segments(schedule, f.stream, f.config.type, kSmall);
  EXPECT_LE(plan.tape_bytes(), kSmall);
  filter::MeasurementFeed feed(f.stream);
  const std::unique_ptr<filter::StateFilter> run = filter::make_filter(f.config);
  filter::ScheduleObserver quiet;
  const std::vector<filter::Checkpoint> checkpoints = filter::run_with_checkpoints(schedule, plan, feed, *run, quiet);
  const std::unique_ptr<filter::FilterAdjoint> adjoint = filter::make_adjoint(f.config);
  filter::AdjointObserver none;
  filter::AdjointSweep sweep(*adjoint, none, &feed);
  filter::Tape tape;
  const std::size_t peak = filter::take_back_segments(schedule, plan, checkpoints, feed, *run, tape, sweep);
  EXPECT_LE(peak, kSmall);
  EXPECT_LE(tape.capacity_bytes(), kSmall);
}

TEST(CheckpointedGradient, ABoundBelowOneStepGivesSegmentsOfOneStep) {
  const LogFixture& f = short_ekf_log();
  const filter::Schedule schedule = filter::make_schedule(f.stream, f.config.frequency, f.config.sensor_timeout);
  const filter::SegmentPlan plan = filter::plan_segments(schedule, f.stream, f.config.type, kOneStep);
  std::size_t recording_steps = 0;
  for (const filter::Step& step : schedule.steps)
    recording_steps += step.kind == filter::StepKind::Predict || step.kind == filter::StepKind::Correct ||
                       step.kind == filter::StepKind::Initialize;
  EXPECT_EQ(plan.segments(), recording_steps);
  EXPECT_EQ(plan.max_records, 1u);
  EXPECT_EQ(plan.max_doubles, filter::kEkfPredictRecord);  // the largest record, a predict's
  // No bound, and a bound the whole run fits in: one segment.
  EXPECT_EQ(filter::plan_segments(schedule, f.stream, f.config.type, 0).segments(), 1u);
  EXPECT_EQ(filter::plan_segments(schedule, f.stream, f.config.type, GradientOptions{}.tape_memory_bytes).segments(),
            1u);
}

// A tape that does not match the steps taken back is an error, not a silent misalignment.
TEST(CheckpointedGradient, ATapeOutOfStepWithTheRangeIsRefused) {
  const LogFixture& f = short_ekf_log();
  const filter::Schedule schedule = filter::make_schedule(f.stream, f.config.frequency, f.config.sensor_timeout);
  filter::MeasurementFeed feed(f.stream);
  const std::unique_ptr<filter::StateFilter> run = filter::make_filter(f.config);
  filter::ScheduleObserver quiet;
  filter::Tape tape;
  filter::run_schedule(schedule, feed, *run, quiet, &tape);
  const std::unique_ptr<filter::FilterAdjoint> adjoint = filter::make_adjoint(f.config);
  filter::AdjointObserver none;
  filter::AdjointSweep sweep(*adjoint, none, &feed);
  EXPECT_THROW(sweep.take_back(schedule, schedule.steps.size() / 2, schedule.steps.size(), tape), InvalidArgument);
}

}  // namespace
}  // namespace navtune::tuning_test
