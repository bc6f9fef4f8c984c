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
//   BM_SurveyCheckpointing: the gradient with and without checkpointing (filter/checkpoint.hpp)
//   side by side in one run: on the one-hour survey the whole tape against a 200 MB bound, and a
//   three-hour survey (the same scenario with mission.survey.duration 10800) at 200 MB. Each
//   variant runs in a forked child of its own, so that its peak resident memory (VmHWM) is its
//   own and not the high-water mark of whatever ran before it in this process: the child
//   simulates the log, builds the objective, and runs two gradients (the second timed: the tape
//   buffer is then allocated, as in tuning, where every gradient after the first reuses it).
//   Counters: time ratios (to the whole-tape gradient of the one-hour survey, per mission-hour),
//   the tape's peak and segments, and each child's peak RSS and its growth over the gradients.
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/sim/simulator.hpp"
#include "navtune/tuning/parameters.hpp"
#include "navtune/tuning/replay_objective.hpp"

#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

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
  // No bound: the whole tape, as before checkpointing (BM_SurveyCheckpointing compares).
  const tuning::ReplayObjective objective(config, stream, *log.truth, tuning::ObjectiveOptions{},
                                          tuning::GradientOptions{0});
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

// One checkpointing variant's figures, as a forked child measured them.
struct GradientRun {
  double seconds_per_hour = 0.0;  // the second gradient's time per mission-hour
  double tape_bytes = 0.0;        // peak of the tape
  double segments = 0.0;
  double rss_before_bytes = 0.0;  // VmRSS with the log and objective built, before any gradient
  double peak_rss_bytes = 0.0;    // VmHWM after the gradients
};

// A field of /proc/self/status in bytes (VmRSS, VmHWM).
double status_bytes(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1)) * 1024.0;  // kB
  }
  return 0.0;
}

// The survey scenario, its survey's duration set to `hours` (a copy of the file beside the others).
sim::ScenarioSpec survey(double hours) {
  const std::filesystem::path root(NAVTUNE_SOURCE_DIR);
  std::ifstream in(root / "configs/scenarios/litter-survey-1h.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "duration: 3600";
  yaml.replace(yaml.find(from), from.size(), "duration: " + std::to_string(static_cast<int>(hours * 3600.0)));
  const std::filesystem::path copy =
      std::filesystem::temp_directory_path() / ("navtune-bench-survey-" + std::to_string(getpid()) + ".yaml");
  std::ofstream(copy) << yaml;
  const sim::ScenarioSpec spec = config::load_scenario(copy);
  std::filesystem::remove(copy);
  return spec;
}

GradientRun measure_gradient(double hours, std::size_t tape_bytes) {
  const std::filesystem::path root(NAVTUNE_SOURCE_DIR);
  const log::MeasurementLog log = sim::simulate(survey(hours), 1);
  const filter::FilterConfig config = config::load_filter(root / "configs/filters/paper-imu-dvl-usbl.yaml");
  const filter::MeasurementStream stream = filter::prepare_measurements(config, log.sensors, log.manifest.transforms);
  const tuning::ReplayObjective objective(config, stream, *log.truth, tuning::ObjectiveOptions{},
                                          tuning::GradientOptions{tape_bytes});
  const tuning::FilterParameters parameters = tuning::parameters_of(config, stream);
  tuning::FilterParameters gradient;
  GradientRun run;
  run.rss_before_bytes = status_bytes("VmRSS");
  objective.value_and_gradient(parameters, gradient);
  const auto t0 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(objective.value_and_gradient(parameters, gradient));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.seconds_per_hour = seconds / (log.manifest.duration / 3600.0);
  run.tape_bytes = static_cast<double>(objective.gradient_memory().peak_tape_bytes);
  run.segments = static_cast<double>(objective.gradient_memory().segments);
  run.peak_rss_bytes = status_bytes("VmHWM");
  return run;
}

// measure_gradient in a forked child, its figures sent back through a pipe.
GradientRun in_child(double hours, std::size_t tape_bytes) {
  int fds[2];
  if (pipe(fds) != 0) std::abort();
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    const GradientRun run = measure_gradient(hours, tape_bytes);
    const bool sent = write(fds[1], &run, sizeof run) == static_cast<ssize_t>(sizeof run);
    _exit(sent ? 0 : 1);
  }
  close(fds[1]);
  GradientRun run;
  const bool got = read(fds[0], &run, sizeof run) == static_cast<ssize_t>(sizeof run);
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) std::abort();
  return run;
}

void BM_SurveyCheckpointing(benchmark::State& state) {
  constexpr std::size_t kBound = 200 * tuning::kMegabyte;
  GradientRun whole, bounded, long_mission;
  for (auto _ : state) {
    whole = in_child(1.0, 0);
    bounded = in_child(1.0, kBound);
    long_mission = in_child(3.0, kBound);
  }
  const auto mb = [](double bytes) { return bytes / 1e6; };
  state.counters["1h_whole_gradient_s"] = whole.seconds_per_hour;
  state.counters["1h_whole_tape_MB"] = mb(whole.tape_bytes);
  state.counters["1h_whole_peak_rss_MB"] = mb(whole.peak_rss_bytes);
  state.counters["1h_whole_rss_growth_MB"] = mb(whole.peak_rss_bytes - whole.rss_before_bytes);
  state.counters["1h_200MB_time_ratio"] = bounded.seconds_per_hour / whole.seconds_per_hour;
  state.counters["1h_200MB_tape_MB"] = mb(bounded.tape_bytes);
  state.counters["1h_200MB_segments"] = bounded.segments;
  state.counters["1h_200MB_peak_rss_MB"] = mb(bounded.peak_rss_bytes);
  state.counters["1h_200MB_rss_growth_MB"] = mb(bounded.peak_rss_bytes - bounded.rss_before_bytes);
  state.counters["3h_200MB_time_per_hour_ratio"] = long_mission.seconds_per_hour / whole.seconds_per_hour;
  state.counters["3h_200MB_tape_MB"] = mb(long_mission.tape_bytes);
  state.counters["3h_200MB_segments"] = long_mission.segments;
  state.counters["3h_200MB_peak_rss_MB"] = mb(long_mission.peak_rss_bytes);
  state.counters["3h_200MB_rss_growth_MB"] = mb(long_mission.peak_rss_bytes - long_mission.rss_before_bytes);
}

BENCHMARK(BM_Value)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValueAndGradient)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GradientRatio)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurveyHour)->Iterations(2)->Unit(benchmark::kSecond);
BENCHMARK(BM_SurveyCheckpointing)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
