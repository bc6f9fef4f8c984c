#include "navtune/filter/ekf15.hpp"

#include "navtune/core/rotation.hpp"
#include "navtune/filter/process_model.hpp"

#include <Eigen/LU>

#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

// Speed notes. The work is O(n^2) per predict and O(n^2 m) per correct on a 15 x 15 column-major
// P, written as loops over contiguous columns (SSE2 packets where the compiler would not find
// them), with the sizes m = 1, 2, 3 of the usual sensors fixed at compile time.
//
// Symmetry: while P is exactly symmetric (P0, Q and every R_S exactly symmetric, as they
// normally are) only one triangle of each update is computed and the other is mirrored, which
// keeps P exactly symmetric. That differs from the full, never re-symmetrised arithmetic of
// robot_localization (and of the dense reference) only at the rounding level (~1e-14 relative).
// A P or an R_S that is not exactly symmetric gets the full computation of every entry, and a
// non-symmetric Q is added entry by entry, so any asymmetry in the inputs is propagated exactly
// as the full formulas propagate it. Exact symmetry is checked (in O(n^2), on 2 x 2 tiles) unless
// the previous step of process() already knows it.
namespace navtune::filter {
namespace {

constexpr int kN = kStateSize;

// wrap_angle with a fast path for angles already in range; bitwise the same result (for
// 0 < a + pi < 2 pi, fmod(a + pi, 2 pi) is exactly a + pi).
inline double wrap(double a) {
  constexpr double pi = std::numbers::pi, two_pi = 2.0 * std::numbers::pi;
  const double shifted = a + pi;
  if (shifted > 0.0 && shifted < two_pi) return shifted - pi;
  return wrap_angle(a);
}

void wrap_angles(StateVector& x) {
  for (int i = kRoll; i <= kYaw; ++i) x[i] = wrap(x[i]);
}

// Bounded-size types: m <= 15 lives on the stack, so correct() never allocates.
using SubMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kStateSize, kStateSize>;
// m x 15, row-major so that each row (one measured entry's gain or covariance row) is contiguous.
using RowsMatrix = Eigen::Matrix<double, Eigen::Dynamic, kStateSize, Eigen::RowMajor, kStateSize, kStateSize>;
using Lu = Eigen::PartialPivLU<SubMatrix>;

// Solves A X = B in place given the LU factors of A (P A = L U), row by row. Eigen's blocked
// triangular solver is tuned for large matrices; for m <= 15 rows of 15 right-hand sides plain
// substitution on whole contiguous rows is several times faster.
template <class Rows>
void solve_in_place(const Lu& lu, Rows& rows) {
  const SubMatrix& factors = lu.matrixLU();
  const int m = static_cast<int>(factors.rows());
  rows = lu.permutationP() * rows;
  for (int i = 1; i < m; ++i) {  // L y = P b, unit diagonal
    for (int k = 0; k < i; ++k) rows.row(i) -= factors(i, k) * rows.row(k);
  }
  for (int i = m - 1; i >= 0; --i) {  // U x = y
    for (int k = i + 1; k < m; ++k) rows.row(i) -= factors(i, k) * rows.row(k);
    rows.row(i) /= factors(i, i);
  }
}

// robot_localization fuses only masked entries whose value is finite; NaN/Inf are dropped.
int finite_measured_indices(const Measurement& measurement, std::array<int, kStateSize>& indices) {
  int count = 0;
  for (int i = 0; i < kStateSize; ++i) {
    if (measurement.mask[i] && std::isfinite(measurement.values[i])) indices[count++] = i;
  }
  return count;
}

// A negative variance is taken as its magnitude, and a (near-)zero one is raised to 1e-9 so
// that S stays invertible when P is also (near-)zero there.
double repaired_variance(double variance) {
  if (variance < 0.0) variance = std::fabs(variance);
  if (variance < 1e-9) variance = 1e-9;
  return variance;
}

// ---- Exact symmetry of a 15 x 15 column-major matrix ---------------------------------------
// The transposed accesses are done on 2 x 2 tiles (index pairs (2a, 2a+1), a = 0..6, plus the
// last index 14), so that every load and store is a contiguous pair.

// True iff m(i, j) == m(j, i) for all i, j (false with a NaN off the diagonal).
bool exactly_symmetric(const double* m) {
#if defined(__SSE2__)
  __m128d equal = _mm_cmpeq_pd(_mm_setzero_pd(), _mm_setzero_pd());  // all ones
  for (int b = 1; b < 7; ++b) {
    for (int a = 0; a < b; ++a) {
      const double* u = m + 2 * a + kN * (2 * b);  // columns 2b, 2b+1 at rows 2a, 2a+1
      const double* l = m + 2 * b + kN * (2 * a);  // columns 2a, 2a+1 at rows 2b, 2b+1
      const __m128d l0 = _mm_loadu_pd(l), l1 = _mm_loadu_pd(l + kN);
      equal = _mm_and_pd(equal, _mm_cmpeq_pd(_mm_loadu_pd(u), _mm_unpacklo_pd(l0, l1)));
      equal = _mm_and_pd(equal, _mm_cmpeq_pd(_mm_loadu_pd(u + kN), _mm_unpackhi_pd(l0, l1)));
    }
  }
  for (int a = 0; a < 7; ++a) {
    // Column 14 at rows 2a, 2a+1 against row 14 at columns 2a, 2a+1.
    const __m128d row = _mm_loadh_pd(_mm_load_sd(m + 14 + kN * (2 * a)), m + 14 + kN * (2 * a + 1));
    equal = _mm_and_pd(equal, _mm_cmpeq_pd(_mm_loadu_pd(m + 2 * a + kN * 14), row));
    // Inside the diagonal tile: (2a, 2a+1) against (2a+1, 2a).
    equal = _mm_and_pd(
        equal, _mm_cmpeq_pd(_mm_load_sd(m + 2 * a + kN * (2 * a + 1)), _mm_load_sd(m + 2 * a + 1 + kN * (2 * a))));
  }
  return _mm_movemask_pd(equal) == 3;
#else
  bool symmetric = true;
  for (int j = 1; j < kN; ++j) {
    for (int i = 0; i < j; ++i) symmetric &= m[i + kN * j] == m[j + kN * i];
  }
  return symmetric;
#endif
}

// ---- Prediction ----------------------------------------------------------------------------

// m(i, j) += dt Q(i, j), with dt speed^2 instead of dt on the pose block when asked.
void add_process_noise(const StateMatrix& q, double pose_scale, double scale, double* m) {
  const double* qm = q.data();
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) m[i + kN * j] += pose_scale * qm[i + kN * j];
    for (int i = 6; i < kN; ++i) m[i + kN * j] += scale * qm[i + kN * j];
  }
  for (int k = 6 * kN; k < kN * kN; ++k) m[k] += scale * qm[k];
}

// m <- J m J^T + (noise as add_process_noise) for an exactly symmetric m; returns whether the
// result is exactly symmetric (i.e. whether Q is). With B = J - I, whose non-zero rows are
// 0..8 (position, angles, velocity):
//   Y = m J^T    changes columns 0..8 only; each row of them is 9 combinations of entries of the
//                same row, so the loop runs over rows along contiguous columns and vectorises;
//   J Y          rows 9..14 are those of Y, so the lower triangle only needs rows 0..8 of
//                columns 0..8 on or below the diagonal; the upper triangle is mirrored, and the
//                noise is added to both while mirroring.
// Each entry is summed in the same order as propagate_covariance (one dot product per block,
// blocks added in the order angles, velocity, acceleration); terms that are structurally zero in
// process_step's Jacobian (the yaw column of de/de, de/de(pitch, pitch), de/dw(pitch and yaw,
// roll rate), dz/dyaw) are skipped.
bool propagate_symmetric(const ProcessJacobianBlocks& jacobian, const StateMatrix& q, double pose_scale, double scale,
                         double* m) {
  const Mat3& pa = jacobian.position_angles;
  const Mat3& pv = jacobian.position_velocity;
  const Mat3& pc = jacobian.position_accel;
  const Mat3& aa = jacobian.angles_angles;
  const Mat3& ar = jacobian.angles_rates;
  // Local copies: the compiler then knows they do not alias m.
  const double pa00 = pa(0, 0), pa01 = pa(0, 1), pa02 = pa(0, 2);
  const double pa10 = pa(1, 0), pa11 = pa(1, 1), pa12 = pa(1, 2);
  const double pa20 = pa(2, 0), pa21 = pa(2, 1);
  double pvl[3][3], pcl[3][3];
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      pvl[r][k] = pv(r, k);
      pcl[r][k] = pc(r, k);
    }
  }
  const double aa00 = aa(0, 0), aa01 = aa(0, 1), aa10 = aa(1, 0), aa20 = aa(2, 0), aa21 = aa(2, 1);
  const double ar00 = ar(0, 0), ar01 = ar(0, 1), ar02 = ar(0, 2);
  const double ar11 = ar(1, 1), ar12 = ar(1, 2), ar21 = ar(2, 1), ar22 = ar(2, 2);
  const double va = jacobian.velocity_accel;

  // The 9 changed entries of one row (stage 1) or column (stage 2), from the entries 3..14.
  auto position = [&](int r, double base, double e0, double e1, double e2, double v0, double v1, double v2, double a0,
                      double a1, double a2) {
    const double pe = r == 0   ? pa00 * e0 + pa01 * e1 + pa02 * e2
                      : r == 1 ? pa10 * e0 + pa11 * e1 + pa12 * e2
                               : pa20 * e0 + pa21 * e1;
    return ((base + pe) + (pvl[r][0] * v0 + pvl[r][1] * v1 + pvl[r][2] * v2)) +
           (pcl[r][0] * a0 + pcl[r][1] * a1 + pcl[r][2] * a2);
  };
  auto roll = [&](double e0, double e1, double w0, double w1, double w2) {
    return (e0 + (aa00 * e0 + aa01 * e1)) + (ar00 * w0 + ar01 * w1 + ar02 * w2);
  };
  auto pitch = [&](double e0, double e1, double w1, double w2) { return (e1 + aa10 * e0) + (ar11 * w1 + ar12 * w2); };
  auto yaw = [&](double e0, double e1, double e2, double w1, double w2) {
    return (e2 + (aa20 * e0 + aa21 * e1)) + (ar21 * w1 + ar22 * w2);
  };

  // Stage 1: Y = m J^T, in place, row by row.
  double* const c0 = m;
  for (int i = 0; i < kN; ++i) {
    const double e0 = c0[i + 3 * kN], e1 = c0[i + 4 * kN], e2 = c0[i + 5 * kN];
    const double v0 = c0[i + 6 * kN], v1 = c0[i + 7 * kN], v2 = c0[i + 8 * kN];
    const double w0 = c0[i + 9 * kN], w1 = c0[i + 10 * kN], w2 = c0[i + 11 * kN];
    const double a0 = c0[i + 12 * kN], a1 = c0[i + 13 * kN], a2 = c0[i + 14 * kN];
    const double y0 = position(0, c0[i], e0, e1, e2, v0, v1, v2, a0, a1, a2);
    const double y1 = position(1, c0[i + kN], e0, e1, e2, v0, v1, v2, a0, a1, a2);
    const double y2 = position(2, c0[i + 2 * kN], e0, e1, e2, v0, v1, v2, a0, a1, a2);
    c0[i] = y0;
    c0[i + kN] = y1;
    c0[i + 2 * kN] = y2;
    c0[i + 3 * kN] = roll(e0, e1, w0, w1, w2);
    c0[i + 4 * kN] = pitch(e0, e1, w1, w2);
    c0[i + 5 * kN] = yaw(e0, e1, e2, w1, w2);
    c0[i + 6 * kN] = v0 + va * a0;
    c0[i + 7 * kN] = v1 + va * a1;
    c0[i + 8 * kN] = v2 + va * a2;
  }

  // Stage 2: rows 0..8 of J Y on and below the diagonal, column by column (unrolled, so that
  // each column computes just its rows j..8).
  auto column = [&](auto j_constant) {
    constexpr int j = decltype(j_constant)::value;
    double* c = m + kN * j;
    const double e0 = c[3], e1 = c[4], e2 = c[5];
    const double v0 = c[6], v1 = c[7], v2 = c[8];
    const double w0 = c[9], w1 = c[10], w2 = c[11];
    const double a0 = c[12], a1 = c[13], a2 = c[14];
    if constexpr (j <= 0) c[0] = position(0, c[0], e0, e1, e2, v0, v1, v2, a0, a1, a2);
    if constexpr (j <= 1) c[1] = position(1, c[1], e0, e1, e2, v0, v1, v2, a0, a1, a2);
    if constexpr (j <= 2) c[2] = position(2, c[2], e0, e1, e2, v0, v1, v2, a0, a1, a2);
    if constexpr (j <= 3) c[3] = roll(e0, e1, w0, w1, w2);
    if constexpr (j <= 4) c[4] = pitch(e0, e1, w1, w2);
    if constexpr (j <= 5) c[5] = yaw(e0, e1, e2, w1, w2);
    if constexpr (j <= 6) c[6] = v0 + va * a0;
    if constexpr (j <= 7) c[7] = v1 + va * a1;
    c[8] = v2 + va * a2;
  };
  [&]<int... J>(std::integer_sequence<int, J...>) { (column(std::integral_constant<int, J>{}), ...); }
  (std::make_integer_sequence<int, 9>{});

  // Upper triangle := lower triangle, plus the noise on both, comparing Q with its transpose on
  // the way (rows 9..14 of columns 9..14 were not touched and are symmetric already).
  const double* qm = q.data();
#if defined(__SSE2__)
  const __m128d sp = _mm_set1_pd(pose_scale), s = _mm_set1_pd(scale);
  __m128d q_equal = _mm_cmpeq_pd(_mm_setzero_pd(), _mm_setzero_pd());
  for (int b = 1; b < 7; ++b) {
    for (int a = 0; a < b; ++a) {
      const int upper = 2 * a + kN * (2 * b), lower = 2 * b + kN * (2 * a);
      const __m128d f = (a < 3 && b < 3) ? sp : s;
      const __m128d l0 = _mm_loadu_pd(m + lower), l1 = _mm_loadu_pd(m + lower + kN);
      const __m128d ql0 = _mm_loadu_pd(qm + lower), ql1 = _mm_loadu_pd(qm + lower + kN);
      const __m128d qu0 = _mm_loadu_pd(qm + upper), qu1 = _mm_loadu_pd(qm + upper + kN);
      _mm_storeu_pd(m + upper, _mm_add_pd(_mm_unpacklo_pd(l0, l1), _mm_mul_pd(f, qu0)));
      _mm_storeu_pd(m + upper + kN, _mm_add_pd(_mm_unpackhi_pd(l0, l1), _mm_mul_pd(f, qu1)));
      _mm_storeu_pd(m + lower, _mm_add_pd(l0, _mm_mul_pd(f, ql0)));
      _mm_storeu_pd(m + lower + kN, _mm_add_pd(l1, _mm_mul_pd(f, ql1)));
      q_equal = _mm_and_pd(q_equal, _mm_cmpeq_pd(qu0, _mm_unpacklo_pd(ql0, ql1)));
      q_equal = _mm_and_pd(q_equal, _mm_cmpeq_pd(qu1, _mm_unpackhi_pd(ql0, ql1)));
    }
  }
  for (int a = 0; a < 7; ++a) {
    const __m128d f = a < 3 ? sp : s;
    // Inside the diagonal tile: columns 2a, 2a + 1 hold [d0, lower] and [upper, d1].
    const int d0 = 2 * a + kN * (2 * a);
    const __m128d c0 = _mm_loadu_pd(m + d0), c1 = _mm_loadu_pd(m + d0 + kN);
    const __m128d q0 = _mm_loadu_pd(qm + d0), q1 = _mm_loadu_pd(qm + d0 + kN);
    _mm_storeu_pd(m + d0, _mm_add_pd(c0, _mm_mul_pd(f, q0)));
    _mm_storeu_pd(m + d0 + kN, _mm_add_pd(_mm_unpackhi_pd(c0, c1), _mm_mul_pd(f, q1)));
    q_equal = _mm_and_pd(q_equal, _mm_cmpeq_pd(_mm_unpackhi_pd(q0, q0), _mm_unpacklo_pd(q1, q1)));
    // Column 14 at rows 2a, 2a + 1 from row 14 at columns 2a, 2a + 1.
    const int up = 2 * a + kN * 14, lo0 = 14 + kN * (2 * a), lo1 = lo0 + kN;
    const __m128d lower = _mm_loadh_pd(_mm_load_sd(m + lo0), m + lo1);
    const __m128d ql = _mm_loadh_pd(_mm_load_sd(qm + lo0), qm + lo1);
    const __m128d qu = _mm_loadu_pd(qm + up);
    const __m128d new_lower = _mm_add_pd(lower, _mm_mul_pd(s, ql));
    _mm_storeu_pd(m + up, _mm_add_pd(lower, _mm_mul_pd(s, qu)));
    _mm_storel_pd(m + lo0, new_lower);
    _mm_storeh_pd(m + lo1, new_lower);
    q_equal = _mm_and_pd(q_equal, _mm_cmpeq_pd(qu, ql));
  }
  bool q_symmetric = _mm_movemask_pd(q_equal) == 3;
#else
  bool q_symmetric = true;
  for (int b = 1; b < 7; ++b) {
    for (int a = 0; a < b; ++a) {
      const double f = (a < 3 && b < 3) ? pose_scale : scale;
      for (int jj = 0; jj < 2; ++jj) {
        for (int ii = 0; ii < 2; ++ii) {
          const int upper = 2 * a + ii + kN * (2 * b + jj), lower = 2 * b + jj + kN * (2 * a + ii);
          const double v = m[lower];
          m[upper] = v + f * qm[upper];
          m[lower] = v + f * qm[lower];
          q_symmetric &= qm[upper] == qm[lower];
        }
      }
    }
  }
  for (int a = 0; a < 7; ++a) {
    const double f = a < 3 ? pose_scale : scale;
    // Inside the diagonal tile.
    const int d0 = 2 * a + kN * (2 * a), upper = d0 + kN, lower = d0 + 1;
    const double v = m[lower];
    m[upper] = v + f * qm[upper];
    m[lower] = v + f * qm[lower];
    m[d0] += f * qm[d0];
    m[upper + 1] += f * qm[upper + 1];
    q_symmetric &= qm[upper] == qm[lower];
    // Row and column 14.
    for (int i = 2 * a; i < 2 * a + 2; ++i) {
      const int up = i + kN * 14, lo = 14 + kN * i;
      const double w = m[lo];
      m[up] = w + scale * qm[up];
      m[lo] = w + scale * qm[lo];
      q_symmetric &= qm[up] == qm[lo];
    }
  }
#endif
  m[kN * kN - 1] += scale * qm[kN * kN - 1];
  return q_symmetric;
}

// predict(dt); returns true if P is then known to be exactly symmetric.
bool predict_covariance_and_state(const Ekf15Params& params, double dt, StateVector& x, StateMatrix& p) {
  const ProcessStep step = process_step(x, dt);
  // Speed of the pre-predict state: a vehicle at rest gets no pose process noise.
  const double pose_scale = params.dynamic_process_noise_covariance ? dt * x.segment<6>(kVx).squaredNorm() : dt;
  bool symmetric = false;
  if (exactly_symmetric(p.data())) {
    symmetric = propagate_symmetric(step.jacobian, params.process_noise_covariance, pose_scale, dt, p.data());
  } else {
    propagate_covariance(step.jacobian, p);
    add_process_noise(params.process_noise_covariance, pose_scale, dt, p.data());
  }
  x = step.next_state;
  return symmetric;
}

// ---- Correction ----------------------------------------------------------------------------

// Rows of 15 doubles padded to 16 (zero), 16-byte aligned, so the loops over them run on whole
// packets: G = P H^T (row k = column idx[k] of P), K^T, C^T and L = H P (row k = row idx[k] of
// P; = G^T when P is symmetric), all taken before P changes.
constexpr int kLd = 16;
struct alignas(16) Rows {
  double v[kStateSize][kLd];
};

// Copies G (and L unless P is symmetric) out of P.
template <int M>
void gather(int m_runtime, const int* idx, const double* pm, bool symmetric, Rows& g, Rows& l) {
  const int m = M > 0 ? M : m_runtime;
  for (int k = 0; k < m; ++k) {
    const double* src = pm + kN * idx[k];
    for (int i = 0; i < kN; ++i) g.v[k][i] = src[i];
    g.v[k][kN] = 0.0;
  }
  if (!symmetric) {
    for (int k = 0; k < m; ++k) {
      for (int j = 0; j < kN; ++j) l.v[k][j] = pm[idx[k] + kN * j];
      l.v[k][kN] = 0.0;
    }
  }
}

// P+(i, j) = P(i, j) - sum_k K(i, k) L(k, j) + sum_l C(i, l) K(j, l) for rows 0..j of every
// column j, each value also stored at (j, i): the upper triangle, mirrored as it is computed.
template <int M>
void joseph_symmetric(int m_runtime, const Rows& gain, const Rows& corr, const Rows& l, double* pm) {
  const int m = M > 0 ? M : m_runtime;
  constexpr int kMax = M > 0 ? M : kStateSize;
  // One entry, in the same order as the packets below.
  auto entry = [&](int i, int j) {
    double v = pm[i + kN * j];
    for (int k = 0; k < m; ++k) v -= gain.v[k][i] * l.v[k][j];
    for (int k = 0; k < m; ++k) v += corr.v[k][i] * gain.v[k][j];
    return v;
  };
#if defined(__SSE2__)
  // Columns in pairs (j, j + 1) sharing the loads of K and C: rows below j are above both
  // diagonals and are mirrored two at a time; then the 2 x 2 block on the diagonal.
  struct Coefficients {
    __m128d l[kMax], k[kMax];
  };
  auto coefficients = [&](int j) {
    Coefficients c;
    for (int k = 0; k < m; ++k) {
      c.l[k] = _mm_set1_pd(l.v[k][j]);
      c.k[k] = _mm_set1_pd(gain.v[k][j]);
    }
    return c;
  };
  auto packet = [&](__m128d v, const __m128d* gk, const __m128d* ck, const Coefficients& c) {
    for (int k = 0; k < m; ++k) v = _mm_sub_pd(v, _mm_mul_pd(gk[k], c.l[k]));
    for (int k = 0; k < m; ++k) v = _mm_add_pd(v, _mm_mul_pd(ck[k], c.k[k]));
    return v;
  };
  for (int j = 0; j + 1 < kN; j += 2) {
    double* c0 = pm + kN * j;
    double* c1 = c0 + kN;
    const Coefficients a = coefficients(j), b = coefficients(j + 1);
    for (int i = 0; i < j; i += 2) {
      __m128d gk[kMax], ck[kMax];
      for (int k = 0; k < m; ++k) {
        gk[k] = _mm_load_pd(&gain.v[k][i]);
        ck[k] = _mm_load_pd(&corr.v[k][i]);
      }
      const __m128d va = packet(_mm_loadu_pd(c0 + i), gk, ck, a);
      const __m128d vb = packet(_mm_loadu_pd(c1 + i), gk, ck, b);
      _mm_storeu_pd(c0 + i, va);
      _mm_storeu_pd(c1 + i, vb);
      _mm_storeu_pd(pm + j + kN * i, _mm_unpacklo_pd(va, vb));        // (j, i), (j + 1, i)
      _mm_storeu_pd(pm + j + kN * (i + 1), _mm_unpackhi_pd(va, vb));  // (j, i + 1), (j + 1, i + 1)
    }
    __m128d gk[kMax], ck[kMax];
    for (int k = 0; k < m; ++k) {
      gk[k] = _mm_load_pd(&gain.v[k][j]);
      ck[k] = _mm_load_pd(&corr.v[k][j]);
    }
    const __m128d vb = packet(_mm_loadu_pd(c1 + j), gk, ck, b);  // (j, j + 1), (j + 1, j + 1)
    const double diagonal = entry(j, j);
    _mm_storeu_pd(c1 + j, vb);
    _mm_storel_pd(c0 + j + 1, vb);
    c0[j] = diagonal;
  }
  {  // the last column, 14
    constexpr int j = kN - 1;
    double* col = pm + kN * j;
    const Coefficients c = coefficients(j);
    for (int i = 0; i < j; i += 2) {
      __m128d gk[kMax], ck[kMax];
      for (int k = 0; k < m; ++k) {
        gk[k] = _mm_load_pd(&gain.v[k][i]);
        ck[k] = _mm_load_pd(&corr.v[k][i]);
      }
      const __m128d v = packet(_mm_loadu_pd(col + i), gk, ck, c);
      _mm_storeu_pd(col + i, v);
      _mm_storel_pd(pm + j + kN * i, v);
      _mm_storeh_pd(pm + j + kN * (i + 1), v);
    }
    col[j] = entry(j, j);
  }
#else
  for (int j = 0; j < kN; ++j) {
    for (int i = 0; i <= j; ++i) {
      const double v = entry(i, j);
      pm[i + kN * j] = v;
      pm[j + kN * i] = v;
    }
  }
#endif
}

// The same for every entry (P or R_S not exactly symmetric).
template <int M>
void joseph_full(int m_runtime, const Rows& gain, const Rows& corr, const Rows& l, double* pm) {
  const int m = M > 0 ? M : m_runtime;
  constexpr int kMax = M > 0 ? M : kStateSize;
  for (int j = 0; j < kN; ++j) {
    double* col = pm + kN * j;
    double lj[kMax], kj[kMax];
    for (int k = 0; k < m; ++k) {
      lj[k] = l.v[k][j];
      kj[k] = gain.v[k][j];
    }
    for (int i = 0; i < kN; ++i) {
      double v = col[i];
      for (int k = 0; k < m; ++k) v -= gain.v[k][i] * lj[k];
      for (int k = 0; k < m; ++k) v += corr.v[k][i] * kj[k];
      col[i] = v;
    }
  }
}

// The update once K is known, shared by every m. M > 0 fixes m at compile time (fully unrolled
// small loops); M = 0 takes it from m_runtime; idx are the measured indices and r(k, l) is R_S.
// The Joseph form with H a selection, with A = (I - K H) P = P - K L:
//   (I - K H) P (I - K H)^T + K R_S K^T = A + C K^T,   C = K R_S - A H^T,
// and A H^T = G - K (H P H^T), so C needs only G, K and the measured block of P, and
//   P+(i, j) = P(i, j) - sum_k K(i, k) L(k, j) + sum_l C(i, l) K(j, l)
// is one pass over P (O(n^2 m)). C is zero but for rounding; it is formed as
// K R_S - (G - K H P H^T), whose two parts are both about K R_S, rather than as the equal
// K S - G, which cancels at the (often much larger) size of G and drifts from the dense
// reference by ~1e-13 instead of ~1e-14. With P and R_S exactly symmetric the result is
// symmetric too: only its upper triangle is computed, and mirrored, which keeps P exactly
// symmetric.
template <int M, class R>
void apply_update(int m_runtime, const int* idx, const double* nu, const Rows& g, const Rows& gain, const Rows& l,
                  const R& r, bool symmetric, StateVector& x, StateMatrix& p) {
  const int m = M > 0 ? M : m_runtime;
  for (int i = 0; i < kN; ++i) {
    double v = x[i];
    for (int k = 0; k < m; ++k) v += nu[k] * gain.v[k][i];
    x[i] = v;
  }
  // A diagonal R_S (the usual case) contributes one product per entry of K R_S: skipping the
  // exact zeros does not change the result.
  bool r_diagonal = true;
  for (int c = 0; c < m; ++c) {
    for (int k = 0; k < m; ++k) r_diagonal &= k == c || r(k, c) == 0.0;
  }
  Rows corr;  // C^T
  for (int c = 0; c < m; ++c) {
    double hph[M > 0 ? M : kStateSize];
    for (int k = 0; k < m; ++k) hph[k] = l.v[k][idx[c]];
    if (r_diagonal) {
      const double rc = r(c, c);
      for (int i = 0; i < kLd; ++i) {
        double a = g.v[c][i];
        for (int k = 0; k < m; ++k) a -= gain.v[k][i] * hph[k];
        corr.v[c][i] = -a + rc * gain.v[c][i];
      }
    } else {
      for (int i = 0; i < kLd; ++i) {
        double a = g.v[c][i];
        for (int k = 0; k < m; ++k) a -= gain.v[k][i] * hph[k];
        double v = -a;
        for (int k = 0; k < m; ++k) v += r(k, c) * gain.v[k][i];
        corr.v[c][i] = v;
      }
    }
  }
  if (symmetric) {
    joseph_symmetric<M>(m, gain, corr, l, p.data());
  } else {
    joseph_full<M>(m, gain, corr, l, p.data());
  }
}

// The correction for a fixed number of measured entries M = 1, 2, 3 (the IMU, DVL, depth and
// USBL parts), with S^-1 formed explicitly in closed form (as the dense reference's .inverse()
// forms it) and K = (P H^T) S^-1.
template <int M>
using Small = Eigen::Matrix<double, M, M>;

template <int M>
Small<M> small_inverse(const Small<M>& s) {
  if constexpr (M == 1) {
    Small<M> inv;
    inv(0, 0) = 1.0 / s(0, 0);
    return inv;
  } else {
    return s.inverse();  // cofactors for 2x2 and 3x3
  }
}

template <int M>
void correct_fixed(const Measurement& measurement, double threshold_squared, bool known_symmetric, StateVector& x,
                   StateMatrix& p, CorrectionResult& result) {
  const int* idx = result.measured_indices.data();
  const double* pm = p.data();

  Small<M> r_sub, s;
  double nu[M];
  result.innovation.resize(M);
  result.innovation_variance.resize(M);
  bool r_symmetric = true;
  for (int k = 0; k < M; ++k) {
    for (int l = 0; l < M; ++l) r_sub(k, l) = measurement.covariance(idx[k], idx[l]);
    r_sub(k, k) = repaired_variance(r_sub(k, k));
    for (int l = 0; l < k; ++l) r_symmetric &= r_sub(k, l) == r_sub(l, k);
  }
  for (int k = 0; k < M; ++k) {
    for (int l = 0; l < M; ++l) s(k, l) = pm[idx[k] + kN * idx[l]] + r_sub(k, l);
    double v = measurement.values[idx[k]] - x[idx[k]];
    if (is_angle_state(idx[k])) v = wrap(v);
    nu[k] = v;
    result.innovation[k] = v;
    result.innovation_variance[k] = s(k, k);
  }
  const Small<M> s_inv = small_inverse<M>(s);
  double d2 = 0.0;
  for (int k = 0; k < M; ++k) {
    double t = 0.0;
    for (int l = 0; l < M; ++l) t += s_inv(k, l) * nu[l];
    d2 += nu[k] * t;
  }
  result.mahalanobis_squared = d2;
  // Written so that a NaN d^2 is rejected (see the header).
  if (!(d2 < threshold_squared)) return;
  result.accepted = true;

  const bool symmetric = r_symmetric && (known_symmetric || exactly_symmetric(pm));
  Rows g, l, gain;
  gather<M>(M, idx, pm, symmetric, g, l);
  // K = G S^-1, column by column (K^T row by row).
  for (int c = 0; c < M; ++c) {
    for (int i = 0; i < kLd; ++i) {
      double v = g.v[0][i] * s_inv(0, c);
      for (int k = 1; k < M; ++k) v += g.v[k][i] * s_inv(k, c);
      gain.v[c][i] = v;
    }
  }
  apply_update<M>(M, idx, nu, g, gain, symmetric ? g : l, r_sub, symmetric, x, p);
}

// Any m >= 1: S factored by LU, as a general matrix.
void correct_general(const Measurement& measurement, int m, double threshold_squared, bool known_symmetric,
                     StateVector& x, StateMatrix& p, CorrectionResult& result) {
  const std::array<int, kStateSize>& idx = result.measured_indices;
  SubMatrix r_sub(m, m);
  bool r_symmetric = true;
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) r_sub(k, l) = measurement.covariance(idx[k], idx[l]);
    r_sub(k, k) = repaired_variance(r_sub(k, k));
    for (int l = 0; l < k; ++l) r_symmetric &= r_sub(k, l) == r_sub(l, k);
  }
  // S^T = (H P H^T + R_S)^T. Factoring the transpose gives K^T = S^-T (P H^T)^T directly.
  // P and R are only nearly symmetric in general, so S is treated as a general matrix (LU,
  // like the inverse robot_localization takes).
  SubMatrix s_transposed(m, m);
  result.innovation.resize(m);
  result.innovation_variance.resize(m);
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) s_transposed(k, l) = p(idx[l], idx[k]) + r_sub(l, k);
    double nu = measurement.values[idx[k]] - x[idx[k]];
    if (is_angle_state(idx[k])) nu = wrap(nu);
    result.innovation[k] = nu;
    result.innovation_variance[k] = s_transposed(k, k);
  }
  const Lu lu(s_transposed);

  // nu^T S^-1 nu is a scalar, so it equals nu^T S^-T nu.
  MeasurementVector weighted_innovation = result.innovation;
  solve_in_place(lu, weighted_innovation);
  result.mahalanobis_squared = result.innovation.dot(weighted_innovation);
  // Written so that a NaN d^2 is rejected (see the header).
  if (!(result.mahalanobis_squared < threshold_squared)) return;
  result.accepted = true;

  // Row k of K^T solves S^T K^T = (P H^T)^T, whose row k is column idx[k] of P.
  const bool symmetric = r_symmetric && (known_symmetric || exactly_symmetric(p.data()));
  Rows g, l, gain;
  gather<0>(m, idx.data(), p.data(), symmetric, g, l);
  RowsMatrix gain_t(m, kStateSize);
  for (int k = 0; k < m; ++k) {
    for (int i = 0; i < kStateSize; ++i) gain_t(k, i) = g.v[k][i];
  }
  solve_in_place(lu, gain_t);
  for (int k = 0; k < m; ++k) {
    for (int i = 0; i < kStateSize; ++i) gain.v[k][i] = gain_t(k, i);
    gain.v[k][kN] = 0.0;
  }
  apply_update<0>(m, idx.data(), result.innovation.data(), g, gain, symmetric ? g : l, r_sub, symmetric, x, p);
}

// correct(z); known_symmetric: P is known to be exactly symmetric (saves checking it).
// result must be freshly default-constructed.
void correct_state(const Measurement& measurement, bool known_symmetric, StateVector& x, StateMatrix& p,
                   CorrectionResult& result) {
  const int m = finite_measured_indices(measurement, result.measured_indices);
  result.measured_count = m;
  const double threshold_squared = measurement.rejection_threshold * measurement.rejection_threshold;
  if (m == 0) {
    // Nothing to fuse: d^2 = 0 against the gate; an accepted empty update only re-wraps the
    // angles, as any accepted update does.
    result.accepted = 0.0 < threshold_squared;
  } else if (m == 1) {
    correct_fixed<1>(measurement, threshold_squared, known_symmetric, x, p, result);
  } else if (m == 2) {
    correct_fixed<2>(measurement, threshold_squared, known_symmetric, x, p, result);
  } else if (m == 3) {
    correct_fixed<3>(measurement, threshold_squared, known_symmetric, x, p, result);
  } else {
    correct_general(measurement, m, threshold_squared, known_symmetric, x, p, result);
  }
  if (result.accepted) wrap_angles(x);
}

}  // namespace

StateMatrix default_process_noise_covariance() {
  StateVector diag;
  diag << 0.05, 0.05, 0.06, 0.03, 0.03, 0.06, 0.025, 0.025, 0.04, 0.01, 0.01, 0.02, 0.01, 0.01, 0.015;
  return diag.asDiagonal();
}

Ekf15::Ekf15(const Ekf15Params& params) : params_(params) { reset(); }

void Ekf15::reset() {
  state_ = params_.initial_state;
  covariance_ = params_.initial_estimate_covariance;
  last_time_ = 0.0;
  initialized_ = false;
}

void Ekf15::initialize(const StateVector& state, const StateMatrix& covariance, double time) {
  state_ = state;
  covariance_ = covariance;
  last_time_ = time;
  initialized_ = true;
}

void Ekf15::initialize_from(const Measurement& measurement) {
  // Copies the measured values and the measured block of R as they are (no variance repair, no
  // angle wrapping), like robot_localization; other entries keep their initial values.
  std::array<int, kStateSize> indices;
  const int count = finite_measured_indices(measurement, indices);
  for (int k = 0; k < count; ++k) {
    state_[indices[k]] = measurement.values[indices[k]];
    for (int l = 0; l < count; ++l) {
      covariance_(indices[k], indices[l]) = measurement.covariance(indices[k], indices[l]);
    }
  }
  last_time_ = measurement.time;
  initialized_ = true;
}

ProcessResult Ekf15::process(const Measurement& measurement) {
  ProcessResult result;
  if (!initialized_) {
    initialize_from(measurement);
    result.initialized_filter = true;
    return result;
  }
  result.dt = measurement.time - last_time_;
  bool known_symmetric = false;
  if (result.dt > 0.0) {
    known_symmetric = predict_covariance_and_state(params_, result.dt, state_, covariance_);
    result.predicted = true;
  }
  correct_state(measurement, known_symmetric, state_, covariance_, result.correction);
  // An out-of-order measurement is fused against the current state but does not move time back.
  if (result.dt >= 0.0) last_time_ = measurement.time;
  return result;
}

bool Ekf15::predict_to(double time) {
  if (!initialized_ || !(time > last_time_)) return false;
  predict(time - last_time_);
  last_time_ = time;
  return true;
}

void Ekf15::predict(double dt) { predict_covariance_and_state(params_, dt, state_, covariance_); }

CorrectionResult Ekf15::correct(const Measurement& measurement) {
  CorrectionResult result;
  correct_state(measurement, false, state_, covariance_, result);
  return result;
}

void Ekf15::wrap_state_angles() { wrap_angles(state_); }

}  // namespace navtune::filter
