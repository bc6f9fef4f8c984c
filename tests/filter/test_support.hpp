#pragma once
// Deterministic random numbers and random measurement streams for the filter tests.
//
// TestRng: std::mt19937_64 (its output sequence is fixed by the C++ standard) with our own
// uniform and Box-Muller normal transforms, so a seed gives the same numbers with any standard
// library (std::uniform_real_distribution and std::normal_distribution are not specified
// exactly).
#include "navtune/core/rotation.hpp"
#include "navtune/core/state.hpp"
#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/measurement.hpp"
#include "navtune/filter/process_model.hpp"
#include "navtune/filter/schedule.hpp"
#include "navtune/filter/ukf15.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <utility>

namespace navtune::filter_test {

using filter::Measurement;
using filter::process_model;
using filter::StateMask;

/// A filter with robot_localization's clock (FilterBase::processMeasurement and the timer path),
/// as the tests drive it one measurement at a time.
template <class Filter>
class Clocked {
 public:
  template <class... Args>
  explicit Clocked(Args&&... args) : filter_(std::forward<Args>(args)...) {}

  filter::ProcessResult process(const Measurement& m) { return clock_.process(filter_, m); }
  bool predict_to(double time) { return clock_.predict_to(filter_, time); }
  void predict(double dt) { filter_.predict(dt); }
  filter::CorrectionResult correct(const Measurement& m) { return filter_.correct(m); }
  /// Sets the whole estimate and marks the filter initialised at `time`.
  void initialize(const StateVector& state, const StateMatrix& covariance, double time) {
    filter_.set_estimate(state, covariance);
    clock_.start(time);
  }
  void reset() {
    filter_.reset();
    clock_.reset();
  }
  const StateVector& state() const { return filter_.state(); }
  const StateMatrix& covariance() const { return filter_.covariance(); }
  double last_time() const { return clock_.last_time(); }
  bool initialized() const { return clock_.initialized(); }
  Filter& filter() { return filter_; }

 private:
  Filter filter_;
  filter::FilterClock clock_;
};
using ClockedEkf = Clocked<filter::Ekf15>;
using ClockedUkf = Clocked<filter::Ukf15>;

class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform on [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool chance(double p) { return uniform() < p; }
  int index(int n) { return static_cast<int>(uniform() * n); }

  /// N(0, 1) by Box-Muller; the second value of each pair is kept for the next call.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1], so the log is finite
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }
  double normal(double sigma) { return sigma * normal(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// A random symmetric positive definite n x n block with variances around `scale`.
inline Eigen::MatrixXd random_spd(TestRng& rng, int n, double scale, double correlation) {
  Eigen::MatrixXd l(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) l(r, c) = rng.normal();
  }
  Eigen::MatrixXd spd = correlation * (l * l.transpose()) / n;
  for (int i = 0; i < n; ++i) spd(i, i) += 1.0;
  return scale * spd;
}

/// Measurements of a smoothly moving vehicle, mixing the message parts robot_localization
/// produces (IMU orientation / angular velocity / linear acceleration, twist, pose z, pose x y,
/// and occasionally an arbitrary mask), with random masks, correlated R, dt > 0, = 0 and < 0,
/// NaN/Inf entries, negative variances, outliers and active gates.
///
/// With `exactly_symmetric_r`, every R block is made bitwise symmetric ((r + r^T) / 2: both
/// triangles get the same rounded sum), as real sensors' covariances are; otherwise the Gram
/// product random_spd forms leaves R symmetric only to rounding, and the first such R sends the
/// fast filter off its symmetric path for good.
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed, bool exactly_symmetric_r = false)
      : rng_(seed), exactly_symmetric_r_(exactly_symmetric_r) {
    truth_ = StateVector::Zero();
    truth_[kX] = 20.0;
    truth_[kY] = -5.0;
    truth_[kZ] = -10.0;
    truth_[kYaw] = 3.0;  // starts near +pi so the yaw crosses the wrap
    truth_[kVx] = 1.5;
    truth_[kVyaw] = 0.2;
  }

  Measurement next() {
    Measurement m;
    const double u = rng_.uniform();
    double dt = 0.0;
    if (u < 0.6) {
      dt = rng_.uniform(0.001, 0.1);
    } else if (u < 0.9) {
      dt = 0.0;
    } else {
      dt = -rng_.uniform(0.0, 0.1);
    }
    if (dt > 0.0) {
      advance_truth(dt);
      newest_time_ += dt;
      m.time = newest_time_;
    } else {
      m.time = newest_time_ + dt;  // same stamp, or older than the newest one
    }

    const int kind = rng_.index(20);
    if (kind < 4) {
      fill(m, kRoll, 3, rng_.uniform(0.005, 0.05));
    } else if (kind < 8) {
      fill(m, kVroll, 3, rng_.uniform(0.005, 0.03));
    } else if (kind < 11) {
      fill(m, kAx, 3, rng_.uniform(0.05, 0.3));
    } else if (kind < 14) {
      fill(m, kVx, 3, rng_.uniform(0.01, 0.1));
    } else if (kind < 16) {
      fill(m, kZ, 1, rng_.uniform(0.02, 0.2));
    } else if (kind < 19) {
      fill(m, kX, 2, rng_.uniform(0.3, 2.0));
    } else {
      fill(m, kX, kStateSize, rng_.uniform(0.05, 0.5));  // odometry-like, up to m = 15
    }

    if (rng_.chance(0.5)) {
      const double thresholds[] = {2.0, 3.0, 5.0};
      m.rejection_threshold = thresholds[rng_.index(3)];
    }
    m.source_id = kind;
    return m;
  }

  const StateVector& truth() const { return truth_; }

 private:
  void advance_truth(double dt) {
    truth_ = process_model(truth_, dt);
    // Mean-reverting rates and accelerations keep roll and pitch small and the speed moderate.
    const double s = std::sqrt(dt);
    truth_[kVroll] += -0.5 * truth_[kRoll] * dt - 0.2 * truth_[kVroll] * dt + rng_.normal(0.05) * s;
    truth_[kVpitch] += -0.5 * truth_[kPitch] * dt - 0.2 * truth_[kVpitch] * dt + rng_.normal(0.05) * s;
    truth_[kVyaw] += -0.05 * truth_[kVyaw] * dt + rng_.normal(0.05) * s;
    truth_[kAx] = -0.3 * (truth_[kVx] - 1.5) + rng_.normal(0.05);
    truth_[kAy] = -0.3 * truth_[kVy] + rng_.normal(0.05);
    truth_[kAz] = -0.3 * truth_[kVz] + rng_.normal(0.05);
  }

  // Measures a random subset of [first, first + count) with standard deviation sigma.
  void fill(Measurement& m, int first, int count, double sigma) {
    for (int i = first; i < first + count; ++i) m.mask[i] = rng_.chance(0.8);
    if (rng_.chance(0.01)) m.mask = StateMask{};  // nothing measured at all
    Eigen::MatrixXd r = random_spd(rng_, count, sigma * sigma, rng_.chance(0.5) ? 0.8 : 0.0);
    if (exactly_symmetric_r_) r = (0.5 * (r + r.transpose())).eval();
    m.covariance.block(first, first, count, count) = r;
    // Entries of R outside the measured block must be ignored: put junk there.
    if (count < kStateSize) m.covariance(first == 0 ? kStateSize - 1 : 0, first) = 123.0;
    for (int k = 0; k < count; ++k) {
      const int i = first + k;
      double value = truth_[i] + rng_.normal(std::sqrt(r(k, k)));
      if (rng_.chance(0.04)) value += 10.0 * sigma * (rng_.chance(0.5) ? 1.0 : -1.0);  // outlier
      if (is_angle_state(i)) value = wrap_angle(value);
      m.values[i] = value;
    }
    const int some = first + rng_.index(count);
    if (m.mask[some] && rng_.chance(0.02)) {
      m.values[some] = rng_.chance(0.5) ? std::nan("") : -std::numeric_limits<double>::infinity();
    }
    if (m.mask[some] && rng_.chance(0.02)) m.covariance(some, some) = -m.covariance(some, some);
  }

  TestRng rng_;
  bool exactly_symmetric_r_ = false;
  StateVector truth_;
  double newest_time_ = 0.0;
};

/// |a - b| for state entry i, with angle differences wrapped.
inline double state_difference(int i, double a, double b) {
  return is_angle_state(i) ? std::fabs(wrap_angle(a - b)) : std::fabs(a - b);
}

/// The largest entrywise difference between two estimates, relative to each entry's natural
/// scale: max(|x_i|, sigma_i) for states and sqrt(P_ii P_jj) for covariances (a bound on
/// |P_ij| for a covariance matrix). Returns max over the state and the covariance.
struct EstimateDifference {
  double state = 0.0;
  double covariance = 0.0;
};

inline EstimateDifference relative_difference(const StateVector& x, const StateMatrix& p, const StateVector& x_ref,
                                              const StateMatrix& p_ref) {
  EstimateDifference d;
  for (int i = 0; i < kStateSize; ++i) {
    const double scale = std::max({std::fabs(x_ref[i]), std::sqrt(std::fabs(p_ref(i, i))), 1e-300});
    d.state = std::max(d.state, state_difference(i, x[i], x_ref[i]) / scale);
    for (int j = 0; j < kStateSize; ++j) {
      const double pscale = std::max(std::sqrt(std::fabs(p_ref(i, i) * p_ref(j, j))), 1e-300);
      d.covariance = std::max(d.covariance, std::fabs(p(i, j) - p_ref(i, j)) / pscale);
    }
  }
  return d;
}

}  // namespace navtune::filter_test
