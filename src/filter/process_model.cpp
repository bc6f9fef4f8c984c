#include "navtune/filter/process_model.hpp"

#include "navtune/core/rotation.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace navtune::filter {

ProcessStep process_step(const StateVector& x, double dt) {
  const double sr = std::sin(x[kRoll]), cr = std::cos(x[kRoll]);
  const double cp = std::cos(x[kPitch]), tp = std::tan(x[kPitch]);
  const Mat3 rot = rotation_from_rpy(x[kRoll], x[kPitch], x[kYaw]);

  const Vec3 rates = x.segment<3>(kVroll);
  const Vec3 accel = x.segment<3>(kAx);
  const double half_dt2 = 0.5 * dt * dt;
  // Body-frame displacement over the step, and the same in the world frame.
  const Vec3 d_body = x.segment<3>(kVx) * dt + accel * half_dt2;
  const Vec3 d_world = rot * d_body;

  Mat3 euler_rate;  // T: body rates -> Euler angle rates
  euler_rate << 1.0, sr * tp, cr * tp,
                0.0, cr, -sr,
                0.0, sr / cp, cr / cp;

  ProcessStep step;
  StateVector& next = step.next_state;
  next = x;
  next.segment<3>(kX) += d_world;
  next.segment<3>(kRoll) += euler_rate * (rates * dt);
  next.segment<3>(kVx) += accel * dt;
  for (int i = kRoll; i <= kYaw; ++i) next[i] = wrap_angle(next[i]);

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

StateMatrix process_jacobian(const StateVector& x, double dt) {
  return to_dense(process_step(x, dt).jacobian);
}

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
  // J P J^T = (J (J P)^T)^T holds for any P, symmetric or not (Joseph updates leave P only
  // nearly symmetric and robot_localization never re-symmetrises).
  multiply_by_jacobian(jacobian, p);
  p.transposeInPlace();
  multiply_by_jacobian(jacobian, p);
  p.transposeInPlace();
}

}  // namespace navtune::filter
