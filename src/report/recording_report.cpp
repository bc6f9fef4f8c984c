#include "navtune/report/recording_report.hpp"

#include "navtune/report/tables.hpp"
#include "navtune/report/tuning_report.hpp"
#include "navtune/tuning/parameters.hpp"

namespace navtune::report {

std::string recording_tuning_report(const tuning::StudySpec& spec, const tuning::RecordingStudyResult& r,
                                    const std::string& study_path) {
  const tuning::RecordingData& d = *spec.recordings;
  const bool reference = !d.reference.empty();
  std::string o = "# " + r.name + "\n\n";
  o += "Tuned on recordings by `navtune tune " + study_path + "` (mapping `" + d.mapping + "`).\n\n";
  o += "- **Training:** ";
  for (std::size_t i = 0; i < d.train.size(); ++i) o += (i ? ", " : "") + std::string("`") + d.train[i].name + "`";
  if (d.train_until > 0.0)
    o += ", its first " + sig(100.0 * d.train_until) + " % of the span (the rest removed before tuning)";
  o += ".\n- **Held out:** ";
  if (d.train_until > 0.0) {
    o += "the rest of that recording (the filter runs the whole recording; only the held-out window is scored).\n";
  } else {
    for (std::size_t i = 0; i < d.validate.size(); ++i)
      o += (i ? ", " : "") + std::string("`") + d.validate[i].name + "`";
    o += d.validate.size() > 1 ? " (whole recordings).\n" : " (the whole recording).\n";
  }
  o += "- **Objective:** ";
  if (reference)
    o += "mean squared horizontal error against `" + d.reference +
         "` (not fused), the estimate interpolated at each reference stamp, after a 2-D rigid alignment "
         "(rotation + translation, least squares) of the reference onto the estimate fitted on the training "
         "window for each filter; held out: that alignment applied unchanged.\n";
  else
    o += "the innovations' negative log-likelihood, mean over accepted corrections of 0.5 (log det S + d^2).\n";
  o += "- **Optimiser:** `" + spec.optimizer.optimizer + "` (" + (r.gradient ? "exact gradient" : "derivative-free") +
       "): " + r.optimizer.status + "; " + std::to_string(r.optimizer.evaluations) +
       " evaluations. Training objective " + sig(r.training_before, 6) + " -> " + sig(r.training_after, 6) + ".\n";
  o += "- **Free:** Q's diagonal (R is each message's covariance, as robot_localization takes it, so it is not "
       "tuned: a tuned R could not be written to robot_localization's parameter file).\n";
  if (!r.checks_overridden.empty()) {
    o += "- **Pre-flight checks overridden** (`--ignore-check`): these failed and were tuned past, so the result "
         "fits Q to them:\n";
    for (const auto& c : r.checks_overridden) o += "  - " + c + "\n";
  }
  o += "\n";
  o += subject_to_text(r.constraints, "the training recordings", spec.objective.measure_band.has_value());
  o += convergence_section(tuning::make_search_record(r.search, spec.screening, r.parameters)) + "\n";
  for (std::size_t i = 0; i < r.before.size(); ++i) {
    const tuning::WindowScore& b = r.before[i];
    const tuning::WindowScore& a = r.after[i];
    o += "## Held out: " + b.label + "\n\nWindow " + sig(b.from, 4) + " s to " + sig(b.to, 4) +
         " s of the recording.\n\n| | configured | tuned |\n|---|---|---|\n";
    o += "| innovation NLL (mean over " + std::to_string(b.corrections) + " / " + std::to_string(a.corrections) +
         " corrections) | " + sig(b.nll, 4) + " | " + sig(a.nll, 4) + " |\n";
    if (b.reference_samples > 0) {
      o += "| horizontal RMS error vs " + d.reference + " (" + std::to_string(b.reference_samples) + " fixes), m | " +
           sig(b.horizontal_rms, 4) + " | " + sig(a.horizontal_rms, 4) + " |\n";
      o += "| final horizontal error, m | " + sig(b.final_horizontal_error, 4) + " | " +
           sig(a.final_horizontal_error, 4) + " |\n";
    }
    o += "\nConsistency: mean NIS per measurement part against its expected value (the mean number of measured "
         "entries, dof) and the fraction rejected by the gate.\n\n"
         "| part | updates | dof | NIS configured | NIS tuned | rejected configured | rejected tuned |\n"
         "|---|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < b.parts.size(); ++k)
      o += "| " + b.parts[k].name + " | " + std::to_string(b.parts[k].updates) + " | " + sig(b.parts[k].nis_dof, 3) +
           " | " + sig(b.parts[k].nis_mean, 4) + " | " + sig(a.parts[k].nis_mean, 4) + " | " +
           sig(b.parts[k].rejected_fraction, 3) + " | " + sig(a.parts[k].rejected_fraction, 3) + " |\n";
    o += "\n";
  }
  o += consistency_section(r.consistency, "the held-out data, tuned filter (innovation tests only: no truth)") + "\n";
  o += "## Tuned values\n\n| parameter | configured | tuned |\n|---|---|---|\n";
  const std::vector<double> before = tuning::to_vector(r.initial), after = tuning::to_vector(r.tuned);
  for (const auto& p : r.parameters) {
    const double v = p.value_in(after);
    const char* bound = v <= p.lower * (1 + 1e-6)   ? " (at its lower bound)"
                        : v >= p.upper * (1 - 1e-6) ? " (at its upper bound)"
                                                    : "";
    o += "| " + p.name + " | " + sig(p.value_in(before), 4) + " | " + sig(v, 4) + bound + " |\n";
  }
  o += "\n`ekf.yaml` beside this file is the tuned filter as a robot_localization parameter file (`navtune "
       "export-rl tuned.yaml --out ekf.yaml` writes it again); its sensor names stand for the topics.\n";
  return o;
}

}  // namespace navtune::report
