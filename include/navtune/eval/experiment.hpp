#pragma once
// Monte Carlo experiments: configurations x seeds, simulated and filtered in parallel threads.
// Every (configuration, seed) job is independent and lands in its own slot, so results are
// bit-identical whatever the thread count.
#include "navtune/eval/metrics.hpp"
#include "navtune/eval/statistics.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/sim/scenario_spec.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace navtune::eval {

struct ExperimentRun {
  std::string label;
  std::string group;  // optional grouping for reports (e.g. "Table II")
  sim::ScenarioSpec scenario;
  filter::FilterConfig filter;
};

struct ExperimentSpec {
  std::string name;
  std::vector<std::uint64_t> seeds;
  std::vector<ExperimentRun> runs;
};

struct RunSummary {
  std::string label;
  std::string group;
  std::vector<Metrics> per_seed;  // in seed order
  std::array<MeanCi, 6> mse;      // per pose axis, over seeds
  MeanCi final_position_error;
  MeanCi nees;
  HorizontalAccuracy horizontal;  // pooled over every time sample of every seed
  Consistency consistency;        // pooled over the seeds, in seed order
};

struct ExperimentResult {
  std::string name;
  std::vector<std::uint64_t> seeds;
  std::vector<RunSummary> runs;
};

/// Called after each finished job with (done, total); from worker threads, serialised.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

/// threads == 0: one per hardware thread. Errors in a job (an unflyable mission, a filter input
/// missing from the log) are rethrown after all threads stopped.
ExperimentResult run_experiment(const ExperimentSpec& spec, unsigned threads = 0, const Progress& progress = {});

/// Summary statistics of per-seed metrics.
RunSummary summarise(std::string label, std::string group, std::vector<Metrics> per_seed);

/// Mean and 95 % confidence interval of the horizontal MSE, mse_x + mse_y per seed.
MeanCi horizontal_mse(const RunSummary& s);

}  // namespace navtune::eval
