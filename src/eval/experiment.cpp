#include "navtune/eval/experiment.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/parallel.hpp"
#include "navtune/eval/run_filter.hpp"
#include "navtune/sim/simulator.hpp"

#include <mutex>

namespace navtune::eval {

MeanCi horizontal_mse(const RunSummary& s) {
  std::vector<double> h;
  h.reserve(s.per_seed.size());
  for (const auto& m : s.per_seed) h.push_back(m.mse[0] + m.mse[1]);
  return mean_ci95(h);
}

RunSummary summarise(std::string label, std::string group, std::vector<Metrics> per_seed) {
  RunSummary s;
  s.label = std::move(label);
  s.group = std::move(group);
  s.per_seed = std::move(per_seed);
  for (int k = 0; k < 6; ++k) {
    std::vector<double> v;
    for (const auto& m : s.per_seed) v.push_back(m.mse[k]);
    s.mse[k] = mean_ci95(v);
  }
  std::vector<double> fpe, nees;
  for (const auto& m : s.per_seed) {
    fpe.push_back(m.final_position_error);
    nees.push_back(m.nees_mean);
  }
  s.final_position_error = mean_ci95(fpe);
  std::vector<const std::vector<double>*> runs;
  for (const auto& m : s.per_seed) runs.push_back(&m.horizontal_errors);
  if (!s.per_seed.empty()) s.horizontal = pooled_horizontal_accuracy(runs);
  s.nees = mean_ci95(nees);
  std::vector<const Metrics*> seeds;
  for (const auto& m : s.per_seed) seeds.push_back(&m);
  s.consistency = consistency(seeds);
  return s;
}

ExperimentResult run_experiment(const ExperimentSpec& spec, unsigned threads, const Progress& progress) {
  const std::size_t seeds = spec.seeds.size(), total = spec.runs.size() * seeds;
  std::vector<Metrics> results(total);
  std::mutex mutex;
  std::size_t done = 0;
  parallel_for(total, threads, [&](std::size_t job) {
    const ExperimentRun& run = spec.runs[job / seeds];
    const log::MeasurementLog log = sim::simulate(run.scenario, spec.seeds[job % seeds]);
    FilterRun fr;
    try {
      fr = run_filter(run.filter, log);
    } catch (const filter::FilterDivergence& e) {
      throw filter::FilterDivergence(run.label + ", seed " + std::to_string(spec.seeds[job % seeds]) + ": " + e.what());
    }
    if (!fr.metrics) throw InvalidArgument(run.label + ": the filter produced no estimate");
    results[job] = std::move(*fr.metrics);
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (progress) progress(done, total);
  });

  ExperimentResult out;
  out.name = spec.name;
  out.seeds = spec.seeds;
  for (std::size_t r = 0; r < spec.runs.size(); ++r) {
    std::vector<Metrics> per_seed(results.begin() + static_cast<std::ptrdiff_t>(r * seeds),
                                  results.begin() + static_cast<std::ptrdiff_t>((r + 1) * seeds));
    out.runs.push_back(summarise(spec.runs[r].label, spec.runs[r].group, std::move(per_seed)));
  }
  return out;
}

}  // namespace navtune::eval
