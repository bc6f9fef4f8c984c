// Regression test on the committed selections (reports/selection/, the default survey, and
// reports/selection-paper/, the paper mission): every tuned suite's committed filter, re-run on
// the selection's validation seeds, reproduces the MSE (and, with a metric target, the pooled
// statistic) recorded in suites.csv (the pipeline is deterministic, so the tolerance only covers
// the shortest round-trip printing: 1e-12 relative), and the recorded statuses follow from those
// numbers.
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/selection_loader.hpp"
#include "navtune/eval/experiment.hpp"
#include "navtune/selection/search.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace navtune::selection {
namespace {

namespace fs = std::filesystem;

std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) header.push_back(f);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::size_t start = 0;
    for (std::size_t c = 0; c < header.size(); ++c) {
      std::size_t end = line.find(',', start);
      if (line[start] == '"') end = line.find(',', line.find('"', start + 1));  // a quoted field
      row[header[c]] = line.substr(start, end == std::string::npos ? std::string::npos : end - start);
      start = end == std::string::npos ? line.size() : end + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

// Every tuned suite of the committed report `report` of `selection` reproduces its numbers.
void expect_reproduced(const std::string& report, const std::string& selection) {
  const fs::path dir = testing::source_path(report);
  const SelectionSpec spec = config::load_selection(testing::source_path(selection));
  const std::vector<Suite> suites = enumerate_suites(spec);
  const auto rows = read_csv(dir / "suites.csv");
  ASSERT_EQ(rows.size(), suites.size());
  int tuned = 0, chosen = 0;
  for (const auto& row : rows) {
    const std::string status = row.at("status");
    if (row.at("chosen") == "yes") {
      ++chosen;
      EXPECT_EQ(status, "feasible");
    }
    if (status != "feasible" && status != "infeasible" && status != "tuning-limited") continue;
    ++tuned;
    SCOPED_TRACE(row.at("id"));
    const auto suite = std::find_if(suites.begin(), suites.end(), [&](const Suite& s) { return s.id == row.at("id"); });
    ASSERT_NE(suite, suites.end());
    tuning::StudySpec study = suite_study(spec, *suite);
    const double period = row.at("period").empty() ? 0.0 : std::stod(row.at("period"));
    if (period > 0) study.scenario.resurfacing.period = period;
    eval::ExperimentSpec e;
    e.name = "regression";
    e.seeds = spec.validation_seeds;
    e.runs.push_back({"tuned", "", study.scenario, config::load_filter(dir / row.at("directory") / "filter.yaml")});
    const eval::RunSummary r = eval::run_experiment(e).runs[0];
    const eval::MeanCi hc = eval::horizontal_mse(r);
    const double recorded_x = std::stod(row.at("mse_x")), recorded_h = std::stod(row.at("horizontal_mse"));
    EXPECT_NEAR(r.mse[0].mean, recorded_x, 1e-12 * recorded_x);
    EXPECT_NEAR(hc.mean, recorded_h, 1e-12 * recorded_h);
    // The status follows from the target: the horizontal MSE's upper bound, or the pooled statistic.
    if (spec.target.horizontal_mse) {
      EXPECT_EQ(status == "feasible", hc.mean + hc.half_width <= *spec.target.horizontal_mse);
    }
    if (spec.target.metric) {
      const std::string name = eval::metric_name(spec.target.metric->metric);  // suites.csv's column but 2DRMS's
      const double value = eval::metric_value(r.horizontal, spec.target.metric->metric);
      const double recorded = std::stod(row.at(name == "2drms" ? "drms2" : name));
      EXPECT_NEAR(value, recorded, 1e-12 * recorded);
      EXPECT_EQ(status == "feasible", value <= spec.target.metric->max);
    }
  }
  EXPECT_EQ(chosen, 1);
  EXPECT_GE(tuned, 1);
}

TEST(CommittedSelection, DefaultSurveySuitesReproduceTheirRecordedValidation) {
  expect_reproduced("reports/selection", "configs/selection/default.yaml");
}

TEST(CommittedSelection, PaperMissionSuitesReproduceTheirRecordedValidation) {
  expect_reproduced("reports/selection-paper", "configs/selection/paper.yaml");
}

}  // namespace
}  // namespace navtune::selection
