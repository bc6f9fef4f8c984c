#pragma once
// Bounded memory for reverse mode: checkpointing of the forward replay. The tape of a whole run
// grows with the mission (about 1 KB per measurement); instead the schedule is cut into
// consecutive segments whose tape fits a bound, the forward run keeps only the filter's and the
// node's state at each segment start (a Checkpoint), and the backward pass re-runs each segment
// from its checkpoint, last first, recording just that segment's tape, and takes it back
// (AdjointSweep carries the cotangents across the cuts). Every step runs forward twice instead
// of once; the gradient is bit-identical to the one from a whole tape.
//
// Segments are uniform in tape bytes, not revolve's binomial schedule: one extra forward run is
// cheap beside the adjoint (the reverse sweep costs several forward runs), and the checkpoints
// of a 3-hour mission at a 200 MB bound are a few dozen KB, so one level of checkpoints suffices.
//
// Where a segment may be cut: any step. Every tape record is self-contained (a UKF correction
// that used the points a predict kept stores those points in its own record; the cotangent it
// hands back to that predict lives in the adjoint object, which persists across segments), and
// everything the forward run carries across a cut is in the checkpoint: the filter's
// FilterSnapshot (x, P, the EKF's symmetry flag, the UKF's kept points and their flag) and the
// node's NodeState (the differentiated angular velocity). The per-measurement state terms the
// feed computed at the arrivals stay in the feed from the first forward run; re-running an
// arrival writes the same values.
#include "navtune/filter/adjoint.hpp"
#include "navtune/filter/measurement_stream.hpp"
#include "navtune/filter/replay.hpp"

#include <cstddef>
#include <vector>

namespace navtune::filter {

/// The schedule's cut into segments, with the most tape any segment can need.
struct SegmentPlan {
  std::vector<std::size_t> starts;  // first step of each segment, increasing; starts[0] == 0
  std::size_t steps = 0;            // the schedule's steps
  std::size_t max_records = 0;      // bounds on one segment's records and payload doubles
  std::size_t max_doubles = 0;

  std::size_t segments() const { return starts.size(); }
  std::size_t end_of(std::size_t segment) const { return segment + 1 < starts.size() ? starts[segment + 1] : steps; }
  /// Bytes of a tape reserved for the largest segment (the peak of a checkpointed gradient's tape).
  std::size_t tape_bytes() const { return max_records * sizeof(TapeRecord) + max_doubles * sizeof(double); }
};

/// An upper bound on the payload doubles filter `type` records at `step` (a correction's measured
/// entries are at most its part's; a UKF correction is counted with fresh sigma points).
std::size_t record_doubles_bound(FilterType type, const Step& step, const MeasurementStream& stream);

/// Cuts the schedule greedily into the fewest segments whose tape (by record_doubles_bound) fits
/// in `tape_bytes`. A step whose own record exceeds the bound gets a segment to itself: the run
/// still works, and its peak is that record. `tape_bytes` 0 asks for no cut (one segment).
SegmentPlan plan_segments(const Schedule& schedule, const MeasurementStream& stream, FilterType type,
                          std::size_t tape_bytes);

/// Everything a forward run needs to go on from a step.
struct Checkpoint {
  FilterSnapshot filter;
  NodeState node;
};

/// The forward run over every step (from the filter's current state), without a tape, reporting
/// to `observer` and keeping a checkpoint at each segment start.
std::vector<Checkpoint> run_with_checkpoints(const Schedule& schedule, const SegmentPlan& plan, MeasurementFeed& feed,
                                             StateFilter& filter, ScheduleObserver& observer);

/// The backward pass: each segment, last first, re-run from its checkpoint recording into `tape`
/// (cleared each time), then taken back by `sweep`. `feed` is the one the forward run used.
/// Returns the most bytes the tape held.
std::size_t take_back_segments(const Schedule& schedule, const SegmentPlan& plan,
                               const std::vector<Checkpoint>& checkpoints, MeasurementFeed& feed, StateFilter& filter,
                               Tape& tape, AdjointSweep& sweep);

}  // namespace navtune::filter
