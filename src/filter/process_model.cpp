#include "navtune/filter/process_model.hpp"

#include "navtune/core/rotation.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace navtune::filter {
namespace {

// wrap_angle with a fast path for angles already in range; bitwise the same result (for
// 0 < a + pi < 2 pi, fmod(a + pi, 2 pi) is exactly a + pi).
inline double wrap(double a) {
  constexpr double pi = std::numbers::pi, two_pi = 2.0 * std::numbers::pi;
  const double shifted = a + pi;
  if (shifted > 0.0 && shifted < two_pi) return shifted - pi;
  return wrap_angle(a);
}

}  // namespace

ProcessStep process_step(const StateVector& x, double dt) {
  // One sin/cos per angle (the compiler fuses each pair into sincos) and tan = sin / cos; R is
  // written out exactly as rotation_from_rpy writes it, so it is bitwise the same matrix.
  const double sr = std::sin(x[kRoll]), cr = std::cos(x[kRoll]);
  const double sp = std::sin(x[kPitch]), cp = std::cos(x[kPitch]), tp = sp / cp;
  const double sy = std::sin(x[kYaw]), cy = std::cos(x[kYaw]);
  Mat3 rot;
  // clang-format off
  rot << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
         sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
         -sp,     cp * sr,                cp * cr;
  // clang-format on

  const Vec3 rates = x.segment<3>(kVroll);
  const Vec3 accel = x.segment<3>(kAx);
  const double half_dt2 = 0.5 * dt * dt;
  // Body-frame displacement over the step, and the same in the world frame.
  const Vec3 d_body = x.segment<3>(kVx) * dt + accel * half_dt2;
  const Vec3 d_world = rot * d_body;

  Mat3 euler_rate;  // T: body rates -> Euler angle rates
  // clang-format off
  euler_rate << 1.0, sr * tp, cr * tp,
                0.0, cr, -sr,
                0.0, sr / cp, cr / cp;
  // clang-format on

  ProcessStep step;
  StateVector& next = step.next_state;
  next = x;
  next.segment<3>(kX) += d_world;
  next.segment<3>(kRoll) += euler_rate * (rates * dt);
  next.segment<3>(kVx) += accel * dt;
  for (int i = kRoll; i <= kYaw; ++i) next[i] = wrap(next[i]);

  ProcessJacobianBlocks& j = step.jacobian;
  // Derivatives of R d through the factors of R = Rz Ry Rx:
  //   dR/droll  = R [e_x]x,   dR/dpitch = R [Rx^T e_y]x,   dR/dyaw = [e_z]x R,
  // so each column is one cross product (Rx^T e_y = (0, cos r, -sin r)).
  const Vec3 pitch_axis(0.0, cr, -sr);
  j.position_angles.col(0) = rot * Vec3::UnitX().cross(d_body);
  j.position_angles.col(1) = rot * pitch_axis.cross(d_body);
  j.position_angles.col(2) = Vec3::UnitZ().cross(d_world);
  j.position_velocity = rot * dt;
  j.position_accel = rot * half_dt2;

  // d(T w dt)/d(roll, pitch); T does not depend on yaw.
  const double wy = rates[1], wz = rates[2];
  const double sec_p = 1.0 / cp;
  j.angles_angles.setZero();
  j.angles_angles(0, 0) = (cr * tp * wy - sr * tp * wz) * dt;
  j.angles_angles(0, 1) = (sr * sec_p * sec_p * wy + cr * sec_p * sec_p * wz) * dt;
  j.angles_angles(1, 0) = (-sr * wy - cr * wz) * dt;
  j.angles_angles(2, 0) = (cr * sec_p * wy - sr * sec_p * wz) * dt;
  j.angles_angles(2, 1) = (sr * tp * sec_p * wy + cr * tp * sec_p * wz) * dt;
  j.angles_rates = euler_rate * dt;
  j.velocity_accel = dt;
  return step;
}

StateVector process_model(const StateVector& x, double dt) { return process_step(x, dt).next_state; }

StateMatrix to_dense(const ProcessJacobianBlocks& jacobian) {
  StateMatrix j = StateMatrix::Identity();
  j.block<3, 3>(kX, kRoll) = jacobian.position_angles;
  j.block<3, 3>(kX, kVx) = jacobian.position_velocity;
  j.block<3, 3>(kX, kAx) = jacobian.position_accel;
  j.block<3, 3>(kRoll, kRoll) += jacobian.angles_angles;
  j.block<3, 3>(kRoll, kVroll) = jacobian.angles_rates;
  j.block<3, 3>(kVx, kAx) = jacobian.velocity_accel * Mat3::Identity();
  return j;
}

StateMatrix process_jacobian(const StateVector& x, double dt) { return to_dense(process_step(x, dt).jacobian); }

void multiply_by_jacobian(const ProcessJacobianBlocks& jacobian, StateMatrix& m) {
  using RowBlock = Eigen::Matrix<double, 3, kStateSize>;
  // Only the position, angle and velocity rows of J differ from the identity. The new rows are
  // built from the old ones before any of them is overwritten.
  // (lazyProduct: coefficient-wise evaluation; Eigen would otherwise send these 3 x 15 products
  // through its blocked GEMM, which costs more than the arithmetic.)
  RowBlock position = m.middleRows<3>(kX);
  position.noalias() += jacobian.position_angles.lazyProduct(m.middleRows<3>(kRoll));
  position.noalias() += jacobian.position_velocity.lazyProduct(m.middleRows<3>(kVx));
  position.noalias() += jacobian.position_accel.lazyProduct(m.middleRows<3>(kAx));

  RowBlock angles = m.middleRows<3>(kRoll);
  angles.noalias() += jacobian.angles_angles.leftCols<2>().lazyProduct(m.middleRows<2>(kRoll));
  angles.noalias() += jacobian.angles_rates.lazyProduct(m.middleRows<3>(kVroll));

  m.middleRows<3>(kVx) += jacobian.velocity_accel * m.middleRows<3>(kAx);
  m.middleRows<3>(kX) = position;
  m.middleRows<3>(kRoll) = angles;
}

void propagate_covariance(const ProcessJacobianBlocks& jacobian, StateMatrix& p) {
  // J P J^T = (J P) J^T for any P, symmetric or not (Joseph updates leave P only nearly
  // symmetric and robot_localization never re-symmetrises). Both factors are applied in place
  // on the column-major storage, without transposing:
  //   J P   changes rows 0..8: for each column, 9 new entries from entries 3..14 of that column;
  //   . J^T changes columns 0..8: for each row i, 9 new entries from entries (i, 3..14), i.e.
  //         the same arithmetic on contiguous columns, so the loop over i vectorises.
  // Every entry is grouped as in multiply_by_jacobian (a 3-term dot product per block, the
  // blocks added in the order angles, velocity, acceleration).
  const Mat3& pa = jacobian.position_angles;
  const Mat3& pv = jacobian.position_velocity;
  const Mat3& pc = jacobian.position_accel;
  const Mat3& aa = jacobian.angles_angles;
  const Mat3& ar = jacobian.angles_rates;
  const double va = jacobian.velocity_accel;
  double* const m = p.data();
  constexpr int n = kStateSize;

  for (int j = 0; j < n; ++j) {  // rows 0..8 of J P, column j
    double* c = m + n * j;
    const double e0 = c[3], e1 = c[4], e2 = c[5];
    const double v0 = c[6], v1 = c[7], v2 = c[8];
    const double w0 = c[9], w1 = c[10], w2 = c[11];
    const double a0 = c[12], a1 = c[13], a2 = c[14];
    for (int r = 0; r < 3; ++r) {
      c[r] =
          ((c[r] + (pa(r, 0) * e0 + pa(r, 1) * e1 + pa(r, 2) * e2)) + (pv(r, 0) * v0 + pv(r, 1) * v1 + pv(r, 2) * v2)) +
          (pc(r, 0) * a0 + pc(r, 1) * a1 + pc(r, 2) * a2);
    }
    const double e[3] = {e0, e1, e2};
    for (int r = 0; r < 3; ++r) {
      c[3 + r] = (e[r] + (aa(r, 0) * e0 + aa(r, 1) * e1)) + (ar(r, 0) * w0 + ar(r, 1) * w1 + ar(r, 2) * w2);
    }
    c[6] = v0 + va * a0;
    c[7] = v1 + va * a1;
    c[8] = v2 + va * a2;
  }

  // Columns 0..8 of (J P) J^T. The coefficients are copied to locals so the compiler knows they
  // do not alias the matrix.
  double cpa[3][3], cpv[3][3], cpc[3][3], caa[3][2], car[3][3];
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      cpa[r][k] = pa(r, k);
      cpv[r][k] = pv(r, k);
      cpc[r][k] = pc(r, k);
      car[r][k] = ar(r, k);
    }
    caa[r][0] = aa(r, 0);
    caa[r][1] = aa(r, 1);
  }
  double* const col[n] = {m,         m + n,     m + 2 * n,  m + 3 * n,  m + 4 * n,  m + 5 * n,  m + 6 * n, m + 7 * n,
                          m + 8 * n, m + 9 * n, m + 10 * n, m + 11 * n, m + 12 * n, m + 13 * n, m + 14 * n};
  for (int i = 0; i < n; ++i) {
    const double e0 = col[3][i], e1 = col[4][i], e2 = col[5][i];
    const double v0 = col[6][i], v1 = col[7][i], v2 = col[8][i];
    const double w0 = col[9][i], w1 = col[10][i], w2 = col[11][i];
    const double a0 = col[12][i], a1 = col[13][i], a2 = col[14][i];
    double out[9];
    for (int r = 0; r < 3; ++r) {
      out[r] = ((col[r][i] + (cpa[r][0] * e0 + cpa[r][1] * e1 + cpa[r][2] * e2)) +
                (cpv[r][0] * v0 + cpv[r][1] * v1 + cpv[r][2] * v2)) +
               (cpc[r][0] * a0 + cpc[r][1] * a1 + cpc[r][2] * a2);
    }
    const double e[3] = {e0, e1, e2};
    for (int r = 0; r < 3; ++r) {
      out[3 + r] = (e[r] + (caa[r][0] * e0 + caa[r][1] * e1)) + (car[r][0] * w0 + car[r][1] * w1 + car[r][2] * w2);
    }
    out[6] = v0 + va * a0;
    out[7] = v1 + va * a1;
    out[8] = v2 + va * a2;
    for (int c = 0; c < 9; ++c) col[c][i] = out[c];
  }
}

}  // namespace navtune::filter
