// tuned.yaml: the per-seed validation record and the scenario read back, and a per-seed list that
// does not match the validation seeds reported with file, line:column and key; the consistency
// section round-trips to the bit, and a record without it (older files) reads as without.
#include "navtune/config/tuned_loader.hpp"
#include "navtune/config/tuned_writer.hpp"
#include "navtune/core/error.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

// A consistency result with values that need every digit (and an untested, componentless input).
eval::Consistency sample_consistency() {
  eval::Consistency c;
  c.runs = 3;
  c.lags = 2;
  c.innovations = true;
  c.verdict = eval::Verdict::Fail;
  eval::InputResult in;
  in.name = "imu0.orientation";
  in.verdict = eval::Verdict::Fail;
  in.nis = {1000, 7, 3000, 0.1 + 0.2 + 2.9, {2.8469387755102042, 3.1585}, eval::Verdict::High};
  eval::ComponentResult x;
  x.component = "yaw";
  x.samples = 1000;
  x.skipped = 30;
  x.mean_sigma = -0.0123456789012345;
  x.mean_limit = 1.959963984540054 / std::sqrt(1000.0);
  x.mean = eval::Verdict::Pass;
  x.rho = {0.3333333333333333, -1e-17};
  x.rho_limit = {0.062, 0.0619};
  x.ljung_box = 111.25;
  x.ljung_box_limit = 5.991464547107979;
  x.whiteness = eval::Verdict::Fail;
  in.components = {x, x};
  in.components[1].component = "roll";
  c.inputs = {in};
  eval::InputResult gps;
  gps.name = "pose2";
  c.inputs.push_back(gps);
  c.nees_horizontal = eval::NeesResult{"horizontal", 2, 3, 500, {1.0, 3.5}, 0.9, 0.02, 0.08, eval::Verdict::Pass};
  c.nees_pose = eval::NeesResult{"pose", 6, 3, 500, {4.0, 8.5}, 0.5, 0.0, 0.5, eval::Verdict::High};
  return c;
}

TEST(TunedLoader, ARecordWithoutConsistencyReadsAsWithout) {
  TempDir dir("tuned");
  testing::write_file(dir / "tuned.yaml", kRecord);
  const tuning::TunedRecord r = load_tuned(dir / "tuned.yaml");
  EXPECT_FALSE(r.consistency);
  EXPECT_EQ(tuned_to_yaml(r).find("consistency"), std::string::npos);
}

TEST(TunedLoader, TheConsistencySectionRoundTrips) {
  TempDir dir("tuned");
  testing::write_file(dir / "old.yaml", kRecord);
  tuning::TunedRecord r = load_tuned(dir / "old.yaml");
  r.search.starts.push_back({"configured", "ok", true, "", 1, 2, 1.0});  // the writer always lists the starts
  r.consistency = sample_consistency();
  const std::string text = tuned_to_yaml(r);
  testing::write_file(dir / "tuned.yaml", text);
  const tuning::TunedRecord back = load_tuned(dir / "tuned.yaml");
  ASSERT_TRUE(back.consistency);
  EXPECT_EQ(tuned_to_yaml(back), text);  // written again, the same bytes
  const eval::Consistency& c = *back.consistency;
  const eval::Consistency want = sample_consistency();
  EXPECT_EQ(c.verdict, eval::Verdict::Fail);
  EXPECT_EQ(c.runs, 3u);
  EXPECT_EQ(c.lags, 2);
  ASSERT_EQ(c.inputs.size(), 2u);
  EXPECT_EQ(c.inputs[0].name, "imu0.orientation");
  EXPECT_EQ(c.inputs[0].nis.mean, want.inputs[0].nis.mean);  // bit for bit
  EXPECT_EQ(c.inputs[0].nis.band.lower, want.inputs[0].nis.band.lower);
  EXPECT_EQ(c.inputs[0].nis.rejected, 7u);
  EXPECT_EQ(c.inputs[0].nis.verdict, eval::Verdict::High);
  ASSERT_EQ(c.inputs[0].components.size(), 2u);
  EXPECT_EQ(c.inputs[0].components[0].component, "yaw");
  EXPECT_EQ(c.inputs[0].components[1].component, "roll");  // in the file's order
  EXPECT_EQ(c.inputs[0].components[0].mean_sigma, want.inputs[0].components[0].mean_sigma);
  EXPECT_EQ(c.inputs[0].components[0].rho, want.inputs[0].components[0].rho);
  EXPECT_EQ(c.inputs[0].components[0].skipped, 30u);
  EXPECT_EQ(c.inputs[0].components[0].whiteness, eval::Verdict::Fail);
  EXPECT_TRUE(c.inputs[1].components.empty());
  EXPECT_EQ(c.inputs[1].verdict, eval::Verdict::Untested);
  ASSERT_TRUE(c.nees_horizontal && c.nees_pose);
  EXPECT_EQ(c.nees_pose->verdict, eval::Verdict::High);
  EXPECT_EQ(c.nees_horizontal->inside, 0.9);
  EXPECT_EQ(c.nees_horizontal->times, 500u);
}

TEST(TunedLoader, AWrongVerdictInTheConsistencySectionNamesTheKey) {
  TempDir dir("tuned");
  testing::write_file(dir / "old.yaml", kRecord);
  tuning::TunedRecord r = load_tuned(dir / "old.yaml");
  r.search.starts.push_back({"configured", "ok", true, "", 1, 2, 1.0});  // the writer always lists the starts
  r.consistency = sample_consistency();
  std::string text = tuned_to_yaml(r);
  text.replace(text.find("whiteness: fail"), 15, "whiteness: maybe");
  testing::write_file(dir / "tuned.yaml", text);
  try {
    load_tuned(dir / "tuned.yaml");
    FAIL() << "accepted a verdict 'maybe'";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("consistency.inputs.imu0.orientation.components.yaw.whiteness"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace navtune::config
