#include "navtune/filter/replay.hpp"

#include "navtune/core/number_text.hpp"

#include <cmath>
#include <string>

namespace navtune::filter {
namespace {

// Keeps what replay() returns: the published estimate, per-part statistics, the trace.
class ReplayRecorder final : public ScheduleObserver {
 public:
  ReplayRecorder(const MeasurementStream& stream, MeasurementFeed& feed, ReplayResult& result, bool keep_trace,
                 ScheduleObserver* corrections)
      : stream_(stream), feed_(feed), result_(result), keep_trace_(keep_trace), corrections_(corrections) {}

  void initialized(std::size_t i) override {
    last_measurement_ = i;
    if (keep_trace_) result_.trace.push_back(trace_row(i, nullptr));
  }

  void corrected(std::size_t i, const CorrectionResult& r) override {
    last_measurement_ = i;
    result_.statistics[stream_.part[i]].add(r.accepted, r.mahalanobis_squared, r.measured_count);
    if (keep_trace_) result_.trace.push_back(trace_row(i, &r));
    if (corrections_) corrections_->corrected(i, r);
  }

  void published(std::size_t row, const StateFilter& filter) override {
    if (!healthy(filter)) throw divergence(result_.schedule.publish_times[row], filter);
    EstimateRow e;
    e.t = result_.schedule.publish_times[row];
    e.state = filter.state();
    e.variance = filter.covariance().diagonal();
    e.pose_covariance = filter.covariance().topLeftCorner<6, 6>();
    result_.estimate.push_back(e);
  }

 private:
  // The measurement as fed (the feed still holds it: the trace row is taken right after its step).
  TraceRow trace_row(std::size_t i, const CorrectionResult* r) {
    const MeasurementPart& part = stream_.parts[stream_.part[i]];
    const Measurement& m = feed_.at(i);
    TraceRow row;
    row.time = m.time;
    row.part = stream_.part[i];
    row.initialized_filter = r == nullptr;
    row.accepted = r == nullptr || r->accepted;
    row.mahalanobis_squared = r ? r->mahalanobis_squared : 0.0;
    row.measured = r ? r->measured_count : static_cast<int>(part.indices.size());
    for (int k : part.indices) {
      row.values[k] = m.values[k];
      row.variances[k] = m.covariance(k, k);
    }
    if (r) {
      for (int j = 0; j < r->measured_count; ++j) {
        const int idx = r->measured_indices[j];
        row.innovation[idx] = r->innovation[j];
        row.innovation_variance[idx] = r->innovation_variance[j];
      }
    }
    return row;
  }

  FilterDivergence divergence(double t, const StateFilter& filter) const {
    std::string what;
    for (int k = 0; k < kStateSize && what.empty(); ++k) {
      const std::string name(kStateNames[k]);
      if (!std::isfinite(filter.state()[k])) what = name + " = " + shortest(filter.state()[k]);
      const double v = filter.covariance()(k, k);
      if (!std::isfinite(v) || v < 0.0) what = "the variance of " + name + " = " + shortest(v);
    }
    const std::size_t i = last_measurement_;
    return FilterDivergence("the filter diverged by t = " + shortest(t) + " s (" + what + ") after measurement " +
                            std::to_string(i) + " (" + stream_.parts[stream_.part[i]].name +
                            " at t = " + shortest(stream_.time[i]) + " s); no estimate was written past it");
  }

  const MeasurementStream& stream_;
  MeasurementFeed& feed_;
  ReplayResult& result_;
  bool keep_trace_;
  ScheduleObserver* corrections_;
  std::size_t last_measurement_ = 0;
};

}  // namespace

bool healthy(const StateFilter& filter) {
  const StateVector& x = filter.state();
  const StateMatrix& p = filter.covariance();
  for (int k = 0; k < kStateSize; ++k) {
    if (!std::isfinite(x[k]) || !std::isfinite(p(k, k)) || p(k, k) < 0.0) return false;
  }
  return true;
}

void run_schedule(const Schedule& schedule, MeasurementFeed& feed, StateFilter& filter, ScheduleObserver& observer,
                  Tape* tape) {
  NodeState node;
  run_steps(schedule, 0, schedule.steps.size(), feed, filter, node, observer, tape);
}

void run_steps(const Schedule& schedule, std::size_t first, std::size_t last, MeasurementFeed& feed,
               StateFilter& filter, NodeState& node, ScheduleObserver& observer, Tape* tape) {
  for (std::size_t s = first; s < last; ++s) {
    const Step& step = schedule.steps[s];
    switch (step.kind) {
      case StepKind::Arrive:
        feed.arrive(step.index, filter.state(), node.angular_acceleration);
        break;
      case StepKind::Differentiate: {
        const Vec3 rate = filter.state().segment<3>(kVroll);
        node.angular_acceleration = (rate - node.previous_rate) / step.dt;
        node.previous_rate = rate;
        break;
      }
      case StepKind::Initialize:
        filter.initialize(feed.at(step.index), tape);
        observer.initialized(step.index);
        break;
      case StepKind::Predict:
        filter.predict(step.dt, tape);
        break;
      case StepKind::Correct:
        observer.corrected(step.index, filter.correct(feed.at(step.index), tape));
        break;
      case StepKind::Publish:
        observer.published(step.index, filter);
        break;
    }
  }
}

ReplayResult replay(const FilterConfig& config, const MeasurementStream& stream, bool keep_trace,
                    ScheduleObserver* corrections) {
  ReplayResult result;
  result.statistics.resize(stream.parts.size());
  result.schedule = make_schedule(stream, config.frequency, config.sensor_timeout);
  result.estimate.reserve(result.schedule.publish_times.size());
  if (keep_trace) result.trace.reserve(stream.size());
  MeasurementFeed feed(stream);
  const std::unique_ptr<StateFilter> filter = make_filter(config);
  ReplayRecorder recorder(stream, feed, result, keep_trace, corrections);
  run_schedule(result.schedule, feed, *filter, recorder);
  return result;
}

}  // namespace navtune::filter
