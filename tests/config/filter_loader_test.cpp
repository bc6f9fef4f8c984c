#include "navtune/config/filter_loader.hpp"
#include "navtune/config/filter_writer.hpp"
#include "navtune/core/error.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

namespace navtune::config {
namespace {

using testing::TempDir;

TEST(FilterLoader, PaperFilterHasEquationTwelveAndTwentyHertz) {
  const auto cfg = load_filter(testing::source_path("configs/filters/paper-imu-dvl-usbl.yaml"));
  EXPECT_DOUBLE_EQ(cfg.frequency, 20.0);
  const double q[15] = {1e-3, 1e-3, 1e-3, 0.3, 0.3, 0.3, 0.5, 0.5, 0.1, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3};
  for (int i = 0; i < 15; ++i) EXPECT_DOUBLE_EQ(cfg.base.process_noise_covariance(i, i), q[i]);
  EXPECT_DOUBLE_EQ(cfg.base.process_noise_covariance(0, 1), 0.0);
  ASSERT_EQ(cfg.inputs.size(), 4u);
  EXPECT_EQ(cfg.inputs[0].parameter, "imu0");
  EXPECT_TRUE(cfg.inputs[0].remove_gravitational_acceleration);
  EXPECT_EQ(cfg.inputs[2].sensor, "dvl");
  EXPECT_EQ(cfg.inputs[3].sensor, "usbl");
  EXPECT_TRUE(cfg.inputs[3].config[kX] && cfg.inputs[3].config[kY] && !cfg.inputs[3].config[kZ]);
  EXPECT_EQ(cfg.inputs[3].covariance_source, filter::CovarianceSource::ReportedStd);
}

TEST(FilterLoader, AllShippedFiltersLoad) {
  for (const char* f : {"paper-imu.yaml", "paper-imu-usbl.yaml", "paper-imu-dvl.yaml", "paper-imu-dvl-usbl.yaml",
                        "paper-imu-usbl-surface.yaml", "paper-imu-surface.yaml"})
    EXPECT_NO_THROW(load_filter(testing::source_path(std::string("configs/filters/") + f))) << f;
}

TEST(FilterLoader, RosTwoParameterFileNestingAndFullMatrices) {
  TempDir dir("filter");
  std::string q = "[";
  for (int i = 0; i < 225; ++i) q += (i ? ", " : "") + std::string(i % 16 == 0 ? "0.5" : "0");
  q += "]";
  testing::write_file(dir / "f.yaml",
                      "ekf_filter_node:\n  ros__parameters:\n    frequency: 10\n    world_frame: odom\n"
                      "    process_noise_covariance: " +
                          q +
                          "\n    pose0: usbl\n"
                          "    pose0_config: [true, true, false, false, false, false, false, false, false, false, "
                          "false, false, false, false, false]\n"
                          "    pose0_rejection_threshold: 3\n");
  const auto cfg = load_filter(dir / "f.yaml");
  EXPECT_DOUBLE_EQ(cfg.frequency, 10.0);
  EXPECT_DOUBLE_EQ(cfg.sensor_timeout, 0.1);  // robot_localization's default 1 / frequency
  EXPECT_DOUBLE_EQ(cfg.base.process_noise_covariance(14, 14), 0.5);
  EXPECT_DOUBLE_EQ(cfg.inputs[0].rejection, 3.0);
}

const std::string kTunedBase =
    "frequency: 20\npose0: usbl\n"
    "pose0_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, "
    "false]\n";

TEST(FilterLoader, NodeInputKindsFramesAndStaticTransformsSurviveAWriteAndReload) {
  TempDir dir("filter");
  const std::string mask =
      "[true, true, false, false, false, true, true, false, false, false, false, true, false, false, false]\n";
  testing::write_file(dir / "f.yaml",
                      "frequency: 30\nodom_frame: odom_a\nbase_link_frame: body\nworld_frame: map\n"
                      "static_transforms: [{parent: body, child: imu_link, translation: [0, -0.3, 0.52], "
                      "rpy: [1.5707963267948966, 0, -1.5707963267948966]}]\n"
                      "odom0: wheels\nodom0_config: " +
                          mask +
                          "odom0_differential: true\nodom0_pose_use_child_frame: true\n"
                          "odom0_twist_rejection_threshold: 4\nodom0_queue_size: 10\n"
                          "pose0: gps\npose0_config: " +
                          mask + "pose0_relative: true\npose0_covariance_source: message\n");
  const auto cfg = load_filter(dir / "f.yaml");
  ASSERT_EQ(cfg.inputs.size(), 2u);
  EXPECT_EQ(cfg.inputs[0].type, filter::InputType::Odom);
  EXPECT_TRUE(cfg.inputs[0].differential && cfg.inputs[0].pose_use_child_frame);
  EXPECT_EQ(cfg.inputs[0].twist_rejection, 4.0);
  EXPECT_EQ(cfg.inputs[0].queue_size, 10);
  EXPECT_EQ(cfg.inputs[0].covariance_source, filter::CovarianceSource::Automatic);
  EXPECT_TRUE(cfg.inputs[1].relative);
  EXPECT_EQ(cfg.inputs[1].covariance_source, filter::CovarianceSource::Message);
  EXPECT_EQ(cfg.frames.odom, "odom_a");
  EXPECT_EQ(cfg.frames.world, "map");
  EXPECT_EQ(cfg.frames.base_link, "body");
  ASSERT_EQ(cfg.static_transforms.size(), 1u);
  // setRPY(pi/2, 0, -pi/2) = (0.5, -0.5, -0.5, 0.5).
  const auto& q = cfg.static_transforms[0].rotation;
  EXPECT_NEAR(q[0], 0.5, 1e-15);
  EXPECT_NEAR(q[1], -0.5, 1e-15);
  EXPECT_NEAR(q[2], -0.5, 1e-15);
  EXPECT_NEAR(q[3], 0.5, 1e-15);

  testing::write_file(dir / "g.yaml", filter_to_yaml(cfg, "rewritten"));
  const auto again = load_filter(dir / "g.yaml");
  EXPECT_EQ(filter_to_yaml(again, "rewritten"), filter_to_yaml(cfg, "rewritten"));
  EXPECT_EQ(again.static_transforms[0].rotation, cfg.static_transforms[0].rotation);
  EXPECT_EQ(again.inputs[0].queue_size, 10);
  EXPECT_EQ(again.frames.world, "map");
}

TEST(FilterLoader, WhereATunedFilterWasTunedSurvivesAWriteAndStaysOutOfTheRosExport) {
  TempDir dir("filter");
  testing::write_file(dir / "f.yaml", kTunedBase + "tuned_on: {study: s10, scenario: paper-surface, preset: as-run}\n");
  const auto cfg = load_filter(dir / "f.yaml");
  ASSERT_TRUE(cfg.tuned_on.has_value());
  EXPECT_EQ(cfg.tuned_on->study, "s10");
  EXPECT_EQ(cfg.tuned_on->scenario, "paper-surface");
  EXPECT_EQ(cfg.tuned_on->preset, "as-run");
  EXPECT_TRUE(cfg.tuned_on->recordings.empty());
  testing::write_file(dir / "g.yaml", filter_to_yaml(cfg, "rewritten"));
  const auto again = load_filter(dir / "g.yaml");
  ASSERT_TRUE(again.tuned_on.has_value());
  EXPECT_EQ(again.tuned_on->preset, "as-run");
  // robot_localization's parameter file does not carry navtune's record.
  EXPECT_EQ(filter_to_yaml(cfg, "x", "ekf_filter_node").find("tuned_on"), std::string::npos);
  testing::write_file(dir / "h.yaml",
                      kTunedBase + "tuned_on: {study: r, scenario: pool, recordings: [a.bag, b.bag]}\n");
  EXPECT_EQ(load_filter(dir / "h.yaml").tuned_on->recordings, (std::vector<std::string>{"a.bag", "b.bag"}));
  testing::write_file(dir / "bad.yaml", kTunedBase + "tuned_on: {study: r, scenery: pool}\n");
  EXPECT_THROW(load_filter(dir / "bad.yaml"), ConfigError);
}

struct Case {
  const char* label;
  std::string yaml;
  int line, column;
  const char* key;
  const char* says;
  friend void PrintTo(const Case& c, std::ostream* os) { *os << c.label; }
};

const std::string kBase =
    "frequency: 20\n"
    "pose0: usbl\n"
    "pose0_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, "
    "false]\n";

class FilterErrors : public ::testing::TestWithParam<Case> {};

TEST_P(FilterErrors, NameFileLineColumnAndKey) {
  const Case& c = GetParam();
  TempDir dir("filter");
  const auto file = dir / "bad.yaml";
  testing::write_file(file, c.yaml);
  try {
    load_filter(file);
    FAIL() << c.label;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, FilterErrors,
    ::testing::Values(
        Case{"unknown parameter", kBase + "frequncy: 30\n", 4, 1, "frequncy", "unknown robot_localization parameter"},
        Case{"unknown input key", kBase + "pose0_rejection: 3\n", 4, 1, "pose0_rejection",
             "unknown parameter for input pose0"},
        Case{"short config", "pose0: usbl\npose0_config: [true, true]\n", 2, 15, "pose0_config", "15 booleans"},
        Case{"bad boolean",
             "pose0: usbl\npose0_config: [yes, true, false, false, false, false, false, false, false, false, false, "
             "false, false, false, false]\n",
             2, 16, "pose0_config[0]", "true or false"},
        Case{"odometry without config", kBase + "odom0: wheels\n", 4, 8, "odom0_config", "missing"},
        Case{"differential and relative", kBase + "pose0_differential: true\npose0_relative: true\n", 5, 17,
             "pose0_relative", "set only one"},
        Case{"differential twist",
             "twist0: dvl\ntwist0_config: [false, false, false, false, false, false, true, true, true, false, false, "
             "false, false, false, false]\ntwist0_differential: true\n",
             3, 1, "twist0_differential", "unknown parameter for input twist0"},
        Case{"child frame on a pose input", kBase + "pose0_pose_use_child_frame: true\n", 4, 1,
             "pose0_pose_use_child_frame", "unknown parameter for input pose0"},
        Case{"queue size", kBase + "pose0_queue_size: 0\n", 4, 19, "pose0_queue_size", ""},
        Case{"world frame", kBase + "world_frame: base_link\n", 4, 14, "world_frame", "map_frame or the odom_frame"},
        Case{"same frames", kBase + "odom_frame: base_link\n", 1, 1, "map_frame", "must differ"},
        Case{"transform quaternion",
             kBase + "static_transforms: [{parent: base_link, child: imu, rotation: [0, 0, 0, 2]}]\n", 4, 63,
             "static_transforms[0].rotation", "unit quaternion"},
        Case{"transform rpy and rotation",
             kBase + "static_transforms: [{parent: a, child: b, rpy: [0, 0, 0], rotation: [0, 0, 0, 1]}]\n", 4, 69,
             "static_transforms[0].rotation", "not both"},
        Case{"transform frames", kBase + "static_transforms: [{parent: a, child: a}]\n", 4, 21, "static_transforms[0]",
             "two different frame names"},
        Case{"Q length", kBase + "process_noise_covariance: [1, 2, 3]\n", 4, 27, "process_noise_covariance",
             "15 (diagonal) or 225"},
        Case{"negative threshold", kBase + "pose0_rejection_threshold: -1\n", 4, 28, "pose0_rejection_threshold",
             "> 0"},
        Case{"covariance source", kBase + "pose0_covariance_source: datasheet\n", 4, 26, "pose0_covariance_source",
             "automatic, message, noise_std, reported_std or variances"},
        Case{"variances without source", kBase + "pose0_variances: [1, 2, 3]\n", 4, 18, "pose0_variances",
             "is not 'variances'"},
        Case{"missing config", "frequency: 20\npose0: usbl\n", 2, 8, "pose0_config", "missing"},
        Case{"no inputs", "frequency: 20\n", 1, 1, "(inputs)", "no inputs"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n = info.param.label;
      for (char& ch : n)
        if (ch == ' ') ch = '_';
      return n;
    });

}  // namespace
}  // namespace navtune::config
