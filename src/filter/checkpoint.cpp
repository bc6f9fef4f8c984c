#include "navtune/filter/checkpoint.hpp"

#include "navtune/core/error.hpp"
#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/ukf15.hpp"

namespace navtune::filter {

std::size_t record_doubles_bound(FilterType type, const Step& step, const MeasurementStream& stream) {
  const bool ukf = type == FilterType::Ukf;
  switch (step.kind) {
    case StepKind::Predict:
      return ukf ? kUkfPredictRecord : kEkfPredictRecord;
    case StepKind::Correct: {
      const int m = static_cast<int>(stream.parts[stream.part[step.index]].indices.size());
      return ukf ? ukf_correction_record(m, true) : ekf_correction_record(m);
    }
    default:
      return 0;  // an initialisation records no payload; the other steps record nothing
  }
}

namespace {

bool records(StepKind kind) {
  return kind == StepKind::Predict || kind == StepKind::Correct || kind == StepKind::Initialize;
}

}  // namespace

SegmentPlan plan_segments(const Schedule& schedule, const MeasurementStream& stream, FilterType type,
                          std::size_t tape_bytes) {
  SegmentPlan plan;
  plan.steps = schedule.steps.size();
  plan.starts.push_back(0);
  std::size_t records_in = 0, doubles_in = 0;
  for (std::size_t s = 0; s < plan.steps; ++s) {
    const Step& step = schedule.steps[s];
    if (!records(step.kind)) continue;
    const std::size_t doubles = record_doubles_bound(type, step, stream);
    const std::size_t bytes = (records_in + 1) * sizeof(TapeRecord) + (doubles_in + doubles) * sizeof(double);
    if (tape_bytes > 0 && bytes > tape_bytes && records_in > 0) {
      plan.starts.push_back(s);
      records_in = doubles_in = 0;
    }
    ++records_in;
    doubles_in += doubles;
    plan.max_records = std::max(plan.max_records, records_in);
    plan.max_doubles = std::max(plan.max_doubles, doubles_in);
  }
  return plan;
}

std::vector<Checkpoint> run_with_checkpoints(const Schedule& schedule, const SegmentPlan& plan, MeasurementFeed& feed,
                                             StateFilter& filter, ScheduleObserver& observer) {
  std::vector<Checkpoint> checkpoints;
  checkpoints.reserve(plan.segments());
  NodeState node;
  for (std::size_t k = 0; k < plan.segments(); ++k) {
    checkpoints.push_back({filter.save_state(), node});
    run_steps(schedule, plan.starts[k], plan.end_of(k), feed, filter, node, observer);
  }
  return checkpoints;
}

std::size_t take_back_segments(const Schedule& schedule, const SegmentPlan& plan,
                               const std::vector<Checkpoint>& checkpoints, MeasurementFeed& feed, StateFilter& filter,
                               Tape& tape, AdjointSweep& sweep) {
  if (checkpoints.size() != plan.segments())
    throw InvalidArgument("checkpointed adjoint: " + std::to_string(checkpoints.size()) + " checkpoints for " +
                          std::to_string(plan.segments()) + " segments");
  tape.reserve(plan.max_records, plan.max_doubles);
  ScheduleObserver quiet;  // the forward run already reported every step
  std::size_t peak = 0;
  for (std::size_t k = plan.segments(); k-- > 0;) {
    filter.restore_state(checkpoints[k].filter);
    NodeState node = checkpoints[k].node;
    tape.clear();
    run_steps(schedule, plan.starts[k], plan.end_of(k), feed, filter, node, quiet, &tape);
    peak = std::max(peak, tape.bytes());
    sweep.take_back(schedule, plan.starts[k], plan.end_of(k), tape);
  }
  return peak;
}

}  // namespace navtune::filter
