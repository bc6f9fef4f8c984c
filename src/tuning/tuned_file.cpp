#include "navtune/tuning/tuned_file.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/core/version.hpp"
#include "navtune/eval/metrics.hpp"

#include <limits>

namespace navtune::tuning {
SearchRecord make_search_record(const SearchOutcome& outcome, const Screening& screening,
                                const std::vector<FreeParameter>& parameters) {
  SearchRecord r;
  const optim::Result& best = outcome.best().result;
  r.converged = best.converged;
  r.criterion = best.criterion;
  const optim::Stationarity& st = best.stationarity;
  const auto name = [&](std::size_t i) { return i < parameters.size() ? parameters[i].name : std::to_string(i); };
  if (st.largest_index >= 0) {
    r.largest_elasticity = st.largest;
    r.largest_elasticity_parameter = name(static_cast<std::size_t>(st.largest_index));
  }
  for (std::size_t i = 0; i < st.bound.size(); ++i)
    if (st.bound[i] != 0) r.at_bounds.push_back({name(i), st.bound[i] > 0, st.elasticities[i]});
  r.elasticity_below = screening.elasticity_below;
  r.screening_note = outcome.screening_note;
  r.screening = outcome.screening;
  for (const auto& s : outcome.starts)
    r.starts.push_back({s.origin, s.result.status, s.result.converged, s.result.criterion, s.result.iterations,
                        s.result.evaluations, s.result.value});
  r.chosen_start = static_cast<int>(outcome.chosen);
  return r;
}

TunedRecord make_record(const StudySpec& spec, const StudyResult& result, const std::string& study_path,
                        const std::string& filter_file) {
  if (result.chosen < 0) throw InvalidArgument(spec.name + ": no candidate period met the target; nothing to record");
  const TuneResult& c = result.candidates[static_cast<std::size_t>(result.chosen)];
  TunedRecord r;
  r.name = spec.name;
  r.navtune_version = kVersion;
  r.input_hash = result.input_hash;
  r.study = study_path;
  r.filter_file = filter_file;
  r.period = c.period;
  r.training_seeds = spec.training_seeds;
  r.validation_seeds = spec.validation_seeds;
  r.optimizer = spec.optimizer.optimizer;
  r.status = c.optimizer.status;
  r.success = c.optimizer.success;
  r.iterations = c.optimizer.iterations;
  r.evaluations = c.optimizer.evaluations;
  r.search = make_search_record(c.search, spec.screening, result.parameters);
  r.training_before = c.training_before;
  r.training_after = c.training_after;
  for (const ConsistencyConstraint& k : c.constraints)
    r.constraints.push_back({measure_name(k.measure), k.band, k.training, k.satisfied()});
  for (int k = 0; k < 6; ++k) {
    r.validation_configured[k] = c.validation_before.mse[k].mean;
    r.validation_tuned[k] = c.validation_after.mse[k].mean;
    r.validation_tuned_ci[k] = c.validation_after.mse[k].half_width;
  }
  for (const eval::Metrics& m : c.validation_after.per_seed)
    for (int k = 0; k < 2; ++k) r.validation_tuned_per_seed[k].push_back(m.mse[k]);
  r.consistency = c.validation_after.consistency;
  r.scenario = spec.scenario.name + (spec.scenario.preset.empty() ? "" : " (" + spec.scenario.preset + ")");
  const std::vector<double> flat = to_vector(c.tuned);
  for (const FreeParameter& p : result.parameters) r.values[p.name] = p.value_in(flat);
  if (result.period_searched) {
    r.period_method = result.period_method;
    r.target_horizontal_mse = result.target_horizontal_mse;
    for (const auto& k : result.candidates) r.candidates.push_back({k.period, k.horizontal_upper, k.feasible});
  }
  return r;
}

}  // namespace navtune::tuning
