#pragma once
// The UKF's weighted means over sigma points and their adjoint, and a correction's sums or moments,
// written once for the filter and its adjoint (private to the filter module).
#include "navtune/core/rotation.hpp"
#include "navtune/filter/ukf15.hpp"

#include <array>
#include <cmath>

namespace navtune::filter {

// The UKF's working sizes: m x m, m, 15 x m, m x 31 (m <= 15 measured entries).
using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kStateSize, kStateSize>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kStateSize, 1>;
using Columns = Eigen::Matrix<double, kStateSize, Eigen::Dynamic, 0, kStateSize, kStateSize>;
using MeasuredPoints = Eigen::Matrix<double, Eigen::Dynamic, kSigmaPoints, 0, kStateSize, kSigmaPoints>;

template <int Rows>
using SigmaMean = Eigen::Matrix<double, Rows, 1, 0, Rows == Eigen::Dynamic ? kStateSize : Rows, 1>;

inline constexpr std::array<bool, kStateSize> kStateAngles = {false, false, false, true,  true,  true,  false, false,
                                                              false, false, false, false, false, false, false};

/// A correction's moments where they stand for the sums over its sigma points (ukf15.hpp):
/// z^ = mean_S, Pzz = M_SS, Pxz = M_:S for the m measured state indices idx.
template <class Mean, class Moments, class Predicted, class Pzz, class Pxz>
void measured_moments(const Mean& mean, const Moments& moments, const int* idx, int m, Predicted& predicted, Pzz& pzz,
                      Pxz& pxz) {
  for (int l = 0; l < m; ++l) {
    predicted[l] = mean[idx[l]];
    pxz.col(l) = moments.col(idx[l]);
    for (int k = 0; k < m; ++k) pzz(k, l) = moments(idx[k], idx[l]);
  }
}

/// sum_i w_i v_i over the columns of `points`, with the rows in `angle_rows` replaced by the
/// circular mean atan2(sum w_i sin v_i, sum w_i cos v_i) (robot_localization's mean of angles).
/// That is computed as v_0 + atan2(sum w_i sin d_i, sum w_i cos d_i), d_i = v_i - v_0 (the sums
/// rotated by -v_0; wrapped into (-pi, pi]): equal in exact arithmetic, closer to it in floating
/// point (no weight of 1e6 multiplies a sine of order 1), and mostly without calls to sin and cos.
template <class Points>
SigmaMean<Points::RowsAtCompileTime> weighted_mean(const Points& points, const std::array<double, kSigmaPoints>& w,
                                                   const std::array<bool, kStateSize>& angle_rows) {
  SigmaMean<Points::RowsAtCompileTime> mean = SigmaMean<Points::RowsAtCompileTime>::Zero(points.rows());
  for (int i = 0; i < kSigmaPoints; ++i) mean.noalias() += w[i] * points.col(i);
  for (int k = 0; k < points.rows(); ++k) {
    if (!angle_rows[k]) continue;
    const double reference = points(k, 0);
    double s = 0.0, c = 0.0;
    for (int i = 0; i < kSigmaPoints; ++i) {
      double sin_d, cos_d;
      small_angle_sin_cos(points(k, i) - reference, sin_d, cos_d);
      s += w[i] * sin_d;
      c += w[i] * cos_d;
    }
    mean[k] = wrap_angle(reference + std::atan2(s, c));
  }
  return mean;
}

/// points_bar += (d mean / d points)^T mean_bar for the mean above, and, when given,
/// weights_bar += (d mean / d w)^T mean_bar. For an angle's mean, with the sums rotated as above
/// (A = sum w_i cos d_i, B = sum w_i sin d_i, which the rotation leaves |(A, B)| = |(C, S)|):
/// d mean / d v_i = w_i (A cos d_i + B sin d_i) / (A^2 + B^2), d mean / d w_i = (A sin d_i -
/// B cos d_i) / (A^2 + B^2).
template <class Points, class Bar, class MeanBar>
void weighted_mean_adjoint(const Points& points, const std::array<double, kSigmaPoints>& w,
                           const std::array<bool, kStateSize>& angle_rows, const MeanBar& mean_bar, Bar& points_bar,
                           std::array<double, kSigmaPoints>* weights_bar = nullptr) {
  std::array<double, kSigmaPoints> sin_d, cos_d;
  for (int k = 0; k < points.rows(); ++k) {
    if (!angle_rows[k]) {
      for (int i = 0; i < kSigmaPoints; ++i) points_bar(k, i) += w[i] * mean_bar[k];
      if (weights_bar) {
        for (int i = 0; i < kSigmaPoints; ++i) (*weights_bar)[i] += mean_bar[k] * points(k, i);
      }
      continue;
    }
    const double reference = points(k, 0);
    double b = 0.0, a = 0.0;
    for (int i = 0; i < kSigmaPoints; ++i) {
      small_angle_sin_cos(points(k, i) - reference, sin_d[i], cos_d[i]);
      b += w[i] * sin_d[i];
      a += w[i] * cos_d[i];
    }
    const double scale = mean_bar[k] / (a * a + b * b);
    for (int i = 0; i < kSigmaPoints; ++i) {
      points_bar(k, i) += scale * w[i] * (a * cos_d[i] + b * sin_d[i]);
      if (weights_bar) (*weights_bar)[i] += scale * (a * sin_d[i] - b * cos_d[i]);
    }
  }
}

/// robot_localization's sums over the sigma points (ukf15.hpp): Z = the rows idx of sigma (into
/// points), z^ = their weighted mean, dz = Z - z^ and dx = chi - x, both wrapped at the positions k
/// whose measured state is an angle (robot_localization wraps position k of dx, not state idx[k]),
/// and Pzz += sum Wc dz dz^T, Pxz += sum Wc dx dz^T (both zero on entry).
template <class Sigma, class X, class Points, class Predicted, class Pzz, class Pxz>
void sigma_point_sums(const Sigma& sigma, const X& x, const int* idx, int m, const UkfWeights& weights,
                      const std::array<bool, kStateSize>& angle_rows, Points& points, Predicted& predicted, Points& dz,
                      SigmaPoints& dx, Pzz& pzz, Pxz& pxz) {
  for (int k = 0; k < m; ++k) points.row(k) = sigma.row(idx[k]);
  predicted = weighted_mean(points, weights.mean, angle_rows);
  for (int i = 0; i < kSigmaPoints; ++i) {
    dz.col(i) = points.col(i) - predicted;
    dx.col(i) = sigma.col(i) - x;
    for (int k = 0; k < m; ++k) {
      if (!angle_rows[k]) continue;
      dz(k, i) = wrap_angle(dz(k, i));
      dx(k, i) = wrap_angle(dx(k, i));
    }
    pzz.noalias() += weights.covariance[i] * (dz.col(i) * dz.col(i).transpose());
    pxz.noalias() += weights.covariance[i] * (dx.col(i) * dz.col(i).transpose());
  }
}

}  // namespace navtune::filter
