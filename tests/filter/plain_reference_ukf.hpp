#pragma once
// A deliberately plain robot_localization UKF, written straight from its formulas with dynamic
// dense matrices: the transfer matrix F(chi, dt) built entry by entry for every sigma point (as
// ukf.cpp builds it), x = sum Wm chi with circular means of the angles, P = sum Wc d d^T + dt Q',
// the correction's sums with the subset-index wrap of robot_localization, S inverted with
// .inverse(), P -= K Pzz K^T. Its quirks are kept on purpose (ukf15.hpp lists them). It shares
// nothing with the fast filter but the state layout and wrap_angle, so the two check each other.
#include "navtune/core/rotation.hpp"
#include "navtune/core/state.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

namespace navtune::reference {

struct PlainUkfResult {
  bool accepted = false;
  double mahalanobis_squared = 0.0;
  int measured_count = 0;
};

class PlainReferenceUkf {
 public:
  PlainReferenceUkf(const StateMatrix& q, const StateMatrix& p0, const StateVector& x0, bool dynamic, double alpha,
                    double kappa, double beta)
      : q_(q), x_(x0), p_(p0), dynamic_(dynamic), sigma_(2 * kStateSize + 1, Eigen::VectorXd::Zero(kStateSize)) {
    const double n = kStateSize;
    lambda_ = alpha * alpha * (n + kappa) - n;
    wm_.assign(2 * kStateSize + 1, 1.0 / (2.0 * (n + lambda_)));
    wc_ = wm_;
    wm_[0] = lambda_ / (n + lambda_);
    wc_[0] = wm_[0] + (1.0 - alpha * alpha + beta);
  }

  const StateVector& state() const { return x_; }
  const StateMatrix& covariance() const { return p_; }

  /// FilterBase::processMeasurement: the first measurement initialises; later ones predict over
  /// dt > 0 and correct; the time moves on iff dt >= 0.
  template <class MeasurementLike>
  PlainUkfResult process(const MeasurementLike& z) {
    if (!initialized_) {
      initialize(z.mask, z.values, z.covariance);
      initialized_ = true;
      t_last_ = z.time;
      return {true, 0.0, 0};
    }
    const double dt = z.time - t_last_;
    if (dt > 0) predict(dt);
    const PlainUkfResult r = correct(z.mask, z.values, z.covariance, z.rejection_threshold);
    if (dt >= 0) t_last_ = z.time;
    return r;
  }

  void initialize(const std::array<bool, kStateSize>& mask, const StateVector& z, const StateMatrix& r) {
    for (int i = 0; i < kStateSize; ++i) {
      if (!mask[i] || !std::isfinite(z(i))) continue;
      x_(i) = z(i);
      for (int j = 0; j < kStateSize; ++j) {
        if (mask[j] && std::isfinite(z(j))) p_(i, j) = r(i, j);
      }
    }
  }

  void predict(double dt) {
    generate();
    for (auto& chi : sigma_) chi = transfer(chi, dt) * chi;
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(kStateSize);
    for (std::size_t i = 0; i < sigma_.size(); ++i) mean += wm_[i] * sigma_[i];
    for (int k = kRoll; k <= kYaw; ++k) {
      double s = 0, c = 0;
      for (std::size_t i = 0; i < sigma_.size(); ++i) {
        s += wm_[i] * std::sin(sigma_[i](k));
        c += wm_[i] * std::cos(sigma_[i](k));
      }
      mean(k) = std::atan2(s, c);
    }
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(kStateSize, kStateSize);
    for (std::size_t i = 0; i < sigma_.size(); ++i) {
      Eigen::VectorXd d = sigma_[i] - mean;
      for (int k = kRoll; k <= kYaw; ++k) d(k) = wrap_angle(d(k));
      p += wc_[i] * d * d.transpose();
    }
    Eigen::MatrixXd noise = q_;
    if (dynamic_) {
      const double speed_squared = mean.segment(kVx, 6).squaredNorm();  // the predicted mean's
      noise.topLeftCorner(6, 6) *= speed_squared;
    }
    p += dt * noise;
    for (int k = kRoll; k <= kYaw; ++k) mean(k) = wrap_angle(mean(k));
    x_ = mean;
    p_ = p;
    uncorrected_ = true;
  }

  PlainUkfResult correct(const std::array<bool, kStateSize>& mask, const StateVector& z, const StateMatrix& r_full,
                         double threshold) {
    PlainUkfResult result;
    if (!uncorrected_) generate();
    std::vector<int> idx;
    for (int i = 0; i < kStateSize; ++i) {
      if (mask[i] && std::isfinite(z(i))) idx.push_back(i);
    }
    const int m = static_cast<int>(idx.size());
    result.measured_count = m;
    if (m == 0) {
      result.accepted = 0.0 < threshold * threshold;
      if (result.accepted) uncorrected_ = false;
      return result;
    }
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, kStateSize);
    Eigen::MatrixXd r(m, m);
    Eigen::VectorXd zs(m);
    for (int k = 0; k < m; ++k) {
      h(k, idx[k]) = 1.0;
      zs(k) = z(idx[k]);
      for (int l = 0; l < m; ++l) r(k, l) = r_full(idx[k], idx[l]);
      if (r(k, k) < 0) r(k, k) = -r(k, k);
      if (r(k, k) < 1e-9) r(k, k) = 1e-9;
    }
    std::vector<Eigen::VectorXd> zi;
    for (const auto& chi : sigma_) zi.push_back(h * chi);
    Eigen::VectorXd zhat = Eigen::VectorXd::Zero(m);
    for (std::size_t i = 0; i < zi.size(); ++i) zhat += wm_[i] * zi[i];
    for (int k = 0; k < m; ++k) {
      if (!is_angle_state(idx[k])) continue;
      double s = 0, c = 0;
      for (std::size_t i = 0; i < zi.size(); ++i) {
        s += wm_[i] * std::sin(zi[i](k));
        c += wm_[i] * std::cos(zi[i](k));
      }
      zhat(k) = std::atan2(s, c);
    }
    Eigen::MatrixXd pzz = Eigen::MatrixXd::Zero(m, m), pxz = Eigen::MatrixXd::Zero(kStateSize, m);
    for (std::size_t i = 0; i < sigma_.size(); ++i) {
      Eigen::VectorXd dz = zi[i] - zhat;
      Eigen::VectorXd dx = sigma_[i] - Eigen::VectorXd(x_);
      for (int k = 0; k < m; ++k) {
        if (!is_angle_state(idx[k])) continue;
        dz(k) = wrap_angle(dz(k));
        dx(k) = wrap_angle(dx(k));  // robot_localization: position k, not state idx[k]
      }
      pzz += wc_[i] * dz * dz.transpose();
      pxz += wc_[i] * dx * dz.transpose();
    }
    const Eigen::MatrixXd s_inv = (pzz + r).inverse();
    const Eigen::MatrixXd k_gain = pxz * s_inv;
    Eigen::VectorXd nu = zs - zhat;
    for (int k = 0; k < m; ++k) {
      if (is_angle_state(idx[k])) nu(k) = wrap_angle(nu(k));
    }
    result.mahalanobis_squared = nu.dot(s_inv * nu);
    if (!(result.mahalanobis_squared < threshold * threshold)) return result;
    result.accepted = true;
    x_ += k_gain * nu;
    p_ -= k_gain * pzz * k_gain.transpose();
    for (int k = kRoll; k <= kYaw; ++k) x_(k) = wrap_angle(x_(k));
    uncorrected_ = false;
    return result;
  }

 private:
  void generate() {
    const Eigen::MatrixXd a = (kStateSize + lambda_) * Eigen::MatrixXd(p_);
    const Eigen::MatrixXd l = a.llt().matrixL();
    sigma_[0] = x_;
    for (int i = 0; i < kStateSize; ++i) {
      sigma_[1 + i] = Eigen::VectorXd(x_) + l.col(i);
      sigma_[1 + kStateSize + i] = Eigen::VectorXd(x_) - l.col(i);
    }
  }

  // ukf.cpp's transfer function: the identity with these entries, from the point's own angles.
  static Eigen::MatrixXd transfer(const Eigen::VectorXd& x, double dt) {
    const double cr = std::cos(x(kRoll)), sr = std::sin(x(kRoll));
    const double cp = std::cos(x(kPitch)), sp = std::sin(x(kPitch)), tp = std::tan(x(kPitch));
    const double cy = std::cos(x(kYaw)), sy = std::sin(x(kYaw));
    Eigen::MatrixXd f = Eigen::MatrixXd::Identity(kStateSize, kStateSize);
    const double rot[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                              {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                              {-sp, cp * sr, cp * cr}};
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
    return f;
  }

  StateMatrix q_;
  StateVector x_;
  StateMatrix p_;
  bool dynamic_;
  double lambda_ = 0.0;
  std::vector<double> wm_, wc_;
  std::vector<Eigen::VectorXd> sigma_;  // all zero until the first predict
  bool uncorrected_ = true;
  bool initialized_ = false;
  double t_last_ = 0.0;
};

}  // namespace navtune::reference
