#pragma once
// A deliberately plain robot_localization EKF, written straight from the formulas with dense
// matrices everywhere: F and J built entry by entry, x+ = F x, P+ = J P J^T + dt Q', a full
// m x 15 H, S inverted with .inverse(), and the dense Joseph form. It shares nothing with the
// fast filter except the state layout and wrap_angle, so the two check each other.
//
// Header-only; used by the tests and by bench/bench_filter.cpp.
#include "navtune/core/rotation.hpp"
#include "navtune/core/state.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

namespace navtune::reference {

struct DenseResult {
  bool initialized_filter = false;
  bool predicted = false;
  bool accepted = false;
  double mahalanobis_squared = 0.0;
  int measured_count = 0;
};

class DenseReferenceEkf {
 public:
  DenseReferenceEkf(const StateMatrix& process_noise, const StateMatrix& initial_covariance,
                    const StateVector& initial_state, bool dynamic_process_noise)
      : q_(process_noise), x_(initial_state), p_(initial_covariance), dynamic_(dynamic_process_noise) {}

  /// Any measurement-like type with time, mask, values, covariance and rejection_threshold.
  template <class MeasurementLike>
  DenseResult process(const MeasurementLike& z) {
    return process(z.time, z.mask, z.values, z.covariance, z.rejection_threshold);
  }

  DenseResult process(double t, const std::array<bool, kStateSize>& mask, const StateVector& z, const StateMatrix& r,
                      double threshold) {
    DenseResult result;
    if (!initialized_) {
      // First measurement: copy measured values and the measured block of R; no update.
      // (Non-finite values are skipped here too, as in the fast filter.)
      for (int i = 0; i < kStateSize; ++i) {
        if (!mask[i] || !std::isfinite(z(i))) continue;
        x_(i) = z(i);
        for (int j = 0; j < kStateSize; ++j) {
          if (mask[j] && std::isfinite(z(j))) p_(i, j) = r(i, j);
        }
      }
      initialized_ = true;
      t_last_ = t;
      result.initialized_filter = true;
      return result;
    }
    const double dt = t - t_last_;
    if (dt > 0) {
      predict(dt);
      result.predicted = true;
    }
    correct(mask, z, r, threshold, result);
    if (dt >= 0) t_last_ = t;
    return result;
  }

  void predict(double dt) {
    const double roll = x_(kRoll), pitch = x_(kPitch), yaw = x_(kYaw);
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double cp = std::cos(pitch), sp = std::sin(pitch), tp = std::tan(pitch);
    const double cy = std::cos(yaw), sy = std::sin(yaw);

    // R = Rz(yaw) Ry(pitch) Rx(roll), written out.
    double rot[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                        {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                        {-sp, cp * sr, cp * cr}};

    StateMatrix f = StateMatrix::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        f(kX + r, kVx + c) = rot[r][c] * dt;
        f(kX + r, kAx + c) = 0.5 * rot[r][c] * dt * dt;
      }
    }
    f(kRoll, kVroll) = dt;
    f(kRoll, kVpitch) = sr * tp * dt;
    f(kRoll, kVyaw) = cr * tp * dt;
    f(kPitch, kVpitch) = cr * dt;
    f(kPitch, kVyaw) = -sr * dt;
    f(kYaw, kVpitch) = sr / cp * dt;
    f(kYaw, kVyaw) = cr / cp * dt;
    f(kVx, kAx) = dt;
    f(kVy, kAy) = dt;
    f(kVz, kAz) = dt;

    // J = F plus the derivatives of F with respect to the angles, applied to x.
    StateMatrix j = f;
    const double d[3] = {x_(kVx) * dt + 0.5 * x_(kAx) * dt * dt, x_(kVy) * dt + 0.5 * x_(kAy) * dt * dt,
                         x_(kVz) * dt + 0.5 * x_(kAz) * dt * dt};
    const double drot_droll[3][3] = {{0, cy * sp * cr + sy * sr, -cy * sp * sr + sy * cr},
                                     {0, sy * sp * cr - cy * sr, -sy * sp * sr - cy * cr},
                                     {0, cp * cr, -cp * sr}};
    const double drot_dpitch[3][3] = {
        {-cy * sp, cy * cp * sr, cy * cp * cr}, {-sy * sp, sy * cp * sr, sy * cp * cr}, {-cp, -sp * sr, -sp * cr}};
    const double drot_dyaw[3][3] = {{-sy * cp, -sy * sp * sr - cy * cr, -sy * sp * cr + cy * sr},
                                    {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                                    {0, 0, 0}};
    for (int r = 0; r < 3; ++r) {
      double a = 0, b = 0, c = 0;
      for (int k = 0; k < 3; ++k) {
        a += drot_droll[r][k] * d[k];
        b += drot_dpitch[r][k] * d[k];
        c += drot_dyaw[r][k] * d[k];
      }
      j(kX + r, kRoll) = a;
      j(kX + r, kPitch) = b;
      j(kX + r, kYaw) = c;
    }
    const double wy = x_(kVpitch), wz = x_(kVyaw);
    j(kRoll, kRoll) = 1 + (cr * tp * wy - sr * tp * wz) * dt;
    j(kRoll, kPitch) = (sr / (cp * cp) * wy + cr / (cp * cp) * wz) * dt;
    j(kPitch, kRoll) = (-sr * wy - cr * wz) * dt;
    j(kYaw, kRoll) = (cr / cp * wy - sr / cp * wz) * dt;
    j(kYaw, kPitch) = (sr * tp / cp * wy + cr * tp / cp * wz) * dt;

    StateMatrix q = q_;
    if (dynamic_) {
      double speed = 0;
      for (int i = kVx; i <= kVyaw; ++i) speed += x_(i) * x_(i);
      speed = std::sqrt(speed);
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) q(r, c) = speed * q_(r, c) * speed;
      }
    }

    x_ = (f * x_).eval();
    for (int i = kRoll; i <= kYaw; ++i) x_(i) = wrap_angle(x_(i));
    p_ = (j * p_ * j.transpose()).eval();
    p_ += dt * q;
  }

  const StateVector& state() const { return x_; }
  const StateMatrix& covariance() const { return p_; }
  double last_time() const { return t_last_; }

 private:
  void correct(const std::array<bool, kStateSize>& mask, const StateVector& z, const StateMatrix& r, double threshold,
               DenseResult& result) {
    std::vector<int> used;
    for (int i = 0; i < kStateSize; ++i) {
      if (mask[i] && std::isfinite(z(i))) used.push_back(i);
    }
    const int m = static_cast<int>(used.size());
    result.measured_count = m;
    if (m == 0) {
      // d^2 = 0 against the gate; an accepted empty update changes nothing but the angle wrap.
      result.accepted = 0.0 < threshold * threshold;
      if (result.accepted) {
        for (int i = kRoll; i <= kYaw; ++i) x_(i) = wrap_angle(x_(i));
      }
      return;
    }
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, kStateSize);
    Eigen::MatrixXd r_sub(m, m);
    Eigen::VectorXd z_sub(m), x_sub(m);
    for (int k = 0; k < m; ++k) {
      h(k, used[k]) = 1.0;
      z_sub(k) = z(used[k]);
      x_sub(k) = x_(used[k]);
      for (int l = 0; l < m; ++l) r_sub(k, l) = r(used[k], used[l]);
      if (r_sub(k, k) < 0) r_sub(k, k) = -r_sub(k, k);
      if (r_sub(k, k) < 1e-9) r_sub(k, k) = 1e-9;
    }
    const Eigen::MatrixXd pht = p_ * h.transpose();
    const Eigen::MatrixXd s_inv = (h * pht + r_sub).inverse();
    const Eigen::MatrixXd k_gain = pht * s_inv;
    Eigen::VectorXd nu = z_sub - x_sub;
    for (int k = 0; k < m; ++k) {
      if (is_angle_state(used[k])) nu(k) = wrap_angle(nu(k));
    }
    result.mahalanobis_squared = nu.dot(s_inv * nu);
    if (!(result.mahalanobis_squared < threshold * threshold)) return;
    result.accepted = true;
    x_ += k_gain * nu;
    const Eigen::MatrixXd i_kh = Eigen::MatrixXd::Identity(kStateSize, kStateSize) - k_gain * h;
    const Eigen::MatrixXd joseph = i_kh * p_ * i_kh.transpose() + k_gain * r_sub * k_gain.transpose();
    p_ = joseph;
    for (int i = kRoll; i <= kYaw; ++i) x_(i) = wrap_angle(x_(i));
  }

  StateMatrix q_;
  StateVector x_;
  StateMatrix p_;
  bool dynamic_ = false;
  bool initialized_ = false;
  double t_last_ = 0.0;
};

}  // namespace navtune::reference
