#include "navtune/config/tuned_writer.hpp"

#include "navtune/core/number_text.hpp"
#include "navtune/eval/metrics.hpp"
#include "navtune/log/yaml_text.hpp"

namespace navtune::config {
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

std::string tuned_to_yaml(const tuning::TunedRecord& r) {
  std::string o = "# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.\n";
  o += "format: navtune-tuned/1\n";
  o += "name: " + log::yaml_quoted(r.name) + "\n";
  o += "navtune_version: " + log::yaml_scalar(r.navtune_version) + "\n";
  o += "input_hash: " + log::yaml_quoted(r.input_hash) + "\n";
  o += "study: " + log::yaml_quoted(r.study) + "\n";
  if (!r.scenario.empty()) o += "scenario: " + log::yaml_quoted(r.scenario) + "\n";
  o += "filter: " + log::yaml_quoted(r.filter_file) + "\n";
  o += "period: " + (r.period > 0 ? shortest(r.period) : std::string("none")) + "\n";
  o += "seeds:\n  training: " + seeds(r.training_seeds) + "\n  validation: " + seeds(r.validation_seeds) + "\n";
  o += "optimizer:\n  name: " + log::yaml_scalar(r.optimizer) + "\n  status: " + log::yaml_quoted(r.status) +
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
    o += "period_search:\n  method: " + log::yaml_scalar(r.period_method) +
         "\n  target_horizontal_mse: " + shortest(r.target_horizontal_mse) + "\n  candidates:\n";
    for (const auto& c : r.candidates)
      o += "    - {period: " + shortest(c.period) + ", horizontal_upper: " + shortest(c.horizontal_upper) +
           ", feasible: " + (c.feasible ? "true" : "false") + "}\n";
  }
  o += "values:\n";
  for (const auto& [k, v] : r.values) o += "  " + log::yaml_quoted(k) + ": " + shortest(v) + "\n";
  return o;
}

}  // namespace navtune::config
