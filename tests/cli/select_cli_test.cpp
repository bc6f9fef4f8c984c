// `navtune select` as a user runs it: a two-suite selection on a short mission, its report and
// per-suite files, refusal to overwrite, resume, and bad input.
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace navtune::testing {
namespace {

namespace fs = std::filesystem;

// One IMU and one depth sensor, with or without a DVL: without it nothing bounds the horizontal
// drift (the IMU's turn-on bias alone is 0.196 m/s^2, tens of metres over 40 s); with a
// 0.01 m/s DVL the error stays at centimetres. The answer is the DVL suite.
const char* kCatalog = R"(currency: EUR
operations: {cost_per_hour: 100, planned_hours: 50, source: estimate}
imu:
  - id: mems
    grade: 1
    price: {amount: 10, source: estimate, verified: false}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1}
dvl:
  - {id: none}
  - id: d1
    grade: 1
    price: {amount: 100, source: estimate, verified: false}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1, noise_sigma: 0.01}
usbl:
  - {id: none}
depth:
  - id: p
    grade: 1
    price: {amount: 5, source: estimate, verified: true}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1, noise_sigma: 0.2}
surface_fix:
  - {id: none}
)";

const char* kScenario = R"(name: line
mission:
  waypoints: [[0, 0], [16, 0]]
  depth: 5
  speed: 0.5
  seabed_depth: 20
sensors:
  imu: {}
)";

std::string selection_text() {
  return "name: cli\nscenario: scenario.yaml\nfilter: " +
         source_path("configs/filters/selection-template.yaml").string() +
         "\ncatalog: catalog.yaml\ntarget: {horizontal_mse: 1.0}\nrequired: [imu, depth]\n"
         "free:\n  process_noise: {entries: [x, y, vx, vy]}\n  measurement_scale: {entries: all}\n"
         "optimizer: {name: ipopt, max_iterations: 4, max_evaluations: 12}\n"
         "training_seeds: [1, 2]\nvalidation_seeds: [3, 4, 5]\n";
}

TEST(SelectCli, ChoosesTheCheapestFeasibleSuiteWritesTheReportAndResumes) {
  TempDir dir("select-cli");
  write_file(dir / "catalog.yaml", kCatalog);
  write_file(dir / "scenario.yaml", kScenario);
  write_file(dir / "s.yaml", selection_text());
  const std::string out = (dir / "out").string();
  const CliResult r = run_cli("select " + (dir / "s.yaml").string() + " --out " + out + " -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string chosen = "imu-mems.dvl-d1.usbl-none.depth-p.surface_fix-none";
  EXPECT_NE(r.out.find("cheapest suite meeting the target: " + chosen), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 suites, 2 tuned"), std::string::npos) << r.out;
  for (const char* f : {"README.md", "suites.csv", "pareto.svg", "pareto.png", "outcomes.csv"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  for (const char* f : {"tuned.yaml", "filter.yaml", "ekf.yaml", "report.md"})
    EXPECT_TRUE(fs::exists(dir / "out" / "suites" / chosen / f)) << f;
  const std::string report = read_file(dir / "out" / "README.md");
  EXPECT_NE(report.find("## The answer"), std::string::npos);
  EXPECT_NE(report.find("**d1**"),
            std::string::npos);  // the chosen suite, by its short name (kinds common to all suites left out)
  EXPECT_NE(report.find("suites/" + chosen + "/ekf.yaml"), std::string::npos);
  // The chosen suite's consistency tests follow its answer, as its tuned.yaml records them.
  const std::size_t answer = report.find("## The answer");
  const std::size_t consistency = report.find("## Consistency", answer);
  ASSERT_NE(consistency, std::string::npos);
  EXPECT_NE(report.find("on the validation seeds, the chosen suite's tuned filter (3 runs pooled", consistency),
            std::string::npos);
  const std::string csv = read_file(dir / "out" / "suites.csv");

  // The same directory again: refused without --resume (a usage error), nothing overwritten.
  const CliResult again = run_cli("select " + (dir / "s.yaml").string() + " --out " + out + " -q", dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_EQ(read_file(dir / "out" / "suites.csv"), csv);

  // Resumed: every outcome is reused and the results are identical.
  const CliResult resumed = run_cli("select " + (dir / "s.yaml").string() + " --out " + out + " -q --resume", dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("2 tuned (2 from a previous run)"), std::string::npos) << resumed.out;
  EXPECT_EQ(read_file(dir / "out" / "suites.csv"), csv);
  // Its consistency section, read back from the suite's tuned.yaml, is the one the tuning wrote.
  const auto section = [](const std::string& text) {
    const std::size_t from = text.find("## Consistency");
    return from == std::string::npos ? std::string() : text.substr(from, text.find("**Why:**", from) - from);
  };
  EXPECT_EQ(section(read_file(dir / "out" / "README.md")), section(report));
}

TEST(SelectCli, BadInputNamesTheFileAndKeyExitsTwoAndWritesNothing) {
  TempDir dir("select-cli");
  write_file(dir / "catalog.yaml", kCatalog);
  write_file(dir / "scenario.yaml", kScenario);
  write_file(dir / "s.yaml", selection_text() + "serach: {prune: false}\n");
  const CliResult r = run_cli("select " + (dir / "s.yaml").string() + " --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("serach"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace navtune::testing
