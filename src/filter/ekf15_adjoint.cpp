#include "ekf15_adjoint.hpp"

#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/process_model.hpp"

namespace navtune::filter {
namespace {

constexpr int kN = kStateSize;

// Only the symmetric part of Pbar matters. The correction's update below is B^T G B only for a
// symmetric G; on an antisymmetric part it acts like (I + H^T K^T) A (I - K H), which grows, so
// rounding's antisymmetric residue would blow up over thousands of corrections.
void symmetrize(StateMatrix& g) {
  for (int c = 0; c < kN; ++c) {
    for (int r = c + 1; r < kN; ++r) {
      const double mean = 0.5 * (g(r, c) + g(c, r));
      g(r, c) = mean;
      g(c, r) = mean;
    }
  }
}

}  // namespace

void Ekf15Adjoint::predict(const Tape& tape, const TapeRecord& record) {
  const double* data = tape.payload(record);
  const double dt = data[0];
  const Eigen::Map<const StateVector> x(data + 1);
  const Eigen::Map<const StateMatrix> p(data + 1 + kN);
  StateVector& xbar = state_bar_;
  StateMatrix& g = covariance_bar_;
  const ProcessStep step = process_step(x, dt);
  const ProcessJacobianBlocks& jacobian = step.jacobian;

  // dt Q', its pose block scaled by |v|^2 with the dynamic Q (|v| before the predict).
  const double speed_squared_bar = add_process_noise_bar(dt, x.segment<6>(kVx).squaredNorm());

  // Jbar = 2 G+ J P; only J's position and angle rows depend on x.
  StateMatrix jp = p;
  multiply_by_jacobian(jacobian, jp);
  const PoseRows weight = g.topRows<6>().lazyProduct(jp);
  StateVector xbar_before = jacobian_transpose_times(jacobian, xbar);
  xbar_before += 2.0 * jacobian_contraction_gradient(x, dt, weight);
  xbar_before.segment<6>(kVx) += (2.0 * speed_squared_bar) * x.segment<6>(kVx);
  xbar = xbar_before;

  // G = J^T G+ J = (J^T (J^T G+)^T)^T; with G+ symmetric the last transpose is not needed.
  multiply_by_jacobian_transpose(jacobian, g);
  g.transposeInPlace();
  multiply_by_jacobian_transpose(jacobian, g);
}

void Ekf15Adjoint::correct(const Tape& tape, const TapeRecord& record, const LikelihoodWeights& likelihood,
                           MeasurementMatrix& r_bar) {
  std::array<int, kN> idx;
  const int m = indices_of(record.measured, idx);
  const double* data = tape.payload(record);
  using GainRows = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, kN, Eigen::RowMajor>>;
  const GainRows gain_t(data, m, kN);  // K^T: K is stored column-major
  const double* w = data + kN * m;     // S^-1 nu
  const Eigen::Map<const Eigen::MatrixXd> s_inv(w + m, m, m);
  const double* slope = w + m + m * m;
  StateVector& xbar = state_bar_;
  StateMatrix& g = covariance_bar_;
  const double c = likelihood.mahalanobis, c_det = likelihood.log_det;

  using Columns = Eigen::Matrix<double, kN, Eigen::Dynamic, 0, kN, kN>;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kN, 1> a(m);  // K^T xbar+
  Columns gk(kN, m);                                        // M = G+ K
  for (int k = 0; k < m; ++k) {
    a[k] = gain_t.row(k).dot(xbar.transpose());
    gk.col(k).noalias() = g.lazyProduct(gain_t.row(k).transpose());
  }
  MeasurementMatrix kt_gk(m, m);  // K^T G+ K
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
  r_bar.resize(m, m);
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) {
      double s_bar = -0.5 * (a[k] * w[l] + w[k] * a[l]);
      // The likelihood's 0.5 (log det S + d^2) with one weight as before; a different log-det
      // weight (a NIS: none) corrects it, so the likelihood's gradient keeps its bits.
      const double s_inv_sym = 0.5 * (s_inv(k, l) + s_inv(l, k));
      if (c != 0.0) s_bar += 0.5 * c * (s_inv_sym - w[k] * w[l]);
      if (c_det != c) s_bar += 0.5 * (c_det - c) * s_inv_sym;
      g(idx[k], idx[l]) += kt_gk(k, l) + s_bar;
      r_bar(k, l) = kt_gk(k, l) + s_bar;
    }
    r_bar(k, k) *= slope[k];
  }
  measurement_bar_.resize(m);
  for (int k = 0; k < m; ++k) {
    measurement_bar_[k] = a[k] + c * w[k];  // nu = z - x_S
    xbar[idx[k]] -= measurement_bar_[k];
  }
  symmetrize(g);
}

}  // namespace navtune::filter
