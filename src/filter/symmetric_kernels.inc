// The symmetric kernels' implementation, included by symmetric_kernels.cpp twice: once with
// NAVTUNE_KERNEL_SSE2 set (SSE2 packets; the build's default on x86-64) into namespace
// kernels::sse2, once without it into kernels::portable, so that both paths are built and tested
// against each other (tests/filter/symmetric_kernels_test.cpp) whatever the machine.
//
// Inputs and outputs are 15 x 15 column-major matrices; the transposed accesses are done on 2 x 2
// tiles (index pairs (2a, 2a+1), a = 0..6, plus the last index 14), so that every load and store
// is a contiguous pair.
namespace {

constexpr int kN = kStateSize;

}  // namespace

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
                         StateMatrix& p) {
  double* const m = p.data();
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
#if NAVTUNE_KERNEL_SSE2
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

// P+(i, j) = P(i, j) - sum_k K(i, k) L(k, j) + sum_l C(i, l) K(j, l) for rows 0..j of every
// column j, each value also stored at (j, i): the upper triangle, mirrored as it is computed.
template <int M>
void joseph_symmetric_m(int m_runtime, const PaddedRows& gain, const PaddedRows& corr, const PaddedRows& l,
                        double* pm) {
  const int m = M > 0 ? M : m_runtime;
  [[maybe_unused]] constexpr int kMax = M > 0 ? M : kStateSize;
  // One entry, in the same order as the packets below.
  auto entry = [&](int i, int j) {
    double v = pm[i + kN * j];
    for (int k = 0; k < m; ++k) v -= gain.v[k][i] * l.v[k][j];
    for (int k = 0; k < m; ++k) v += corr.v[k][i] * gain.v[k][j];
    return v;
  };
#if NAVTUNE_KERNEL_SSE2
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

void joseph_symmetric(int m, const PaddedRows& gain, const PaddedRows& correction, const PaddedRows& l,
                      StateMatrix& p) {
  switch (m) {
    case 1:
      joseph_symmetric_m<1>(m, gain, correction, l, p.data());
      break;
    case 2:
      joseph_symmetric_m<2>(m, gain, correction, l, p.data());
      break;
    case 3:
      joseph_symmetric_m<3>(m, gain, correction, l, p.data());
      break;
    default:
      joseph_symmetric_m<0>(m, gain, correction, l, p.data());
      break;
  }
}
