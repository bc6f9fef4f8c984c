// Simulation speed: simulated mission-seconds per wall-second for the paper scenario, in memory
// and with the log written to disk, measured side by side; and a one-hour litter survey with
// every error model on (configs/scenarios/litter-survey-1h.yaml), which must stay routine.
#include "navtune/config/scenario_loader.hpp"
#include "navtune/sim/simulator.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

namespace {

navtune::sim::ScenarioSpec paper() {
  return navtune::config::load_scenario(std::filesystem::path(NAVTUNE_SOURCE_DIR) / "configs/scenarios/paper.yaml");
}

void BM_SimulatePaperInMemory(benchmark::State& state) {
  const auto spec = paper();
  double mission_seconds = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto log = navtune::sim::simulate(spec, seed++);
    mission_seconds += log.manifest.duration;
    benchmark::DoNotOptimize(log);
  }
  state.counters["mission_s_per_wall_s"] = benchmark::Counter(mission_seconds, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatePaperInMemory)->Unit(benchmark::kMillisecond);

void BM_SimulatePaperAndWriteLog(benchmark::State& state) {
  const auto spec = paper();
  const auto dir = std::filesystem::temp_directory_path() / ("navtune-bench-" + std::to_string(std::random_device{}()));
  double mission_seconds = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto log = navtune::sim::simulate(spec, seed++);
    navtune::log::write_log(log, dir, /*overwrite=*/true);
    mission_seconds += log.manifest.duration;
  }
  std::filesystem::remove_all(dir);
  state.counters["mission_s_per_wall_s"] = benchmark::Counter(mission_seconds, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatePaperAndWriteLog)->Unit(benchmark::kMillisecond);

void BM_SimulateLitterSurvey1h(benchmark::State& state) {
  const auto spec = navtune::config::load_scenario(std::filesystem::path(NAVTUNE_SOURCE_DIR) /
                                                   "configs/scenarios/litter-survey-1h.yaml");
  double mission_seconds = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto log = navtune::sim::simulate(spec, seed++);
    mission_seconds += log.manifest.duration;
    benchmark::DoNotOptimize(log);
  }
  state.counters["mission_s_per_wall_s"] = benchmark::Counter(mission_seconds, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateLitterSurvey1h)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
