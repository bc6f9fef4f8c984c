#include "navtune/report/tuning_report.hpp"

#include "navtune/eval/metrics.hpp"
#include "navtune/report/plot.hpp"
#include "navtune/report/tables.hpp"

#include <algorithm>
#include <cmath>

namespace navtune::report {
namespace {

// The gradient's tape bound and what it costs, when the study set it or the run was checkpointed
// (otherwise nothing: a whole tape within the default bound is the plain gradient). From the plan,
// so the same whatever the ranks and whether the evaluations were computed or resumed.
std::string megabytes(std::size_t bytes) {
  return sig(static_cast<double>(bytes) / static_cast<double>(tuning::kMegabyte)) + " MB";
}

std::string gradient_memory_text(const tuning::StudySpec& spec, const tuning::GradientMemory& m) {
  if (!spec.gradient_given && m.segments <= 1) return "";
  std::string text = "\nGradient memory: tape bound " + megabytes(m.bound_bytes) +
                     " per seed; a seed's tape takes at most " + megabytes(m.peak_tape_bytes);
  if (m.segments <= 1) return text + " (one tape of the whole run, no recomputation).\n";
  return text + " in " + std::to_string(m.segments) + " checkpointed segments (checkpoints " +
         megabytes(m.checkpoint_bytes) + "); each gradient re-runs the forward replay once more.\n";
}

}  // namespace

std::string subject_to_text(const std::vector<tuning::ConsistencyConstraint>& constraints, const std::string& over,
                            bool band_given) {
  if (constraints.empty()) return "";
  std::string md = "Subject to each measure over " + over + " staying in " +
                   (band_given ? std::string("the study's band (a calibration target, not a test)")
                               : std::string("its 95 % chi-square band")) +
                   " (docs/tuning.md):\n\n| measure | band | training, tuned | inside |\n|---|---|---|---|\n";
  for (const auto& k : constraints)
    md += "| " + tuning::measure_label(k.measure) + " | " + sig(k.band.lower, 4) + "–" + sig(k.band.upper, 4) + " | " +
          sig(k.training, 4) + " | " + (k.satisfied() ? "yes" : "**no**") + " |\n";
  return md +
         "\nAt a constrained optimum the objective's own elasticities need not vanish (an active constraint "
         "balances them): the elasticities below are those of the Lagrangian's gradient, and convergence is judged "
         "on the constrained problem, feasibility included.\n\n";
}

std::string convergence_section(const tuning::SearchRecord& s) {
  std::string md = "\n## Convergence\n\n";
  if (s.starts.empty()) return md + "Not recorded.\n";
  const auto& best = s.starts[static_cast<std::size_t>(s.chosen_start)];
  md += s.converged ? "**Converged** by " + s.criterion + ". "
                    : std::string("**Did not converge**: no first-order criterion holds at the tuned point. ");
  md += "The run: " + best.status + ".";
  if (!s.largest_elasticity_parameter.empty())
    md += " Largest remaining elasticity |d log J / d log θ| of a parameter free to move: " +
          sig(s.largest_elasticity, 3) + " (" + s.largest_elasticity_parameter + ").";
  md += "\n\n";
  if (!s.at_bounds.empty()) {
    md +=
        "Held at a bound (the objective would fall further past it: the bound, or the filter's model, is "
        "what limits the fit):\n\n| parameter | bound | elasticity |\n|---|---|---|\n";
    for (const auto& b : s.at_bounds)
      md += "| " + b.name + " | " + (b.upper ? "upper" : "lower") + " | " + sig(b.elasticity, 3) + " |\n";
    md += "\n";
  }
  md += "| start | origin | training objective | iterations | evaluations | outcome |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < s.starts.size(); ++i) {
    const auto& r = s.starts[i];
    md += "| " + std::to_string(i) + (static_cast<int>(i) == s.chosen_start ? " (chosen)" : "") + " | " + r.origin +
          " | " + sig(r.value, 6) + " | " + std::to_string(r.iterations) + " | " + std::to_string(r.evaluations) +
          " | " + (r.converged ? "converged by " + r.criterion + "; " : std::string("not converged; ")) + r.status +
          " |\n";
  }
  if (!(s.elasticity_below > 0.0)) return md + "\nScreening: off.\n";
  if (!s.screening_note.empty()) return md + "\nScreening: " + s.screening_note + ".\n";
  std::size_t flat = 0;
  for (const auto& p : s.screening) flat += p.flat ? 1 : 0;
  md += "\nScreening: " + std::to_string(flat) + " of " + std::to_string(s.screening.size()) +
        " parameters have an elasticity |d log J / d log θ| below " + sig(s.elasticity_below) +
        " both at the configured start and at the first start's optimum: the training data barely constrain "
        "them (every start still searches them).\n\n";
  md += "| parameter | elasticity at the start | at the first optimum | flat |\n|---|---|---|---|\n";
  for (const auto& p : s.screening)
    md += "| " + p.name + " | " + sig(p.at_start, 3) + " | " + sig(p.at_first_optimum, 3) + " | " +
          (p.flat ? "yes" : "no") + " |\n";
  return md;
}

std::string consistency_section(const eval::Consistency& c, const std::string& what) {
  const auto v = [](eval::Verdict x) { return std::string(eval::verdict_name(x)); };
  std::string md = "\n## Consistency\n\n**" +
                   std::string(c.verdict == eval::Verdict::Pass   ? "Consistent"
                               : c.verdict == eval::Verdict::Fail ? "Not consistent"
                                                                  : "Untested") +
                   "** on " + what + " (" + std::to_string(c.runs) +
                   " runs pooled; tests and bands in docs/consistency.md). Innovations standardised per component "
                   "by diag(S), each entry's first " +
                   std::to_string(eval::kDefaultBurnIn) +
                   " samples per run (the start-up transient) left out of the mean and "
                   "whiteness tests; whiteness over lags 1-" +
                   std::to_string(c.lags) + " in samples of each input.\n\n";
  md +=
      "| input | verdict | updates (gated) | NIS mean | 95 % band | NIS | component | mean (σ) | ± limit | mean | "
      "lag-1 ρ "
      "| Ljung–Box (limit) | whiteness |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const eval::InputResult& in : c.inputs) {
    const eval::NisResult& n = in.nis;
    const std::string head = "| " + in.name + " | " + v(in.verdict) + " | " + std::to_string(n.updates) + " (" +
                             std::to_string(n.rejected) + ") | " + sig(n.mean, 4) + " | " + sig(n.band.lower, 4) + "–" +
                             sig(n.band.upper, 4) + " | " + v(n.verdict) + " | ";
    if (in.components.empty()) md += head + "– | | | | | | |\n";
    for (std::size_t j = 0; j < in.components.size(); ++j) {
      const eval::ComponentResult& x = in.components[j];
      md += (j == 0 ? head : std::string("| | | | | | | ")) + x.component + " | " + sig(x.mean_sigma, 3) + " | " +
            sig(x.mean_limit, 2) + " | " + v(x.mean) + " | " + (x.rho.empty() ? "–" : sig(x.rho.front(), 3)) + " | " +
            (x.rho.empty() ? "–" : sig(x.ljung_box, 4) + " (" + sig(x.ljung_box_limit, 4) + ")") + " | " +
            v(x.whiteness) + " |\n";
    }
  }
  if (!c.nees_horizontal && !c.nees_pose) return md;
  md +=
      "\nNEES against truth, per time over the runs (a time average has no valid band: the errors are correlated "
      "in time):\n\n| block | dof | runs | times | band (all runs) | inside | below | above | verdict |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto* e : {&c.nees_horizontal, &c.nees_pose}) {
    if (!*e) continue;
    const eval::NeesResult& n = **e;
    md += "| " + n.block + " | " + std::to_string(n.dof) + " | " + std::to_string(n.runs) + " | " +
          std::to_string(n.times) + " | " + sig(n.band.lower, 4) + "–" + sig(n.band.upper, 4) + " | " +
          sig(100.0 * n.inside, 3) + " % | " + sig(100.0 * n.below, 3) + " % | " + sig(100.0 * n.above, 3) + " % | " +
          v(n.verdict) + " |\n";
  }
  return md;
}

std::string tuning_report(const tuning::StudySpec& spec, const tuning::StudyResult& result,
                          const std::filesystem::path& dir) {
  std::string md = "# Tuning study: " + spec.name + "\n\n";
  md += "Scenario `" + spec.scenario.name + "`, preset `" +
        (spec.scenario.preset.empty() ? "none" : spec.scenario.preset) +
        "`: the tuned filter is tuned for this scenario and these sensor models (`navtune run` warns on a log of "
        "another).\n\n";
  md += "Inputs hash `" + result.input_hash + "`; optimiser `" + spec.optimizer.optimizer + "`; " +
        std::to_string(spec.training_seeds.size()) + " training seeds, " +
        std::to_string(spec.validation_seeds.size()) + " held-out validation seeds. Objective: " +
        (spec.objective.kind == tuning::ObjectiveOptions::Kind::Mse
             ? "weighted per-axis MSE against truth"
             : "negative log-likelihood of the innovations (no truth)") +
        ".\n";
  if (result.chosen < 0) {
    md += "\n**No candidate period met the target** (upper 95 % bound of the horizontal MSE <= " +
          sig(result.target_horizontal_mse) + " m²).\n";
  }
  const tuning::TuneResult& c = result.candidates[static_cast<std::size_t>(std::max(0, result.chosen))];
  md += gradient_memory_text(spec, c.gradient_memory);
  if (result.chosen >= 0) {
    md +=
        "\n## Result" + std::string(c.period > 0 ? " at a resurfacing period of " + sig(c.period) + " s" : "") + "\n\n";
    md += "Optimiser: " + c.optimizer.status + " after " + std::to_string(c.optimizer.iterations) + " iterations and " +
          std::to_string(c.optimizer.evaluations) + " evaluations. Training objective " + sig(c.training_before, 4) +
          " → " + sig(c.training_after, 4) + ".\n\n";
    md += subject_to_text(c.constraints, "the " + std::to_string(spec.training_seeds.size()) + " training seeds",
                          spec.objective.measure_band.has_value());
    md +=
        "Validation seeds, MSE per axis (mean ± 95 % CI half-width):\n\n| axis | configured filter | tuned filter | "
        "ratio |\n|---|---|---|---|\n";
    for (int k = 0; k < 6; ++k)
      md += std::string("| ") + eval::kPoseAxes[k] + " | " + mean_pm(c.validation_before.mse[k]) + " | " +
            mean_pm(c.validation_after.mse[k]) + " | " +
            sig(c.validation_after.mse[k].mean / c.validation_before.mse[k].mean, 2) + "× |\n";
    md += "\nFree parameters (start → tuned):\n\n| parameter | start | tuned |\n|---|---|---|\n";
    const std::vector<double> a = tuning::to_vector(c.initial), b = tuning::to_vector(c.tuned);
    for (const auto& p : result.parameters)
      md += "| " + p.name + " | " + sig(p.value_in(a)) + " | " + sig(p.value_in(b)) + " |\n";
    md += consistency_section(c.validation_after.consistency, "the validation seeds, tuned filter");
    md += convergence_section(tuning::make_search_record(c.search, spec.screening, result.parameters));
  }
  // Convergence of the chosen candidate.
  Figure conv;
  conv.title = "Convergence: " + spec.name;
  conv.width = 900;
  conv.height = 500;
  Panel p;
  p.xlabel = "evaluation";
  p.ylabel = "training objective";
  p.log_y = true;
  // Under constraints an infeasible point's objective is drawn apart and never counts as the best.
  const bool constrained = !c.history_feasible.empty();
  Series values{constrained ? "objective, feasible" : "objective", {}, {}, "points pt 7 ps 0.5 lc rgb \"#1f77b4\""};
  Series infeasible{"objective, outside a band", {}, {}, "points pt 6 ps 0.5 lc rgb \"#aaaaaa\""};
  Series best{constrained ? "best feasible so far" : "best so far", {}, {}, "lines lw 2 lc rgb \"#d62728\""};
  double b_so_far = INFINITY;
  for (std::size_t k = 0; k < c.history.size(); ++k) {
    const auto [i, v] = c.history[k];
    if (!(v > 0) || !std::isfinite(v)) continue;
    if (constrained && !c.history_feasible[k]) {
      infeasible.x.push_back(i);
      infeasible.y.push_back(v);
      continue;
    }
    values.x.push_back(i);
    values.y.push_back(v);
    b_so_far = std::min(b_so_far, v);
    best.x.push_back(i);
    best.y.push_back(b_so_far);
  }
  p.series = {values, best};
  if (!infeasible.x.empty()) p.series.insert(p.series.begin(), infeasible);
  if (constrained && values.x.empty()) p.series = {infeasible};  // no feasible point at all
  conv.panels = {p};
  render(conv, dir / "convergence");
  md += "\n![convergence](convergence.png)\n";
  if (result.period_searched) {
    md += "\n## Resurfacing period (" + result.period_method +
          ")\n\nTarget: upper 95 % bound of the horizontal MSE "
          "(mse_x + mse_y) on the validation seeds <= " +
          sig(result.target_horizontal_mse) +
          " m². Each period was "
          "tuned on its own.\n\n| period (s) | horizontal MSE, mean | upper 95 % bound | meets the target "
          "|\n|---|---|---|---|\n";
    std::vector<const tuning::TuneResult*> sorted;
    for (const auto& k : result.candidates) sorted.push_back(&k);
    std::sort(sorted.begin(), sorted.end(), [](auto* x, auto* y) { return x->period < y->period; });
    Figure f;
    f.title = "Tuned horizontal MSE versus resurfacing period";
    f.width = 900;
    f.height = 500;
    Panel q;
    q.xlabel = "resurfacing period (s)";
    q.ylabel = "mse_x + mse_y (m²)";
    q.log_y = true;
    Series mean{"mean (validation)", {}, {}, "linespoints pt 7 lc rgb \"#1f77b4\""};
    Series upper{"upper 95 % bound", {}, {}, "linespoints pt 6 lc rgb \"#ff7f0e\""};
    for (const auto* k : sorted) {
      const double m = k->validation_after.mse[0].mean + k->validation_after.mse[1].mean;
      md += "| " + sig(k->period) + " | " + sig(m) + " | " + sig(k->horizontal_upper) + " | " +
            (k->feasible ? "yes" : "no") + " |\n";
      mean.x.push_back(k->period);
      mean.y.push_back(m);
      upper.x.push_back(k->period);
      upper.y.push_back(k->horizontal_upper);
    }
    Series target{"target",
                  {sorted.front()->period, sorted.back()->period},
                  {result.target_horizontal_mse, result.target_horizontal_mse},
                  "lines dt 2 lw 2 lc rgb \"black\""};
    q.series = {mean, upper, target};
    f.panels = {q};
    render(f, dir / "mse_vs_period");
    md += "\n![MSE versus period](mse_vs_period.png)\n";
  }
  return md;
}

}  // namespace navtune::report
