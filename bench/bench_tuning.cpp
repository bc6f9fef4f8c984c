// A whole tuning study's cost: tuning/studies/paper-imu-usbl-surface-10s.yaml (IMU+USBL with a
// surface fix every 10 s) with 16 training seeds in place of its 4, tuned from the paper's filter
// (a cold start, as a new user's study starts), run as `navtune tune` runs it (simulation of the
// training seeds, every start to a first-order criterion with the plateau escape, validation on
// the 200 held-out seeds), in one process with the machine's threads. Figures, not a timed test.
//   BM_Study16Seeds/<starts>: the study's own settings with starts.count = <starts> (1, the
//   configured start alone, is the committed study's; 3 adds two perturbed starts). Counters:
//   evaluations (objective calls), iterations (Ipopt's, summed over the starts), converged (1
//   when the chosen start converged by a first-order criterion), escapes (plateau escapes of the
//   chosen start), training (the objective at the optimum), validation_x and validation_y (the
//   tuned filter's mean MSE on the validation seeds, m^2), seconds (wall), tuning_s (to the last
//   objective call: the training seeds' simulation and every start) and validation_s (the rest:
//   2 x 200 seeds).
//   BM_EvaluationRate/<filter>: the IMU+DVL study tuned by Ipopt for its first 40 objective
//   evaluations (every one with its exact gradient), EKF (0, tuning/studies/paper-imu-dvl.yaml) and
//   UKF (1, paper-imu-dvl-ukf.yaml: the same filter in ukf_localization_node, alpha free), 4
//   training seeds and 2 validation seeds, one thread: counter evaluations_per_s (objective and
//   gradient over the 4 seeds, per second of tuning), side by side in one run.
#include "navtune/config/study_loader.hpp"
#include "navtune/tuning/tuner.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

namespace {

using namespace navtune;

void BM_Study16Seeds(benchmark::State& state) {
  const std::filesystem::path root(NAVTUNE_SOURCE_DIR);
  tuning::StudySpec study = config::load_study(root / "tuning/studies/paper-imu-usbl-surface-10s.yaml");
  study.training_seeds.clear();
  for (std::uint64_t s = 101; s < 101 + 16; ++s) study.training_seeds.push_back(s);
  study.starts.count = static_cast<int>(state.range(0));
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "navtune-bench-tuning";
  for (auto _ : state) {
    std::filesystem::remove_all(out);
    tuning::RunOptions options;
    options.out = out;
    const auto started = std::chrono::steady_clock::now();
    auto last_evaluation = started;  // the tuning ends at the last objective call, validation follows
    options.progress = [&](const tuning::ProgressReport&) { last_evaluation = std::chrono::steady_clock::now(); };
    const tuning::StudyResult r = tuning::run_study(study, options);
    const auto ended = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(ended - started).count();
    state.counters["tuning_s"] = std::chrono::duration<double>(last_evaluation - started).count();
    state.counters["validation_s"] = std::chrono::duration<double>(ended - last_evaluation).count();
    const tuning::TuneResult& c = r.candidates.front();
    state.counters["evaluations"] = static_cast<double>(c.history.size());
    state.counters["iterations"] = c.optimizer.iterations;
    state.counters["converged"] = c.optimizer.converged ? 1 : 0;
    state.counters["escapes"] = c.search.best().result.plateau_escapes;
    state.counters["validation_x"] = c.validation_after.mse[0].mean;
    state.counters["validation_y"] = c.validation_after.mse[1].mean;
    state.counters["training"] = c.training_after;
    state.counters["seconds"] = seconds;
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_Study16Seeds)->Arg(3)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

void BM_EvaluationRate(benchmark::State& state) {
  const std::filesystem::path root(NAVTUNE_SOURCE_DIR);
  const char* file =
      state.range(0) == 0 ? "tuning/studies/paper-imu-dvl.yaml" : "tuning/studies/paper-imu-dvl-ukf.yaml";
  tuning::StudySpec study = config::load_study(root / file);
  study.optimizer.max_evaluations = 40;
  study.starts.count = 1;
  study.validation_seeds.resize(2);
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "navtune-bench-evaluation-rate";
  for (auto _ : state) {
    std::filesystem::remove_all(out);
    tuning::RunOptions options;
    options.out = out;
    options.threads = 1;
    std::size_t calls = 0;
    std::chrono::steady_clock::time_point first, last;
    options.progress = [&](const tuning::ProgressReport&) {
      last = std::chrono::steady_clock::now();
      if (calls++ == 0) first = last;
    };
    const tuning::StudyResult r = tuning::run_study(study, options);
    const double evaluations = static_cast<double>(r.candidates.front().history.size());
    // From the first objective call's report to the last: the simulation of the seeds excluded.
    state.counters["evaluations"] = evaluations;
    state.counters["evaluations_per_s"] = (evaluations - 1.0) / std::chrono::duration<double>(last - first).count();
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_EvaluationRate)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
