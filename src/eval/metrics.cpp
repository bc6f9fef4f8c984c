#include "navtune/eval/metrics.hpp"

#include "navtune/eval/pose_error.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/core/rotation.hpp"
#include "navtune/log/table_file.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace navtune::eval {
namespace {

void append(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  append_shortest(out, v);
}

void axes_object(std::string& out, const std::array<double, 6>& v) {
  out += "{";
  for (int i = 0; i < 6; ++i) {
    out += (i ? ", " : "") + double_quoted(kPoseAxes[i]) + ": ";
    append(out, v[i]);
  }
  out += "}";
}

}  // namespace

PartScore part_score(const std::string& name, const filter::PartStatistics& s) {
  PartScore ps;
  ps.name = name;
  ps.updates = s.updates;
  ps.rejected = s.rejected;
  if (s.accepted() > 0) {
    ps.nis_mean = s.nis_sum / static_cast<double>(s.accepted());
    ps.nis_dof = static_cast<double>(s.dof_sum) / static_cast<double>(s.accepted());
  }
  if (s.updates > 0) ps.rejected_fraction = static_cast<double>(s.rejected) / static_cast<double>(s.updates);
  return ps;
}

Metrics score(const std::vector<filter::EstimateRow>& estimate, const log::Table& truth,
              const std::vector<filter::MeasurementPart>& parts,
              const std::vector<filter::PartStatistics>& statistics) {
  if (truth.cols() != kStateSize) throw DataError("truth", 0, "expected the 15 state columns");
  if (estimate.empty()) throw DataError("estimate", 0, "no estimate rows to score");
  Metrics m;
  m.samples = estimate.size();
  PoseErrorSums sums;
  bool full_covariance = true;
  m.horizontal_errors.reserve(estimate.size());
  m.error_times.reserve(estimate.size());
  m.nees_horizontal.reserve(estimate.size());
  m.nees_pose.reserve(estimate.size());
  for (const filter::EstimateRow& row : estimate) {
    bool interpolated = false;
    const Pose e = pose_error(row.state.head<6>(), truth_at(truth, row.t, &interpolated).head<6>());
    m.interpolated += interpolated;
    sums.add(e);
    m.horizontal_errors.push_back(std::hypot(e[0], e[1]));
    m.error_times.push_back(row.t);
    // NEES on the pose block; a non-positive-definite block (cannot happen for a healthy
    // filter) scores as infinity rather than a silently wrong number.
    const bool has_full = row.pose_covariance.allFinite() && !row.pose_covariance.isZero(0.0);
    full_covariance = full_covariance && has_full;
    const PoseMatrix p = has_full ? row.pose_covariance : PoseMatrix(row.variance.head<6>().asDiagonal());
    double nees = 0.0, nees_xy = 0.0;
    sums.add_nees(e, p, nullptr, &nees);
    mahalanobis_squared<2>(e.head<2>(), p.topLeftCorner<2, 2>(), nees_xy);
    m.nees_pose.push_back(nees);
    m.nees_horizontal.push_back(nees_xy);
  }
  for (int k = 0; k < 6; ++k) {
    m.mse[k] = sums.mse(k);
    m.rmse[k] = std::sqrt(m.mse[k]);
    m.max_abs[k] = sums.max_abs(k);
  }
  m.horizontal = horizontal_accuracy(m.horizontal_errors);
  m.nees_mean = sums.nees_mean();
  m.nees_from_diagonal = !full_covariance;
  const StateVector last = truth_at(truth, estimate.back().t);
  m.final_position_error = (estimate.back().state.head<3>() - last.head<3>()).norm();
  for (std::size_t p = 0; p < parts.size() && p < statistics.size(); ++p) {
    m.parts.push_back(part_score(parts[p].name, statistics[p]));
    // NIS sums only; run_filter replaces them with the replay's innovation sums.
    m.innovations.push_back({parts[p].name, statistics[p], false, {}});
  }
  return m;
}

Consistency consistency(const std::vector<const Metrics*>& runs, int lags) {
  std::vector<const std::vector<PartSums>*> innovations;
  std::vector<NeesSeries> horizontal, pose;
  for (const Metrics* m : runs) {
    innovations.push_back(&m->innovations);
    horizontal.push_back({&m->error_times, &m->nees_horizontal});
    pose.push_back({&m->error_times, &m->nees_pose});
  }
  Consistency c = assess_innovations(innovations, lags);
  if (!runs.empty()) {
    c.nees_horizontal = assess_nees(horizontal, 2, "horizontal");
    c.nees_pose = assess_nees(pose, 6, "pose");
  }
  settle_verdict(c);
  return c;
}

double horizontal_error_at(const Metrics& m, double t) {
  const auto after = std::upper_bound(m.error_times.begin(), m.error_times.end(), t);
  if (after == m.error_times.begin()) throw InvalidArgument("no estimate at or before t = " + shortest(t) + " s");
  return m.horizontal_errors[static_cast<std::size_t>(after - m.error_times.begin()) - 1];
}

std::string to_json(const Metrics& m) {
  std::string out = std::string(kMetricsJsonStart) + std::to_string(m.samples) + ",\n  \"mse\": ";
  axes_object(out, m.mse);
  out += ",\n  \"rmse\": ";
  axes_object(out, m.rmse);
  out += ",\n  \"max_abs\": ";
  axes_object(out, m.max_abs);
  out += ",\n  \"final_position_error\": ";
  append(out, m.final_position_error);
  out += ",\n  \"nees\": {\"mean\": ";
  append(out, m.nees_mean);
  out += ", \"dof\": " + std::to_string(m.nees_dof) +
         ", \"from_diagonal\": " + (m.nees_from_diagonal ? "true" : "false") + "}";
  out += ",\n  \"nis\": {";
  for (std::size_t i = 0; i < m.parts.size(); ++i) {
    out += (i ? ", " : "") + double_quoted(m.parts[i].name) + ": {\"mean\": ";
    append(out, m.parts[i].nis_mean);
    out += ", \"dof\": ";
    append(out, m.parts[i].nis_dof);
    out += ", \"updates\": " + std::to_string(m.parts[i].updates) + "}";
  }
  out += "},\n  \"rejected_fraction\": {";
  for (std::size_t i = 0; i < m.parts.size(); ++i) {
    out += (i ? ", " : "") + double_quoted(m.parts[i].name) + ": ";
    append(out, m.parts[i].rejected_fraction);
  }
  out += "},\n  \"horizontal\": {";
  const HorizontalAccuracy& h = m.horizontal;
  const AccuracyMetric all[] = {AccuracyMetric::Drms2, AccuracyMetric::Cep50, AccuracyMetric::Cep95,
                                AccuracyMetric::Max, AccuracyMetric::Final};
  for (std::size_t i = 0; i < std::size(all); ++i) {
    out += (i ? ", " : "") + double_quoted(metric_name(all[i])) + ": ";
    append(out, metric_value(h, all[i]));
  }
  out += "},\n  \"consistency\": " + consistency_json(consistency({&m}), 2) + "\n}\n";
  return out;
}

std::vector<filter::EstimateRow> estimate_rows_from_table(const log::Table& table) {
  std::vector<filter::EstimateRow> rows(table.rows());
  for (std::size_t i = 0; i < table.rows(); ++i) {
    rows[i].t = table.t[i];
    for (int k = 0; k < kStateSize; ++k) {
      rows[i].state[k] = table.at(i, k);
      rows[i].variance[k] = table.at(i, kStateSize + k);
    }
    rows[i].pose_covariance.setZero();  // not in the file: score() falls back to the diagonal
  }
  return rows;
}

log::Table estimate_table(const std::vector<filter::EstimateRow>& rows) {
  log::Table table;
  table.columns = log::estimate_columns();
  table.reserve(rows.size());
  double values[2 * kStateSize];
  for (const auto& r : rows) {
    for (int k = 0; k < kStateSize; ++k) {
      values[k] = r.state[k];
      values[kStateSize + k] = r.variance[k];
    }
    table.append(r.t, values);
  }
  return table;
}

}  // namespace navtune::eval
