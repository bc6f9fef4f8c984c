// The process model f, its analytic Jacobian, and the structured J P J^T.
#include "dense_reference_ekf.hpp"
#include "test_support.hpp"

#include "navtune/core/rotation.hpp"
#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/process_model.hpp"
#include "navtune/filter/ukf15.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace navtune::filter {
namespace {

using filter_test::TestRng;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

// Finite-difference check of J at x, with a tolerance per entry from the error analysis of the
// central difference (f(x + h e_j) - f(x - h e_j)) / 2h:
//   truncation <= h^2 / 6 * max |d^3 f_i / dx_j^3|,   rounding <= c eps S_i / h,
// where S_i bounds the magnitude of the terms summed into f_i (each evaluation of f_i is off by a
// few eps S_i, and the difference is divided by 2h; c = 8 covers the handful of roundings).
// Third derivatives: f is affine in p, v, w, a, so only the angle columns truncate. For the
// position rows d^k(R d)/de^k is R (or Rz Ry) times k cross products with unit axes, so its
// norm is <= |d|. For the angle rows T w dt involves sin, cos, tan(pitch) and sec(pitch); their
// third derivatives are bounded by 6 sec^4(pitch) (tan''' = 2 sec^2 (1 + 3 tan^2),
// sec''' = sec tan (6 sec^2 - 1)), times (|wy| + |wz|) dt.
// Angle steps are h = 1e-6 (truncation ~1e-13 B3, rounding ~2e-9 S); the other columns have no
// truncation error, so they use h = 1e-3 max(1, |x_j|) to keep rounding small.
struct JacobianCheck {
  double worst_ratio = 0.0;  // max |FD - J| / tolerance; <= 1 passes
  double largest_tolerance = 0.0;
};

JacobianCheck check_jacobian(const StateVector& x, double dt, const StateMatrix& analytic) {
  const double sec_p = 1.0 / std::fabs(std::cos(x[kPitch]));
  const Vec3 v = x.segment<3>(kVx), a = x.segment<3>(kAx), w = x.segment<3>(kVroll);
  const double d_norm = (v * dt + 0.5 * a * dt * dt).norm();
  const double rate_sum = (std::fabs(w[1]) + std::fabs(w[2])) * dt;

  JacobianCheck check;
  for (int j = 0; j < kStateSize; ++j) {
    const double h = is_angle_state(j) ? 1e-6 : 1e-3 * std::max(1.0, std::fabs(x[j]));
    StateVector xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const double step = xp[j] - xm[j];  // the step actually taken, after rounding
    const StateVector fp = process_model(xp, dt), fm = process_model(xm, dt);
    for (int i = 0; i < kStateSize; ++i) {
      // Angle outputs may wrap between the two evaluations: wrap their difference.
      const double diff = is_angle_state(i) ? wrap_angle(fp[i] - fm[i]) : fp[i] - fm[i];
      const double numeric = diff / step;

      double third_derivative = 0.0, magnitude = std::fabs(x[i]);
      if (i <= kZ) {
        third_derivative = is_angle_state(j) ? d_norm : 0.0;
        magnitude += v.norm() * dt + a.norm() * dt * dt;
      } else if (is_angle_state(i)) {
        third_derivative = is_angle_state(j) ? 6.0 * std::pow(sec_p, 4) * rate_sum : 0.0;
        magnitude = kPi + 3.0 * sec_p * w.lpNorm<1>() * dt;
      } else if (i <= kVz) {
        magnitude += std::fabs(a[i - kVx]) * dt;
      }
      const double tolerance = h * h / 6.0 * third_derivative + 8.0 * kEps * magnitude / h + 1e-300;
      check.worst_ratio = std::max(check.worst_ratio, std::fabs(numeric - analytic(i, j)) / tolerance);
      check.largest_tolerance = std::max(check.largest_tolerance, tolerance);
    }
  }
  return check;
}

StateVector make_state(double roll, double pitch, double yaw, Vec3 v, Vec3 w, Vec3 a) {
  StateVector x = StateVector::Zero();
  x.segment<3>(kX) = Vec3(120.0, -340.0, -25.0);
  x[kRoll] = roll;
  x[kPitch] = pitch;
  x[kYaw] = yaw;
  x.segment<3>(kVx) = v;
  x.segment<3>(kVroll) = w;
  x.segment<3>(kAx) = a;
  return x;
}

struct AwkwardState {
  const char* name;
  StateVector x;
  double dt;
};

std::vector<AwkwardState> awkward_states() {
  const double deg = kPi / 180.0;
  const Vec3 v(1.2, -0.4, 0.3), w(0.1, -0.2, 0.3), a(0.2, 0.1, -0.3);
  return {
      {"yaw just below +pi, turning through it", make_state(0.2, 0.1, kPi - 1e-7, v, w, a), 0.1},
      {"yaw just above -pi, turning through it", make_state(-0.2, 0.1, -kPi + 1e-7, v, -w, a), 0.1},
      {"pitch +80 deg", make_state(0.3, 80 * deg, 1.0, v, w, a), 0.1},
      {"pitch -80 deg", make_state(-0.3, -80 * deg, -2.0, v, w, a), 0.1},
      {"zero rates", make_state(0.1, 0.2, 0.3, v, Vec3::Zero(), a), 0.1},
      {"at rest", make_state(0.1, 0.2, 0.3, Vec3::Zero(), Vec3::Zero(), Vec3::Zero()), 0.1},
      {"large rates", make_state(0.4, -0.5, 2.5, v, Vec3(3.0, -4.0, 5.0), a), 0.1},
      {"large rates near pitch 80 deg", make_state(1.0, 80 * deg, -0.7, v, Vec3(-2.0, 3.0, -4.0), a), 0.05},
      {"large velocities", make_state(0.5, 0.4, -1.0, Vec3(50.0, -30.0, 20.0), w, Vec3(5.0, -3.0, 2.0)), 0.5},
      {"long step", make_state(-0.6, 0.3, 1.7, v, w, a), 2.0},
  };
}

TEST(ProcessJacobian, MatchesCentralDifferencesAtAwkwardStates) {
  for (const AwkwardState& s : awkward_states()) {
    const JacobianCheck check = check_jacobian(s.x, s.dt, process_jacobian(s.x, s.dt));
    EXPECT_LE(check.worst_ratio, 1.0) << s.name;
    // The tolerance must stay far below the size of the entries it checks.
    EXPECT_LT(check.largest_tolerance, 1e-6) << s.name;
  }
}

TEST(ProcessJacobian, MatchesCentralDifferencesAtRandomStates) {
  TestRng rng(5);
  for (int n = 0; n < 200; ++n) {
    StateVector x;
    for (int i = 0; i < kStateSize; ++i) x[i] = rng.uniform(-3.0, 3.0);
    x[kPitch] = rng.uniform(-1.3, 1.3);
    const double dt = rng.uniform(0.001, 0.5);
    EXPECT_LE(check_jacobian(x, dt, process_jacobian(x, dt)).worst_ratio, 1.0) << "state " << n;
  }
}

TEST(ProcessJacobian, CheckDetectsTheHistoricalYawPitchSignError) {
  // robot_localization once had the sign of d yaw / d pitch wrong; the check must catch it.
  const AwkwardState s = awkward_states()[6];
  StateMatrix wrong = process_jacobian(s.x, s.dt);
  wrong(kYaw, kPitch) = -wrong(kYaw, kPitch);
  EXPECT_GT(check_jacobian(s.x, s.dt, wrong).worst_ratio, 1e3);
}

TEST(ProcessModel, MovesAlongTheHeadingAndIntegratesRates) {
  StateVector x = StateVector::Zero();
  x[kYaw] = kPi / 2;
  x[kVx] = 1.0;
  x[kAx] = 0.5;
  x[kVyaw] = 0.25;
  const StateVector next = process_model(x, 2.0);
  // d = v dt + a dt^2 / 2 = 3 m forward, which is +y at yaw = 90 deg.
  EXPECT_NEAR(next[kX], 0.0, 1e-15);
  EXPECT_NEAR(next[kY], 3.0, 1e-15);
  EXPECT_NEAR(next[kYaw], kPi / 2 + 0.5, 1e-15);
  EXPECT_NEAR(next[kVx], 2.0, 1e-15);  // v += a dt, no rotation of the body velocity
  EXPECT_EQ(next[kVy], 0.0);
}

TEST(ProcessModel, WrapsTheAnglesIntoHalfOpenInterval) {
  StateVector x = StateVector::Zero();
  x[kYaw] = kPi - 0.01;
  x[kVyaw] = 1.0;
  const StateVector next = process_model(x, 0.02);
  EXPECT_NEAR(next[kYaw], -kPi + 0.01, 1e-12);
  EXPECT_GT(next[kYaw], -kPi);
  EXPECT_LE(next[kYaw], kPi);
}

TEST(SmallAngleSinCos, WithinTwoUlpsOfTheLibrary) {
  // The polynomials' remainders are under a tenth of an ulp below 2^-5 and their Horner sums round
  // about once (1 + t with |t| < 2e-4, then times d): with the library's own half ulp, two ulps.
  TestRng rng(17);
  std::vector<double> deviations = {0.0, -0.0, 1e-300, -1e-17, 0x1p-5, -0x1p-5, std::nextafter(0x1p-5, 0.0), 0.3, -2.0};
  for (int i = 0; i < 20000; ++i) deviations.push_back(rng.uniform(-0x1p-5, 0x1p-5) * std::pow(10.0, -rng.index(8)));
  for (double d : deviations) {
    double s = 0.0, c = 0.0;
    small_angle_sin_cos(d, s, c);
    EXPECT_LE(std::fabs(s - std::sin(d)), 2.0 * kEps * std::fabs(std::sin(d))) << d;
    EXPECT_LE(std::fabs(c - std::cos(d)), 2.0 * kEps) << d;
  }
}

TEST(TransitionColumns, EqualsTransitionColumnByColumnToAFewUlps) {
  // Sigma points of a full covariance: columns 0..5 move the angles, 6..14 share the centre's.
  // The turned sines and cosines are an ulp or two off the library's, so R and T are a few eps
  // off and each entry of f moves by a few eps times the terms summed into it (all O(1) here).
  TestRng rng(29);
  for (int trial = 0; trial < 50; ++trial) {
    StateVector x;
    for (int i = 0; i < kStateSize; ++i) x[i] = rng.uniform(-1.0, 1.0);
    x[kYaw] = rng.uniform(-kPi, kPi);
    StateMatrix a;
    for (int i = 0; i < kStateSize * kStateSize; ++i) a.data()[i] = rng.uniform(-1.0, 1.0);
    const StateMatrix p = 0.05 * (a * a.transpose()) + 0.01 * StateMatrix::Identity();
    SigmaPoints points;
    StateMatrix factor;
    ASSERT_TRUE(sigma_points(x, p, trial % 2 ? 1.35 : 1.5e-5, points, factor));
    SigmaPoints moved = points;
    const double dt = 0.1;
    transition_columns(moved, dt);
    for (int i = 0; i < kSigmaPoints; ++i) {
      const StateVector expected = transition(points.col(i), dt);
      for (int k = 0; k < kStateSize; ++k)
        ASSERT_LE(std::fabs(moved(k, i) - expected[k]), 32.0 * kEps * (1.0 + std::fabs(points(k, i))))
            << "trial " << trial << ", point " << i << ", entry " << k;
      const bool shares_attitude = (i >= 7 && i <= 15) || i >= 22;  // x +- L_j, j >= 6
      if (shares_attitude) {
        EXPECT_TRUE(moved.col(i) == expected) << "point " << i << " shares the centre's attitude";
      }
    }
  }
}

TEST(PropagateCovariance, StructuredProductMatchesDenseFormula) {
  TestRng rng(7);
  const std::vector<AwkwardState> states = awkward_states();
  for (const AwkwardState& s : states) {
    const StateMatrix p = filter_test::random_spd(rng, kStateSize, 1.0, 2.0);
    const ProcessStep step = process_step(s.x, s.dt);
    const StateMatrix j = to_dense(step.jacobian);
    const StateMatrix dense = j * p * j.transpose();
    StateMatrix fast = p;
    propagate_covariance(step.jacobian, fast);
    const double scale = dense.cwiseAbs().maxCoeff();
    EXPECT_LE((fast - dense).cwiseAbs().maxCoeff(), 1e-12 * scale) << s.name;

    StateMatrix left = p;
    multiply_by_jacobian(step.jacobian, left);
    EXPECT_LE((left - j * p).cwiseAbs().maxCoeff(), 1e-12 * (j * p).cwiseAbs().maxCoeff()) << s.name;
  }
}

TEST(PropagateCovariance, HandlesANonSymmetricMatrix) {
  // J P J^T must hold for the slightly non-symmetric P the Joseph form leaves behind.
  TestRng rng(8);
  StateMatrix p;
  for (int i = 0; i < kStateSize; ++i) {
    for (int k = 0; k < kStateSize; ++k) p(i, k) = rng.normal();
  }
  const AwkwardState s = awkward_states()[6];
  const ProcessStep step = process_step(s.x, s.dt);
  const StateMatrix j = to_dense(step.jacobian);
  const StateMatrix dense = j * p * j.transpose();
  propagate_covariance(step.jacobian, p);
  EXPECT_LE((p - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff());
}

TEST(Ekf15Predict, OneStepMatchesTheDenseReference) {
  // The dense reference builds F and J entry by entry from the formulas, independently of
  // process_model.cpp (explicit dR/dangle matrices instead of cross products).
  TestRng rng(9);
  for (const AwkwardState& s : awkward_states()) {
    for (bool dynamic : {false, true}) {
      FilterBaseParams params;
      params.initial_state = s.x;
      params.initial_estimate_covariance = filter_test::random_spd(rng, kStateSize, 0.5, 1.0);
      params.process_noise_covariance = filter_test::random_spd(rng, kStateSize, 0.1, 0.5);
      params.dynamic_process_noise_covariance = dynamic;
      filter_test::ClockedEkf fast(params);
      reference::DenseReferenceEkf dense(params.process_noise_covariance, params.initial_estimate_covariance, s.x,
                                         dynamic);
      fast.predict(s.dt);
      dense.predict(s.dt);
      const auto d =
          filter_test::relative_difference(fast.state(), fast.covariance(), dense.state(), dense.covariance());
      EXPECT_LE(d.state, 1e-12) << s.name;
      EXPECT_LE(d.covariance, 1e-12) << s.name;
    }
  }
}

}  // namespace
}  // namespace navtune::filter
