// End-to-end tests of `navtune simulate`, run as a user would run it.
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>

namespace navtune {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

using Result = testing::CliResult;

Result run(const std::string& args, const TempDir& scratch) { return testing::run_cli(args, scratch); }

std::string paper() { return testing::source_path("configs/scenarios/paper.yaml").string(); }

TEST(SimulateCli, WritesEveryFileOfTheLogDirectory) {
  TempDir dir("cli");
  const Result r = run("simulate " + paper() + " --seed 1 --out " + (dir / "log").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"manifest.yaml", "truth.csv", "truth_events.csv", "imu.csv", "dvl.csv", "depth.csv", "usbl.csv"})
    EXPECT_TRUE(fs::is_regular_file(dir / "log" / f)) << f;
  EXPECT_NE(testing::read_file(dir / "log" / "imu.csv").rfind("t,roll,pitch,yaw,wx,wy,wz,ax,ay,az\n", 0),
            std::string::npos);
}

TEST(SimulateCli, SameSeedGivesIdenticalBytesDifferentSeedDoesNot) {
  TempDir dir("cli");
  ASSERT_EQ(run("simulate " + paper() + " --seed 5 --out " + (dir / "a").string(), dir).exit_code, 0);
  ASSERT_EQ(run("simulate " + paper() + " --seed 5 --out " + (dir / "b").string(), dir).exit_code, 0);
  ASSERT_EQ(run("simulate " + paper() + " --seed 6 --out " + (dir / "c").string(), dir).exit_code, 0);
  for (const auto& entry : fs::directory_iterator(dir / "a")) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(testing::read_file(entry.path()), testing::read_file(dir / "b" / name)) << name;
  }
  EXPECT_NE(testing::read_file(dir / "a" / "imu.csv"), testing::read_file(dir / "c" / "imu.csv"));
  EXPECT_EQ(testing::read_file(dir / "a" / "truth.csv"), testing::read_file(dir / "c" / "truth.csv"));
}

TEST(SimulateCli, BadConfigExitsWithTwoNamesTheLineAndWritesNothing) {
  TempDir dir("cli");
  const fs::path bad = dir / "bad.yaml";
  std::string text = testing::read_file(paper());
  text.replace(text.find("  depth: 5 "), 11, "  depht: 5 ");
  testing::write_file(bad, text);
  const Result r = run("simulate " + bad.string() + " --seed 1 --out " + (dir / "log").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mission.depht"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "log"));
}

TEST(SimulateCli, RefusesToOverwriteAnExistingLog) {
  TempDir dir("cli");
  fs::create_directories(dir / "log");
  testing::write_file(dir / "log" / "keep.txt", "mine");
  const Result r = run("simulate " + paper() + " --out " + (dir / "log").string(), dir);
  EXPECT_EQ(r.exit_code, 2);  // a usage error, naming the path and the reason
  EXPECT_NE(r.err.find("is not empty"), std::string::npos) << r.err;
  EXPECT_EQ(testing::read_file(dir / "log" / "keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(dir / "log" / "manifest.yaml"));
}

TEST(SimulateCli, UsageErrorsExitWithTwo) {
  TempDir dir("cli");
  EXPECT_EQ(run("simulate", dir).exit_code, 2);
  EXPECT_EQ(run("frobnicate", dir).exit_code, 2);
}

}  // namespace
}  // namespace navtune
