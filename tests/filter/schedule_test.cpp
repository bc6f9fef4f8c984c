// The node's loop as the schedule computes it: tick times, the exact timeout comparison, the
// processMeasurement clock, publication.
#include "navtune/filter/schedule.hpp"
#include "navtune/filter/measurement_stream.hpp"

#include "navtune/core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace navtune::filter {
namespace {

// The steps the node's rules give, written out plainly from robot_localization's code: every tick
// processes the measurements stamped <= now; an idle tick predicts iff now - t_last >= timeout in
// doubles, then t_last := t_last + dt; a tick that advanced t_last publishes. Compared with the
// schedule step by step. Returns how many idle ticks fell short of the timeout by less than 1e-9 s
// (there navtune's old tolerance predicted and the node does not).
int check_timer_rule(const std::vector<double>& stamps, double frequency, double timeout) {
  std::vector<Step> expected;
  const std::int64_t period = timer_period_ns(frequency);
  std::size_t next = 0;
  bool initialized = false;
  double last = 0.0, published = 0.0;  // the node's last published stamp starts at 0
  int near_misses = 0;
  for (std::int64_t k = 1; next < stamps.size(); ++k) {
    const double now = ros_seconds(k * period);
    const bool idle = !(stamps[next] <= now);
    for (; next < stamps.size() && stamps[next] <= now; ++next) {
      const auto i = static_cast<std::uint32_t>(next);
      if (!initialized) {
        expected.push_back({StepKind::Initialize, i, 0.0});
        initialized = true;
        last = stamps[next];
        continue;
      }
      if (stamps[next] > last) expected.push_back({StepKind::Predict, i, stamps[next] - last});
      expected.push_back({StepKind::Correct, i, 0.0});
      if (stamps[next] >= last) last = stamps[next];
    }
    if (idle && initialized) {
      const double dt = now - last;
      if (dt >= timeout) {
        expected.push_back({StepKind::Predict, 0, dt});
        last = last + dt;
      } else if (dt >= timeout - 1e-9) {
        ++near_misses;
      }
    }
    if (initialized && last > published) {
      published = last;
      expected.push_back({StepKind::Publish, 0, 0.0});
    }
  }
  const Schedule schedule = make_schedule(stamps, frequency, timeout);
  EXPECT_EQ(schedule.steps.size(), expected.size());
  for (std::size_t s = 0; s < std::min(expected.size(), schedule.steps.size()); ++s) {
    const Step& a = schedule.steps[s];
    const Step& b = expected[s];
    EXPECT_EQ(a.kind, b.kind) << "step " << s;
    if (a.kind != b.kind) break;
    if (a.kind == StepKind::Predict) {
      EXPECT_EQ(a.dt, b.dt) << "step " << s;
    }
    if (a.kind == StepKind::Initialize || a.kind == StepKind::Correct) {
      EXPECT_EQ(a.index, b.index) << "step " << s;
    }
  }
  return near_misses;
}

TEST(Schedule, TickTimesAreWholeNanosecondPeriods) {
  EXPECT_EQ(timer_period_ns(30.0), 33'333'333);  // ros::Duration(1 / 30): nanoseconds rounded
  EXPECT_EQ(timer_period_ns(20.0), 50'000'000);
  EXPECT_EQ(timer_period_ns(0.5), 2'000'000'000);
  EXPECT_EQ(timer_period_ns(3.0), 333'333'333);
  EXPECT_EQ(ros_seconds(1'500'000'000), 1.0 + 1e-9 * 500'000'000.0);
  // ros::Time::toSec is sec + 1e-9 nsec, which is not always the nearest double to ns / 1e9.
  EXPECT_EQ(ros_seconds(3 * 33'333'333), 1e-9 * 99'999'999.0);
}

TEST(Schedule, TimeoutIsComparedExactlyAsTheNodeDoes) {
  // 200 Hz, sensor_timeout 0.005 s, a 1 Hz sensor: consecutive tick times differ by 0.005 s but for
  // rounding, so many idle ticks fall just short of the timeout and do not predict.
  std::vector<double> stamps;
  for (int k = 0; k <= 20; ++k) stamps.push_back(k);
  const int near_misses = check_timer_rule(stamps, 200.0, 0.005);
  EXPECT_GT(near_misses, 500) << "the comparison must be exact: these ticks predict under a 1e-9 tolerance";
  const Schedule s = make_schedule(stamps, 200.0, 0.005);
  const std::size_t idle = 20 * 199;
  EXPECT_LT(s.timer_predicts, idle * 9 / 10);
  EXPECT_GT(s.timer_predicts, idle / 10);
}

TEST(Schedule, TimerRuleHoldsOnEveryTickAtOtherRates) {
  std::vector<double> stamps;
  for (int k = 0; k < 40; ++k) stamps.push_back(0.7 * k + (k % 3 == 0 ? 0.013 : 0.0));
  check_timer_rule(stamps, 20.0, 0.05);
  check_timer_rule(stamps, 90.0, 1.0 / 90.0);
  check_timer_rule(stamps, 30.0, 0.2);
}

TEST(Schedule, ZeroTimeoutPredictsOnEveryIdleTick) {
  // With sensor_timeout 0 every idle tick predicts; only idle ticks do.
  const Schedule s = make_schedule({0.0, 1.0}, 10.0, 0.0);
  EXPECT_EQ(s.timer_predicts, 8u);  // ticks at 0.2 .. 0.9 (0.1 initialised, 1.0 processed t = 1)
  EXPECT_EQ(s.corrections, 1u);
}

TEST(Schedule, QueueProcessesATicksMeasurementsByStamp) {
  // Tick 1.0 sees the two 1.0 stamps (equal stamps: correct only); tick 1.1 the other three,
  // which the node's queue takes in stamp order: 1.01 before 1.02.
  const Schedule s = make_schedule({1.0, 1.0, 1.02, 1.01, 1.03}, 10.0, 1.0);
  std::vector<StepKind> kinds;
  std::vector<std::uint32_t> order;
  for (const Step& step : s.steps) {
    kinds.push_back(step.kind);
    if (step.kind == StepKind::Correct || step.kind == StepKind::Initialize) order.push_back(step.index);
  }
  const std::vector<StepKind> expected = {StepKind::Initialize, StepKind::Correct, StepKind::Publish, StepKind::Predict,
                                          StepKind::Correct,    StepKind::Predict, StepKind::Correct, StepKind::Predict,
                                          StepKind::Correct,    StepKind::Publish};
  EXPECT_EQ(kinds, expected);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 1, 3, 2, 4}));
  EXPECT_EQ(s.publish_times, (std::vector<double>{1.0, 1.03}));
  EXPECT_EQ(s.steps[3].dt, 1.01 - 1.0);
  EXPECT_EQ(s.steps[5].dt, 1.02 - 1.01);
  EXPECT_EQ(s.steps[7].dt, 1.03 - 1.02);
}

TEST(Schedule, LateMeasurementIsCorrectedWithoutGoingBackInTime) {
  // Stamped 1.02 but received at 1.15, after 1.05 was fused: processMeasurement's clock corrects
  // with it (dt < 0: no predict) and keeps the last time at 1.05.
  MeasurementStream stream;
  stream.time = {1.0, 1.05, 1.02};
  stream.arrival = {1.0, 1.05, 1.15};
  const Schedule s = make_schedule(stream, 10.0, 1.0);
  std::vector<StepKind> kinds;
  for (const Step& step : s.steps) kinds.push_back(step.kind);
  const std::vector<StepKind> expected = {StepKind::Initialize, StepKind::Publish, StepKind::Predict,
                                          StepKind::Correct,    StepKind::Publish, StepKind::Correct};
  EXPECT_EQ(kinds, expected);
  EXPECT_EQ(s.steps[2].dt, 1.05 - 1.0);
  EXPECT_EQ(s.publish_times, (std::vector<double>{1.0, 1.05}));
  // Received at the stamp, the same measurements are fused in stamp order instead.
  stream.arrival.clear();
  const Schedule in_time = make_schedule(stream, 10.0, 1.0);
  EXPECT_EQ(in_time.publish_times, (std::vector<double>{1.0, 1.05}));
  EXPECT_EQ(in_time.steps[2].dt, 1.02 - 1.0);
}

TEST(Schedule, ValidateDeltaClampsHugeGaps) {
  EXPECT_EQ(validated_delta(100000.0), 100000.0);
  EXPECT_EQ(validated_delta(100000.5), 0.01);
  const Schedule s = make_schedule({0.0, 200000.0}, 1e-3, 1e9);
  // Initialised at t = 0 (nothing published there), then the predict to the second stamp.
  ASSERT_EQ(s.steps[1].kind, StepKind::Predict);
  EXPECT_EQ(s.steps[1].dt, 0.01);
  EXPECT_EQ(s.publish_times, (std::vector<double>{200000.0}));  // stamped at the measurement
}

TEST(Schedule, RefusesATimerThatWouldTickTooOften) {
  EXPECT_THROW(make_schedule({0.0, 1e7}, 1000.0, 0.001), InvalidArgument);
  EXPECT_THROW(make_schedule({0.0, 1.0}, 0.0, 0.001), InvalidArgument);
  EXPECT_THROW(make_schedule({0.0, std::nan("")}, 10.0, 0.1), InvalidArgument);
}

}  // namespace
}  // namespace navtune::filter
