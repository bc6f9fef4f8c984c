// The tuning objective's cost: value() (a forward replay) against value_and_gradient() (forward
// with tape + adjoint pass) on the paper scenario (seed 1, IMU+DVL+USBL paper filter), for the
// full parameter set (15 Q + 15 P0 + one scale per measurement part), with the EKF and with the
// UKF (the same configuration as ukf_localization_node, its default alpha, kappa, beta).
//   BM_Value, BM_ValueAndGradient: each on its own (items = measurements replayed).
//   BM_GradientRatio: both, alternately in every iteration, timed with a steady clock; counter
//   "ratio" = gradient time / value time (the target is <= 5 for either filter), plus the tape size.
// The argument selects the filter: 0 = EKF, 1 = UKF.
//   BM_SurveyHour: the same on a one-hour mission (configs/scenarios/litter-survey-1h.yaml, seed
//   1, its DVL mounted with a lever arm), EKF: the cost of one evaluation and of one gradient per
//   mission-hour and seed, and the tape a gradient holds (no checkpointing: it grows with the
//   mission), with the process's peak resident memory after it.
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/sim/simulator.hpp"
#include "navtune/tuning/parameters.hpp"
#include "navtune/tuning/replay_objective.hpp"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <memory>

namespace {

using namespace navtune;

struct Problem {
  filter::FilterConfig config;
  filter::MeasurementStream stream;
  log::Table truth;
  std::unique_ptr<tuning::ReplayObjective> objective;
  tuning::FilterParameters parameters;
};

Problem make_problem(filter::FilterType type) {
  const std::filesystem::path root(NAVTUNE_SOURCE_DIR);
  Problem p;
  const sim::ScenarioSpec spec = config::load_scenario(root / "configs/scenarios/paper.yaml");
  const log::MeasurementLog log = sim::simulate(spec, 1);
  p.config = config::load_filter(root / "configs/filters/paper-imu-dvl-usbl.yaml");
  p.config.type = type;
  p.stream = filter::prepare_measurements(p.config, log.sensors);
  p.truth = *log.truth;
  p.objective = std::make_unique<tuning::ReplayObjective>(p.config, p.stream, p.truth, tuning::ObjectiveOptions{});
  p.parameters = tuning::parameters_of(p.config, p.stream);
  return p;
}

const Problem& problem(const benchmark::State& state) {
  static const Problem ekf = make_problem(filter::FilterType::Ekf);
  static const Problem ukf = make_problem(filter::FilterType::Ukf);
  return state.range(0) == 0 ? ekf : ukf;
}

void set_common_counters(benchmark::State& state, const Problem& p) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.stream.size()));
  state.counters["measurements"] = static_cast<double>(p.stream.size());
  state.counters["parameters"] = static_cast<double>(tuning::parameter_count(p.parameters));
}

void BM_Value(benchmark::State& state) {
  const Problem& p = problem(state);
  for (auto _ : state) benchmark::DoNotOptimize(p.objective->value(p.parameters));
  set_common_counters(state, p);
}

void BM_ValueAndGradient(benchmark::State& state) {
  const Problem& p = problem(state);
  tuning::FilterParameters gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.objective->value_and_gradient(p.parameters, gradient));
    benchmark::DoNotOptimize(gradient.process_noise_diagonal.data());
  }
  set_common_counters(state, p);
}

void BM_GradientRatio(benchmark::State& state) {
  const Problem& p = problem(state);
  tuning::FilterParameters gradient;
  using Clock = std::chrono::steady_clock;
  Clock::duration value_time{}, gradient_time{};
  for (auto _ : state) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(p.objective->value(p.parameters));
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(p.objective->value_and_gradient(p.parameters, gradient));
    const auto t2 = Clock::now();
    value_time += t1 - t0;
    gradient_time += t2 - t1;
  }
  const double n = static_cast<double>(state.iterations());
  const double value_ms = std::chrono::duration<double, std::milli>(value_time).count() / n;
  const double gradient_ms = std::chrono::duration<double, std::milli>(gradient_time).count() / n;
  set_common_counters(state, p);
  state.counters["value_ms"] = value_ms;
  state.counters["gradient_ms"] = gradient_ms;
  state.counters["ratio"] = gradient_ms / value_ms;
  state.counters["tape_MB"] = static_cast<double>(p.objective->tape_bytes()) / 1e6;
  state.counters["tape_B_per_meas"] =
      static_cast<double>(p.objective->tape_bytes()) / static_cast<double>(p.stream.size());
}

void BM_SurveyHour(benchmark::State& state) {
  const std::filesystem::path root(NAVTUNE_SOURCE_DIR);
  const sim::ScenarioSpec spec = config::load_scenario(root / "configs/scenarios/litter-survey-1h.yaml");
  const log::MeasurementLog log = sim::simulate(spec, 1);
  const filter::FilterConfig config = config::load_filter(root / "configs/filters/paper-imu-dvl-usbl.yaml");
  const filter::MeasurementStream stream = filter::prepare_measurements(config, log.sensors, log.manifest.transforms);
  const tuning::ReplayObjective objective(config, stream, *log.truth, tuning::ObjectiveOptions{});
  const tuning::FilterParameters parameters = tuning::parameters_of(config, stream);
  tuning::FilterParameters gradient;
  using Clock = std::chrono::steady_clock;
  Clock::duration value_time{}, gradient_time{};
  for (auto _ : state) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(objective.value(parameters));
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(objective.value_and_gradient(parameters, gradient));
    const auto t2 = Clock::now();
    value_time += t1 - t0;
    gradient_time += t2 - t1;
  }
  const double n = static_cast<double>(state.iterations());
  const double hours = log.manifest.duration / 3600.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["measurements"] = static_cast<double>(stream.size());
  state.counters["value_s_per_hour"] = std::chrono::duration<double>(value_time).count() / n / hours;
  state.counters["gradient_s_per_hour"] = std::chrono::duration<double>(gradient_time).count() / n / hours;
  state.counters["tape_MB"] = static_cast<double>(objective.tape_bytes()) / 1e6;
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1e3;
}

BENCHMARK(BM_Value)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValueAndGradient)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GradientRatio)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurveyHour)->Iterations(2)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
