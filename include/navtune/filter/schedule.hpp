#pragma once
// The node's loop, computed once per measurement stream and filter configuration: the ordered
// steps robot_localization's node takes (initialise, predict over dt, correct measurement i,
// publish estimate row r). Replay, the tuning objective and its adjoint all run these steps, so
// the timing rules live here alone.
//
// The rules (robot_localization_node: RosFilter::periodicUpdate and integrateMeasurements,
// FilterBase::processMeasurement; see docs/filter.md):
//   - The timer ticks at now_k = k * T, T = ros::Duration(1 / frequency) in whole nanoseconds
//     (rounded), now_k converted to seconds as ros::Time::toSec does (sec + 1e-9 nsec).
//   - Before tick k the callbacks of the measurements that arrived by now_k run, in stream order:
//     each goes into the queue, and one whose part has state terms takes them from the filter's
//     state at that moment (an Arrive step).
//   - A tick takes from the queue, by stamp (equal stamps in stream order; robot_localization
//     leaves those to its heap), every measurement stamped <= now_k. The first one ever
//     initialises the filter; later ones predict over dt = t - t_last when dt > 0, then correct;
//     t_last := t when dt >= 0 (older data are fused against the newer state, no retrodiction).
//   - A tick whose queue was empty predicts over dt = now_k - t_last iff the filter is
//     initialised and dt >= sensor_timeout (compared exactly, as doubles), and then sets
//     t_last := t_last + dt (not now_k: the node's own arithmetic).
//   - When a part needs the angular acceleration (an accelerometer's lever arm), each tick of an
//     initialised filter ends with differentiateMeasurements: alpha = (omega - omega_prev) / dt,
//     dt = now_k - the previous such tick (0 at first) (a Differentiate step).
//   - Every dt is first passed through noetic's validateDelta (dt > 1e5 s becomes 0.01 s).
//   - After a tick, the estimate is published stamped t_last if t_last is newer than the last
//     published stamp (the node suppresses "corrected" publications otherwise).
#include "navtune/filter/state_filter.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace navtune::filter {

enum class StepKind : std::uint8_t { Initialize, Predict, Correct, Publish, Arrive, Differentiate };

struct Step {
  StepKind kind = StepKind::Publish;
  std::uint32_t index = 0;  // Initialize, Correct, Arrive: the measurement; Publish: the estimate row
  double dt = 0.0;          // Predict, Differentiate
};

struct Schedule {
  std::vector<Step> steps;
  std::vector<double> publish_times;  // the stamp of each estimate row
  std::size_t predicts = 0;
  std::size_t corrections = 0;
  std::size_t timer_predicts = 0;  // of which on idle ticks
};

/// robot_localization's Duration(1 / frequency), in nanoseconds.
std::int64_t timer_period_ns(double frequency);
/// ros::Time(ns).toSec().
double ros_seconds(std::int64_t ns);
/// noetic's FilterBase::validateDelta: a dt above 1e5 s becomes 0.01 s.
double validated_delta(double dt);

struct MeasurementStream;

/// Builds the schedule for a stream (arrivals, stamps, state terms). Throws InvalidArgument when
/// frequency is not positive, a stamp is not finite, or the timer would tick more than navtune's
/// row limit over the stream's span.
Schedule make_schedule(const MeasurementStream& stream, double frequency, double sensor_timeout);
/// The same for measurements that arrive at their stamps, in this order, without state terms.
Schedule make_schedule(const std::vector<double>& stamps, double frequency, double sensor_timeout);

/// FilterBase::processMeasurement for callers that feed a filter one measurement at a time
/// (tests, tools): the same clock rule the schedule applies per measurement.
struct ProcessResult {
  bool initialized_filter = false;  ///< this measurement initialised the filter; nothing fused
  bool predicted = false;           ///< a prediction over dt > 0 ran before the correction
  double dt = 0.0;                  ///< measurement time - previous t_last (0 when initialising)
  CorrectionResult correction;      ///< meaningful only when !initialized_filter
};

class FilterClock {
 public:
  bool initialized() const { return initialized_; }
  double last_time() const { return last_time_; }
  ProcessResult process(StateFilter& filter, const Measurement& measurement, Tape* tape = nullptr);
  /// The timer path without its timeout test: predicts to `time` if initialised and later.
  bool predict_to(StateFilter& filter, double time, Tape* tape = nullptr);
  /// Marks the filter initialised at `time` (after its estimate was set directly, as set_pose does).
  void start(double time) { initialized_ = true, last_time_ = time; }
  void reset() { initialized_ = false, last_time_ = 0.0; }

 private:
  bool initialized_ = false;
  double last_time_ = 0.0;
};

}  // namespace navtune::filter
