#include "navtune/report/tuned_summary.hpp"

#include "navtune/report/tables.hpp"

#include <algorithm>

namespace navtune::report {
namespace {

// "4 starts, 12 of 36 flat, " (what the multi-start and the screening found), "" for neither.
std::string search_counts(const tuning::SearchRecord& s) {
  std::string out;
  if (s.starts.size() > 1) out += std::to_string(s.starts.size()) + " starts, ";
  if (!s.screening.empty()) {
    std::size_t flat = 0;
    for (const auto& p : s.screening) flat += p.flat ? 1 : 0;
    out += std::to_string(flat) + " of " + std::to_string(s.screening.size()) + " flat, ";
  }
  return out;
}

// What an input contributes: the sensor it reads and the state variables it fuses.
std::string input_identity(const filter::InputConfig& in) {
  std::string id = in.sensor + ":";
  for (bool b : in.config) id += b ? '1' : '0';
  return id;
}

std::vector<std::string> identities(const filter::FilterConfig& f) {
  std::vector<std::string> ids;
  for (const auto& in : f.inputs) ids.push_back(input_identity(in));
  std::sort(ids.begin(), ids.end());
  return ids;
}

// The measures a study was held to (empty: none).
std::vector<std::string> constraint_names(const tuning::TunedRecord& r) {
  std::vector<std::string> names;
  for (const auto& c : r.constraints) names.push_back(c.measure);
  return names;
}

bool same_validation(const tuning::TunedRecord& a, const tuning::TunedRecord& b) {
  return !a.scenario.empty() && a.scenario == b.scenario && a.period == b.period &&
         a.validation_seeds == b.validation_seeds && !a.validation_tuned_per_seed[0].empty() &&
         a.validation_tuned_per_seed[0].size() == b.validation_tuned_per_seed[0].size();
}

// Sensor and filter comparisons pair studies tuned to the same objective (constraints included).
bool comparable(const tuning::TunedRecord& a, const tuning::TunedRecord& b) {
  return same_validation(a, b) && constraint_names(a) == constraint_names(b);
}

// The per-time NEES test's share of times inside the band, per block, of a tuned filter's validation.
std::string nees_inside(const tuning::TunedRecord& r) {
  if (!r.consistency || !r.consistency->nees_horizontal || !r.consistency->nees_pose) return "–";
  return sig(100.0 * r.consistency->nees_horizontal->inside, 2) + " % / " +
         sig(100.0 * r.consistency->nees_pose->inside, 2) + " %";
}

std::string verdict(const eval::MeanCi& d) {
  if (d.mean + d.half_width < 0) return "better (significant)";
  if (d.mean <= 0) return "at least as good";
  if (d.mean - d.half_width > 0) return "**worse (significant)**";
  return "**worse** (within the CI)";
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string signed_sig(double v, int digits = 3) { return (v > 0 ? "+" : "") + sig(v, digits); }

// Extended minus base, seed by seed, per horizontal axis.
std::array<eval::MeanCi, 2> paired_difference(const tuning::TunedRecord& base, const tuning::TunedRecord& extended) {
  std::array<eval::MeanCi, 2> difference;
  for (int k = 0; k < 2; ++k) {
    const auto& vb = base.validation_tuned_per_seed[k];
    const auto& vx = extended.validation_tuned_per_seed[k];
    std::vector<double> d(vb.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = vx[i] - vb[i];
    difference[k] = eval::mean_ci95(d);
  }
  return difference;
}

std::string paired_cells(const tuning::TunedRecord& b, const tuning::TunedRecord& x,
                         const std::array<eval::MeanCi, 2>& d) {
  std::string cells;
  for (int k = 0; k < 2; ++k)
    cells += " | " + sig(b.validation_tuned[k]) + " | " + sig(x.validation_tuned[k]) + " | " + signed_sig(d[k].mean) +
             " ± " + sig(d[k].half_width, 2) + ": " + verdict(d[k]);
  return cells + " |\n";
}

// Each (free, constrained) pair: the paired MSE difference and the per-time NEES test of both.
std::string consistency_cost_section(const std::vector<TunedEntry>& entries,
                                     const std::vector<ConsistencyCost>& costs) {
  if (costs.empty()) return "";
  std::string md =
      "\n## What consistency costs in MSE\n\n"
      "Pairs of studies of the same filter on the same scenario, period and validation seeds, one tuned for the "
      "MSE alone and one subject to consistency (`objective.subject_to`, docs/tuning.md): the difference of their "
      "MSE (constrained − free), seed by seed, as mean ± the 95 % CI half-width of the paired difference, and "
      "how often the per-time NEES test on the validation seeds finds each filter inside its band "
      "(horizontal / pose; a consistent filter: about 95 %).\n\n"
      "| free | constrained | subject to | X free | X constrained | ΔX | Y free | Y constrained | ΔY | NEES inside, "
      "free | NEES inside, constrained |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ConsistencyCost& c : costs) {
    const tuning::TunedRecord& f = entries[c.free].record;
    const tuning::TunedRecord& k = entries[c.constrained].record;
    std::vector<std::string> measures;
    for (const auto& m : k.constraints)
      measures.push_back(m.measure + " in " + sig(m.band.lower, 3) + "–" + sig(m.band.upper, 3));
    std::string cells = paired_cells(f, k, c.difference);
    cells.pop_back();  // the row goes on past the paired cells' line end
    md += "| " + f.name + " | " + k.name + " | " + joined(measures) + cells + " " + nees_inside(f) + " | " +
          nees_inside(k) + " |\n";
  }
  return md;
}

}  // namespace

std::vector<SensorAddition> sensor_additions(const std::vector<TunedEntry>& entries) {
  std::vector<std::vector<std::string>> ids;
  for (const auto& e : entries) ids.push_back(identities(e.filter));
  std::vector<SensorAddition> out;
  for (std::size_t b = 0; b < entries.size(); ++b)
    for (std::size_t x = 0; x < entries.size(); ++x) {
      if (b == x || !comparable(entries[b].record, entries[x].record)) continue;
      if (entries[b].filter.type != entries[x].filter.type) continue;
      if (ids[x].size() <= ids[b].size() || !std::includes(ids[x].begin(), ids[x].end(), ids[b].begin(), ids[b].end()))
        continue;
      SensorAddition a;
      a.base = b;
      a.extended = x;
      for (const auto& in : entries[x].filter.inputs)
        if (!std::binary_search(ids[b].begin(), ids[b].end(), input_identity(in))) a.added.push_back(in.sensor);
      a.difference = paired_difference(entries[b].record, entries[x].record);
      out.push_back(std::move(a));
    }
  return out;
}

std::vector<FilterComparison> ukf_against_ekf(const std::vector<TunedEntry>& entries) {
  std::vector<FilterComparison> out;
  for (std::size_t e = 0; e < entries.size(); ++e) {
    if (entries[e].filter.type != filter::FilterType::Ekf) continue;
    for (std::size_t u = 0; u < entries.size(); ++u) {
      if (entries[u].filter.type != filter::FilterType::Ukf || !comparable(entries[e].record, entries[u].record) ||
          identities(entries[e].filter) != identities(entries[u].filter))
        continue;
      out.push_back({e, u, paired_difference(entries[e].record, entries[u].record)});
    }
  }
  return out;
}

std::vector<ConsistencyCost> consistency_costs(const std::vector<TunedEntry>& entries) {
  std::vector<ConsistencyCost> out;
  for (std::size_t f = 0; f < entries.size(); ++f) {
    if (!entries[f].record.constraints.empty()) continue;
    for (std::size_t c = 0; c < entries.size(); ++c) {
      if (entries[c].record.constraints.empty() || !same_validation(entries[f].record, entries[c].record) ||
          entries[f].filter.type != entries[c].filter.type ||
          identities(entries[f].filter) != identities(entries[c].filter))
        continue;
      out.push_back({f, c, paired_difference(entries[f].record, entries[c].record)});
    }
  }
  return out;
}

std::string tuned_summary(const std::vector<TunedEntry>& entries) {
  std::string md =
      std::string(kTunedSummaryTitle) +
      "\n\n"
      "Each row is a study under `tuning/studies/` (as-run preset), tuned on its training seeds and "
      "scored on its held-out validation seeds; MSE in m² (mean over the validation seeds, ± the 95 % "
      "CI half-width of the tuned mean). \"configured\" is the paper's filter (its Q, R from the sensors' "
      "reported covariances). Regenerate with `bash scripts/tune_paper.sh`.\n\n"
      "| study | filter | period (s) | seeds (train / valid.) | X configured | X tuned | Y configured | Y tuned | "
      "tuned ≤ "
      "configured | converged | optimiser |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : entries) {
    const tuning::TunedRecord& r = e.record;
    const bool better =
        r.validation_tuned[0] <= r.validation_configured[0] && r.validation_tuned[1] <= r.validation_configured[1];
    md += "| [" + r.name + "](" + e.dir + "/report.md) | " +
          (e.filter.type == filter::FilterType::Ukf ? "UKF" : "EKF") + " | " +
          (r.period > 0 ? sig(r.period) : std::string("—")) + " | " + std::to_string(r.training_seeds.size()) + " / " +
          std::to_string(r.validation_seeds.size()) + " | " + sig(r.validation_configured[0]) + " | " +
          sig(r.validation_tuned[0]) + " ± " + sig(r.validation_tuned_ci[0], 2) + " | " +
          sig(r.validation_configured[1]) + " | " + sig(r.validation_tuned[1]) + " ± " +
          sig(r.validation_tuned_ci[1], 2) + " | " + (better ? "yes" : "**no**") + " | " +
          (r.search.converged ? "yes" : "**no**") + " | " + r.status + " (" + search_counts(r.search) +
          std::to_string(r.iterations) + " it., " + std::to_string(r.evaluations) + " ev.) |\n";
  }
  const std::vector<SensorAddition> additions = sensor_additions(entries);
  const std::vector<FilterComparison> filters = ukf_against_ekf(entries);
  const std::vector<ConsistencyCost> costs = consistency_costs(entries);
  md += consistency_cost_section(entries, costs);
  if (!filters.empty()) {
    md +=
        "\n## The UKF against the EKF, both tuned\n\n"
        "Pairs of studies that fuse the same inputs on the same scenario, period and validation seeds, one in "
        "robot_localization's EKF and one in its UKF (`ukf_localization_node`), "
        "each tuned: the difference of their MSE (UKF − EKF), seed by seed, as mean ± the 95 % CI half-width of the "
        "paired difference. Negative: the UKF is better.\n\n"
        "| EKF study | UKF study | X EKF | X UKF | ΔX | Y EKF | Y UKF | ΔY |\n"
        "|---|---|---|---|---|---|---|---|\n";
    for (const FilterComparison& c : filters) {
      const tuning::TunedRecord& e = entries[c.ekf].record;
      const tuning::TunedRecord& u = entries[c.ukf].record;
      md += "| " + e.name + " | " + u.name + paired_cells(e, u, c.difference);
    }
  }
  if (additions.empty()) return md;
  md +=
      "\n## Does adding a sensor help, once both filters are tuned?\n\n"
      "For every pair of studies on the same scenario, period and validation seeds where one filter fuses "
      "everything the other does and more: the difference of the tuned filters' MSE (with − without), "
      "seed by seed, as mean ± the 95 % CI half-width of the paired difference (Student t). Pairing removes "
      "the variation the seeds share, so these intervals are much narrower than those of the two means. "
      "Negative: the added sensor helps.\n\n"
      "| without | with | added | X without | X with | ΔX | Y without | Y with | ΔY |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const SensorAddition& a : additions) {
    const tuning::TunedRecord& b = entries[a.base].record;
    const tuning::TunedRecord& x = entries[a.extended].record;
    md += "| " + b.name + " | " + x.name + " | " + joined(a.added) + paired_cells(b, x, a.difference);
  }
  return md;
}

}  // namespace navtune::report
