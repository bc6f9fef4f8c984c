#include "process_adjoint.hpp"

#include <array>
#include <cmath>

namespace navtune::tuning::detail {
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

void multiply_by_jacobian_transpose(const filter::ProcessJacobianBlocks& j, StateMatrix& m) {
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

StateVector jacobian_transpose_times(const filter::ProcessJacobianBlocks& j, const StateVector& v) {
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

}  // namespace navtune::tuning::detail
