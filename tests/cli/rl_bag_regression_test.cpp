// robot_localization's own bag regressions through navtune, as a user runs them: `navtune import`
// of the committed bag, then `navtune run` of the .test file's parameters
// (configs/filters/rl-bag*.yaml), and the last published position within the test's tolerance of
// its expected final position (test_localization_node_bag_pose_tester.cpp checks the 3-D distance).
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace navtune {
namespace {

using testing::TempDir;

struct BagRegression {
  const char* name;
  const char* bag;     // tests/data/recordings/<bag>.bag
  const char* filter;  // configs/filters/<filter>.yaml
  double x, y, z;      // the .test file's final_x, final_y, final_z
  double tolerance;    // its tolerance (m)
};

// The last row's x, y, z of an estimate CSV (t first).
std::array<double, 3> final_position(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line, last;
  while (std::getline(lines, line))
    if (!line.empty()) last = line;
  std::istringstream fields(last);
  std::string t, x, y, z;
  std::getline(fields, t, ',');
  std::getline(fields, x, ',');
  std::getline(fields, y, ',');
  std::getline(fields, z, ',');
  return {std::stod(x), std::stod(y), std::stod(z)};
}

class RlBagRegression : public ::testing::TestWithParam<BagRegression> {};

TEST_P(RlBagRegression, FinalPositionWithinRobotLocalizationsTolerance) {
  const BagRegression& c = GetParam();
  TempDir dir("rlbag");
  const std::string log = (dir / "log").string(), estimate = (dir / "estimate.csv").string();
  const auto imported =
      testing::run_cli(std::string("import tests/data/recordings/") + c.bag + ".bag --mapping configs/recordings/" +
                           c.bag + ".yaml --out " + log + " -q",
                       dir);
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  const auto ran = testing::run_cli(
      std::string("run configs/filters/") + c.filter + ".yaml --log " + log + " --out " + estimate + " -q", dir);
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const auto p = final_position(testing::read_file(estimate));
  const double distance = std::hypot(p[0] - c.x, p[1] - c.y, p[2] - c.z);
  EXPECT_LT(distance, c.tolerance) << "final position (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
}

INSTANTIATE_TEST_SUITE_P(
    Bags, RlBagRegression,
    ::testing::Values(BagRegression{"test1_ekf", "test1", "rl-bag1-ekf", -40.0454, -76.9988, -2.6974, 1.0452},
                      BagRegression{"test1_ukf", "test1", "rl-bag1-ukf", -39.7333, -76.9820, -2.4427, 1.2910},
                      BagRegression{"test2_ekf", "test2", "rl-bag2-ekf", 1.0206, 3.4292, 0.7419, 0.1383},
                      BagRegression{"test2_ukf", "test2", "rl-bag2-ukf", 1.0438, 3.4940, 0.7260, 0.2351}),
    [](const ::testing::TestParamInfo<BagRegression>& info) { return info.param.name; });

}  // namespace
}  // namespace navtune
