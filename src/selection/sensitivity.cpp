#include "navtune/selection/sensitivity.hpp"

#include "navtune/core/error.hpp"
#include "navtune/eval/experiment.hpp"
#include "navtune/sim/survey.hpp"
#include "navtune/tuning/tuner.hpp"

#include <algorithm>

namespace navtune::selection {

namespace fs = std::filesystem;

namespace {

// The dearest answer over the cells; infinity while a cell has none.
double dearest_answer(const SensitivityResult& r) {
  double worst = 0.0;
  for (const SensitivityCell& c : r.cells) {
    if (c.point < 0) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, r.points[static_cast<std::size_t>(c.point)].total_cost);
  }
  return worst;
}

// The pooled accuracy of a tuned candidate on the validation seeds, the survey flown for `duration`.
eval::HorizontalAccuracy validate_at(const SelectionSpec& spec, const tuning::StudySpec& study,
                                     const tuning::TuneResult& candidate, double duration, unsigned threads) {
  const std::optional<double> own =
      spec.scenario.mission.survey ? spec.scenario.mission.survey->duration : std::nullopt;
  if (own && *own == duration) return candidate.validation_after.horizontal;
  sim::ScenarioSpec scenario = study.scenario;
  scenario.mission = sim::with_survey_duration(scenario.mission, duration);
  if (candidate.period > 0.0) scenario.resurfacing.period = candidate.period;
  eval::ExperimentSpec e;
  e.name = "sensitivity";
  e.seeds = spec.validation_seeds;
  e.runs.push_back({"tuned", "", scenario, candidate.tuned_filter});
  return eval::run_experiment(e, threads).runs.front().horizontal;
}

// Every cell whose bound the point meets, and that has no cheaper answer yet, takes it.
void offer(SensitivityResult& r, std::size_t point) {
  const SensitivityPoint& p = r.points[point];
  for (SensitivityCell& c : r.cells) {
    if (c.duration != p.duration || !(p.value <= c.target)) continue;
    if (c.point >= 0) {
      const SensitivityPoint& q = r.points[static_cast<std::size_t>(c.point)];
      const bool better =
          p.total_cost < q.total_cost || (p.total_cost == q.total_cost && p.suite == q.suite && p.period > q.period);
      if (!better) continue;
    }
    c.point = static_cast<int>(point);
  }
}

// Every cell's cheapest unconverged point that misses its bound below the answer's cost: a "no"
// that a tuning limit, not the sensors, may have given.
void mark_unproven(SensitivityResult& r) {
  for (SensitivityCell& c : r.cells) {
    const double answer =
        c.point < 0 ? std::numeric_limits<double>::infinity() : r.points[static_cast<std::size_t>(c.point)].total_cost;
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const SensitivityPoint& p = r.points[i];
      if (p.converged || p.duration != c.duration || p.value <= c.target || !(p.total_cost < answer)) continue;
      if (c.unproven_by < 0 || p.total_cost < r.points[static_cast<std::size_t>(c.unproven_by)].total_cost)
        c.unproven_by = static_cast<int>(i);
    }
  }
}

}  // namespace

SensitivityResult run_sensitivity(const SelectionSpec& spec, const SearchOptions& options,
                                  const SelectionResult& selection,
                                  const std::function<void(const SensitivityProgress&)>& progress) {
  if (!spec.sensitivity) throw InvalidArgument("selection " + spec.file.string() + " has no sensitivity block");
  if (!spec.target.metric) throw InvalidArgument("a sensitivity table needs a metric target");
  const SensitivitySpec& sens = *spec.sensitivity;
  SensitivityResult r;
  r.metric = spec.target.metric->metric;
  r.max_cost = sens.max_cost.value_or(spec.budget.value_or(std::numeric_limits<double>::infinity()));
  r.durations = sens.durations;
  r.targets = sens.targets;
  for (double d : sens.durations)
    for (double t : sens.targets) r.cells.push_back({d, t, -1, -1});

  for (std::size_t i = 0; i < selection.suites.size(); ++i) {
    const SuiteOutcome& o = selection.suites[i];
    if (o.status == SuiteStatus::OverBudget) continue;
    if (o.cost_lower_bound > r.max_cost) {
      r.stopped_at = static_cast<int>(i);
      r.stop_reason = "max_cost";
      break;
    }
    if (o.cost_lower_bound > dearest_answer(r)) {
      r.stopped_at = static_cast<int>(i);
      r.stop_reason = "bound";
      break;
    }
    const bool tuned_before = is_tuned(o.status);
    const tuning::StudySpec study = suite_study(spec, o.suite);
    tuning::RunOptions run;
    run.out = options.out / (tuned_before ? fs::path(o.directory) : fs::path("sensitivity") / o.directory);
    run.resume = true;  // retraces a tuned suite's log at no cost; continues an interrupted one
    run.threads = options.threads;
    run.progress = options.tuning_progress;
    fs::create_directories(run.out);
    if (progress) progress({o.suite.id, 0.0, static_cast<int>(r.considered.size())});
    const tuning::StudyResult tuned = tuning::run_study(study, run);
    r.considered.push_back(static_cast<int>(i));
    if (!tuned_before) {
      ++r.tuned_here;
      // Its tuned files beside its log, at the candidate the search would report (a cell's
      // answer may be it).
      if (options.write_suite) {
        tuning::StudyResult shown = tuned;
        bool feasible = false;
        shown.chosen = reported_candidate(tuned, study.period, feasible);
        options.write_suite(o.suite, study, shown, run.out, run.out);
      }
    }
    for (const tuning::TuneResult& c : tuned.candidates) {
      const double cost = o.suite.hardware_cost + operations_cost(spec, o.suite, c.period);
      for (double d : sens.durations) {
        if (progress) progress({o.suite.id, d, static_cast<int>(r.considered.size())});
        SensitivityPoint p;
        p.suite = static_cast<int>(i);
        p.period = c.period;
        p.total_cost = cost;
        p.duration = d;
        p.converged = c.optimizer.converged;
        p.accuracy = validate_at(spec, study, c, d, options.threads);
        p.value = eval::metric_value(p.accuracy, r.metric);
        r.points.push_back(p);
        offer(r, r.points.size() - 1);
      }
    }
  }
  mark_unproven(r);
  return r;
}

}  // namespace navtune::selection
