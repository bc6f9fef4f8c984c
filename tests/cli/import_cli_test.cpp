// End-to-end tests of `navtune import`, run as a user would run it.
#include "navtune/log/measurement_log.hpp"
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace navtune {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using Result = testing::CliResult;

Result run(const std::string& args, const TempDir& scratch) { return testing::run_cli(args, scratch); }

const std::string kTest2 = "tests/data/recordings/test2.bag";
const std::string kTest2Mapping = "configs/recordings/test2.yaml";

TEST(ImportCli, WritesAReadableLogAndASummary) {
  TempDir dir("importcli");
  const fs::path out = dir / "test2";
  const Result r = run("import " + kTest2 + " --mapping " + kTest2Mapping + " --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("imu"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3061"), std::string::npos) << r.out;  // rows of /imu/data
  EXPECT_NE(r.out.find("3060"), std::string::npos) << r.out;  // rows of the odometry
  const log::MeasurementLog log = log::read_log(out);
  ASSERT_EQ(log.sensors.size(), 2u);
  EXPECT_EQ(log.sensors[0].table.rows(), 3061u);
  EXPECT_EQ(log.sensors[1].info.kind, log::SensorKind::Odometry);
  EXPECT_TRUE(log.sensors[0].info.per_sample_covariance);
  EXPECT_TRUE(log.sensors[0].info.receive_times);
  // No temporary sibling is left behind.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 3u);  // the log, stdout.txt, stderr.txt
}

TEST(ImportCli, ListsTopicsTypesCountsAndWhetherDecoded) {
  TempDir dir("importcli");
  const Result r = run("import tests/data/recordings/x15_2017-11-18-22-17-01.bag --list", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ROS 1 bag, 8 topics"), std::string::npos) << r.out;
  const auto line_of = [&](const std::string& topic) {
    const auto at = r.out.find(topic);
    return at == std::string::npos ? std::string() : r.out.substr(at, r.out.find('\n', at) - at);
  };
  const std::string twist = line_of("/provider_dvl/dvl_twist");
  EXPECT_NE(twist.find("geometry_msgs/TwistStamped"), std::string::npos) << twist;
  EXPECT_NE(twist.find(" 64 "), std::string::npos) << twist;
  EXPECT_NE(twist.find("yes"), std::string::npos) << twist;
  EXPECT_NE(line_of("/provider_dvl/dvl_data").find("no"), std::string::npos) << r.out;
}

TEST(ImportCli, RefusesAnExistingLogUnlessOverwrite) {
  TempDir dir("importcli");
  const std::string args = "import " + kTest2 + " --mapping " + kTest2Mapping + " --out " + (dir / "o").string();
  ASSERT_EQ(run(args, dir).exit_code, 0);
  const Result again = run(args, dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(run(args + " --overwrite -q", dir).exit_code, 0);
}

TEST(ImportCli, MappedTopicMissingIsBadInputAndWritesNothing) {
  TempDir dir("importcli");
  testing::write_file(dir / "m.yaml",
                      "sensors:\n  - topic: /imu/data\n    name: imu\n  - topic: /fix\n    name: gps\n");
  const Result r =
      run("import " + kTest2 + " --mapping " + (dir / "m.yaml").string() + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "m.yaml").string() + ":4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sensors[1].topic"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
}

TEST(ImportCli, CorruptBagIsBadInputAndWritesNothing) {
  TempDir dir("importcli");
  std::string bytes = testing::read_file(testing::source_path(kTest2));
  bytes.resize(bytes.size() * 2 / 3);
  testing::write_file(dir / "cut.bag", bytes);
  const Result r = run(
      "import " + (dir / "cut.bag").string() + " --mapping " + kTest2Mapping + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cut.bag"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
}

TEST(ImportCli, MissingRecordingIsAnIoFailure) {
  TempDir dir("importcli");
  const Result r = run("import no/such.bag --mapping " + kTest2Mapping + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir / "o"));
}

TEST(ImportCli, UsageErrors) {
  TempDir dir("importcli");
  EXPECT_EQ(run("import " + kTest2 + " --out " + (dir / "o").string(), dir).exit_code, 2);  // no --mapping
  EXPECT_EQ(run("import " + kTest2 + " --mapping " + kTest2Mapping, dir).exit_code, 2);     // no --out
  EXPECT_EQ(run("import " + kTest2 + " --list --out " + (dir / "o").string(), dir).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "o"));
}

}  // namespace
}  // namespace navtune
