#pragma once
// Scoring an estimate against truth: per-axis MSE over the estimate's stamps (angle errors
// wrapped), RMSE, max error, final position error, NEES, and per measurement part the NIS and
// the fraction of rejected updates.
#include "navtune/eval/accuracy.hpp"
#include "navtune/eval/consistency.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/log/measurement_log.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace navtune::eval {

inline constexpr std::array<const char*, 6> kPoseAxes = {"x", "y", "z", "roll", "pitch", "yaw"};

struct PartScore {
  std::string name;
  std::uint64_t updates = 0;   // attempted
  std::uint64_t rejected = 0;  // by the gate
  double nis_mean = 0.0;       // mean d^2 over accepted updates (0 without any)
  double nis_dof = 0.0;        // mean number of measured entries of those (the NIS's expected value)
  double rejected_fraction = 0.0;
};

/// A part's score from its NIS sums.
PartScore part_score(const std::string& name, const filter::PartStatistics& statistics);

struct Metrics {
  std::size_t samples = 0;       // estimate rows scored
  std::size_t interpolated = 0;  // of which truth had no exact row (Hermite-interpolated)
  std::array<double, 6> mse{};   // x y z (m^2), roll pitch yaw (rad^2)
  std::array<double, 6> rmse{};
  std::array<double, 6> max_abs{};
  double final_position_error = 0.0;  // |p_est - p_true| at the last estimate (m)
  double nees_mean = 0.0;             // mean over rows of e^T P^-1 e on the 6-dof pose
  int nees_dof = 6;
  bool nees_from_diagonal = false;  // P's off-diagonal pose terms were not available
  std::vector<PartScore> parts;     // empty when no filter statistics were available
  // Horizontal error hypot(ex, ey) at every estimate row (with the rows' times), and its
  // statistics (see accuracy.hpp).
  std::vector<double> horizontal_errors;
  std::vector<double> error_times;
  HorizontalAccuracy horizontal;
  // NEES at every estimate row: of the horizontal position (x, y; 2 dof) and of the pose (6 dof).
  std::vector<double> nees_horizontal, nees_pose;
  // Per part: the NIS sums (from the statistics given to score) and, after a replay in-process
  // (run_filter), the standardised innovations' sums for the mean and whiteness tests.
  std::vector<PartSums> innovations;
};

/// The consistency tests pooled over runs (seeds), given in seed order: the innovation tests on
/// every part, and the NEES ensemble tests on the horizontal position and the pose. Throws
/// InvalidArgument when the runs fuse different parts.
Consistency consistency(const std::vector<const Metrics*>& runs, int lags = kDefaultLags);

/// The horizontal error at time t: that of the last estimate at or before t (what the vehicle
/// knew then). Throws InvalidArgument when t precedes the first estimate.
double horizontal_error_at(const Metrics& metrics, double t);

/// Scores estimate rows against truth (a table with the 15 state columns). Truth must cover the
/// estimate's time span; a stamp without an exact truth row is interpolated (cubic Hermite on
/// position with the true velocity, linear on wrapped angles). Throws DataError when it cannot.
Metrics score(const std::vector<filter::EstimateRow>& estimate, const log::Table& truth,
              const std::vector<filter::MeasurementPart>& parts = {},
              const std::vector<filter::PartStatistics>& statistics = {});

/// How to_json's text begins: what tells a metrics file from a user's file of the same name.
inline constexpr std::string_view kMetricsJsonStart = "{\n  \"samples\": ";

/// The metrics as JSON with keys mse, rmse, max_abs, final_position_error, nees, nis,
/// rejected_fraction (per-axis objects keyed x..yaw; per-part objects keyed by part name),
/// horizontal ({2drms, cep50, cep95, max_error, final_error} in m) and consistency (this run's
/// tests, consistency_json).
std::string to_json(const Metrics& metrics);

/// Estimate rows from an estimate.csv table (diagonal variances only).
std::vector<filter::EstimateRow> estimate_rows_from_table(const log::Table& table);
/// An estimate.csv table from estimate rows.
log::Table estimate_table(const std::vector<filter::EstimateRow>& rows);

}  // namespace navtune::eval
