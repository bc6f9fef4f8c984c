#include "navtune/filter/schedule.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/filter/measurement_stream.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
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

namespace {

struct ScheduleInput {
  const std::vector<double>& stamps;
  const std::vector<double>& arrivals;     // empty: the stamps
  const std::vector<std::uint8_t>& terms;  // empty: none
};

// The node's queue: the earliest stamp first, equal stamps in arrival (stream) order.
class MeasurementQueue {
 public:
  explicit MeasurementQueue(const std::vector<double>& stamps) : stamps_(stamps) {}
  void push(std::size_t i) { heap_.push(static_cast<std::uint32_t>(i)); }
  bool empty() const { return heap_.empty(); }
  std::size_t top() const { return heap_.top(); }
  void pop() { heap_.pop(); }

 private:
  struct Later {
    const std::vector<double>* stamps;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      const double ta = (*stamps)[a], tb = (*stamps)[b];
      return ta > tb || (ta == tb && a > b);
    }
  };
  const std::vector<double>& stamps_;
  std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, Later> heap_{Later{&stamps_}};
};

Schedule build_schedule(const ScheduleInput& in, double frequency, double sensor_timeout) {
  if (!(frequency > 0.0) || !std::isfinite(frequency))
    throw InvalidArgument("frequency must be positive and finite, found " + std::to_string(frequency));
  Schedule schedule;
  const std::vector<double>& stamps = in.stamps;
  const std::size_t n = stamps.size();
  if (n == 0) return schedule;
  // Callbacks run in stream order, so a measurement arrives no earlier than the one before it.
  std::vector<double> arrival(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = in.arrivals.empty() ? stamps[i] : in.arrivals[i];
    if (!std::isfinite(stamps[i]) || !std::isfinite(a)) throw InvalidArgument("a measurement stamp is not finite");
    arrival[i] = i > 0 ? std::max(a, arrival[i - 1]) : a;
  }
  const bool differentiate =
      std::any_of(in.terms.begin(), in.terms.end(), [](std::uint8_t t) { return (t & kAccelerationLeverArm) != 0; });
  const std::int64_t period = timer_period_ns(frequency);
  if (period <= 0) throw InvalidArgument("frequency " + std::to_string(frequency) + " Hz is above 1 GHz");
  // The first tick that can see the first measurement (earlier ticks do nothing: the filter is
  // not initialised), and a bound on the ticks until the last one is processed.
  const double first = arrival.front();
  const double last = std::max(arrival.back(), *std::max_element(stamps.begin(), stamps.end()));
  const double ticks_to_first = std::floor(first * 1e9 / static_cast<double>(period));
  const double span_ticks = (last - first) * 1e9 / static_cast<double>(period) + 2.0;
  if (std::fabs(ticks_to_first) > 9e18 / static_cast<double>(period) ||
      span_ticks > static_cast<double>(limits::kMaxRows))
    throw InvalidArgument("the stamps span " + shortest(last - first) + " s: at " + shortest(frequency) +
                          " Hz that is over " + std::to_string(limits::kMaxRows) +
                          " timer ticks (estimate rows), the most navtune holds");

  bool initialized = false;
  double last_time = 0.0, last_differentiated = 0.0;
  // robot_localization's last published stamp starts at 0 and an estimate must be later than it:
  // none is published at t = 0 (a simulated log's first sample initialises the filter there).
  double last_published = 0.0;
  std::size_t next = 0;
  MeasurementQueue queue(stamps);
  auto push = [&](StepKind kind, std::size_t index, double dt) {
    schedule.steps.push_back({kind, static_cast<std::uint32_t>(index), dt});
  };
  // ros::Timer first fires one period after it starts (at 0 here).
  for (std::int64_t k = std::max<std::int64_t>(1, static_cast<std::int64_t>(ticks_to_first));
       next < n || !queue.empty(); ++k) {
    const double now = ros_seconds(k * period);
    for (; next < n && arrival[next] <= now; ++next) {
      if (!in.terms.empty() && in.terms[next] != kNoStateTerm) push(StepKind::Arrive, next, 0.0);
      queue.push(next);
    }
    const bool queue_empty = queue.empty();
    while (!queue.empty() && stamps[queue.top()] <= now) {
      const std::size_t i = queue.top();
      queue.pop();
      const MeasurementTiming timing = measurement_timing(initialized, last_time, stamps[i]);
      if (timing.initialize) {
        push(StepKind::Initialize, i, 0.0);
        initialized = true;
      } else {
        if (timing.predict) {
          push(StepKind::Predict, i, validated_delta(timing.dt));
          ++schedule.predicts;
        }
        push(StepKind::Correct, i, 0.0);
        ++schedule.corrections;
      }
      last_time = timing.next_last_time;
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
    if (differentiate && initialized) {
      push(StepKind::Differentiate, 0, now - last_differentiated);
      last_differentiated = now;
    }
    if (initialized && last_time > last_published) {
      last_published = last_time;
      push(StepKind::Publish, schedule.publish_times.size(), 0.0);
      schedule.publish_times.push_back(last_time);
    }
  }
  return schedule;
}

}  // namespace

Schedule make_schedule(const MeasurementStream& stream, double frequency, double sensor_timeout) {
  return build_schedule({stream.time, stream.arrival, stream.state_terms}, frequency, sensor_timeout);
}

Schedule make_schedule(const std::vector<double>& stamps, double frequency, double sensor_timeout) {
  static const std::vector<double> no_arrivals;
  static const std::vector<std::uint8_t> no_terms;
  return build_schedule({stamps, no_arrivals, no_terms}, frequency, sensor_timeout);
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
