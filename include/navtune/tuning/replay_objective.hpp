#pragma once
// A tuning objective over one measurement stream, and its exact gradient by reverse mode.
//
// The objective runs the stream through the configured filter (EKF or UKF) on the node's
// schedule, exactly as filter::replay does, for given FilterParameters, and returns
//   Mse:            (1/N) sum over estimate rows of sum_k w_k e_k^2, e = estimate - truth at
//                   the row's stamp on x y z roll pitch yaw (angle errors wrapped), N = rows;
//   InnovationNll:  mean over accepted corrections (the initialising measurement and rejected
//                   ones excluded) of 0.5 (log det S + nu^T S^-1 nu); needs no truth (an
//                   accepted update without finite entries counts with a zero term);
// plus, when nees_weight > 0, nees_weight * (log(mean NEES / 6))^2 with the NEES of each row
// e^T P_pose^-1 e on the 6-dof pose block (needs truth).
//
// Beside the objective it computes consistency measures (ObjectiveOptions::measures, for
// constraints): the mean over estimate rows of a block's NEES per degree of freedom,
// e_B^T P_B^-1 e_B / dof_B, with each one's exact gradient from the same tape (one more backward
// sweep each; a checkpointed run re-runs its segments once per sweep).
//
// value_and_gradient() differentiates the run exactly (to rounding) with respect to every
// parameter in natural units: the filter records its steps on a tape as it runs them, then the
// steps are taken back (filter/adjoint.hpp). Cost: a few value() calls whatever the number of
// parameters.
//
// Everything that does not depend on the parameters (the schedule, the truth at every estimate
// stamp) is prepared once in the constructor. Deterministic: the same inputs give bit-identical
// outputs. value() and value_and_gradient() may be called concurrently on one object; the
// gradient reuses one tape, and a call that finds it busy records its own.
//
// The tape's memory is bounded (GradientOptions): a run whose tape would exceed the bound is
// checkpointed (filter/checkpoint.hpp), at the cost of one more forward run per gradient, with
// the same bits.
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/measurement_stream.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/tuning/parameters.hpp"

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace navtune::tuning {

/// A consistency measure, about 1 for a consistent filter: the mean over estimate rows of the NEES
/// of a block of the pose error per degree of freedom (needs truth), or a measurement part's NIS
/// per degree of freedom over its accepted corrections, sum d^2 / sum m (needs none).
struct Measure {
  enum class Kind {
    NeesHorizontal,  // x, y (2 dof)
    NeesPose,        // x y z roll pitch yaw (6 dof)
    Nis              // one measurement part's innovations
  } kind = Kind::NeesHorizontal;
  std::string part;  // Nis: the part, as the parameters name it ("pose1", "imu0.orientation")
  static Measure nees_horizontal() { return {Kind::NeesHorizontal, {}}; }
  static Measure nees_pose() { return {Kind::NeesPose, {}}; }
  static Measure nis(std::string part) { return {Kind::Nis, std::move(part)}; }
  bool operator==(const Measure&) const = default;
};
/// The part name that stands for every part of the filter in a NIS constraint (`nis: all`),
/// expanded by the study before the objective sees it.
inline constexpr const char* kEveryPart = "all";
/// "nees_horizontal", "nees_pose" or "nis_<part>": the evaluation log's columns, tuned.yaml's keys.
std::string measure_name(const Measure& m);
/// How reports name it: "NEES/dof horizontal", "NEES/dof pose", "NIS/dof <part>".
std::string measure_label(const Measure& m);
/// A NEES block's degrees of freedom (2 or 6; 0 for a NIS, whose dof vary per correction).
int nees_dof(const Measure& m);

struct ObjectiveOptions {
  std::array<double, 6> axis_weights = {1, 1, 0, 0, 0, 0};  // x y z roll pitch yaw (Mse)
  enum class Kind { Mse, InnovationNll } kind = Kind::Mse;
  double nees_weight = 0.0;       // weight of the NEES-consistency penalty; 0 = none
  std::vector<Measure> measures;  // computed beside the objective (constraints); none by default
  // The band a tuning holds each measure in (objective.subject_to.band); none: the chi-square band
  // of the training seeds (tuning::consistency_constraints).
  std::optional<std::array<double, 2>> measure_band;
};

/// An evaluation's objective and measures (in ObjectiveOptions::measures' order) and, when asked
/// for, their gradients in natural units (NaN where the value is +infinity).
struct ReplayOutputs {
  double value = 0.0;
  std::vector<double> measures;
  FilterParameters gradient;
  std::vector<FilterParameters> measure_gradients;
};

/// One megabyte of the memory bound, as the study key and the report count it.
inline constexpr std::size_t kMegabyte = 1000 * 1000;

struct GradientOptions {
  /// The most tape one gradient records (per seed, as every seed runs its own gradient, possibly
  /// concurrently). A longer run is checkpointed. 0: no bound (the whole run's tape).
  /// The default, 256 MB, keeps a gradient of missions up to about 25 minutes on one tape (no
  /// recomputation, the committed studies are far shorter) and a few seeds within the memory of
  /// a laptop; a 1-hour survey (594 MB) is then cut into three segments.
  std::size_t tape_memory_bytes = 256 * kMegabyte;
};

/// What a gradient's tape takes: as planned (before any run; the tape allocates that) or as the
/// last gradient used it.
struct GradientMemory {
  std::size_t bound_bytes = 0;       // GradientOptions::tape_memory_bytes
  std::size_t peak_tape_bytes = 0;   // the most bytes the tape holds
  std::size_t segments = 1;          // 1: one tape of the whole run, no recomputation
  std::size_t checkpoint_bytes = 0;  // the filter states kept at the segment starts
};

class ReplayObjective {
 public:
  /// Throws InvalidArgument for a non-diagonal Q, an empty stream, no estimate rows, non-finite
  /// options, or missing truth when the objective needs it (Mse, or nees_weight > 0); DataError
  /// when truth does not cover an estimate stamp (as eval::score). P0's off-diagonal entries, if
  /// any, are kept fixed; only its diagonal is a parameter. `truth` may be empty for
  /// InnovationNll without the NEES term.
  ReplayObjective(const filter::FilterConfig& config, const filter::MeasurementStream& stream, const log::Table& truth,
                  ObjectiveOptions options, GradientOptions gradient = {});
  ~ReplayObjective();
  ReplayObjective(ReplayObjective&&) noexcept;
  ReplayObjective& operator=(ReplayObjective&&) noexcept;

  /// The objective (forward replay only, no tape). +infinity when it is undefined at `p` (a
  /// non-positive-definite S for InnovationNll, or pose covariance for the NEES term).
  /// Throws InvalidArgument when p has the wrong number of scales or a non-finite entry.
  double value(const FilterParameters& p) const;

  /// The objective and d value / d parameter (natural units, not log), written into `gradient`
  /// (resized to p's layout). Where value is +infinity the gradient is NaN.
  double value_and_gradient(const FilterParameters& p, FilterParameters& gradient) const;

  /// The objective and the measures, with every gradient when `with_gradients` (a measure that is
  /// undefined, as the objective, is +infinity). value() and value_and_gradient() are this.
  ReplayOutputs evaluate(const FilterParameters& p, bool with_gradients) const;

  /// The gate's decision for every attempted correction (initialisation excluded), in processing
  /// order: true = fused. The gradient is exact where these do not change.
  std::vector<bool> gate_decisions(const FilterParameters& p) const;

  const ObjectiveOptions& options() const;
  std::size_t measurement_count() const;
  std::size_t estimate_row_count() const;
  std::size_t part_count() const;
  /// Bytes of the tape the last value_and_gradient() call recorded (0 before the first; the
  /// largest segment's when checkpointed).
  std::size_t tape_bytes() const;
  /// The memory of the last value_and_gradient() call's tape and checkpoints.
  GradientMemory gradient_memory() const;
  /// The same as planned from the schedule, for any parameters (the tape reserves this peak, an
  /// upper bound on what any gradient uses).
  GradientMemory planned_memory() const;

  struct Model;  // what the constructor prepares (private to the implementation)

 private:
  struct TapeBuffer;
  std::unique_ptr<const Model> model_;
  std::unique_ptr<TapeBuffer> tape_;
};

}  // namespace navtune::tuning
