#include "navtune/filter/schedule.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/core/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace navtune::filter {
namespace {

constexpr std::int64_t kNanosecondsPerSecond = 1'000'000'000;

// FilterBase::processMeasurement's clock for one measurement stamped t.
struct MeasurementTiming {
  bool initialize = false;
  bool predict = false;
  double dt = 0.0;  // t - t_last, before validateDelta
  double next_last_time = 0.0;
};

MeasurementTiming measurement_timing(bool initialized, double last_time, double t) {
  MeasurementTiming timing;
  if (!initialized) {
    timing.initialize = true;
    timing.next_last_time = t;
    return timing;
  }
  timing.dt = t - last_time;
  timing.predict = timing.dt > 0.0;
  timing.next_last_time = timing.dt >= 0.0 ? t : last_time;
  return timing;
}

}  // namespace

std::int64_t timer_period_ns(double frequency) {
  // ros::Duration(double): whole seconds by floor, nanoseconds rounded.
  const double period = 1.0 / frequency;
  const double seconds = std::floor(period);
  return static_cast<std::int64_t>(seconds) * kNanosecondsPerSecond +
         static_cast<std::int64_t>(std::round((period - seconds) * 1e9));
}

double ros_seconds(std::int64_t ns) {
  const std::int64_t sec = ns / kNanosecondsPerSecond, nsec = ns % kNanosecondsPerSecond;
  return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
}

double validated_delta(double dt) { return dt > 100000.0 ? 0.01 : dt; }

Schedule make_schedule(const std::vector<double>& stamps, double frequency, double sensor_timeout) {
  if (!(frequency > 0.0) || !std::isfinite(frequency))
    throw InvalidArgument("frequency must be positive and finite, found " + std::to_string(frequency));
  Schedule schedule;
  if (stamps.empty()) return schedule;
  for (double t : stamps) {
    if (!std::isfinite(t)) throw InvalidArgument("a measurement stamp is not finite");
  }
  const std::int64_t period = timer_period_ns(frequency);
  if (period <= 0) throw InvalidArgument("frequency " + std::to_string(frequency) + " Hz is above 1 GHz");
  // The first tick that can see the first measurement (earlier ticks do nothing: the filter is
  // not initialised), and a bound on the ticks until the last one.
  const double first = stamps.front(), last = stamps.back();
  const double ticks_to_first = std::floor(first * 1e9 / static_cast<double>(period));
  const double span_ticks = (last - first) * 1e9 / static_cast<double>(period) + 2.0;
  if (std::fabs(ticks_to_first) > 9e18 / static_cast<double>(period) ||
      span_ticks > static_cast<double>(limits::kMaxRows))
    throw InvalidArgument("the stamps span " + shortest(last - first) + " s: at " + shortest(frequency) +
                          " Hz that is over " + std::to_string(limits::kMaxRows) +
                          " timer ticks (estimate rows), the most navtune holds");

  const std::size_t n = stamps.size();
  bool initialized = false;
  double last_time = 0.0;
  double last_published = -std::numeric_limits<double>::infinity();
  std::size_t next = 0;
  auto push = [&](StepKind kind, std::size_t index, double dt) {
    schedule.steps.push_back({kind, static_cast<std::uint32_t>(index), dt});
  };
  // ros::Timer first fires one period after it starts (at 0 here).
  for (std::int64_t k = std::max<std::int64_t>(1, static_cast<std::int64_t>(ticks_to_first)); next < n; ++k) {
    const double now = ros_seconds(k * period);
    const bool queue_empty = !(next < n && stamps[next] <= now);
    while (next < n && stamps[next] <= now) {
      const MeasurementTiming timing = measurement_timing(initialized, last_time, stamps[next]);
      if (timing.initialize) {
        push(StepKind::Initialize, next, 0.0);
        initialized = true;
      } else {
        if (timing.predict) {
          push(StepKind::Predict, next, validated_delta(timing.dt));
          ++schedule.predicts;
        }
        push(StepKind::Correct, next, 0.0);
        ++schedule.corrections;
      }
      last_time = timing.next_last_time;
      ++next;
    }
    if (queue_empty && initialized) {
      double dt = now - last_time;
      if (dt >= sensor_timeout) {
        dt = validated_delta(dt);
        push(StepKind::Predict, 0, dt);
        ++schedule.predicts;
        ++schedule.timer_predicts;
        last_time = last_time + dt;
      }
    }
    if (initialized && last_time > last_published) {
      last_published = last_time;
      push(StepKind::Publish, schedule.publish_times.size(), 0.0);
      schedule.publish_times.push_back(last_time);
    }
  }
  return schedule;
}

ProcessResult FilterClock::process(StateFilter& filter, const Measurement& measurement, Tape* tape) {
  const MeasurementTiming timing = measurement_timing(initialized_, last_time_, measurement.time);
  ProcessResult result;
  if (timing.initialize) {
    filter.initialize(measurement, tape);
    initialized_ = true;
    result.initialized_filter = true;
  } else {
    result.dt = timing.dt;
    if (timing.predict) {
      filter.predict(validated_delta(timing.dt), tape);
      result.predicted = true;
    }
    result.correction = filter.correct(measurement, tape);
  }
  last_time_ = timing.next_last_time;
  return result;
}

bool FilterClock::predict_to(StateFilter& filter, double time, Tape* tape) {
  if (!initialized_ || !(time > last_time_)) return false;
  filter.predict(validated_delta(time - last_time_), tape);
  last_time_ = time;
  return true;
}

}  // namespace navtune::filter
