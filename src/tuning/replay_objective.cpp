#include "navtune/tuning/replay_objective.hpp"

#include "process_adjoint.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/rotation.hpp"
#include "navtune/filter/process_model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <string>

// The adjoint (reverse-mode) pass. Notation: for every forward quantity y, ybar = dL/dy. P is
// symmetric in exact arithmetic and every perturbation the parameters cause in it is symmetric,
// so only the symmetric part of Pbar matters; the pass keeps G = Pbar symmetric (re-projecting
// it after every correction, whose update below is exact for symmetric G only) and uses P = P^T.
//
// The tape, written forwards and read backwards: per predict x and P before it (240 doubles);
// per accepted correction K^T (15 m), w (m) and, for InnovationNll, S^-1 (m^2); per estimate row
// e (6) and, with the NEES term, u = P_pose^-1 e (6); per op one byte for the gate decision.
// J, the rotation and its derivatives are recomputed from the stored x.
//
// Estimate row (e = x_pose - truth, angles wrapped; n rows):
//   Mse:   xbar_k += 2 w_k e_k / n
//   NEES:  with A = P_pose, u = A^-1 e, M = mean(e^T u), c = d penalty / dM = 2 nw log(M/6) / M:
//          xbar_pose += (2c/n) u,   G_pose -= (c/n) u u^T
// Predict (x+ = f(x), P+ = J(x) P J(x)^T + dt Q, J = df/dx):
//   qbar_i += dt G+_ii
//   xbar = J^T xbar+ + d/dx <2 G+ J P, J(x)>          (the second term: J depends on x)
//   G = J^T G+ J
//   (dynamic Q: the pose block is dt |v|^2 Q, adding qbar_i += dt |v|^2 G+_ii for i < 6 and
//    xbar_v += 2 dt (sum_{i<6} q_i G+_ii) v)
// Correction (accepted; S = H P H^T + R_S, K = P H^T S^-1, nu = z - H x, w = S^-1 nu,
// x+ = x + K nu, P+ = (I-KH) P (I-KH)^T + K R_S K^T):
//   Joseph form: dP+ = B dP B^T + K dR_S K^T + (terms in dK with factor K S - P H^T = 0), B = I-KH:
//     G = B^T G+ B = G+ - M H - H^T M^T + H^T K^T M H,  M = G+ K;   Rbar = K^T M
//   x+ = x + K nu:  Kbar = xbar+ nu^T, a = K^T xbar+, nubar = a, xbar = xbar+ - H^T nubar
//   K = P H^T S^-1: Pbar[:, S] += Kbar S^-1 = xbar+ w^T,  Sbar = -K^T Kbar S^-1 = -a w^T
//   InnovationNll term 0.5 c (log det S + nu^T S^-1 nu), c = 1 / accepted corrections:
//     Sbar += 0.5 c (S^-1 - w w^T),  nubar += c w
//   S = H P H^T + R_S:  G_SS += sym(Sbar),  Rbar += Sbar;   scalebar += sum_k Rbar_kk dr_k/ds
// A rejected correction is the identity (the decision is held fixed).
// Initialisation (x_S = z_S, P_SS = s R_part,SS, other entries keep x0 and P0):
//   scalebar += sum_{i in S} G_ii var_i, then G_SS = 0, xbar_S = 0; at the start P0bar = diag(G).
namespace navtune::tuning {
namespace {

// Bounded-size types (m <= 15), as in the filter: no allocation per correction.
using SubMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kStateSize, kStateSize>;
using RowsMatrix = Eigen::Matrix<double, Eigen::Dynamic, kStateSize, Eigen::RowMajor, kStateSize, kStateSize>;
using ColumnsMatrix = Eigen::Matrix<double, kStateSize, Eigen::Dynamic, 0, kStateSize, kStateSize>;
using Lu = Eigen::PartialPivLU<SubMatrix>;
using filter::MeasurementVector;
using Pose = Eigen::Matrix<double, 6, 1>;
using PoseMatrix = Eigen::Matrix<double, 6, 6>;

enum class OpKind : std::uint8_t { Initialize, Predict, Correct, Record };

// One step of the replay, in processing order.
struct Op {
  double dt = 0.0;           // Predict
  std::uint32_t index = 0;   // Initialize, Correct: offset into Model::z; Record: estimate row
  std::uint16_t layout = 0;  // Initialize, Correct
  OpKind kind = OpKind::Record;
};

// The finite measured entries of a measurement (almost always all entries of its part).
struct Layout {
  int part = 0;
  int size = 0;
  std::array<int, kStateSize> state{};  // increasing
};

// Tape record sizes, in doubles.
constexpr std::size_t kPredictRecord = kStateSize + kStateSize * kStateSize;  // x, P before
std::size_t correction_record(int m, bool with_inverse) {
  return static_cast<std::size_t>(m) * (kStateSize + 1) + (with_inverse ? static_cast<std::size_t>(m * m) : 0);
}

// The filter's R repair (ekf15.cpp): |v|, floored at 1e-9; slope = d repaired / d v.
double repaired_variance(double v, double& slope) {
  slope = v < 0.0 ? -1.0 : 1.0;
  v = std::fabs(v);
  if (v < 1e-9) {
    v = 1e-9;
    slope = 0.0;
  }
  return v;
}

void wrap_angles(StateVector& x) {
  for (int i = kRoll; i <= kYaw; ++i) x[i] = wrap_angle(x[i]);
}

// Solves A X = B in place from the LU factors of A (P A = L U), whole rows at a time (B has at
// most 15 rows of up to 15 entries; plain substitution beats Eigen's blocked solver there).
template <class Rows>
void solve_in_place(const Lu& lu, Rows& rows) {
  const SubMatrix& factors = lu.matrixLU();
  const int m = static_cast<int>(factors.rows());
  rows = lu.permutationP() * rows;
  for (int i = 1; i < m; ++i) {
    for (int k = 0; k < i; ++k) rows.row(i) -= factors(i, k) * rows.row(k);
  }
  for (int i = m - 1; i >= 0; --i) {
    for (int k = i + 1; k < m; ++k) rows.row(i) -= factors(i, k) * rows.row(k);
    rows.row(i) /= factors(i, i);
  }
}

// log det from LU factors; false when det <= 0 (S not positive definite).
bool log_determinant(const Lu& lu, double& log_det) {
  const SubMatrix& factors = lu.matrixLU();
  double sign = lu.permutationP().determinant();
  log_det = 0.0;
  for (int i = 0; i < factors.rows(); ++i) {
    const double u = factors(i, i);
    if (u < 0.0) sign = -sign;
    log_det += std::log(std::fabs(u));
  }
  return sign > 0.0 && std::isfinite(log_det);
}

// Truth at t exactly as eval::score takes it: the exact row, else cubic Hermite on position with
// the true world velocity and linear on wrapped angles.
StateVector truth_at(const log::Table& truth, double t) {
  const auto& times = truth.t;
  auto row = [&](std::size_t i) -> StateVector { return Eigen::Map<const StateVector>(truth.row(i)); };
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it != times.end() && *it == t) return row(static_cast<std::size_t>(it - times.begin()));
  if (it == times.begin() || it == times.end())
    throw DataError("truth", 0,
                    "no truth around t = " + std::to_string(t) + " (truth covers [" + std::to_string(times.front()) +
                        ", " + std::to_string(times.back()) + "])");
  const std::size_t hi = static_cast<std::size_t>(it - times.begin()), lo = hi - 1;
  const StateVector a = row(lo), b = row(hi);
  const double h = times[hi] - times[lo], s = (t - times[lo]) / h;
  StateVector x = a + s * (b - a);
  for (int k = kRoll; k <= kYaw; ++k) x[k] = wrap_angle(a[k] + s * wrap_angle(b[k] - a[k]));
  auto world_velocity = [](const StateVector& v) -> Vec3 {
    return rotation_from_rpy(v[kRoll], v[kPitch], v[kYaw]) * Vec3(v[kVx], v[kVy], v[kVz]);
  };
  const Vec3 va = world_velocity(a), vb = world_velocity(b);
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  for (int k = 0; k < 3; ++k) x[k] = h00 * a[k] + h10 * h * va[k] + h01 * b[k] + h11 * h * vb[k];
  return x;
}

// The parameters turned into what the replay uses.
struct ResolvedParameters {
  StateVector q;
  StateMatrix p0;
  std::vector<StateVector> r;        // per part: the repaired s * var the corrections use
  std::vector<StateVector> r_slope;  // d r / d s
  std::vector<StateVector> r_init;   // s * var as initialisation copies it (no repair)
};

// Everything the replay needs that does not depend on the parameters.
struct ObjectiveModel {
  ObjectiveOptions options;
  std::vector<Op> ops;
  std::vector<Layout> layouts;
  std::vector<double> z;                   // finite measured values, per Initialize/Correct op
  std::vector<StateVector> part_variance;  // diag R per part, before scaling
  std::vector<double> part_threshold_squared;
  std::vector<Pose> truth_pose;  // per estimate row
  StateVector initial_state;
  StateMatrix initial_covariance;  // its off-diagonal entries are used as they are
  bool dynamic_process_noise = false;
  bool uses_errors = false;  // rows need e (Mse or NEES)
  bool uses_nees = false;
  bool uses_nll = false;
  std::size_t measurements = 0;
  std::size_t rows = 0;
  std::size_t tape_doubles = 0;  // upper bound of one tape

  ResolvedParameters resolve(const FilterParameters& p) const;
  std::size_t row_record() const { return (uses_errors ? 6 : 0) + (uses_nees ? 6 : 0); }
};

}  // namespace

struct ReplayObjective::Model : ObjectiveModel {};

struct ReplayObjective::TapeBuffer {
  struct Storage {
    std::vector<double> data;
    std::vector<std::uint8_t> accepted;  // per op
  };
  std::mutex mutex;
  Storage storage;
};

namespace {

using Model = ObjectiveModel;

struct ForwardResult {
  double value = 0.0;
  bool defined = true;
  double nll_weight = 0.0;        // c: 1 / accepted corrections
  double nees_coefficient = 0.0;  // d penalty / d mean NEES
  const double* tape_end = nullptr;
};

void predict(StateVector& x, StateMatrix& p, double dt, const StateVector& q, bool dynamic) {
  const filter::ProcessStep step = filter::process_step(x, dt);
  filter::propagate_covariance(step.jacobian, p);
  if (dynamic) {
    const double speed_squared = x.segment<6>(kVx).squaredNorm();
    for (int i = 0; i < 6; ++i) p(i, i) += (dt * speed_squared) * q[i];
    for (int i = 6; i < kStateSize; ++i) p(i, i) += dt * q[i];
  } else {
    p.diagonal() += dt * q;
  }
  x = step.next_state;
}

// The filter's correct() (ekf15.cpp) with R diagonal; records K^T, w = S^-T nu and, for the
// innovation likelihood, S^-1 when kRecord. Returns whether the update was fused.
template <bool kRecord>
bool correct(const Layout& layout, const double* z, const StateVector& r, double threshold_squared, bool with_nll,
             StateVector& x, StateMatrix& p, double& nll_term, bool& defined, double*& tape) {
  const int m = layout.size;
  const auto& idx = layout.state;
  nll_term = 0.0;
  if (m == 0) {
    const bool accepted = 0.0 < threshold_squared;
    if (accepted) wrap_angles(x);
    return accepted;
  }
  // S^T, factored so that K^T = S^-T (P H^T)^T comes out row by row.
  SubMatrix s_transposed(m, m);
  MeasurementVector innovation(m);
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) s_transposed(k, l) = p(idx[l], idx[k]);
    s_transposed(k, k) += r[idx[k]];
    double nu = z[k] - x[idx[k]];
    if (is_angle_state(idx[k])) nu = wrap_angle(nu);
    innovation[k] = nu;
  }
  const Lu lu(s_transposed);
  MeasurementVector weighted = innovation;  // S^-T nu
  solve_in_place(lu, weighted);
  const double mahalanobis_squared = innovation.dot(weighted);
  if (!(mahalanobis_squared < threshold_squared)) return false;

  if (with_nll) {
    double log_det = 0.0;
    if (!log_determinant(lu, log_det)) defined = false;
    nll_term = 0.5 * (log_det + mahalanobis_squared);
  }

  RowsMatrix gain_t(m, kStateSize);
  RowsMatrix rows_of_p(m, kStateSize);
  for (int k = 0; k < m; ++k) {
    gain_t.row(k) = p.col(idx[k]).transpose();
    rows_of_p.row(k) = p.row(idx[k]);
  }
  solve_in_place(lu, gain_t);
  for (int k = 0; k < m; ++k) x += innovation[k] * gain_t.row(k).transpose();
  // Joseph form as in the filter: A = P - K (H P); P = A + (K R_S - A H^T) K^T.
  for (int k = 0; k < m; ++k) p.noalias() -= gain_t.row(k).transpose() * rows_of_p.row(k);
  RowsMatrix correction_t(m, kStateSize);
  for (int l = 0; l < m; ++l) correction_t.row(l) = -p.col(idx[l]).transpose() + r[idx[l]] * gain_t.row(l);
  for (int l = 0; l < m; ++l) p.noalias() += correction_t.row(l).transpose() * gain_t.row(l);
  wrap_angles(x);

  if constexpr (kRecord) {
    tape = std::copy_n(gain_t.data(), m * kStateSize, tape);
    tape = std::copy_n(weighted.data(), m, tape);
    if (with_nll) {
      SubMatrix inverse = SubMatrix::Identity(m, m);  // S^-T, symmetrised: S^-1
      solve_in_place(lu, inverse);
      for (int k = 0; k < m; ++k) {
        for (int l = 0; l < m; ++l) *tape++ = 0.5 * (inverse(k, l) + inverse(l, k));
      }
    }
  }
  return true;
}

template <bool kRecord>
ForwardResult forward(const Model& model, const ResolvedParameters& rp, double* tape, std::uint8_t* accepted_flags,
                      std::vector<bool>* decisions) {
  const ObjectiveOptions& options = model.options;
  StateVector x = model.initial_state;
  StateMatrix p = rp.p0;
  std::array<double, 6> sum_squared{};
  double nll_sum = 0.0, nees_sum = 0.0;
  std::size_t accepted_count = 0;
  ForwardResult result;

  for (std::size_t i = 0; i < model.ops.size(); ++i) {
    const Op& op = model.ops[i];
    switch (op.kind) {
      case OpKind::Initialize: {
        // As the filter's initialize_from: the measured values and the measured block of R,
        // copied without repair; everything else keeps x0 and P0.
        const Layout& layout = model.layouts[op.layout];
        const StateVector& r0 = rp.r_init[static_cast<std::size_t>(layout.part)];
        for (int k = 0; k < layout.size; ++k) {
          const int a = layout.state[k];
          x[a] = model.z[op.index + static_cast<std::size_t>(k)];
          for (int l = 0; l < layout.size; ++l) p(a, layout.state[l]) = 0.0;
          p(a, a) = r0[a];
        }
        break;
      }
      case OpKind::Predict:
        if constexpr (kRecord) {
          tape = std::copy_n(x.data(), kStateSize, tape);
          tape = std::copy_n(p.data(), kStateSize * kStateSize, tape);
        }
        predict(x, p, op.dt, rp.q, model.dynamic_process_noise);
        break;
      case OpKind::Correct: {
        const Layout& layout = model.layouts[op.layout];
        const std::size_t part = static_cast<std::size_t>(layout.part);
        double nll_term = 0.0;
        const bool accepted =
            correct<kRecord>(layout, model.z.data() + op.index, rp.r[part], model.part_threshold_squared[part],
                             model.uses_nll, x, p, nll_term, result.defined, tape);
        if constexpr (kRecord) accepted_flags[i] = accepted;
        if (decisions) decisions->push_back(accepted);
        if (accepted) {
          ++accepted_count;
          nll_sum += nll_term;
        }
        break;
      }
      case OpKind::Record: {
        if (!model.uses_errors) break;
        Pose e;
        const Pose& truth = model.truth_pose[op.index];
        for (int k = 0; k < 6; ++k) {
          e[k] = x[k] - truth[k];
          if (k >= kRoll) e[k] = wrap_angle(e[k]);
          sum_squared[k] += e[k] * e[k];
        }
        if constexpr (kRecord) tape = std::copy_n(e.data(), 6, tape);
        if (model.uses_nees) {
          // As eval::score: Cholesky of the pose block (its lower triangle).
          const PoseMatrix pose_covariance = p.topLeftCorner<6, 6>();
          const Eigen::LLT<PoseMatrix> llt(pose_covariance);
          Pose u = Pose::Zero();
          if (llt.info() == Eigen::Success) {
            u = llt.solve(e);
            nees_sum += e.dot(u);
          } else {
            result.defined = false;
          }
          if constexpr (kRecord) tape = std::copy_n(u.data(), 6, tape);
        }
        break;
      }
    }
  }

  const double n = static_cast<double>(model.rows);
  double value = 0.0;
  if (options.kind == ObjectiveOptions::Kind::Mse) {
    // Summed as eval::score sums: per axis over rows, then divided.
    for (int k = 0; k < 6; ++k) value += options.axis_weights[static_cast<std::size_t>(k)] * (sum_squared[k] / n);
  } else if (accepted_count > 0) {
    result.nll_weight = 1.0 / static_cast<double>(accepted_count);
    value = nll_sum / static_cast<double>(accepted_count);
  }
  if (model.uses_nees) {
    const double mean_nees = nees_sum / n;
    const double log_ratio = std::log(mean_nees / 6.0);
    value += options.nees_weight * log_ratio * log_ratio;
    result.nees_coefficient = 2.0 * options.nees_weight * log_ratio / mean_nees;
    if (!(mean_nees > 0.0)) result.defined = false;
  }
  if (!result.defined || !std::isfinite(value)) {
    result.defined = false;
    value = std::numeric_limits<double>::infinity();
  }
  result.value = value;
  result.tape_end = tape;
  return result;
}

// The predict adjoint (file comment); xbar and g hold the adjoints of x+ and P+ on entry and of
// x and P on return.
void predict_adjoint(const double* record, double dt, const StateVector& q, bool dynamic, StateVector& xbar,
                     StateMatrix& g, StateVector& qbar) {
  const Eigen::Map<const StateVector> x(record);
  const Eigen::Map<const StateMatrix> p(record + kStateSize);
  const filter::ProcessStep step = filter::process_step(x, dt);
  const filter::ProcessJacobianBlocks& jacobian = step.jacobian;

  double pose_noise_weight = 0.0;  // sum_{i<6} q_i G+_ii (dynamic Q only)
  if (dynamic) {
    const double speed_squared = x.segment<6>(kVx).squaredNorm();
    for (int i = 0; i < 6; ++i) {
      qbar[i] += (dt * speed_squared) * g(i, i);
      pose_noise_weight += q[i] * g(i, i);
    }
    for (int i = 6; i < kStateSize; ++i) qbar[i] += dt * g(i, i);
  } else {
    qbar += dt * g.diagonal();
  }

  // Jbar = 2 G+ J P; only J's position and angle rows depend on x.
  StateMatrix jp = p;
  filter::multiply_by_jacobian(jacobian, jp);
  const detail::PoseRows weight = g.topRows<6>().lazyProduct(jp);
  StateVector xbar_before = detail::jacobian_transpose_times(jacobian, xbar);
  xbar_before += 2.0 * detail::jacobian_contraction_gradient(x, dt, weight);
  if (dynamic) xbar_before.segment<6>(kVx) += (2.0 * dt * pose_noise_weight) * x.segment<6>(kVx);
  xbar = xbar_before;

  // G = J^T G+ J = (J^T (J^T G+)^T)^T; with G+ symmetric the last transpose is not needed.
  detail::multiply_by_jacobian_transpose(jacobian, g);
  g.transposeInPlace();
  detail::multiply_by_jacobian_transpose(jacobian, g);
}

// The correction adjoint (file comment) for an accepted update with m > 0 entries.
void correction_adjoint(const Layout& layout, const double* record, bool with_nll, double nll_weight,
                        const StateVector& r_slope, StateVector& xbar, StateMatrix& g, double& scale_bar) {
  const int m = layout.size;
  const auto& idx = layout.state;
  using GainMap = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, kStateSize, Eigen::RowMajor>>;
  const GainMap gain_t(record, m, kStateSize);  // K^T
  const double* w = record + m * kStateSize;    // S^-1 nu
  const double* inverse = w + m;                // S^-1 (with_nll)

  MeasurementVector a(m);           // K^T xbar+
  ColumnsMatrix gk(kStateSize, m);  // M = G+ K
  for (int k = 0; k < m; ++k) {
    a[k] = gain_t.row(k).dot(xbar.transpose());
    gk.col(k).noalias() = g.lazyProduct(gain_t.row(k).transpose());
  }
  SubMatrix kt_gk(m, m);  // K^T G+ K
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) kt_gk(k, l) = gain_t.row(k).dot(gk.col(l).transpose());
  }

  // Joseph: G = B^T G+ B.
  for (int k = 0; k < m; ++k) g.col(idx[k]) -= gk.col(k);
  for (int k = 0; k < m; ++k) g.row(idx[k]) -= gk.col(k).transpose();
  // x+ = x + K nu through K's dependence on P: sym(xbar+ w^T) on the measured columns.
  for (int k = 0; k < m; ++k) {
    g.col(idx[k]) += (0.5 * w[k]) * xbar;
    g.row(idx[k]) += (0.5 * w[k]) * xbar.transpose();
  }
  double r_bar_dot_slope = 0.0;
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) {
      double s_bar = -0.5 * (a[k] * w[l] + w[k] * a[l]);
      if (with_nll) s_bar += 0.5 * nll_weight * (inverse[k * m + l] - w[k] * w[l]);
      g(idx[k], idx[l]) += kt_gk(k, l) + s_bar;
      if (k == l) r_bar_dot_slope += (kt_gk(k, k) + s_bar) * r_slope[idx[k]];
    }
  }
  scale_bar += r_bar_dot_slope;

  for (int k = 0; k < m; ++k) xbar[idx[k]] -= a[k] + (with_nll ? nll_weight * w[k] : 0.0);

  // The update above is B^T G B only for symmetric G; on an antisymmetric part it acts like
  // (I + H^T K^T) A (I - K H), which grows, so rounding's antisymmetric residue would blow up
  // over thousands of corrections. Only the symmetric part of Pbar matters: project onto it.
  for (int c = 0; c < kStateSize; ++c) {
    for (int r = c + 1; r < kStateSize; ++r) {
      const double mean = 0.5 * (g(r, c) + g(c, r));
      g(r, c) = mean;
      g(c, r) = mean;
    }
  }
}

void backward(const Model& model, const ResolvedParameters& rp, const ForwardResult& fr,
              const std::uint8_t* accepted_flags, FilterParameters& gradient) {
  const ObjectiveOptions& options = model.options;
  const double inverse_rows = 1.0 / static_cast<double>(model.rows);
  const bool mse = options.kind == ObjectiveOptions::Kind::Mse;
  std::array<double, 6> error_weight{};  // d value / d e_k = error_weight_k e_k
  for (int k = 0; k < 6; ++k) error_weight[k] = mse ? 2.0 * options.axis_weights[k] * inverse_rows : 0.0;
  const double nees_weight = fr.nees_coefficient * inverse_rows;

  StateVector xbar = StateVector::Zero();
  StateMatrix g = StateMatrix::Zero();
  StateVector qbar = StateVector::Zero();
  std::vector<double> scale_bar(model.part_variance.size(), 0.0);
  const double* tape = fr.tape_end;

  for (std::size_t i = model.ops.size(); i-- > 0;) {
    const Op& op = model.ops[i];
    switch (op.kind) {
      case OpKind::Record: {
        if (!model.uses_errors) break;
        tape -= model.row_record();
        for (int k = 0; k < 6; ++k) xbar[k] += error_weight[k] * tape[k];
        if (model.uses_nees) {
          const Eigen::Map<const Pose> u(tape + 6);
          xbar.head<6>() += (2.0 * nees_weight) * u;
          g.topLeftCorner<6, 6>().noalias() -= nees_weight * (u * u.transpose());
        }
        break;
      }
      case OpKind::Predict:
        tape -= kPredictRecord;
        predict_adjoint(tape, op.dt, rp.q, model.dynamic_process_noise, xbar, g, qbar);
        break;
      case OpKind::Correct: {
        const Layout& layout = model.layouts[op.layout];
        if (!accepted_flags[i] || layout.size == 0) break;
        const std::size_t part = static_cast<std::size_t>(layout.part);
        tape -= correction_record(layout.size, model.uses_nll);
        correction_adjoint(layout, tape, model.uses_nll, fr.nll_weight, rp.r_slope[part], xbar, g, scale_bar[part]);
        break;
      }
      case OpKind::Initialize: {
        const Layout& layout = model.layouts[op.layout];
        const StateVector& variance = model.part_variance[static_cast<std::size_t>(layout.part)];
        double bar = 0.0;
        for (int k = 0; k < layout.size; ++k) {
          const int a = layout.state[k];
          bar += g(a, a) * variance[a];
          for (int l = 0; l < layout.size; ++l) g(a, layout.state[l]) = 0.0;
          xbar[a] = 0.0;
        }
        scale_bar[static_cast<std::size_t>(layout.part)] += bar;
        break;
      }
    }
  }
  gradient.process_noise_diagonal = qbar;
  gradient.initial_covariance_diagonal = g.diagonal();
  gradient.measurement_scale = std::move(scale_bar);
}

}  // namespace

ResolvedParameters ObjectiveModel::resolve(const FilterParameters& p) const {
  if (p.measurement_scale.size() != part_variance.size())
    throw InvalidArgument("filter parameters: expected " + std::to_string(part_variance.size()) +
                          " measurement scales (one per measurement part), found " +
                          std::to_string(p.measurement_scale.size()));
  if (!p.process_noise_diagonal.allFinite() || !p.initial_covariance_diagonal.allFinite() ||
      !std::all_of(p.measurement_scale.begin(), p.measurement_scale.end(), [](double s) { return std::isfinite(s); }))
    throw InvalidArgument("filter parameters: every value must be finite");
  ResolvedParameters rp;
  rp.q = p.process_noise_diagonal;
  rp.p0 = initial_covariance;
  rp.p0.diagonal() = p.initial_covariance_diagonal;
  const std::size_t parts = part_variance.size();
  rp.r.resize(parts);
  rp.r_slope.resize(parts);
  rp.r_init.resize(parts);
  for (std::size_t j = 0; j < parts; ++j) {
    const double s = p.measurement_scale[j];
    for (int i = 0; i < kStateSize; ++i) {
      const double var = part_variance[j][i];
      double slope = 0.0;
      rp.r_init[j][i] = s * var;
      rp.r[j][i] = repaired_variance(s * var, slope);
      rp.r_slope[j][i] = slope * var;
    }
  }
  return rp;
}

ReplayObjective::ReplayObjective(const filter::FilterConfig& config, const filter::MeasurementStream& stream,
                                 const log::Table& truth, ObjectiveOptions options)
    : tape_(std::make_unique<TapeBuffer>()) {
  auto model = std::make_unique<Model>();
  Model& md = *model;
  md.options = options;
  for (double w : options.axis_weights) {
    if (!std::isfinite(w)) throw InvalidArgument("objective: axis weights must be finite");
  }
  if (!std::isfinite(options.nees_weight) || options.nees_weight < 0.0)
    throw InvalidArgument("objective: nees_weight must be finite and >= 0");
  const StateMatrix& q = config.ekf.process_noise_covariance;
  if (!(q - StateMatrix(q.diagonal().asDiagonal())).isZero(0.0))
    throw InvalidArgument("objective: process_noise_covariance must be diagonal to be tuned");
  if (stream.size() == 0) throw InvalidArgument("objective: the measurement stream is empty");
  if (!(config.frequency > 0.0)) throw InvalidArgument("objective: frequency must be positive");

  md.uses_nll = options.kind == ObjectiveOptions::Kind::InnovationNll;
  md.uses_nees = options.nees_weight > 0.0;
  md.uses_errors = !md.uses_nll || md.uses_nees;
  if (md.uses_errors && truth.rows() == 0)
    throw InvalidArgument(std::string("objective: ") + (md.uses_nll ? "the NEES term" : "the MSE objective") +
                          " needs truth");
  if (md.uses_errors && truth.cols() != kStateSize) throw DataError("truth", 0, "expected the 15 state columns");
  md.initial_state = config.ekf.initial_state;
  md.initial_covariance = config.ekf.initial_estimate_covariance;
  md.dynamic_process_noise = config.ekf.dynamic_process_noise_covariance;
  md.measurements = stream.size();
  for (const filter::MeasurementPart& part : stream.parts) {
    md.part_variance.push_back(part.variance);
    md.part_threshold_squared.push_back(part.rejection_threshold * part.rejection_threshold);
  }

  // The finite entries of measurement i, as a layout index (the filter skips NaN/Inf entries).
  auto layout_of = [&](std::size_t i) -> std::uint16_t {
    Layout layout;
    layout.part = stream.part[i];
    const filter::MeasurementPart& part = stream.parts[stream.part[i]];
    const double* v = stream.values.data() + stream.offset[i];
    for (std::size_t j = 0; j < part.indices.size(); ++j) {
      if (std::isfinite(v[j])) layout.state[static_cast<std::size_t>(layout.size++)] = part.indices[j];
    }
    for (std::size_t l = 0; l < md.layouts.size(); ++l) {
      const Layout& other = md.layouts[l];
      if (other.part == layout.part && other.size == layout.size &&
          std::equal(other.state.begin(), other.state.begin() + other.size, layout.state.begin()))
        return static_cast<std::uint16_t>(l);
    }
    if (md.layouts.size() >= 65535) throw InvalidArgument("objective: too many measurement layouts");
    md.layouts.push_back(layout);
    return static_cast<std::uint16_t>(md.layouts.size() - 1);
  };
  auto push_values = [&](std::size_t i) -> std::uint32_t {
    const std::size_t start = md.z.size();
    if (start > std::numeric_limits<std::uint32_t>::max()) throw InvalidArgument("objective: stream too large");
    const filter::MeasurementPart& part = stream.parts[stream.part[i]];
    const double* v = stream.values.data() + stream.offset[i];
    for (std::size_t j = 0; j < part.indices.size(); ++j) {
      if (std::isfinite(v[j])) md.z.push_back(v[j]);
    }
    return static_cast<std::uint32_t>(start);
  };

  // The node's loop (filter::replay) without the filter: which predicts, corrections and estimate
  // rows happen, and when, depends only on the stamps.
  std::vector<double> row_times;
  std::size_t predicts = 0, corrections_doubles = 0;
  const std::size_t n = stream.size();
  std::size_t next = 0;
  bool initialized = false;
  double last_time = 0.0;
  double previous_stamp = -std::numeric_limits<double>::infinity();
  for (std::int64_t k = 1; next < n; ++k) {
    const double now = static_cast<double>(k) / config.frequency;
    bool processed = false;
    while (next < n && stream.time[next] <= now) {
      const double t = stream.time[next];
      Op op;
      op.layout = layout_of(next);
      op.index = push_values(next);
      if (!initialized) {
        op.kind = OpKind::Initialize;
        md.ops.push_back(op);
        initialized = true;
        last_time = t;
      } else {
        const double dt = t - last_time;
        if (dt > 0.0) {
          Op step;
          step.kind = OpKind::Predict;
          step.dt = dt;
          md.ops.push_back(step);
          ++predicts;
        }
        op.kind = OpKind::Correct;
        md.ops.push_back(op);
        corrections_doubles += correction_record(md.layouts[op.layout].size, md.uses_nll);
        if (dt >= 0.0) last_time = t;
      }
      ++next;
      processed = true;
    }
    if (!processed && initialized && now - last_time >= config.sensor_timeout - 1e-9 && now > last_time) {
      Op step;
      step.kind = OpKind::Predict;
      step.dt = now - last_time;
      md.ops.push_back(step);
      ++predicts;
      last_time = now;
    }
    if (initialized && last_time != previous_stamp) {
      previous_stamp = last_time;
      Op row;
      row.kind = OpKind::Record;
      row.index = static_cast<std::uint32_t>(row_times.size());
      md.ops.push_back(row);
      row_times.push_back(last_time);
    }
  }
  md.rows = row_times.size();
  if (md.rows == 0) throw InvalidArgument("objective: the replay produces no estimate rows");
  if (md.uses_errors) {
    md.truth_pose.reserve(md.rows);
    for (double t : row_times) md.truth_pose.push_back(truth_at(truth, t).head<6>());
  }
  md.tape_doubles = predicts * kPredictRecord + corrections_doubles + md.rows * md.row_record();
  model_ = std::move(model);
}

ReplayObjective::~ReplayObjective() = default;
ReplayObjective::ReplayObjective(ReplayObjective&&) noexcept = default;
ReplayObjective& ReplayObjective::operator=(ReplayObjective&&) noexcept = default;

double ReplayObjective::value(const FilterParameters& p) const {
  const ResolvedParameters rp = model_->resolve(p);
  return forward<false>(*model_, rp, nullptr, nullptr, nullptr).value;
}

std::vector<bool> ReplayObjective::gate_decisions(const FilterParameters& p) const {
  const ResolvedParameters rp = model_->resolve(p);
  std::vector<bool> decisions;
  forward<false>(*model_, rp, nullptr, nullptr, &decisions);
  return decisions;
}

double ReplayObjective::value_and_gradient(const FilterParameters& p, FilterParameters& gradient) const {
  const ResolvedParameters rp = model_->resolve(p);
  // The shared buffer stays allocated (and its pages mapped) between calls; a concurrent call
  // records into its own.
  std::unique_lock<std::mutex> lock(tape_->mutex, std::try_to_lock);
  TapeBuffer::Storage local;
  TapeBuffer::Storage& storage = lock.owns_lock() ? tape_->storage : local;
  storage.data.resize(model_->tape_doubles);
  storage.accepted.resize(model_->ops.size());
  const ForwardResult fr = forward<true>(*model_, rp, storage.data.data(), storage.accepted.data(), nullptr);
  if (!fr.defined) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    gradient.process_noise_diagonal.setConstant(nan);
    gradient.initial_covariance_diagonal.setConstant(nan);
    gradient.measurement_scale.assign(p.measurement_scale.size(), nan);
    return fr.value;
  }
  backward(*model_, rp, fr, storage.accepted.data(), gradient);
  return fr.value;
}

const ObjectiveOptions& ReplayObjective::options() const { return model_->options; }
std::size_t ReplayObjective::measurement_count() const { return model_->measurements; }
std::size_t ReplayObjective::estimate_row_count() const { return model_->rows; }
std::size_t ReplayObjective::part_count() const { return model_->part_variance.size(); }
std::size_t ReplayObjective::tape_bytes() const {
  return model_->tape_doubles * sizeof(double) + model_->ops.size() * sizeof(std::uint8_t);
}

}  // namespace navtune::tuning
