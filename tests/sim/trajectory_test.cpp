#include "navtune/sim/trajectory.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/rotation.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace navtune::sim {
namespace {

ScenarioSpec paper() { return config::load_scenario(testing::source_path("configs/scenarios/paper.yaml")); }
ScenarioSpec lawnmower() { return config::load_scenario(testing::source_path("configs/scenarios/lawnmower.yaml")); }

Vec3 world_velocity(const StateVector& x) {
  return rotation_from_rpy(x[kRoll], x[kPitch], x[kYaw]) * Vec3(x[kVx], x[kVy], x[kVz]);
}
Vec3 world_accel(const StateVector& x) {
  return rotation_from_rpy(x[kRoll], x[kPitch], x[kYaw]) * Vec3(x[kAx], x[kAy], x[kAz]);
}

// Integrating the true velocity with the acceleration-corrected trapezoid rule
// (p1 = p0 + h/2 (v0 + v1) + h^2/12 (a0 - a1), local error O(h^5)) must reproduce the pose: this
// holds only if velocity and acceleration are the exact derivatives of position.
void expect_velocity_integrates_to_pose(const Trajectory& traj, double rate) {
  const double h = 1.0 / rate;
  StateVector prev = traj.state_at(0.0);
  Vec3 p(prev[kX], prev[kY], prev[kZ]);
  double worst = 0.0;
  const auto steps = static_cast<long>(traj.duration() * rate);
  for (long k = 1; k <= steps; ++k) {
    const StateVector x = traj.state_at(k * h);
    p += h / 2 * (world_velocity(prev) + world_velocity(x)) + h * h / 12 * (world_accel(prev) - world_accel(x));
    worst = std::max(worst, (p - Vec3(x[kX], x[kY], x[kZ])).norm());
    prev = x;
  }
  EXPECT_LT(worst, 1e-6) << "over " << traj.duration() << " s";
}

TEST(Trajectory, PaperMissionVelocityAndAccelerationIntegrateToThePose) {
  const ScenarioSpec s = paper();
  expect_velocity_integrates_to_pose(Trajectory(s.mission, s.resurfacing), 100.0);
}

TEST(Trajectory, ResurfacingMissionVelocityAndAccelerationIntegrateToThePose) {
  const ScenarioSpec s = lawnmower();
  const Trajectory traj(s.mission, s.resurfacing);
  ASSERT_GT(traj.surfacings().size(), 0u);
  expect_velocity_integrates_to_pose(traj, 100.0);
}

TEST(Trajectory, YawRateIsTheDerivativeOfYawAndRespectsLimits) {
  const ScenarioSpec s = paper();
  const Trajectory traj(s.mission, s.resurfacing);
  const double h = 1e-4;
  double max_rate = 0, max_yaw_acc = 0, max_speed = 0, max_acc = 0, worst_derivative = 0;
  for (double t = h; t < traj.duration() - h; t += 0.05) {
    const StateVector a = traj.state_at(t - h), x = traj.state_at(t), b = traj.state_at(t + h);
    // Central difference: truncation ~ h^2 yaw''' / 6 (< 1e-9 here), rounding ~ 1e-16 / h.
    worst_derivative = std::max(worst_derivative, std::abs(wrap_angle(b[kYaw] - a[kYaw]) / (2 * h) - x[kVyaw]));
    max_rate = std::max(max_rate, std::abs(x[kVyaw]));
    max_yaw_acc = std::max(max_yaw_acc, std::abs((b[kVyaw] - a[kVyaw]) / (2 * h)));
    max_speed = std::max(max_speed, std::abs(x[kVx]));
    max_acc = std::max(max_acc, std::abs(x[kAx]));
  }
  EXPECT_LT(worst_derivative, 1e-7);
  EXPECT_LE(max_rate, s.mission.max_yaw_rate * (1 + 1e-12));
  EXPECT_GT(max_rate, 0.5 * s.mission.max_yaw_rate);  // the turns really turn
  EXPECT_LE(max_yaw_acc, s.mission.max_yaw_acceleration * (1 + 1e-6));
  EXPECT_LE(max_speed, s.mission.speed * (1 + 1e-12));
  EXPECT_LE(max_acc, s.mission.max_acceleration * (1 + 1e-12));
}

TEST(Trajectory, AccelerationIsContinuous) {
  const ScenarioSpec s = lawnmower();
  const Trajectory traj(s.mission, s.resurfacing);
  // Largest jerk of a smoothstep ramp is 6 V / T^2 with T = 1.5 V / a_max, i.e. 8 a_max^2 / (3 V);
  // the turns' centripetal acceleration changes at most as fast as kappa' u^3 + 2 kappa u u'.
  const double h = 1e-3;
  double worst = 0.0;
  StateVector prev = traj.state_at(0.0);
  for (double t = h; t <= traj.duration(); t += h) {
    const StateVector x = traj.state_at(t);
    worst = std::max(worst, (Vec3(x[kAx], x[kAy], x[kAz]) - Vec3(prev[kAx], prev[kAy], prev[kAz])).norm() / h);
    prev = x;
  }
  EXPECT_LT(worst, 1.0) << "jerk bound exceeded: acceleration jumps";
}

TEST(Trajectory, StraightLegsLieOnTheWaypointLines) {
  const ScenarioSpec s = paper();
  const Trajectory traj(s.mission, s.resurfacing);
  const auto& w = s.mission.waypoints;
  // Sample the whole mission; every point far from a corner must be on its leg's line.
  int checked = 0;
  for (double t = 0; t <= traj.duration(); t += 0.1) {
    const StateVector x = traj.state_at(t);
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      const Vec3 a(w[i].x, w[i].y, 0), b(w[i + 1].x, w[i + 1].y, 0), p(x[kX], x[kY], 0);
      const double along = (p - a).dot((b - a).normalized());
      const double across = ((p - a) - along * (b - a).normalized()).norm();
      if (along > 5.0 && along < (b - a).norm() - 5.0 && across < 0.5) {
        EXPECT_LT(across, 1e-9) << "t = " << t;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500);
  const StateVector end = traj.state_at(traj.duration());
  EXPECT_NEAR(end[kX], w.back().x, 1e-9);
  EXPECT_NEAR(end[kY], w.back().y, 1e-9);
  EXPECT_EQ(end[kVx], 0.0);
}

TEST(Trajectory, ResurfacingStopsAscendsDwellsAndReportsOverhead) {
  ScenarioSpec s = lawnmower();
  const Trajectory traj(s.mission, s.resurfacing);
  const ResurfacingSpec& r = s.resurfacing;
  ASSERT_GE(traj.surfacings().size(), 2u);
  for (std::size_t i = 0; i < traj.surface_stays().size(); ++i) {
    const Interval stay = traj.surface_stays()[i];
    EXPECT_NEAR(stay.end - stay.start, r.dwell, 1e-9);
    const StateVector mid = traj.state_at(0.5 * (stay.start + stay.end));
    EXPECT_EQ(mid[kZ], 0.0);
    EXPECT_EQ(mid[kVx], 0.0);
    // Submerged time before each surfacing is the period (rest to rest).
    const double submerged_start = i == 0 ? 0.0 : traj.surfacings()[i - 1].end;
    EXPECT_NEAR(traj.surfacings()[i].start - submerged_start, r.period, 1e-9);
  }
  // Overhead: each stop costs ascent + dwell + descent plus the time lost braking and speeding
  // up again (one ramp, T = 1.5 V / a), so the mission takes longer by that much.
  const double ramp = 1.5 * s.mission.speed / s.mission.max_acceleration;
  const double vertical = [&](double rate) {
    const double rt = 1.5 * rate / s.mission.max_acceleration;
    return s.mission.depth / rate + rt;
  }(r.ascent_rate) + [&](double rate) {
    const double rt = 1.5 * rate / s.mission.max_acceleration;
    return s.mission.depth / rate + rt;
  }(r.descent_rate);
  const double per_stop = vertical + r.dwell + ramp;
  EXPECT_NEAR(traj.duration() - traj.nominal_duration(), per_stop * traj.surfacings().size(), 1e-6);
}

TEST(Trajectory, UnflyableMissionsAreRejectedWithAReason) {
  MissionSpec m;
  m.waypoints = {{0, 0}, {10, 0}, {0, 0.5}};  // a 177 deg turn
  EXPECT_THROW(Trajectory(m, ResurfacingSpec{}), InvalidArgument);
  m.waypoints = {{0, 0}, {10, 0}, {10, 0.3}, {20, 0.3}};  // a 0.3 m leg between two 90 deg turns
  try {
    Trajectory t(m, ResurfacingSpec{});
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("leg 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navtune::sim
