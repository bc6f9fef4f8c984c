#include "navtune/config/tuned_writer.hpp"

#include "navtune/core/number_text.hpp"
#include "navtune/core/version.hpp"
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

// The optimizer block's outcome lines after its name.
std::string optimizer_outcome(const std::string& status, bool success, const tuning::SearchRecord& search,
                              int iterations, int evaluations) {
  std::string o = "  status: " + log::yaml_quoted(status) + "\n  success: " + (success ? "true" : "false") +
                  "\n  converged: " + (search.converged ? "true" : "false") + "\n";
  if (search.converged) o += "  criterion: " + log::yaml_quoted(search.criterion) + "\n";
  if (!search.largest_elasticity_parameter.empty())
    o += "  largest_elasticity:  # |d log J / d log theta| of a parameter free to move, at the tuned point\n"
         "    {parameter: " +
         log::yaml_quoted(search.largest_elasticity_parameter) + ", value: " + shortest(search.largest_elasticity) +
         "}\n";
  if (!search.at_bounds.empty()) {
    o += "  at_bounds:  # held there by a gradient pointing out of the box: the bound or the model limits the fit\n";
    for (const auto& b : search.at_bounds)
      o += "    " + log::yaml_quoted(b.name) + ": {bound: " + (b.upper ? "upper" : "lower") +
           ", elasticity: " + shortest(b.elasticity) + "}\n";
  }
  return o + "  iterations: " + std::to_string(iterations) + "\n  evaluations: " + std::to_string(evaluations) + "\n";
}

// Every start and the screening (both formats).
std::string search_yaml(const tuning::SearchRecord& s) {
  std::string o = "starts:  # every start in order; the chosen one's optimum is the tuned filter\n  chosen: " +
                  std::to_string(s.chosen_start) + "\n  runs:\n";
  for (const auto& r : s.starts)
    o += "    - {origin: " + r.origin + ", value: " + shortest(r.value) +
         ", converged: " + (r.converged ? "true" : "false") +
         (r.converged ? ", criterion: " + log::yaml_quoted(r.criterion) : std::string()) +
         ", iterations: " + std::to_string(r.iterations) + ", evaluations: " + std::to_string(r.evaluations) +
         ", status: " + log::yaml_quoted(r.status) + "}\n";
  if (!(s.elasticity_below > 0.0)) return o + "screening: off\n";
  o += "screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;\n"
       "           # flat: both below the threshold (the training data barely constrain it)\n";
  o += "  elasticity_below: " + shortest(s.elasticity_below) + "\n";
  if (!s.screening_note.empty()) o += "  note: " + log::yaml_quoted(s.screening_note) + "\n";
  if (s.screening.empty()) return o;
  o += "  parameters:\n";
  for (const auto& p : s.screening)
    o += "    " + log::yaml_quoted(p.name) + ": {at_start: " + shortest(p.at_start) +
         ", at_first_optimum: " + shortest(p.at_first_optimum) + ", flat: " + (p.flat ? "true" : "false") + "}\n";
  return o;
}

std::string verdict(eval::Verdict v) { return eval::verdict_name(v); }

std::string band(const eval::Band& b) { return "[" + shortest(b.lower) + ", " + shortest(b.upper) + "]"; }

}  // namespace

std::string consistency_yaml(const eval::Consistency& c, const std::string& what) {
  std::string o = "consistency:  # " + what + " (docs/consistency.md)\n";
  o += "  verdict: " + verdict(c.verdict) + "\n  runs: " + std::to_string(c.runs) +
       "\n  lags: " + std::to_string(c.lags) + "\n  innovations: " + (c.innovations ? "true" : "false") +
       "\n  inputs:\n";
  for (const eval::InputResult& in : c.inputs) {
    const eval::NisResult& n = in.nis;
    o += "    " + log::yaml_quoted(in.name) + ":\n      verdict: " + verdict(in.verdict) +
         "\n      nis: {mean: " + shortest(n.mean) + ", dof_sum: " + std::to_string(n.dof_sum) +
         ", updates: " + std::to_string(n.updates) + ", rejected: " + std::to_string(n.rejected) +
         ", band: " + band(n.band) + ", verdict: " + verdict(n.verdict) + "}\n";
    if (in.components.empty()) continue;
    o += "      components:\n";
    for (const eval::ComponentResult& x : in.components)
      o += "        " + log::yaml_quoted(x.component) + ": {samples: " + std::to_string(x.samples) +
           ", skipped: " + std::to_string(x.skipped) + ", mean_sigma: " + shortest(x.mean_sigma) +
           ", mean_limit: " + shortest(x.mean_limit) + ", mean: " + verdict(x.mean) + ", rho: " + numbers(x.rho) +
           ", rho_limit: " + numbers(x.rho_limit) + ", ljung_box: " + shortest(x.ljung_box) +
           ", ljung_box_limit: " + shortest(x.ljung_box_limit) + ", whiteness: " + verdict(x.whiteness) + "}\n";
  }
  if (!c.nees_horizontal && !c.nees_pose) return o;
  o += "  nees:\n";
  for (const auto* e : {&c.nees_horizontal, &c.nees_pose}) {
    if (!*e) continue;
    const eval::NeesResult& n = **e;
    o += "    " + n.block + ": {dof: " + std::to_string(n.dof) + ", runs: " + std::to_string(n.runs) +
         ", times: " + std::to_string(n.times) + ", band: " + band(n.band) + ", inside: " + shortest(n.inside) +
         ", below: " + shortest(n.below) + ", above: " + shortest(n.above) + ", verdict: " + verdict(n.verdict) + "}\n";
  }
  return o;
}

namespace {

// objective.subject_to: each measure's band and its training value at the tuned point.
std::string subject_to_yaml(const std::vector<tuning::TunedRecord::Constraint>& constraints, const std::string& what) {
  if (constraints.empty()) return "";
  std::string o = "subject_to:  # " + what + ", held in its band\n";
  for (const auto& c : constraints)
    o += "  " + log::yaml_quoted(c.measure) + ": {band: " + band(c.band) + ", training: " + shortest(c.training) +
         ", satisfied: " + (c.satisfied ? "true" : "false") + "}\n";
  return o;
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
  o += "optimizer:\n  name: " + log::yaml_scalar(r.optimizer) + "\n" +
       optimizer_outcome(r.status, r.success, r.search, r.iterations, r.evaluations);
  o += search_yaml(r.search);
  o += "objective:\n  training_before: " + shortest(r.training_before) +
       "\n  training_after: " + shortest(r.training_after) + "\n";
  o += subject_to_yaml(r.constraints, "the mean NEES per dof over the training seeds at the tuned point");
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
  if (r.consistency)
    o += consistency_yaml(*r.consistency, "the tuned filter on the validation seeds, pooled over them");
  o += "values:\n";
  for (const auto& [k, v] : r.values) o += "  " + log::yaml_quoted(k) + ": " + shortest(v) + "\n";
  return o;
}

namespace {

std::string window_yaml(const tuning::WindowScore& w, const std::string& indent) {
  std::string o =
      indent + "nll: " + shortest(w.nll) + "\n" + indent + "corrections: " + std::to_string(w.corrections) + "\n";
  if (w.reference_samples > 0)
    o += indent + "reference: {samples: " + std::to_string(w.reference_samples) +
         ", horizontal_rms: " + shortest(w.horizontal_rms) +
         ", final_horizontal_error: " + shortest(w.final_horizontal_error) + "}\n";
  o += indent + "nis:\n";
  for (const auto& p : w.parts)
    o += indent + "  " + log::yaml_quoted(p.name) + ": {mean: " + shortest(p.nis_mean) +
         ", dof: " + shortest(p.nis_dof) + ", updates: " + std::to_string(p.updates) +
         ", rejected: " + shortest(p.rejected_fraction) + "}\n";
  return o;
}

}  // namespace

std::string recording_held_out_yaml(const std::vector<tuning::WindowScore>& before,
                                    const std::vector<tuning::WindowScore>& after) {
  std::string o = "held_out:\n";
  for (std::size_t i = 0; i < before.size() && i < after.size(); ++i) {
    o += "  - recording: " + log::yaml_quoted(before[i].label) + "\n";
    o += "    window: [" + shortest(before[i].from) + ", " + shortest(before[i].to) + "]\n";
    o += "    configured:\n" + window_yaml(before[i], "      ");
    o += "    tuned:\n" + window_yaml(after[i], "      ");
  }
  return o;
}

std::string recording_tuned_to_yaml(const tuning::StudySpec& spec, const tuning::RecordingStudyResult& r,
                                    const std::string& study_path, const std::string& filter_file) {
  const tuning::RecordingData& d = *spec.recordings;
  std::string o = "# A filter tuned on recordings by navtune tune; filter.yaml holds the configuration itself.\n";
  o += "format: navtune-tuned-recording/1\n";
  o += "name: " + log::yaml_quoted(r.name) + "\n";
  o += "navtune_version: " + log::yaml_scalar(std::string(kVersion)) + "\n";
  o += "input_hash: " + log::yaml_quoted(r.input_hash) + "\n";
  o += "study: " + log::yaml_quoted(study_path) + "\n";
  o += "filter: " + log::yaml_quoted(filter_file) + "\n";
  o += "recordings:\n  mapping: " + log::yaml_quoted(d.mapping) + "\n  train: [";
  for (std::size_t i = 0; i < d.train.size(); ++i) o += (i ? ", " : "") + log::yaml_quoted(d.train[i].name);
  o += "]\n";
  if (!d.validate.empty()) {
    o += "  validate: [";
    for (std::size_t i = 0; i < d.validate.size(); ++i) o += (i ? ", " : "") + log::yaml_quoted(d.validate[i].name);
    o += "]\n";
  }
  if (d.train_until > 0.0) o += "  split: {train_until: " + shortest(d.train_until) + "}\n";
  if (!d.reference.empty()) o += "  reference: {sensor: " + log::yaml_quoted(d.reference) + "}\n";
  o += "  topics:\n";
  for (const auto& [sensor, topic] : d.topics)
    o += "    " + log::yaml_quoted(sensor) + ": " + log::yaml_quoted(topic) + "\n";
  const tuning::SearchRecord search = tuning::make_search_record(r.search, spec.screening, r.parameters);
  o += "optimizer:\n  name: " + log::yaml_scalar(spec.optimizer.optimizer) + "\n" +
       optimizer_outcome(r.optimizer.status, r.optimizer.success, search, r.optimizer.iterations,
                         r.optimizer.evaluations);
  o += search_yaml(search);
  o += std::string("objective:\n  kind: ") + (d.reference.empty() ? "innovation_nll" : "reference_mse") +
       "\n  training_before: " + shortest(r.training_before) + "\n  training_after: " + shortest(r.training_after) +
       "\n";
  std::vector<tuning::TunedRecord::Constraint> constraints;
  for (const tuning::ConsistencyConstraint& k : r.constraints)
    constraints.push_back({tuning::measure_name(k.measure), k.band, k.training, k.satisfied()});
  o += subject_to_yaml(constraints, "each input's NIS per dof over the training recordings at the tuned point");
  o += recording_held_out_yaml(r.before, r.after);
  if (!r.checks_overridden.empty()) {
    o += "preflight:  # failed pre-flight checks, tuned past with --ignore-check\n  overridden:\n";
    for (const auto& c : r.checks_overridden) o += "    - " + log::yaml_quoted(c) + "\n";
  }
  o += consistency_yaml(r.consistency,
                        "the tuned filter on the held-out data, pooled; innovation tests only (no truth)");
  o += "values:\n";
  const std::vector<double> flat = tuning::to_vector(r.tuned);
  for (const auto& p : r.parameters) o += "  " + log::yaml_quoted(p.name) + ": " + shortest(p.value_in(flat)) + "\n";
  return o;
}

}  // namespace navtune::config
