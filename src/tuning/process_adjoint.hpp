#pragma once
// Building blocks of the predict step's adjoint (see replay_objective.cpp for the equations):
// products with J^T using J's block structure, and the gradient of <W, J(x)> with respect to x,
// which needs the second derivatives of the kinematic model.
#include "navtune/core/state.hpp"
#include "navtune/filter/process_model.hpp"

#include <Eigen/Core>

namespace navtune::tuning::detail {

/// The rows of J = df/dx that depend on x are the position and angle rows (0..5).
using PoseRows = Eigen::Matrix<double, 6, kStateSize>;

/// m <- J^T m, in place.
void multiply_by_jacobian_transpose(const filter::ProcessJacobianBlocks& jacobian, StateMatrix& m);

/// J^T v.
StateVector jacobian_transpose_times(const filter::ProcessJacobianBlocks& jacobian, const StateVector& v);

/// d/dx of sum_ab W_ab J_ab(x, dt), where W holds rows 0..5 of a 15x15 weight (the other rows of
/// J are constant).
StateVector jacobian_contraction_gradient(const StateVector& x, double dt, const PoseRows& weight);

}  // namespace navtune::tuning::detail
