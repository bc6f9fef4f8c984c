#pragma once
// Running a filter over a measurement stream with the node's timer semantics: the schedule's
// steps through the one filter core, with observers for what a caller keeps (estimate rows,
// traces, statistics, or an objective's sums).
#include "navtune/core/error.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/measurement_stream.hpp"
#include "navtune/filter/schedule.hpp"
#include "navtune/filter/state_filter.hpp"

#include <cstdint>
#include <vector>

namespace navtune::filter {

/// The estimate went non-finite or a variance negative: a run-time failure of the filter (the
/// input was valid), named by the estimate's stamp and the last measurement fused before it.
class FilterDivergence : public Error {
 public:
  using Error::Error;
};

/// Whether an estimate may be written: every state and variance finite, no variance negative.
bool healthy(const StateFilter& filter);

/// What a run over a schedule reports, step by step.
class ScheduleObserver {
 public:
  virtual ~ScheduleObserver() = default;
  virtual void initialized(std::size_t /*measurement*/) {}
  virtual void corrected(std::size_t /*measurement*/, const CorrectionResult& /*result*/) {}
  virtual void published(std::size_t /*row*/, const StateFilter& /*filter*/) {}
};

/// What the node itself carries between steps (beside the filter and the per-measurement state
/// the feed keeps): RosFilter's angular_acceleration_ and the rate it was last differentiated from.
struct NodeState {
  Vec3 angular_acceleration = Vec3::Zero();
  Vec3 previous_rate = Vec3::Zero();
};

/// Runs the steps through `filter` (from its current estimate), feeding measurement i from
/// `feed`, recording on `tape` when given.
void run_schedule(const Schedule& schedule, MeasurementFeed& feed, StateFilter& filter, ScheduleObserver& observer,
                  Tape* tape = nullptr);
/// The same for steps [first, last) from the node state `node` (updated): a run split into
/// ranges is the run in one piece, bit for bit.
void run_steps(const Schedule& schedule, std::size_t first, std::size_t last, MeasurementFeed& feed,
               StateFilter& filter, NodeState& node, ScheduleObserver& observer, Tape* tape = nullptr);

struct EstimateRow {
  double t = 0.0;  // the estimate's stamp (the filter's last measurement or predict time)
  StateVector state;
  StateVector variance;                         // diagonal of P
  Eigen::Matrix<double, 6, 6> pose_covariance;  // P[0:6, 0:6]
};

struct TraceRow {
  double time = 0.0;
  int part = 0;
  bool initialized_filter = false;  // this measurement initialised the filter
  bool accepted = false;
  double mahalanobis_squared = 0.0;
  int measured = 0;
  StateVector values = StateVector::Zero();  // on the part's mask
  StateVector variances = StateVector::Zero();
  StateVector innovation = StateVector::Zero();           // on the part's mask, angles wrapped
  StateVector innovation_variance = StateVector::Zero();  // diag(S)
};

// A rejected update's d^2 may be infinite (that is why the gate refused it), so the NIS sums run
// over the accepted corrections only and the rejected ones are counted apart.
struct PartStatistics {
  std::uint64_t updates = 0;   // corrections attempted (initialisation excluded)
  std::uint64_t rejected = 0;  // failed the gate
  double nis_sum = 0.0;        // sum of d^2 over accepted corrections
  std::uint64_t dof_sum = 0;   // sum of m over accepted corrections
  std::uint64_t accepted() const { return updates - rejected; }
  /// Counts one attempted correction; its NIS only when the gate accepted it.
  void add(bool accepted_update, double mahalanobis_squared, int measured) {
    ++updates;
    if (!accepted_update) {
      ++rejected;
      return;
    }
    nis_sum += mahalanobis_squared;
    dof_sum += static_cast<std::uint64_t>(measured);
  }
};

struct ReplayResult {
  std::vector<EstimateRow> estimate;
  std::vector<TraceRow> trace;             // filled when requested
  std::vector<PartStatistics> statistics;  // per MeasurementStream::parts entry
  Schedule schedule;
};

/// The node over the whole stream (see schedule.hpp): the configured filter, the estimate
/// published after every tick that advanced t_last, per-part statistics and, when asked, every
/// measurement as fused. Throws FilterDivergence rather than publish an unhealthy estimate.
/// `corrections`, when given, also sees every correction (eval's consistency statistics).
ReplayResult replay(const FilterConfig& config, const MeasurementStream& stream, bool keep_trace = false,
                    ScheduleObserver* corrections = nullptr);

}  // namespace navtune::filter
