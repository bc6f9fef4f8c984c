// The tuned-study summary: which studies nest in which (same scenario, period and seeds, the
// extended filter fusing every input of the base one and more), the paired per-seed difference
// and its verdict, on hand-built records whose numbers are known.
#include "navtune/report/tuned_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace navtune::report {
namespace {

filter::InputConfig input(const std::string& sensor, std::initializer_list<int> fused) {
  filter::InputConfig in;
  in.sensor = sensor;
  in.parameter = sensor + "0";
  for (int i : fused) in.config[static_cast<std::size_t>(i)] = true;
  return in;
}

const filter::InputConfig kImu = input("imu", {3, 4, 5, 9, 10, 11, 12, 13, 14});
const filter::InputConfig kDvl = input("dvl", {6, 7, 8});
const filter::InputConfig kUsbl = input("usbl", {0, 1});

TunedEntry entry(const std::string& name, std::vector<filter::InputConfig> inputs, std::vector<double> x,
                 std::vector<double> y) {
  TunedEntry e;
  e.dir = name;
  e.record.name = name;
  e.record.scenario = "paper (as-run)";
  e.filter.inputs = std::move(inputs);
  for (std::size_t i = 0; i < x.size(); ++i) e.record.validation_seeds.push_back(1001 + i);
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i];
  e.record.validation_tuned[0] = sx / static_cast<double>(x.size());
  e.record.validation_tuned[1] = sy / static_cast<double>(y.size());
  e.record.validation_configured = {1, 1, 0, 0, 0, 0};
  e.record.validation_tuned_per_seed = {std::move(x), std::move(y)};
  return e;
}

TEST(SensorAdditions, PairsOnlyStrictlyNestedStudiesOnTheSameScenarioPeriodAndSeeds) {
  std::vector<TunedEntry> e;
  e.push_back(entry("imu-dvl", {kImu, kDvl}, {0.4, 0.5, 0.6}, {1, 2, 3}));
  e.push_back(entry("imu-dvl-usbl", {kDvl, kUsbl, kImu}, {0.3, 0.5, 0.4}, {1, 2, 3.3}));  // order does not matter
  e.push_back(entry("imu-usbl", {kImu, kUsbl}, {0.3, 0.5, 0.4}, {1, 2, 3}));
  TunedEntry other_scenario = entry("other-scenario", {kImu, kDvl, kUsbl}, {0, 0, 0}, {0, 0, 0});
  other_scenario.record.scenario = "lawnmower (as-run)";
  e.push_back(other_scenario);
  TunedEntry other_period = entry("other-period", {kImu, kDvl, kUsbl}, {0, 0, 0}, {0, 0, 0});
  other_period.record.period = 10;
  e.push_back(other_period);
  TunedEntry other_seeds = entry("other-seeds", {kImu, kDvl, kUsbl}, {0, 0, 0}, {0, 0, 0});
  other_seeds.record.validation_seeds[2] = 7;
  e.push_back(other_seeds);
  TunedEntry usbl_xyz = entry("usbl-fusing-z-too", {kImu, kDvl, input("usbl", {0, 1, 2})}, {0, 0, 0}, {0, 0, 0});
  e.push_back(usbl_xyz);  // nests imu-dvl, but not imu-usbl (its USBL input fuses other variables)
  TunedEntry no_per_seed = entry("old-record", {kImu}, {0, 0, 0}, {0, 0, 0});
  no_per_seed.record.validation_tuned_per_seed = {};
  e.push_back(no_per_seed);

  const std::vector<SensorAddition> a = sensor_additions(e);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& p : a) pairs.emplace_back(e[p.base].record.name, e[p.extended].record.name);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"imu-dvl", "imu-dvl-usbl"}, {"imu-dvl", "usbl-fusing-z-too"}, {"imu-usbl", "imu-dvl-usbl"}};
  EXPECT_EQ(pairs, expected);

  // imu-dvl -> imu-dvl-usbl adds the USBL; the differences are (-0.1, 0, -0.2) and (0, 0, +0.3).
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a[0].added, std::vector<std::string>{"usbl"});
  EXPECT_NEAR(a[0].difference[0].mean, -0.1, 1e-15);
  EXPECT_EQ(a[0].difference[0].n, 3u);
  // Sample standard deviation 0.1 over 3 seeds: half-width t(0.975, 2) * 0.1 / sqrt(3).
  EXPECT_NEAR(a[0].difference[0].half_width, eval::student_t_975(2) * 0.1 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(a[0].difference[1].mean, 0.1, 1e-15);
  EXPECT_EQ(a[2].added, std::vector<std::string>{"dvl"});
}

TEST(TunedSummary, TablesEveryStudyAndGivesEachAdditionItsVerdict) {
  std::vector<TunedEntry> e;
  e.push_back(entry("base", {kImu}, {1.0, 1.5, 0.75, 1.0}, {1.0, 1.0, 1.0, 1.0}));
  // X clearly lower on every seed (significant); Y lower on average but within noise.
  e.push_back(entry("plus-dvl", {kImu, kDvl}, {0.5, 1.0, 0.25, 0.5}, {0.9, 1.2, 0.8, 1.05}));  // exact binary fractions
  const std::string md = tuned_summary(e);
  EXPECT_NE(md.find("| [base](base/report.md) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| [plus-dvl](plus-dvl/report.md) |"), std::string::npos);
  EXPECT_NE(md.find("## Does adding a sensor help"), std::string::npos);
  const std::size_t row = md.find("| base | plus-dvl | dvl |");
  ASSERT_NE(row, std::string::npos) << md;
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(line.find("-0.5 ± 0: better (significant)"), std::string::npos) << line;
  EXPECT_NE(line.find("-0.0125 ± "), std::string::npos) << line;
  EXPECT_NE(line.find(": at least as good"), std::string::npos) << line;

  // Worse on average but inside the interval, then significantly worse.
  e[1].record.validation_tuned_per_seed[1] = {1.1, 0.8, 1.2, 1.05};
  std::string worse = tuned_summary(e);
  EXPECT_NE(worse.find("**worse** (within the CI)"), std::string::npos) << worse;
  e[1].record.validation_tuned_per_seed[1] = {1.1, 1.2, 1.15, 1.1};
  worse = tuned_summary(e);
  EXPECT_NE(worse.find("**worse (significant)**"), std::string::npos) << worse;

  // Without a nested pair there is no such section.
  e[1].filter.inputs = {kDvl};
  EXPECT_EQ(tuned_summary(e).find("Does adding a sensor help"), std::string::npos);
}

}  // namespace
}  // namespace navtune::report
