// End-to-end tests of the pre-flight checks as a user meets them: `navtune check` on a bag and
// on a log, `navtune tune` refusing a recording study whose recordings fail (and going on with
// --ignore-check, which the result records), `navtune run` warning.
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace navtune {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using Result = testing::CliResult;

Result run(const std::string& args, const TempDir& scratch) { return testing::run_cli(args, scratch); }

const std::string kX15 = "tests/data/recordings/x15_2017-11-18-22-17-01.bag";
const std::string kMapping = "configs/recordings/sonia-auv7.yaml";
const std::string kUnfixed = "tests/data/filters/sonia-auv7-ekf-unfixed.yaml";
const std::string kFixed = "configs/filters/sonia-auv7-ekf.yaml";

TEST(CheckCli, CatchesTheSoniaImuFrameOnTheBagAndPassesTheFixedFilter) {
  TempDir dir("checkcli");
  const Result bad = run("check " + kX15 + " --filter " + kUnfixed + " --mapping " + kMapping, dir);
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.out.find("fail  imu (imu0) accelerometer: the accelerometer reads (-0.177, -0.00776, -9.78) m/s^2"),
            std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find("add rpy [pi, 0, 0] to the base_link -> imu static transform"), std::string::npos) << bad.out;
  const Result good = run("check " + kX15 + " --filter " + kFixed + " --mapping " + kMapping, dir);
  EXPECT_EQ(good.exit_code, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("0 failed"), std::string::npos) << good.out;
  EXPECT_NE(good.out.find("pass  imu (imu0) accelerometer"), std::string::npos) << good.out;
}

TEST(CheckCli, ReadsALogAsItIsAndRunWarns) {
  TempDir dir("checkcli-log");
  const fs::path log = dir / "x15";
  ASSERT_EQ(run("import " + kX15 + " --mapping " + kMapping + " -q --out " + log.string(), dir).exit_code, 0);
  const Result c = run("check " + log.string() + " --filter " + kUnfixed, dir);
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.out.find("imu (imu0) gravity-removal: the filter fuses"), std::string::npos) << c.out;
  // run goes ahead, with the failures as warnings.
  const Result r = run("run " + kUnfixed + " -q --log " + log.string() + " --out " + (dir / "e.csv").string(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("navtune: warning: pre-flight check failed: imu (imu0) accelerometer"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "e.csv"));
  const Result fixed = run("run " + kFixed + " -q --log " + log.string() + " --out " + (dir / "f.csv").string(), dir);
  EXPECT_EQ(fixed.exit_code, 0) << fixed.err;
  EXPECT_EQ(fixed.err.find("pre-flight"), std::string::npos) << fixed.err;
}

TEST(CheckCli, BadArgumentsAreClearErrors) {
  TempDir dir("checkcli-args");
  const auto expect = [&](const std::string& args, const std::string& fragment) {
    const Result r = run("check " + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << args << ": " << r.err;
  };
  expect(kX15 + " --filter " + kFixed, "--mapping: required for the recording");
  expect("no-such.bag --filter " + kFixed + " --mapping " + kMapping, "'no-such.bag': no such file or directory");
  expect(kX15 + " --filter " + kFixed + " --mapping " + kMapping + " --replay-seconds 0",
         "--replay-seconds: expected a number of seconds in (0, 1e+06]");
  expect(kX15 + " --mapping " + kMapping, "--filter is required");
}

// A recording study whose filter fails the checks is refused, naming the recording, the input
// and the finding; --ignore-check tunes anyway and says so in tuned.yaml and the report.
TEST(CheckCli, TuneRefusesAFailingRecordingUnlessTold) {
  TempDir dir("checkcli-tune");
  const std::string study = (dir / "study.yaml").string();
  testing::write_file(study, "name: mini\nfilter: " + testing::source_path(kUnfixed).string() +
                                 "\nrecordings:\n  mapping: " + testing::source_path(kMapping).string() +
                                 "\n  train: [" + testing::source_path(kX15).string() +
                                 "]\n  split: {train_until: 0.5}\nfree: {process_noise: {entries: [vx, vy, vz]}}\n"
                                 "objective: {kind: innovation_nll}\noptimizer: {name: ipopt, max_iterations: 2}\n");
  const Result refused = run("tune " + study + " -q --out " + (dir / "t").string(), dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("study 'mini': pre-flight checks failed"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("x15_2017-11-18-22-17-01.bag: imu (imu0) accelerometer"), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("--ignore-check"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "t" / "tuned.yaml"));
  const Result forced = run("tune " + study + " -q --ignore-check --out " + (dir / "u").string(), dir);
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("tuning anyway (--ignore-check)"), std::string::npos) << forced.err;
  const std::string tuned = testing::read_file(dir / "u" / "tuned.yaml");
  EXPECT_NE(tuned.find("preflight:  # failed pre-flight checks, tuned past with --ignore-check"), std::string::npos)
      << tuned;
  EXPECT_NE(tuned.find("imu (imu0) accelerometer"), std::string::npos);
  EXPECT_NE(testing::read_file(dir / "u" / "report.md").find("Pre-flight checks overridden"), std::string::npos);
  // The record still reads back.
  EXPECT_EQ(
      run("export-rl " + (dir / "u" / "tuned.yaml").string() + " --out " + (dir / "rl.yaml").string(), dir).exit_code,
      0);
}

}  // namespace
}  // namespace navtune
