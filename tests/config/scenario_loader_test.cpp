#include "navtune/config/scenario_loader.hpp"
#include "navtune/core/error.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

namespace navtune::config {
namespace {

using testing::TempDir;

TEST(ScenarioLoader, PaperScenarioHasTableOneValues) {
  const sim::ScenarioSpec s = load_scenario(testing::source_path("configs/scenarios/paper.yaml"));
  EXPECT_EQ(s.name, "paper");
  EXPECT_EQ(s.preset, "as-intended");
  ASSERT_TRUE(s.imu && s.dvl && s.depth);
  ASSERT_EQ(s.usbls.size(), 1u);
  EXPECT_DOUBLE_EQ(s.imu->gyroscope_noise_density, 3.394e-4);
  EXPECT_DOUBLE_EQ(s.imu->accelerometer_turn_on_bias_sigma, 0.196);
  EXPECT_DOUBLE_EQ(s.imu->noise_amplitude, 1.0);
  EXPECT_DOUBLE_EQ(s.dvl->noise_sigma * s.dvl->noise_amplitude, 0.1);
  EXPECT_DOUBLE_EQ(s.depth->noise_amplitude, 1.0);
  EXPECT_DOUBLE_EQ(s.depth->kpa_per_meter, 9.80638);
  EXPECT_DOUBLE_EQ(s.usbls[0].noise_sigma, 0.5);
  EXPECT_DOUBLE_EQ(s.usbls[0].stuck_probability, 0.05);
  EXPECT_EQ(s.mission.waypoints.size(), 5u);
}

TEST(ScenarioLoader, AsRunPresetSwitchesUuvAmplitudesOff) {
  const sim::ScenarioSpec s = load_scenario(testing::source_path("configs/scenarios/paper-as-run.yaml"));
  EXPECT_EQ(s.preset, "as-run");
  EXPECT_DOUBLE_EQ(s.imu->noise_amplitude, 0.0);
  EXPECT_TRUE(s.imu->orientation_noise_uuv_quirk);
  EXPECT_DOUBLE_EQ(s.dvl->noise_amplitude, 2.0);
  EXPECT_DOUBLE_EQ(s.depth->noise_amplitude, 0.0);
}

TEST(ScenarioLoader, ShippedScenariosAllLoad) {
  for (const char* name :
       {"paper.yaml", "paper-as-run.yaml", "paper-surface.yaml", "lawnmower.yaml", "litter-survey-1h.yaml"})
    EXPECT_NO_THROW(load_scenario(testing::source_path(std::string("configs/scenarios/") + name))) << name;
}

const char* kMinimal = R"(name: t
mission:
  waypoints: [[0, 0], [20, 0]]
  depth: 5
  speed: 0.5
sensors:
  imu: {}
)";

struct ErrorCase {
  friend void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.label; }
  const char* label;
  std::string yaml;
  int line;
  int column;
  const char* key;
  const char* says;
};

class ScenarioErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ScenarioErrors, NameFileLineColumnKeyAndExpectation) {
  const ErrorCase& c = GetParam();
  TempDir dir("scenario");
  const auto file = dir / "bad.yaml";
  testing::write_file(file, c.yaml);
  try {
    load_scenario(file);
    FAIL() << "no error for " << c.label;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), c.line) << msg;
    EXPECT_EQ(e.column(), c.column) << msg;
    EXPECT_EQ(e.key(), c.key) << msg;
    EXPECT_NE(msg.find(file.string() + ":" + std::to_string(c.line) + ":" + std::to_string(c.column)),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find(c.says), std::string::npos) << msg;
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioErrors,
    ::testing::Values(
        ErrorCase{"unknown key", replace(kMinimal, "  speed: 0.5\n", "  speed: 0.5\n  sped: 1\n"), 6, 3, "mission.sped",
                  "unknown key"},
        ErrorCase{"wrong type", replace(kMinimal, "depth: 5", "depth: deep"), 4, 10, "mission.depth",
                  "expected a number in (0, 11000], found 'deep'"},
        ErrorCase{"out of range", replace(kMinimal, "speed: 0.5", "speed: -1"), 5, 10, "mission.speed",
                  "expected a number in (0, 100]"},
        ErrorCase{"probability", std::string(kMinimal) + "  usbl:\n    stuck_probability: 1.5\n", 9, 24,
                  "sensors.usbl.stuck_probability", "[0, 1]"},
        ErrorCase{"bad waypoint", replace(kMinimal, "[20, 0]]", "[20]]"), 3, 23, "mission.waypoints[1]", "[x, y] pair"},
        ErrorCase{"unknown sensor", std::string(kMinimal) + "  sonar: {}\n", 8, 3, "sensors.sonar", "unknown key"},
        ErrorCase{"bad preset", "preset: as-designed\n" + std::string(kMinimal), 1, 9, "preset",
                  "as-intended or as-run"},
        ErrorCase{"bad mode", std::string(kMinimal) + "resurfacing:\n  mode: sometimes\n", 9, 9, "resurfacing.mode",
                  "none, manoeuvre or periodic"},
        ErrorCase{"missing period", std::string(kMinimal) + "resurfacing:\n  mode: manoeuvre\n", 9, 3,
                  "resurfacing.period", "missing"},
        ErrorCase{"yaml syntax", "mission: [1, 2\n", 2, 1, "", "invalid YAML"},
        ErrorCase{"waypoints and survey",
                  replace(kMinimal, "  depth: 5\n",
                          "  depth: 5\n  survey: {area: {polygon: [[0, 0], [9, 0], [0, 9]]}, lane_spacing: 3, "
                          "lanes: 1}\n"),
                  5, 11, "mission.survey", "either waypoints or a survey"},
        ErrorCase{"survey without lanes or duration",
                  replace(kMinimal, "  waypoints: [[0, 0], [20, 0]]\n",
                          "  survey: {area: {rectangle: {length: 40, width: 20}}, lane_spacing: 10}\n"),
                  3, 11, "mission.survey", "exactly one of lanes and duration"},
        ErrorCase{"depth and altitude", replace(kMinimal, "  depth: 5\n", "  depth: 5\n  altitude: 3\n"), 3, 3,
                  "mission.depth", "exactly one of depth and altitude"},
        ErrorCase{"lever arm of two", std::string(kMinimal) + "  dvl: {lever_arm: [0.1, 0.2]}\n", 8, 20,
                  "sensors.dvl.lever_arm", "expected [x, y, z]"},
        ErrorCase{"float phase without sigma", std::string(kMinimal) + "  surface_fix: {time_to_fixed: 30}\n", 8, 32,
                  "sensors.surface_fix.time_to_fixed", "needs float_sigma"},
        ErrorCase{"unflyable", replace(kMinimal, "[[0, 0], [20, 0]]", "[[0, 0], [20, 0], [0, 0.2]]"), 3, 3, "mission",
                  "turn at waypoint 1"}),
    [](const ::testing::TestParamInfo<ErrorCase>& info) {
      std::string name = info.param.label;
      for (char& ch : name)
        if (ch == ' ') ch = '_';
      return name;
    });

TEST(ScenarioLoader, MissingFileIsAnErrorNamingIt) {
  try {
    load_scenario("/nonexistent/dir/scenario.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/scenario.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(ScenarioLoader, SurveyAndErrorModelKeysLoad) {
  TempDir dir("scenario");
  const auto file = dir / "s.yaml";
  testing::write_file(file, R"(name: t
mission:
  survey:
    area: {rectangle: {origin: [10, 20], length: 100, width: 40}}
    lane_spacing: 10
    lanes: 3
  altitude: 4
  seabed_depth: 20
  speed: 0.5
  latitude: 60
sensors:
  imu: {gyrocompass_heading_sigma: 0.001, heading_bias: 0.01}
  dvl: {scale_factor_sigma: 0.002, misalignment_yaw: 0.01, lever_arm: [0.3, 0, -0.2]}
  usbl: {bearing_sigma: 0.01, acoustic_interval: true, transceiver: [0, 0, 0]}
  surface_fix: {time_to_fix: 20, float_sigma: 0.5, time_to_fixed: 30}
)");
  const auto s = load_scenario(file);
  ASSERT_EQ(s.mission.waypoints.size(), 6u);
  EXPECT_DOUBLE_EQ(s.mission.waypoints[0].x, 10.0);
  EXPECT_DOUBLE_EQ(s.mission.waypoints[0].y, 25.0);
  EXPECT_DOUBLE_EQ(s.mission.depth, 16.0);
  EXPECT_DOUBLE_EQ(s.mission.latitude, 60.0);
  EXPECT_DOUBLE_EQ(s.imu->gyrocompass_heading_sigma, 0.001);
  EXPECT_DOUBLE_EQ(s.dvl->lever_arm[2], -0.2);
  EXPECT_TRUE(s.usbls[0].acoustic_interval);
  EXPECT_DOUBLE_EQ(s.surface_fix->time_to_fixed, 30.0);
}

TEST(ScenarioLoader, ExplicitKeysOverrideThePreset) {
  TempDir dir("scenario");
  const auto file = dir / "s.yaml";
  testing::write_file(file, "preset: as-run\n" + std::string(kMinimal) + "  depth:\n    noise_amplitude: 0.5\n");
  const auto s = load_scenario(file);
  EXPECT_DOUBLE_EQ(s.imu->noise_amplitude, 0.0);    // from the preset
  EXPECT_DOUBLE_EQ(s.depth->noise_amplitude, 0.5);  // explicit
}

}  // namespace
}  // namespace navtune::config
