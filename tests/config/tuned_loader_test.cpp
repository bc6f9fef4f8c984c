// tuned.yaml: the per-seed validation record and the scenario read back, and a per-seed list that
// does not match the validation seeds reported with file, line:column and key.
#include "navtune/config/tuned_loader.hpp"
#include "navtune/core/error.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

namespace navtune::config {
namespace {

using testing::TempDir;

const std::string kRecord =
    "format: navtune-tuned/1\nname: \"t\"\nnavtune_version: 0.1.0\ninput_hash: \"0\"\nstudy: \"s.yaml\"\n"
    "scenario: \"paper (as-run)\"\nfilter: \"filter.yaml\"\nperiod: none\n"
    "seeds:\n  training: [1, 2]\n  validation: {first: 11, count: 3}\n"
    "optimizer:\n  name: ipopt\n  status: \"ok\"\n  success: true\n  iterations: 1\n  evaluations: 2\n"
    "objective:\n  training_before: 2\n  training_after: 1\n"
    "validation_mse:\n  configured: {x: 1, y: 1, z: 0, roll: 0, pitch: 0, yaw: 0}\n"
    "  tuned: {x: 0.2, y: 0.3, z: 0, roll: 0, pitch: 0, yaw: 0}\n"
    "  tuned_ci95: {x: 0.1, y: 0.1, z: 0, roll: 0, pitch: 0, yaw: 0}\n"
    "validation_per_seed:\n  x: [0.1, 0.2, 0.3]\n  y: [0.2, 0.3, 0.4]\n"
    "values:\n  \"Q.x\": 0.5\n";

TEST(TunedLoader, ReadsThePerSeedRecordAndTheScenario) {
  TempDir dir("tuned");
  testing::write_file(dir / "tuned.yaml", kRecord);
  const tuning::TunedRecord r = load_tuned(dir / "tuned.yaml");
  EXPECT_EQ(r.scenario, "paper (as-run)");
  EXPECT_EQ(r.validation_seeds, (std::vector<std::uint64_t>{11, 12, 13}));
  EXPECT_EQ(r.validation_tuned_per_seed[0], (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(r.validation_tuned_per_seed[1], (std::vector<double>{0.2, 0.3, 0.4}));
}

TEST(TunedLoader, APerSeedListOfTheWrongLengthNamesTheFileLineAndKey) {
  TempDir dir("tuned");
  std::string text = kRecord;
  text.replace(text.find("y: [0.2, 0.3, 0.4]"), 18, "y: [0.2, 0.3]");
  testing::write_file(dir / "tuned.yaml", text);
  try {
    load_tuned(dir / "tuned.yaml");
    FAIL() << "accepted a per-seed list shorter than the seeds";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("tuned.yaml:27:"), std::string::npos) << what;
    EXPECT_NE(what.find("validation_per_seed.y"), std::string::npos) << what;
    EXPECT_NE(what.find("3 MSE values"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace navtune::config
