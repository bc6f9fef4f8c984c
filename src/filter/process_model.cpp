#include "navtune/filter/process_model.hpp"

#include "navtune/core/rotation.hpp"

#include <Eigen/Geometry>

#include <array>
#include <bit>
#include <cstdint>

#include <cmath>
#include <numbers>

namespace navtune::filter {

namespace {

// The sines and cosines of roll, pitch and yaw the model uses.
struct AttitudeTrig {
  double sr, cr, sp, cp, sy, cy;
};

AttitudeTrig attitude_trig(const StateVector& x) {
  // One sin/cos per angle (the compiler fuses each pair into sincos).
  return {std::sin(x[kRoll]),  std::cos(x[kRoll]), std::sin(x[kPitch]),
          std::cos(x[kPitch]), std::sin(x[kYaw]),  std::cos(x[kYaw])};
}

// R and T from the sines and cosines of roll, pitch and yaw.
struct Attitude {
  AttitudeTrig trig;
  double tp;        // tan(pitch) = sin / cos
  Mat3 rot;         // R, written out exactly as rotation_from_rpy writes it (bitwise the same)
  Mat3 euler_rate;  // T: body rates -> Euler angle rates
};

Attitude attitude_of(const AttitudeTrig& trig) {
  const double sr = trig.sr, cr = trig.cr, sp = trig.sp, cp = trig.cp, sy = trig.sy, cy = trig.cy;
  Attitude a;
  a.trig = trig;
  a.tp = sp / cp;
  // clang-format off
  a.rot << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
           sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
           -sp,     cp * sr,                cp * cr;
  a.euler_rate << 1.0, sr * a.tp, cr * a.tp,
                  0.0, cr, -sr,
                  0.0, sr / cp, cr / cp;
  // clang-format on
  return a;
}

// The model's step from x's attitude into `next` (not aliasing x), and J into `jacobian` when
// given; the UKF propagates sigma points without wrapping and without J.
void model_step(const StateVector& x, double dt, bool wrap, const Attitude& attitude, StateVector& next,
                ProcessJacobianBlocks* jacobian) {
  const double sr = attitude.trig.sr, cr = attitude.trig.cr, cp = attitude.trig.cp, tp = attitude.tp;
  const Mat3& rot = attitude.rot;
  const Mat3& euler_rate = attitude.euler_rate;
  const Vec3 rates = x.segment<3>(kVroll);
  const Vec3 accel = x.segment<3>(kAx);
  const double half_dt2 = 0.5 * dt * dt;
  // Body-frame displacement over the step, and the same in the world frame.
  const Vec3 d_body = x.segment<3>(kVx) * dt + accel * half_dt2;
  const Vec3 d_world = rot * d_body;

  next = x;
  next.segment<3>(kX) += d_world;
  next.segment<3>(kRoll) += euler_rate * (rates * dt);
  next.segment<3>(kVx) += accel * dt;
  if (wrap) {
    for (int i = kRoll; i <= kYaw; ++i) next[i] = wrap_angle(next[i]);
  }
  if (!jacobian) return;

  ProcessJacobianBlocks& j = *jacobian;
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
}

// sin and cos of a + d from those of a, by the angle-addition formulas.
void turn(double sin_a, double cos_a, double d, double& sin_sum, double& cos_sum) {
  double sin_d, cos_d;
  small_angle_sin_cos(d, sin_d, cos_d);
  sin_sum = sin_a * cos_d + cos_a * sin_d;
  cos_sum = cos_a * cos_d - sin_a * sin_d;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

}  // namespace

ProcessStep process_step(const StateVector& x, double dt) {
  ProcessStep step;
  model_step(x, dt, true, attitude_of(attitude_trig(x)), step.next_state, &step.jacobian);
  return step;
}

StateVector process_model(const StateVector& x, double dt) {
  StateVector next;
  model_step(x, dt, true, attitude_of(attitude_trig(x)), next, nullptr);
  return next;
}

StateVector transition(const StateVector& x, double dt) {
  StateVector next;
  model_step(x, dt, false, attitude_of(attitude_trig(x)), next, nullptr);
  return next;
}

namespace {

using PointColumns = Eigen::Matrix<double, kStateSize, Eigen::Dynamic>;

// Calls visit(i, x_i, attitude of x_i) for every column of `points`, in order, each column read
// before the visit. Sigma points x +- L_j share most of x's angles (L is lower triangular: columns
// 6..14 leave all three alone): those reuse the first column's R and T. The others turn its sines
// and cosines by their small deviations (equal in exact arithmetic, an ulp or two apart in
// floating point).
template <class Visit>
void visit_attitudes(const Eigen::Ref<const PointColumns>& points, Visit visit) {
  if (points.cols() == 0) return;
  const StateVector first = points.col(0);
  const Attitude shared = attitude_of(attitude_trig(first));
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const StateVector x = points.col(i);
    const bool same_roll = same_bits(x[kRoll], first[kRoll]), same_pitch = same_bits(x[kPitch], first[kPitch]),
               same_yaw = same_bits(x[kYaw], first[kYaw]);
    if (same_roll && same_pitch && same_yaw) {
      visit(i, x, shared);
      continue;
    }
    AttitudeTrig trig = shared.trig;
    if (!same_roll) turn(shared.trig.sr, shared.trig.cr, x[kRoll] - first[kRoll], trig.sr, trig.cr);
    if (!same_pitch) turn(shared.trig.sp, shared.trig.cp, x[kPitch] - first[kPitch], trig.sp, trig.cp);
    if (!same_yaw) turn(shared.trig.sy, shared.trig.cy, x[kYaw] - first[kYaw], trig.sy, trig.cy);
    visit(i, x, attitude_of(trig));
  }
}

}  // namespace

void transition_columns(Eigen::Ref<PointColumns> points, double dt) {
  visit_attitudes(points, [&](Eigen::Index i, const StateVector& x, const Attitude& attitude) {
    StateVector next;
    model_step(x, dt, false, attitude, next, nullptr);
    points.col(i) = next;
  });
}

void jacobian_transpose_times_columns(const Eigen::Ref<const PointColumns>& points, double dt,
                                      Eigen::Ref<PointColumns> cotangents) {
  visit_attitudes(points, [&](Eigen::Index i, const StateVector& x, const Attitude& attitude) {
    StateVector next;
    ProcessJacobianBlocks jacobian;
    model_step(x, dt, false, attitude, next, &jacobian);
    cotangents.col(i) = jacobian_transpose_times(jacobian, cotangents.col(i));
  });
}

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

StateVector jacobian_times(const ProcessJacobianBlocks& jacobian, const StateVector& v) {
  // J = I + B with B's non-zero rows 0..8 (position, angles, velocity), each from entries 3..14.
  StateVector r = v;
  r.segment<3>(kX) += jacobian.position_angles * v.segment<3>(kRoll) + jacobian.position_velocity * v.segment<3>(kVx) +
                      jacobian.position_accel * v.segment<3>(kAx);
  r.segment<3>(kRoll) +=
      jacobian.angles_angles.leftCols<2>() * v.segment<2>(kRoll) + jacobian.angles_rates * v.segment<3>(kVroll);
  r.segment<3>(kVx) += jacobian.velocity_accel * v.segment<3>(kAx);
  return r;
}

void multiply_by_jacobian(const ProcessJacobianBlocks& jacobian, StateMatrix& m) {
  for (int j = 0; j < kStateSize; ++j) m.col(j) = jacobian_times(jacobian, m.col(j));
}

void multiply_by_jacobian_transpose_on_right(const ProcessJacobianBlocks& jacobian, StateMatrix& m) {
  using ColumnBlock = Eigen::Matrix<double, kStateSize, 3>;
  // The column analogue of multiply_by_jacobian: m J^T changes columns 0..8, each from the old
  // columns 3..14; every column is contiguous, so each block product runs down whole columns.
  ColumnBlock position = m.middleCols<3>(kX);
  position.noalias() += m.middleCols<3>(kRoll).lazyProduct(jacobian.position_angles.transpose());
  position.noalias() += m.middleCols<3>(kVx).lazyProduct(jacobian.position_velocity.transpose());
  position.noalias() += m.middleCols<3>(kAx).lazyProduct(jacobian.position_accel.transpose());

  ColumnBlock angles = m.middleCols<3>(kRoll);
  angles.noalias() += m.middleCols<2>(kRoll).lazyProduct(jacobian.angles_angles.leftCols<2>().transpose());
  angles.noalias() += m.middleCols<3>(kVroll).lazyProduct(jacobian.angles_rates.transpose());

  m.middleCols<3>(kVx) += jacobian.velocity_accel * m.middleCols<3>(kAx);
  m.middleCols<3>(kX) = position;
  m.middleCols<3>(kRoll) = angles;
}

void propagate_covariance(const ProcessJacobianBlocks& jacobian, StateMatrix& p) {
  // (J P) J^T for any P, symmetric or not: Joseph updates leave P only nearly symmetric, and
  // robot_localization never re-symmetrises.
  multiply_by_jacobian(jacobian, p);
  multiply_by_jacobian_transpose_on_right(jacobian, p);
}

// ---- Derivatives for the adjoint (reverse mode) ---------------------------------------------

namespace {

// A rotation about one axis and its first two derivatives with respect to the angle.
struct AxisRotation {
  std::array<Mat3, 3> derivative;  // R, R', R''
};

// Rx(a) = [1 0 0; 0 c -s; 0 s c], Ry(a) = [c 0 s; 0 1 0; -s 0 c], Rz(a) = [c -s 0; s c 0; 0 0 1].
// Each derivative rotates the 2x2 block by a further 90 degrees and clears the axis entry.
AxisRotation axis_rotation(int axis, double s, double c) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // the plane the rotation acts on
  AxisRotation r;
  const double block[3][4] = {{c, -s, s, c}, {-s, -c, c, -s}, {-c, s, -s, -c}};
  for (int n = 0; n < 3; ++n) {
    Mat3& m = r.derivative[n];
    m.setZero();
    if (n == 0) m(axis, axis) = 1.0;
    m(u, u) = block[n][0];
    m(u, v) = block[n][1];
    m(v, u) = block[n][2];
    m(v, v) = block[n][3];
  }
  return r;
}

double contract(const Mat3& a, const Mat3& b) { return a.cwiseProduct(b).sum(); }

}  // namespace

void multiply_by_jacobian_transpose(const ProcessJacobianBlocks& j, StateMatrix& m) {
  using RowBlock = Eigen::Matrix<double, 3, kStateSize>;
  // J = I + E with E's non-zero blocks in rows 0..8, so J^T m = m + E^T m changes rows 3..14:
  //   rows 3..5   += PA^T m[0:3] + AA^T m[3:6]     rows 6..8   += PV^T m[0:3]
  //   rows 9..11  += AR^T m[3:6]                   rows 12..14 += PAcc^T m[0:3] + dt m[6:9]
  // Each new block reads only old rows 0..8, so they are written from the last to the first.
  const auto position = m.middleRows<3>(kX);
  m.middleRows<3>(kAx).noalias() += j.position_accel.transpose().lazyProduct(position);
  m.middleRows<3>(kAx) += j.velocity_accel * m.middleRows<3>(kVx);
  m.middleRows<3>(kVroll).noalias() += j.angles_rates.transpose().lazyProduct(m.middleRows<3>(kRoll));
  m.middleRows<3>(kVx).noalias() += j.position_velocity.transpose().lazyProduct(position);
  RowBlock angles = m.middleRows<3>(kRoll);
  angles.noalias() += j.position_angles.transpose().lazyProduct(position);
  // AA's yaw column is zero, so only the roll and pitch rows of AA^T m[3:6] are non-zero.
  angles.topRows<2>().noalias() += j.angles_angles.leftCols<2>().transpose().lazyProduct(m.middleRows<3>(kRoll));
  m.middleRows<3>(kRoll) = angles;
}

StateVector jacobian_transpose_times(const ProcessJacobianBlocks& j, const StateVector& v) {
  StateVector r = v;
  const Vec3 position = v.segment<3>(kX), angles = v.segment<3>(kRoll);
  r.segment<3>(kRoll) += j.position_angles.transpose() * position;
  r.segment<2>(kRoll) += j.angles_angles.leftCols<2>().transpose() * angles;
  r.segment<3>(kVx) += j.position_velocity.transpose() * position;
  r.segment<3>(kVroll) += j.angles_rates.transpose() * angles;
  r.segment<3>(kAx) += j.position_accel.transpose() * position + j.velocity_accel * v.segment<3>(kVx);
  return r;
}

StateVector jacobian_contraction_gradient(const StateVector& x, double dt, const PoseRows& w) {
  // The x-dependent blocks of J (process_model.hpp), with R = Rz(yaw) Ry(pitch) Rx(roll),
  // d = v dt + a dt^2/2 and T(roll, pitch) the Euler-rate map:
  //   PA = [R_r d, R_p d, R_y d],  PV = R dt,  PAcc = R dt^2/2,
  //   AA = [T_r w dt, T_p w dt, 0],  AR = T dt.
  // Their contraction with W and its gradient:
  //   <W_pv, PV> + <W_pacc, PAcc> = <Omega, R>,  Omega = dt W_pv + dt^2/2 W_pacc
  //     -> d/d(angle k) = <Omega, R_k>
  //   <W_pa, PA> = sum_j W_pa[:, j] . R_j d
  //     -> d/d(angle k) = sum_j W_pa[:, j] . R_jk d,  d/dv = dt sum_j R_j^T W_pa[:, j],  d/da = dt^2/2 (same)
  //   <W_ar, AR> + <W_aa, AA> = dt (<W_ar, T> + W_aa[:, 0] . T_r w + W_aa[:, 1] . T_p w)
  //     -> d/droll = dt (<W_ar, T_r> + W_aa[:, 0] . T_rr w + W_aa[:, 1] . T_rp w), pitch alike,
  //        d/dw = dt (T_r^T W_aa[:, 0] + T_p^T W_aa[:, 1]).
  const double half_dt2 = 0.5 * dt * dt;
  const double sr = std::sin(x[kRoll]), cr = std::cos(x[kRoll]);
  const double sp = std::sin(x[kPitch]), cp = std::cos(x[kPitch]);
  const double sy = std::sin(x[kYaw]), cy = std::cos(x[kYaw]);
  const AxisRotation rx = axis_rotation(0, sr, cr), ry = axis_rotation(1, sp, cp), rz = axis_rotation(2, sy, cy);
  // d^(n_r + n_p + n_y) R / droll^n_r dpitch^n_p dyaw^n_y
  auto rotation_derivative = [&](int nr, int np, int ny) -> Mat3 {
    return rz.derivative[ny] * (ry.derivative[np] * rx.derivative[nr]);
  };
  const std::array<Mat3, 3> first = {rotation_derivative(1, 0, 0), rotation_derivative(0, 1, 0),
                                     rotation_derivative(0, 0, 1)};
  std::array<std::array<Mat3, 3>, 3> second;
  for (int j = 0; j < 3; ++j) {
    for (int k = j; k < 3; ++k) {
      const int n[3] = {(j == 0) + (k == 0), (j == 1) + (k == 1), (j == 2) + (k == 2)};
      second[j][k] = rotation_derivative(n[0], n[1], n[2]);
      second[k][j] = second[j][k];
    }
  }

  const Vec3 d = x.segment<3>(kVx) * dt + x.segment<3>(kAx) * half_dt2;
  const Mat3 w_pa = w.block<3, 3>(kX, kRoll);
  const Mat3 omega = dt * w.block<3, 3>(kX, kVx) + half_dt2 * w.block<3, 3>(kX, kAx);

  StateVector grad = StateVector::Zero();
  Vec3 velocity_weight = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    double g = contract(omega, first[k]);
    for (int j = 0; j < 3; ++j) g += w_pa.col(j).dot(second[j][k] * d);
    grad[kRoll + k] = g;
    velocity_weight += first[k].transpose() * w_pa.col(k);
  }
  grad.segment<3>(kVx) = dt * velocity_weight;
  grad.segment<3>(kAx) = half_dt2 * velocity_weight;

  // T = [1 s tp, c tp; 0 c -s; 0 s sec, c sec] (s, c of roll; tp = tan, sec = 1/cos of pitch).
  const double tp = std::tan(x[kPitch]), sec = 1.0 / cp;
  const double sec2 = sec * sec;
  Mat3 t_r, t_p, t_rr, t_rp, t_pp;
  t_r << 0, cr * tp, -sr * tp, 0, -sr, -cr, 0, cr * sec, -sr * sec;
  t_rr << 0, -sr * tp, -cr * tp, 0, -cr, sr, 0, -sr * sec, -cr * sec;
  t_p << 0, sr * sec2, cr * sec2, 0, 0, 0, 0, sr * sec * tp, cr * sec * tp;
  t_rp << 0, cr * sec2, -sr * sec2, 0, 0, 0, 0, cr * sec * tp, -sr * sec * tp;
  const double d_sec_tp = sec * (tp * tp + sec2);  // d(sec tan)/dp
  t_pp << 0, 2 * sr * sec2 * tp, 2 * cr * sec2 * tp, 0, 0, 0, 0, sr * d_sec_tp, cr * d_sec_tp;

  const Vec3 rates = x.segment<3>(kVroll);
  const Vec3 w_aa_roll = w.block<3, 1>(kRoll, kRoll), w_aa_pitch = w.block<3, 1>(kRoll, kPitch);
  const Mat3 w_ar = w.block<3, 3>(kRoll, kVroll);
  grad[kRoll] += dt * (contract(w_ar, t_r) + w_aa_roll.dot(t_rr * rates) + w_aa_pitch.dot(t_rp * rates));
  grad[kPitch] += dt * (contract(w_ar, t_p) + w_aa_roll.dot(t_rp * rates) + w_aa_pitch.dot(t_pp * rates));
  grad.segment<3>(kVroll) = dt * (t_r.transpose() * w_aa_roll + t_p.transpose() * w_aa_pitch);
  return grad;
}

}  // namespace navtune::filter
