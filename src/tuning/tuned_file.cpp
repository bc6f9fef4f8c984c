#include "navtune/tuning/tuned_file.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/core/version.hpp"
#include "navtune/eval/metrics.hpp"

#include <limits>

namespace navtune::tuning {
namespace {

std::string seeds(const std::vector<std::uint64_t>& s) {
  bool contiguous = !s.empty();
  for (std::size_t i = 1; contiguous && i < s.size(); ++i) contiguous = s[i] == s[i - 1] + 1;
  if (contiguous && s.size() > 2)
    return "{first: " + std::to_string(s.front()) + ", count: " + std::to_string(s.size()) + "}";
  std::string out = "[";
  for (std::size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + "]";
}

std::string axes(const std::array<double, 6>& v) {
  std::string out = "{";
  for (int k = 0; k < 6; ++k) out += std::string(k ? ", " : "") + eval::kPoseAxes[k] + ": " + shortest(v[k]);
  return out + "}";
}

std::string numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + shortest(v[i]);
  return out + "]";
}

}  // namespace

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
  r.training_before = c.training_before;
  r.training_after = c.training_after;
  for (int k = 0; k < 6; ++k) {
    r.validation_configured[k] = c.validation_before.mse[k].mean;
    r.validation_tuned[k] = c.validation_after.mse[k].mean;
    r.validation_tuned_ci[k] = c.validation_after.mse[k].half_width;
  }
  for (const eval::Metrics& m : c.validation_after.per_seed)
    for (int k = 0; k < 2; ++k) r.validation_tuned_per_seed[k].push_back(m.mse[k]);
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

std::string to_yaml(const TunedRecord& r) {
  std::string o = "# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.\n";
  o += "format: navtune-tuned/1\n";
  o += "name: " + double_quoted(r.name) + "\n";
  o += "navtune_version: " + r.navtune_version + "\n";
  o += "input_hash: \"" + r.input_hash + "\"\n";
  o += "study: " + double_quoted(r.study) + "\n";
  if (!r.scenario.empty()) o += "scenario: " + double_quoted(r.scenario) + "\n";
  o += "filter: " + double_quoted(r.filter_file) + "\n";
  o += "period: " + (r.period > 0 ? shortest(r.period) : std::string("none")) + "\n";
  o += "seeds:\n  training: " + seeds(r.training_seeds) + "\n  validation: " + seeds(r.validation_seeds) + "\n";
  o += "optimizer:\n  name: " + r.optimizer + "\n  status: " + double_quoted(r.status) +
       "\n  success: " + (r.success ? "true" : "false") + "\n  iterations: " + std::to_string(r.iterations) +
       "\n  evaluations: " + std::to_string(r.evaluations) + "\n";
  o += "objective:\n  training_before: " + shortest(r.training_before) +
       "\n  training_after: " + shortest(r.training_after) + "\n";
  o += "validation_mse:\n  configured: " + axes(r.validation_configured) + "\n  tuned: " + axes(r.validation_tuned) +
       "\n  tuned_ci95: " + axes(r.validation_tuned_ci) + "\n";
  if (!r.validation_tuned_per_seed[0].empty())
    o += "validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order\n  x: " +
         numbers(r.validation_tuned_per_seed[0]) + "\n  y: " + numbers(r.validation_tuned_per_seed[1]) + "\n";
  if (!r.period_method.empty()) {
    o += "period_search:\n  method: " + r.period_method +
         "\n  target_horizontal_mse: " + shortest(r.target_horizontal_mse) + "\n  candidates:\n";
    for (const auto& c : r.candidates)
      o += "    - {period: " + shortest(c.period) + ", horizontal_upper: " + shortest(c.horizontal_upper) +
           ", feasible: " + (c.feasible ? "true" : "false") + "}\n";
  }
  o += "values:\n";
  for (const auto& [k, v] : r.values) o += "  " + double_quoted(k) + ": " + shortest(v) + "\n";
  return o;
}

}  // namespace navtune::tuning
