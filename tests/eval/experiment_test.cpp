#include "navtune/eval/experiment.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

namespace navtune::eval {
namespace {

ExperimentSpec small_experiment() {
  ExperimentSpec spec;
  spec.name = "small";
  spec.seeds = {3, 4, 5};
  for (const char* filter : {"paper-imu-dvl.yaml", "paper-imu-usbl.yaml"}) {
    ExperimentRun run;
    run.label = filter;
    run.scenario = config::load_scenario(testing::source_path("configs/scenarios/paper.yaml"));
    run.filter = config::load_filter(testing::source_path(std::string("configs/filters/") + filter));
    spec.runs.push_back(run);
  }
  return spec;
}

TEST(Experiment, ResultsAreBitIdenticalWhateverTheThreadCount) {
  const ExperimentSpec spec = small_experiment();
  const ExperimentResult one = run_experiment(spec, 1), two = run_experiment(spec, 2), many = run_experiment(spec, 5);
  ASSERT_EQ(one.runs.size(), 2u);
  for (std::size_t r = 0; r < one.runs.size(); ++r) {
    ASSERT_EQ(one.runs[r].per_seed.size(), 3u);
    for (std::size_t s = 0; s < 3; ++s) {
      EXPECT_EQ(one.runs[r].per_seed[s].mse, two.runs[r].per_seed[s].mse);
      EXPECT_EQ(one.runs[r].per_seed[s].mse, many.runs[r].per_seed[s].mse);
      EXPECT_EQ(one.runs[r].per_seed[s].nees_mean, many.runs[r].per_seed[s].nees_mean);
    }
    EXPECT_EQ(one.runs[r].mse[0].mean, two.runs[r].mse[0].mean);
    // The pooled consistency tests too, to the last digit (summed in seed order).
    EXPECT_EQ(consistency_json(one.runs[r].consistency, 0), consistency_json(many.runs[r].consistency, 0));
    EXPECT_EQ(one.runs[r].consistency.runs, 3u);
  }
  // Different seeds give different noise, hence different errors.
  EXPECT_NE(one.runs[0].per_seed[0].mse[0], one.runs[0].per_seed[1].mse[0]);
}

TEST(Experiment, SummaryIsTheMeanOverSeeds) {
  const ExperimentResult r = run_experiment(small_experiment(), 2);
  for (const auto& run : r.runs) {
    double sum = 0;
    for (const auto& m : run.per_seed) sum += m.mse[1];
    EXPECT_NEAR(run.mse[1].mean, sum / 3.0, 1e-15);
    EXPECT_GT(run.mse[1].half_width, 0.0);
  }
}

TEST(Experiment, AFailingJobIsReportedNotSwallowed) {
  ExperimentSpec spec = small_experiment();
  spec.runs[1].filter.inputs[0].sensor = "no-such-sensor";
  EXPECT_THROW(run_experiment(spec, 2), std::exception);
}

}  // namespace
}  // namespace navtune::eval
