#pragma once
// Tuning on recordings: a study whose data is one or more imported logs (a recording's sensors,
// no truth) instead of a simulated scenario. Training and held-out validation are either
// separate recordings or one recording split in time; the objective is the innovation likelihood
// or the horizontal error against a reference sensor the filter does not fuse (a GPS held out).
//
// The reference (a `position` sensor in a local ENU frame) and the filter's estimate (its
// world_frame, whose origin and heading are the vehicle's start) are brought together by a 2-D
// rigid alignment (rotation and translation, least squares) fitted on the training window only,
// for each filter separately, and applied unchanged to the held-out window.
#include "navtune/eval/metrics.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/measurement_stream.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/optim/optimizer.hpp"
#include "navtune/tuning/parameters.hpp"
#include "navtune/tuning/replay_objective.hpp"
#include "navtune/tuning/study.hpp"
#include "navtune/tuning/tuner.hpp"

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace navtune::tuning {

/// A 2-D rigid transform p = R(theta) q + t, taking reference (ENU) positions q to the filter's
/// world frame.
struct Alignment2D {
  double theta = 0.0;
  double tx = 0.0, ty = 0.0;
  std::pair<double, double> apply(double x, double y) const;
};

/// The least-squares rigid alignment (Procrustes, no scale) of `reference` onto `estimate`
/// (pairs of x, y). Throws InvalidArgument with fewer than two pairs.
Alignment2D fit_alignment(const std::vector<std::pair<double, double>>& reference,
                          const std::vector<std::pair<double, double>>& estimate);

/// A window of a recording study's data: a training or a held-out part (a whole recording, or
/// one side of a time split), with what it holds to be scored.
struct RecordingWindow {
  bool training = true;
  bool validation_recording = false;  // the recording is one of `validate` (else of `train`)
  std::size_t recording = 0;          // its index there
  double from = 0.0, to = 0.0;        // stamps (s, the log's clock): [from, to], (split, to] after a split
  std::size_t measurements = 0;       // samples of the sensors the filter fuses, stamped in the window
  std::size_t reference_samples = 0;  // samples of the reference sensor there (0 without one)
};

/// The least a window must hold to be scored: measurements the filter fuses, and with a
/// reference its samples (the alignment fits three parameters, so ten leave seven for the
/// error; a floor against empty or degenerate windows, not a promise of accuracy).
inline constexpr std::size_t kMinWindowMeasurements = 10;
inline constexpr std::size_t kMinWindowReferenceSamples = 10;

/// The absolute time where a split recording's training part ends: `train_until` of its span.
double split_time(const log::MeasurementLog& log, double train_until);

/// The study's windows in order: the training ones, then the held-out ones.
std::vector<RecordingWindow> recording_windows(const RecordingData& data, const filter::FilterConfig& filter);

/// Why a window cannot be scored (too few measurements, or reference samples), naming the
/// recording, the window and the minimum; nothing when it can.
std::optional<std::string> window_shortfall(const RecordingWindow& window, const RecordingData& data);

/// The study key that decides a window: recordings.split.train_until for a split, else the
/// recording's entry (recordings.train[i], recordings.validate[i]).
std::string window_key(const RecordingWindow& window, const RecordingData& data);

/// What one run of a filter over a log gives in a window of time.
struct WindowScore {
  std::string label;                        // the recording, and the window when split
  double from = 0.0, to = 0.0;              // the scored window (s, the log's clock)
  std::vector<eval::PartScore> parts;       // NIS per measurement part over its attempted updates
  std::size_t corrections = 0;              // accepted corrections scored by the likelihood
  double nll = 0.0;                         // mean 0.5 (log det S + d^2) over them
  std::size_t reference_samples = 0;        // 0: no reference
  double horizontal_rms = 0.0;              // m, against the aligned reference
  double final_horizontal_error = 0.0;      // m, at the window's last reference sample
  std::vector<eval::PartSums> innovations;  // the consistency tests' sums over the window
};

/// The runs of one filter (its parameters varied) over one log: the training objective, and the
/// scores of a held-out window. Prepared once (the measurements and the node's schedule).
class RecordingEvaluator {
 public:
  /// `reference`: the sensor holding the reference positions ("" = none); it must not be an
  /// input of the filter. Throws InvalidArgument naming what is wrong.
  RecordingEvaluator(const filter::FilterConfig& config, const log::MeasurementLog& log, std::string reference);
  ~RecordingEvaluator();
  RecordingEvaluator(RecordingEvaluator&&) noexcept;

  const filter::MeasurementStream& stream() const;

  /// The mean squared horizontal error against the reference samples stamped in [from, to]
  /// (estimate linearly interpolated between published rows at each reference stamp), after the
  /// rigid alignment fitted on those same samples. +infinity when the filter diverges.
  double reference_objective(const FilterParameters& p, double from, double to) const;

  /// Scores [from, to]: NIS per part and the likelihood over the corrections stamped there; with
  /// a reference, the error against it after the alignment fitted on the reference samples in
  /// [align_from, align_to] (the training window), applied unchanged. Throws FilterDivergence
  /// when the filter diverges.
  WindowScore score(const FilterParameters& p, double from, double to, double align_from, double align_to) const;

  struct Model;

 private:
  std::unique_ptr<Model> model_;
};

struct RecordingStudyResult {
  std::string name;
  std::string input_hash;
  std::vector<FreeParameter> parameters;  // in the optimiser's order
  // The chosen start's result, its iterations and evaluations summed over every start.
  optim::Result optimizer;
  SearchOutcome search;  // screening and every start
  FilterParameters initial, tuned;
  filter::FilterConfig tuned_filter;
  double training_before = 0.0, training_after = 0.0;
  std::vector<std::pair<int, double>> history;
  std::vector<WindowScore> before, after;  // per held-out part: the configured and the tuned filter
  eval::Consistency consistency;           // the tuned filter's innovation tests, pooled over `after`
  double split_time = 0.0;                 // the absolute split time (time split only)
  bool gradient = false;                   // the optimiser used the exact gradient
  // Failed pre-flight checks the caller chose to tune past (navtune tune --ignore-check), one line
  // each ("recording: input (parameter) check: evidence"); written to tuned.yaml and the report.
  std::vector<std::string> checks_overridden;
  // objective.subject_to: each input's NIS band and its training value at the tuned point.
  std::vector<ConsistencyConstraint> constraints;
};

/// Tunes the study's free parameters on the training part(s) and scores the configured and the
/// tuned filter on the held-out part(s). Throws on configuration problems.
RecordingStudyResult run_recording_study(const StudySpec& spec, const RunOptions& options);

}  // namespace navtune::tuning
