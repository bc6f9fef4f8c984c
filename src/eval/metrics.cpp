#include "navtune/eval/metrics.hpp"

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

StateVector truth_row(const log::Table& truth, std::size_t i) { return Eigen::Map<const StateVector>(truth.row(i)); }

Vec3 world_velocity(const StateVector& x) {
  return rotation_from_rpy(x[kRoll], x[kPitch], x[kYaw]) * Vec3(x[kVx], x[kVy], x[kVz]);
}

// Truth at time t: the exact row if there is one, else interpolated between its neighbours.
StateVector truth_at(const log::Table& truth, double t, bool& interpolated) {
  const auto& times = truth.t;
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it != times.end() && *it == t) {
    interpolated = false;
    return truth_row(truth, static_cast<std::size_t>(it - times.begin()));
  }
  if (it == times.begin() || it == times.end())
    throw DataError("truth", 0,
                    "no truth around t = " + std::to_string(t) + " (truth covers [" + std::to_string(times.front()) +
                        ", " + std::to_string(times.back()) + "])");
  interpolated = true;
  const std::size_t hi = static_cast<std::size_t>(it - times.begin()), lo = hi - 1;
  const StateVector a = truth_row(truth, lo), b = truth_row(truth, hi);
  const double h = times[hi] - times[lo], s = (t - times[lo]) / h;
  StateVector x = a + s * (b - a);
  for (int k = kRoll; k <= kYaw; ++k) x[k] = wrap_angle(a[k] + s * wrap_angle(b[k] - a[k]));
  // Cubic Hermite on position with the true world velocity at both ends.
  const Vec3 va = world_velocity(a), vb = world_velocity(b);
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  for (int k = 0; k < 3; ++k) x[k] = h00 * a[k] + h10 * h * va[k] + h01 * b[k] + h11 * h * vb[k];
  return x;
}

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

Metrics score(const std::vector<filter::EstimateRow>& estimate, const log::Table& truth,
              const std::vector<filter::MeasurementPart>& parts,
              const std::vector<filter::PartStatistics>& statistics) {
  if (truth.cols() != kStateSize) throw DataError("truth", 0, "expected the 15 state columns");
  if (estimate.empty()) throw DataError("estimate", 0, "no estimate rows to score");
  Metrics m;
  m.samples = estimate.size();
  std::array<double, 6> sum_sq{};
  double nees_sum = 0.0;
  bool full_covariance = true;
  for (const filter::EstimateRow& row : estimate) {
    bool interpolated = false;
    const StateVector x = truth_at(truth, row.t, interpolated);
    m.interpolated += interpolated;
    Eigen::Matrix<double, 6, 1> e;
    for (int k = 0; k < 6; ++k) {
      e[k] = row.state[k] - x[k];
      if (k >= kRoll) e[k] = wrap_angle(e[k]);
      sum_sq[k] += e[k] * e[k];
      m.max_abs[k] = std::max(m.max_abs[k], std::abs(e[k]));
    }
    // NEES on the pose block; a non-positive-definite block (cannot happen for a healthy
    // filter) scores as infinity rather than a silently wrong number.
    const bool has_full = row.pose_covariance.allFinite() && !row.pose_covariance.isZero(0.0);
    full_covariance = full_covariance && has_full;
    const Eigen::Matrix<double, 6, 6> p =
        has_full ? row.pose_covariance : Eigen::Matrix<double, 6, 6>(row.variance.head<6>().asDiagonal());
    const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(p);
    nees_sum += llt.info() == Eigen::Success ? e.dot(llt.solve(e)) : std::numeric_limits<double>::infinity();
  }
  const double n = static_cast<double>(estimate.size());
  for (int k = 0; k < 6; ++k) {
    m.mse[k] = sum_sq[k] / n;
    m.rmse[k] = std::sqrt(m.mse[k]);
  }
  m.nees_mean = nees_sum / n;
  m.nees_from_diagonal = !full_covariance;
  bool interpolated = false;
  const StateVector last = truth_at(truth, estimate.back().t, interpolated);
  m.final_position_error = (estimate.back().state.head<3>() - last.head<3>()).norm();
  for (std::size_t p = 0; p < parts.size() && p < statistics.size(); ++p) {
    const filter::PartStatistics& s = statistics[p];
    PartScore ps;
    ps.name = parts[p].name;
    ps.updates = s.updates;
    if (s.updates > 0) {
      ps.nis_mean = s.nis_sum / static_cast<double>(s.updates);
      ps.nis_dof = static_cast<double>(s.dof_sum) / static_cast<double>(s.updates);
      ps.rejected_fraction = static_cast<double>(s.rejected) / static_cast<double>(s.updates);
    }
    m.parts.push_back(ps);
  }
  return m;
}

std::string to_json(const Metrics& m) {
  std::string out = "{\n  \"samples\": " + std::to_string(m.samples) + ",\n  \"mse\": ";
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
  out += "}\n}\n";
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
