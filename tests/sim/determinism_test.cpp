#include "navtune/config/scenario_loader.hpp"
#include "navtune/sim/simulator.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

namespace navtune::sim {
namespace {

ScenarioSpec paper() { return config::load_scenario(testing::source_path("configs/scenarios/paper.yaml")); }

bool same_table(const log::Table& a, const log::Table& b) {
  return a.columns == b.columns && a.t == b.t && a.data == b.data;
}

TEST(SimulatorDeterminism, SameSeedSameSamplesDifferentSeedDifferentNoise) {
  const ScenarioSpec spec = paper();
  const auto a = simulate(spec, 42), b = simulate(spec, 42), c = simulate(spec, 43);
  ASSERT_EQ(a.sensors.size(), b.sensors.size());
  for (std::size_t i = 0; i < a.sensors.size(); ++i) {
    EXPECT_TRUE(same_table(a.sensors[i].table, b.sensors[i].table)) << a.sensors[i].info.name;
    EXPECT_FALSE(same_table(a.sensors[i].table, c.sensors[i].table)) << a.sensors[i].info.name;
  }
  EXPECT_TRUE(same_table(*a.truth, *c.truth));  // truth does not depend on the seed
}

TEST(SimulatorDeterminism, RemovingASensorLeavesTheOthersUnchanged) {
  const ScenarioSpec full = paper();
  ScenarioSpec without_usbl = full;
  without_usbl.usbls.clear();
  ScenarioSpec without_dvl = full;
  without_dvl.dvl.reset();
  const auto a = simulate(full, 7), b = simulate(without_usbl, 7), c = simulate(without_dvl, 7);
  for (const char* name : {"imu", "dvl", "depth"})
    EXPECT_TRUE(same_table(a.find(name)->table, b.find(name)->table)) << name;
  for (const char* name : {"imu", "depth", "usbl"})
    EXPECT_TRUE(same_table(a.find(name)->table, c.find(name)->table)) << name;
  EXPECT_EQ(b.find("usbl"), nullptr);
}

TEST(SimulatorDeterminism, ManifestDeclaresTheNoiseActuallyApplied) {
  const auto log = simulate(paper(), 1);
  const auto* imu = log.find("imu");
  ASSERT_NE(imu, nullptr);
  // gyro white std per sample = density / sqrt(dt) at 50 Hz; DVL 2 x 0.05; depth 3 kPa / 9.80638.
  EXPECT_NEAR(imu->info.noise_std[3], 3.394e-4 * std::sqrt(50.0), 1e-15);
  EXPECT_DOUBLE_EQ(log.find("dvl")->info.noise_std[0], 0.1);
  EXPECT_DOUBLE_EQ(log.find("dvl")->info.reported_std[0], 0.05);
  EXPECT_NEAR(log.find("depth")->info.noise_std[0], 3.0 / 9.80638, 1e-15);
  EXPECT_EQ(log.manifest.seed, 1u);
  EXPECT_EQ(log.manifest.sensors.size(), log.sensors.size());
}

}  // namespace
}  // namespace navtune::sim
