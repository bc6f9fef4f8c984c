// End-to-end tests of run, evaluate, experiment and reproduce, run as a user would.
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <regex>

namespace navtune {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

using Result = testing::CliResult;

Result run(const std::string& args, const TempDir& scratch) { return testing::run_cli(args, scratch); }

// The first number after `key` in a JSON text.
double json_number(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return std::nan("");
  return std::stod(m[1]);
}

class FilterCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(run("simulate configs/scenarios/paper.yaml --seed 3 --out " + log_dir(), dir).exit_code, 0);
  }
  std::string log_dir() const { return (dir / "log").string(); }
  TempDir dir{"filtercli"};
};

TEST_F(FilterCli, RunWritesEstimateAndTraceAndEvaluateScoresThem) {
  const Result r =
      run("run configs/filters/paper-imu-dvl-usbl.yaml --log " + log_dir() + " --trace " + (dir / "trace.csv").string(),
          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "log" / "estimate.csv"));
  EXPECT_TRUE(fs::exists(dir / "log" / "estimate.parts.csv"));
  const std::string trace = testing::read_file(dir / "trace.csv");
  EXPECT_EQ(trace.rfind("t,part,initialized,accepted,d2,m,mask,z_x,", 0), 0u);
  EXPECT_NE(trace.find(",imu0.orientation,1,1,"), std::string::npos);  // the initialising measurement
  EXPECT_NE(trace.find(",pose1,0,"), std::string::npos);               // USBL updates

  // Scoring the files gives the same MSE as scoring in-process (the estimate round-trips
  // bit-exactly); NEES differs only in using the diagonal of P.
  ASSERT_EQ(run("evaluate --log " + log_dir() + " --json " + (dir / "file.json").string(), dir).exit_code, 0);
  ASSERT_EQ(run("evaluate --log " + log_dir() + " --filter configs/filters/paper-imu-dvl-usbl.yaml --json " +
                    (dir / "mem.json").string(),
                dir)
                .exit_code,
            0);
  const std::string a = testing::read_file(dir / "file.json"), b = testing::read_file(dir / "mem.json");
  for (const char* key : {"x", "y", "z", "yaw", "final_position_error"}) {
    EXPECT_EQ(json_number(a, key), json_number(b, key)) << key;
    EXPECT_GT(json_number(a, key), 0.0) << key;
  }
  for (const char* key :
       {"\"mse\"", "\"rmse\"", "\"max_abs\"", "\"nees\"", "\"nis\"", "\"rejected_fraction\"", "\"pose1\""})
    EXPECT_NE(a.find(key), std::string::npos) << key;
  EXPECT_NE(a.find("\"from_diagonal\": true"), std::string::npos);
  EXPECT_NE(b.find("\"from_diagonal\": false"), std::string::npos);
  // The consistency tests: from the files the NIS only (the innovations are not in them), in-process
  // every test; the USBL's entries are tested one by one, and the NEES on both blocks.
  EXPECT_NE(a.find("\"consistency\": {\"verdict\": "), std::string::npos) << a;
  EXPECT_NE(a.find("\"innovations\": false"), std::string::npos) << a;
  EXPECT_NE(b.find("\"innovations\": true"), std::string::npos) << b;
  EXPECT_NE(b.find("\"pose1\": {\"verdict\": "), std::string::npos) << b;
  EXPECT_NE(b.find("\"ljung_box\": "), std::string::npos) << b;
  EXPECT_NE(b.find("\"horizontal\": {\"dof\": 2, \"runs\": 1, "), std::string::npos) << b;
  const Result printed = run("evaluate --log " + log_dir() + " --filter configs/filters/paper-imu-dvl-usbl.yaml", dir);
  EXPECT_NE(printed.out.find("consistency: "), std::string::npos) << printed.out;
  EXPECT_NE(printed.out.find("lag-1 rho"), std::string::npos) << printed.out;
  EXPECT_NE(printed.out.find("NEES horizontal (2 dof): "), std::string::npos) << printed.out;
}

// A gated USBL fix 1e200 m off has d^2 = inf: the run exits 0, counts it rejected, and no output
// holds a non-finite number (run_cli checks every text output; the trace leaves its d2 empty).
TEST_F(FilterCli, AGatedOutlierWithInfiniteNisLeavesEveryOutputFinite) {
  const fs::path usbl = dir / "log" / "usbl.csv";
  std::string csv = testing::read_file(usbl);
  const std::size_t row = csv.find("\n100,");
  ASSERT_NE(row, std::string::npos);
  csv.replace(row + 5, csv.find(',', row + 5) - row - 5, "1e200");
  testing::write_file(usbl, csv);
  const fs::path filter = dir / "gated.yaml";
  testing::write_file(filter,
                      testing::read_file(fs::path(NAVTUNE_SOURCE_DIR) / "configs/filters/paper-imu-dvl-usbl.yaml") +
                          "pose1_rejection_threshold: 5\n");
  const Result r = run("run " + filter.string() + " --log " + log_dir() + " --trace " + (dir / "trace.csv").string() +
                           " --out " + (dir / "est.csv").string(),
                       dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string parts = testing::read_file(dir / "est.parts.csv");
  const std::regex pose1("\npose1,([0-9]+),([0-9]+),");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(parts, m, pose1)) << parts;
  EXPECT_GE(std::stoi(m[2]), 1) << parts;
  EXPECT_NE(testing::read_file(dir / "trace.csv").find(",pose1,0,0,,"), std::string::npos);  // d2 left empty
  const Result e = run(
      "evaluate --log " + log_dir() + " --filter " + filter.string() + " --json " + (dir / "gated.json").string(), dir);
  EXPECT_EQ(e.exit_code, 0) << e.err;
}

// run replaces its own estimate (a second run, the same files) but not a user's file of that name
// unless told to (--force).
TEST_F(FilterCli, RunReplacesItsOwnOutputsButAUsersFileOnlyWithForce) {
  const std::string args = "run configs/filters/paper-imu-dvl-usbl.yaml --log " + log_dir() + " --trace " +
                           (dir / "trace.csv").string() + " -q --out " + (dir / "est.csv").string();
  ASSERT_EQ(run(args, dir).exit_code, 0);
  const std::string first = testing::read_file(dir / "est.csv");
  ASSERT_EQ(run(args, dir).exit_code, 0);
  EXPECT_EQ(testing::read_file(dir / "est.csv"), first);
  testing::write_file(dir / "est.csv", "my own table\n");
  const Result refused = run(args, dir);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("is not one navtune wrote"), std::string::npos) << refused.err;
  EXPECT_EQ(testing::read_file(dir / "est.csv"), "my own table\n");
  ASSERT_EQ(run(args + " --force", dir).exit_code, 0);
  EXPECT_EQ(testing::read_file(dir / "est.csv"), first);
}

TEST_F(FilterCli, ATunedFilterWarnsOnALogOfAnotherPresetOrScenarioAndNotOnItsOwn) {
  // The fixture's log is the paper scenario as-intended; the filter says it was tuned as-run.
  const std::string filter = testing::read_file(testing::source_path("configs/filters/paper-imu-dvl-usbl.yaml"));
  testing::write_file(dir / "tuned.yaml", filter + "\ntuned_on: {study: t, scenario: paper, preset: as-run}\n");
  const std::string tuned = (dir / "tuned.yaml").string();
  Result r = run("run " + tuned + " --log " + log_dir() + " -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: this filter was tuned by study 't' on 'paper' (preset as-run)"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the log is 'paper' (preset as-intended)"), std::string::npos) << r.err;
  r = run("evaluate --log " + log_dir() + " --filter " + tuned, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: this filter was tuned"), std::string::npos) << r.err;
  // The same scenario simulated with the tuned preset: no warning.
  const std::string as_run = (dir / "as-run").string();
  ASSERT_EQ(
      run("simulate configs/scenarios/paper.yaml --preset as-run --seed 3 --out " + as_run + " -q", dir).exit_code, 0);
  r = run("run " + tuned + " --log " + as_run + " -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  // An untuned configuration never warns.
  r = run("run configs/filters/paper-imu-dvl-usbl.yaml --log " + as_run + " -q", dir);
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  // A preset that does not exist is bad input.
  r = run("simulate configs/scenarios/paper.yaml --preset as-sailed --out " + (dir / "x").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--preset 'as-sailed'"), std::string::npos) << r.err;
}

TEST_F(FilterCli, EvaluatePrintsTheHorizontalAccuracyAndTheErrorAtGivenTimes) {
  ASSERT_EQ(run("run configs/filters/paper-imu-dvl-usbl.yaml -q --log " + log_dir(), dir).exit_code, 0);
  const Result r = run("evaluate --log " + log_dir() + " --at 10,100 --json " + (dir / "m.json").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("horizontal error (m): 2DRMS "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("horizontal error at t = 10 s: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("horizontal error at t = 100 s: "), std::string::npos) << r.out;
  const std::string json = testing::read_file(dir / "m.json");
  const double cep50 = json_number(json, "cep50"), cep95 = json_number(json, "cep95");
  EXPECT_GT(cep50, 0.0);
  EXPECT_GE(cep95, cep50);
  EXPECT_GE(json_number(json, "max_error"), cep95);
  // A time before the first estimate is bad input, and nothing is printed.
  const Result early = run("evaluate --log " + log_dir() + " --at -5", dir);
  EXPECT_EQ(early.exit_code, 2) << early.err;
  EXPECT_NE(early.err.find("no estimate at or before t = -5 s"), std::string::npos) << early.err;
  EXPECT_EQ(early.out, "");
}

TEST_F(FilterCli, AFilterInputMissingFromTheLogIsBadInput) {
  TempDir scratch("filtercli");
  std::string text = testing::read_file(testing::source_path("configs/filters/paper-imu-usbl.yaml"));
  text.replace(text.find("pose1: usbl"), 11, "pose1: gps0");
  testing::write_file(scratch / "f.yaml", text);
  const Result r = run("run " + (scratch / "f.yaml").string() + " --log " + log_dir(), dir);
  EXPECT_EQ(r.exit_code, 2);
  // Named at the key in the filter file (line 31 of paper-imu-usbl.yaml).
  EXPECT_NE(r.err.find("f.yaml:31:8: 'pose1': the log has no sensor 'gps0'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "log" / "estimate.csv"));
}

TEST_F(FilterCli, EvaluateWithoutTruthIsBadInput) {
  fs::remove(dir / "log" / "truth.csv");
  std::string manifest = testing::read_file(dir / "log" / "manifest.yaml");
  manifest.replace(manifest.find("truth: truth.csv\n"), 17, "");
  testing::write_file(dir / "log" / "manifest.yaml", manifest);
  const Result r = run("evaluate --log " + log_dir() + " --filter configs/filters/paper-imu.yaml", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no truth"), std::string::npos) << r.err;
}

TEST(ExperimentCli, SummaryDoesNotDependOnTheThreadCount) {
  TempDir dir("expcli");
  const std::string yaml =
      "name: small\nseeds: {first: 4, count: 3}\nruns:\n"
      "  - {label: IMU+DVL, scenario: " +
      testing::source_path("configs/scenarios/paper.yaml").string() +
      ", filter: " + testing::source_path("configs/filters/paper-imu-dvl.yaml").string() +
      "}\n"
      "  - {label: IMU+USBL as-run, scenario: " +
      testing::source_path("configs/scenarios/paper.yaml").string() +
      ", filter: " + testing::source_path("configs/filters/paper-imu-usbl.yaml").string() + ", preset: as-run}\n";
  testing::write_file(dir / "e.yaml", yaml);
  ASSERT_EQ(
      run("experiment " + (dir / "e.yaml").string() + " -q --threads 1 --out " + (dir / "one").string(), dir).exit_code,
      0);
  const Result r =
      run("experiment " + (dir / "e.yaml").string() + " -q --threads 2 --out " + (dir / "two").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"summary.csv", "per_seed.csv", "summary.md"})
    EXPECT_EQ(testing::read_file(dir / "one" / f), testing::read_file(dir / "two" / f)) << f;
  EXPECT_NE(r.out.find("| IMU+DVL |"), std::string::npos) << r.out;
  // 3 seeds x 2 runs, plus the header.
  const std::string per_seed = testing::read_file(dir / "one" / "per_seed.csv");
  EXPECT_EQ(std::count(per_seed.begin(), per_seed.end(), '\n'), 7);
}

TEST(ReproduceCli, WritesTheReportWithEveryPaperCellAndTheFigures) {
  TempDir dir("repcli");
  const Result r = run("reproduce -q --seeds 2 --out " + (dir / "paper").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = testing::read_file(dir / "paper" / "README.md");
  for (const char* s :
       {"## Table II", "## Table III", "## Table IV", "| IMU | x | 18.384 |", "| IMU+DVL+USBL | y | 0.28376 |",
        "surface fix every 30 s | y | 0.96057 |", "fig3_imu.png", "fig8_imu_surface.png"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  for (const char* fig :
       {"fig3_imu", "fig4_imu_dvl", "fig5_imu_usbl", "fig6_imu_dvl_usbl", "fig7_usbl_surface", "fig8_imu_surface"}) {
    const std::string png = testing::read_file(dir / "paper" / (std::string(fig) + ".png"));
    ASSERT_GT(png.size(), 8u) << fig;
    EXPECT_EQ(png.substr(1, 3), "PNG") << fig;
    EXPECT_NE(testing::read_file(dir / "paper" / (std::string(fig) + ".svg")).find("<svg"), std::string::npos) << fig;
  }
  // No placeholders: every cell of ours is a number.
  EXPECT_EQ(md.find("| — |"), std::string::npos);
  EXPECT_EQ(md.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace navtune
