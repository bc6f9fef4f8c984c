#pragma once
// robot_localization's kinematic process model over a step dt, and its Jacobian.
//
//   p+ = p + R(e) d,            d = v dt + a dt^2 / 2     (p world, v and a body frame)
//   e+ = wrap(e + T(roll, pitch) w dt)                    (e = roll, pitch, yaw; w body rates)
//   v+ = v + a dt,   w+ = w,   a+ = a
//
// with R = Rz(yaw) Ry(pitch) Rx(roll) (body to world) and T the body-rate to Euler-rate map
//   T = [1  sin(r) tan(p)   cos(r) tan(p) ]
//       [0  cos(r)          -sin(r)       ]
//       [0  sin(r)/cos(p)   cos(r)/cos(p) ].
// There is no w x v coupling and no gravity; the model is singular at pitch = +-90 deg.
//
// The Jacobian J = df/dx (angle wrapping ignored) is the identity plus a few 3x3 blocks, which
// ProcessJacobianBlocks stores so that J P J^T costs O(n^2) instead of two dense 15^3 products.
#include "navtune/core/state.hpp"

namespace navtune::filter {

/// The entries of J = df/dx that differ from the identity.
struct ProcessJacobianBlocks {
  Mat3 position_angles = Mat3::Zero();    ///< dp/d(roll, pitch, yaw) = [dR/dr d, dR/dp d, dR/dy d]
  Mat3 position_velocity = Mat3::Zero();  ///< dp/dv = R dt
  Mat3 position_accel = Mat3::Zero();     ///< dp/da = R dt^2 / 2
  Mat3 angles_angles = Mat3::Zero();      ///< de/de - I (the yaw column is zero)
  Mat3 angles_rates = Mat3::Zero();       ///< de/dw = T dt
  double velocity_accel = 0.0;            ///< dv/da = I dt
};

/// One step of the model: the predicted state and the Jacobian at the pre-step state.
struct ProcessStep {
  StateVector next_state = StateVector::Zero();
  ProcessJacobianBlocks jacobian;
};

/// f(x, dt) and J(x, dt), sharing the trigonometry.
ProcessStep process_step(const StateVector& x, double dt);

/// f(x, dt), angles wrapped to (-pi, pi].
StateVector process_model(const StateVector& x, double dt);

/// f(x, dt) without wrapping the angles (the UKF's projection of a sigma point, F(x) x).
StateVector transition(const StateVector& x, double dt);

/// transition() applied to every column of `points` in place, the sines and cosines of the
/// first column's angles computed once and those of the others' from their deviations from it
/// (the UKF's sigma points; equal to column-by-column transition() up to an ulp or two).
void transition_columns(Eigen::Ref<Eigen::Matrix<double, kStateSize, Eigen::Dynamic>> points, double dt);

/// cotangents_i <- J(points_i, dt)^T cotangents_i for every column, the trigonometry shared as in
/// transition_columns (the UKF adjoint's way back through its projection).
void jacobian_transpose_times_columns(const Eigen::Ref<const Eigen::Matrix<double, kStateSize, Eigen::Dynamic>>& points,
                                      double dt,
                                      Eigen::Ref<Eigen::Matrix<double, kStateSize, Eigen::Dynamic>> cotangents);

/// J(x, dt) as a dense 15x15 matrix (for tests and callers that need it explicitly).
StateMatrix process_jacobian(const StateVector& x, double dt);
StateMatrix to_dense(const ProcessJacobianBlocks& jacobian);

/// J v.
StateVector jacobian_times(const ProcessJacobianBlocks& jacobian, const StateVector& v);

/// m <- J m, in place, touching only the rows J changes.
void multiply_by_jacobian(const ProcessJacobianBlocks& jacobian, StateMatrix& m);

/// m <- m J^T, in place, touching only the columns J^T changes.
void multiply_by_jacobian_transpose_on_right(const ProcessJacobianBlocks& jacobian, StateMatrix& m);

/// p <- J p J^T, in place, in O(n^2) using the block structure of J.
void propagate_covariance(const ProcessJacobianBlocks& jacobian, StateMatrix& p);

// ---- Derivatives for the adjoint ------------------------------------------------------------

/// The rows of J = df/dx that depend on x are the position and angle rows (0..5).
using PoseRows = Eigen::Matrix<double, 6, kStateSize>;

/// m <- J^T m, in place.
void multiply_by_jacobian_transpose(const ProcessJacobianBlocks& jacobian, StateMatrix& m);

/// J^T v.
StateVector jacobian_transpose_times(const ProcessJacobianBlocks& jacobian, const StateVector& v);

/// d/dx of sum_ab W_ab J_ab(x, dt), where W holds rows 0..5 of a 15x15 weight (the other rows of
/// J are constant): the second derivatives of the kinematic model.
StateVector jacobian_contraction_gradient(const StateVector& x, double dt, const PoseRows& weight);

}  // namespace navtune::filter
