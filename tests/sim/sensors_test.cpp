#include "navtune/config/scenario_loader.hpp"
#include "navtune/sim/sensor_models.hpp"
#include "navtune/sim/simulator.hpp"
#include "navtune/sim/trajectory.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace navtune::sim {
namespace {

ScenarioSpec load(const std::string& name) {
  return config::load_scenario(testing::source_path("configs/scenarios/" + name));
}

TEST(UsblModel, StuckFractionMatchesTheRenewalProcess) {
  // Each fresh fix gets stuck with probability p and is then repeated for h more epochs
  // (h = 10 s x 1 Hz - 1 = 9). Cycles are 1 epoch (prob 1-p) or 1+h epochs, so the held
  // fraction is h p / (1 + h p). With C ~ N / (1 + h p) cycles, the held count is h Bin(C, p):
  // its std is h sqrt(C p (1-p)); the tolerance is 4 of those.
  UsblSpec spec;
  UsblModel usbl(spec, RngStream(21, "usbl"));
  const int n = 200000;
  const double h = usbl.hold_epochs(), p = spec.stuck_probability;
  ASSERT_EQ(usbl.hold_epochs(), 9);
  int held = 0;
  std::array<double, 3> previous{};
  StateVector x = StateVector::Zero();
  for (int k = 0; k < n; ++k) {
    x[kX] = 0.1 * k;  // moving, so a repeated value can only come from a hold
    const auto o = usbl.sample(x);
    ASSERT_TRUE(o.fix.has_value());
    if (o.held) {
      ++held;
      EXPECT_EQ(*o.fix, previous);
    }
    previous = *o.fix;
  }
  const double expected = h * p / (1 + h * p);
  const double cycles = n / (1 + h * p);
  const double sd = h * std::sqrt(cycles * p * (1 - p)) / n;
  EXPECT_NEAR(static_cast<double>(held) / n, expected, 4 * sd);
}

TEST(Sensors, DvlAndDepthNoiseHaveTheConfiguredSigma) {
  DvlSpec dvl_spec;  // sigma 0.05 x amplitude 2
  DepthSpec depth_spec;
  depth_spec.noise_amplitude = 1.0;  // 3 kPa -> 0.306 m
  DvlModel dvl(dvl_spec, 50.0, RngStream(4, "dvl"));
  DepthModel depth(depth_spec, RngStream(4, "depth"));
  StateVector x = StateVector::Zero();
  x[kZ] = -5.0;
  x[kVx] = 0.5;
  const int n = 50000;
  double sq_dvl = 0, sq_depth = 0;
  for (int k = 0; k < n; ++k) {
    const auto v = dvl.sample(x);
    ASSERT_TRUE(v.has_value());
    sq_dvl += std::pow((*v)[0] - 0.5, 2) + std::pow((*v)[1], 2) + std::pow((*v)[2], 2);
    sq_depth += std::pow(depth.sample(x) + 5.0, 2);
  }
  // The RMS of n zero-mean Gaussian draws has relative std 1/sqrt(2n); 4 of those.
  const double dvl_sigma = std::sqrt(sq_dvl / (3.0 * n)), depth_sigma = std::sqrt(sq_depth / n);
  EXPECT_NEAR(dvl_sigma / 0.1, 1.0, 4 / std::sqrt(2.0 * 3 * n));
  EXPECT_NEAR(depth_sigma / (3.0 / 9.80638), 1.0, 4 / std::sqrt(2.0 * n));
}

TEST(Sensors, DvlLosesBottomLockAboveMaxAltitude) {
  DvlSpec spec;
  spec.max_altitude = 20.0;
  DvlModel dvl(spec, 25.0, RngStream(1, "dvl"));
  StateVector x = StateVector::Zero();
  x[kZ] = -8.0;  // altitude 17 m: lock
  EXPECT_TRUE(dvl.sample(x).has_value());
  x[kZ] = -4.0;  // altitude 21 m: no lock
  EXPECT_FALSE(dvl.sample(x).has_value());
}

TEST(Simulator, SurfaceFixesOnlyAtTheSurface) {
  const ScenarioSpec spec = load("lawnmower.yaml");
  const log::MeasurementLog log = simulate(spec, 3);
  const Trajectory traj(spec.mission, spec.resurfacing);
  const auto* fix = log.find("surface_fix");
  ASSERT_NE(fix, nullptr);
  ASSERT_GT(fix->table.rows(), 10u);
  for (std::size_t i = 0; i < fix->table.rows(); ++i)
    EXPECT_LT(-traj.state_at(fix->table.t[i])[kZ], spec.surface_fix->depth_threshold) << "t = " << fix->table.t[i];
  // Every surface stay yields fixes at the sensor's rate (dwell 15 s at 1 Hz -> at least 15).
  for (const Interval& stay : traj.surface_stays()) {
    int inside = 0;
    for (double t : fix->table.t) inside += (t >= stay.start && t <= stay.end);
    EXPECT_GE(inside, 15);
  }
  // The DVL has no bottom lock at the surface (altitude 25 m > 20 m): the log says so only in
  // truth_events, and no DVL sample falls inside a lost-lock interval.
  int lock_lost = 0;
  for (const auto& e : log.events) {
    if (e.kind != "dvl_lock_lost") continue;
    ++lock_lost;
    for (double t : log.find("dvl")->table.t) EXPECT_FALSE(t >= e.t_start && t <= e.t_end);
  }
  EXPECT_EQ(lock_lost, static_cast<int>(traj.surfacings().size()));
}

TEST(Simulator, PeriodicSurfaceFixesEveryPeriodWithoutManoeuvre) {
  const ScenarioSpec spec = load("paper-surface.yaml");
  const log::MeasurementLog log = simulate(spec, 1);
  const auto* fix = log.find("surface_fix");
  ASSERT_NE(fix, nullptr);
  const double period = spec.resurfacing.period;
  EXPECT_EQ(fix->table.rows(), static_cast<std::size_t>(std::floor(log.manifest.duration / period)));
  for (std::size_t i = 0; i < fix->table.rows(); ++i) EXPECT_DOUBLE_EQ(fix->table.t[i], (i + 1) * period);
  // No manoeuvre: after its initial dive the vehicle never rises again.
  for (std::size_t i = 1; i < log.truth->rows(); ++i) ASSERT_LE(log.truth->at(i, kZ), log.truth->at(i - 1, kZ));
  EXPECT_DOUBLE_EQ(log.truth->at(log.truth->rows() - 1, kZ), -spec.mission.depth);
  for (const auto& e : log.events) EXPECT_NE(e.kind, "surfacing");
}

TEST(Simulator, TruthHasARowAtEverySensorInstant) {
  const ScenarioSpec spec = load("paper.yaml");
  const log::MeasurementLog log = simulate(spec, 2);
  const auto& truth_t = log.truth->t;
  ASSERT_TRUE(std::is_sorted(truth_t.begin(), truth_t.end()));
  for (const auto& s : log.sensors)
    for (double t : s.table.t)
      EXPECT_TRUE(std::binary_search(truth_t.begin(), truth_t.end(), t)) << s.info.name << " t = " << t;
  // ... and at the truth rate.
  for (int k = 0; k * 0.01 <= log.manifest.duration; k += 37)
    EXPECT_TRUE(std::binary_search(truth_t.begin(), truth_t.end(), k / 100.0));
}

TEST(Simulator, UsblStuckEventsMatchRepeatedValues) {
  const ScenarioSpec spec = load("paper.yaml");
  const log::MeasurementLog log = simulate(spec, 5);
  const auto& usbl = log.find("usbl")->table;
  int events = 0;
  for (const auto& e : log.events) {
    if (e.kind != "usbl_stuck") continue;
    ++events;
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < usbl.rows(); ++i)
      if (usbl.t[i] >= e.t_start && usbl.t[i] <= e.t_end) rows.push_back(i);
    ASSERT_FALSE(rows.empty());
    for (std::size_t i : rows)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(usbl.at(i, c), usbl.at(rows.front(), c));
  }
  EXPECT_GT(events, 0);
}

}  // namespace
}  // namespace navtune::sim
