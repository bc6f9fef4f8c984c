#pragma once
// The sensitivity of a selection's answer (its `sensitivity` block): for each survey duration and
// each bound on the target's statistic, the cheapest suite whose tuned filter meets the bound.
// Every suite is tuned once, on the selection's own mission (the suite's Q and R describe its
// sensors, not the mission's length); each duration re-validates the tuned filters, every
// resurfacing candidate of a suite included, on the selection's validation seeds flown for that
// long. Suites are taken in ascending cost lower bound until the next one cannot be cheaper than
// any cell's answer, so the table is exact for the tuned filters without tuning every suite.
#include "navtune/selection/search.hpp"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace navtune::selection {

/// One tuned candidate of a suite (one resurfacing period), validated on the survey flown for one
/// duration.
struct SensitivityPoint {
  int suite = -1;                     // index into SelectionResult::suites
  double period = 0.0;                // resurfacing period (s; 0: no surface fix)
  double total_cost = 0.0;            // hardware + operations at that period
  double duration = 0.0;              // s of survey
  eval::HorizontalAccuracy accuracy;  // pooled over the validation seeds
  double value = 0.0;                 // the target's statistic (m)
  bool converged = false;             // the candidate's tuning converged (first order)
};

/// The answer for one duration and one bound: the cheapest point meeting it (ties: the earlier
/// suite in lower-bound order, then the longer period).
struct SensitivityCell {
  double duration = 0.0, target = 0.0;
  int point = -1;  // index into SensitivityResult::points; -1: no suite considered meets it
  // The cheapest point that misses the bound at a lower cost than the answer (at any cost when
  // there is none) with a tuning that did not converge: better tuned, it might meet the bound, so
  // the answer is only the cheapest known. -1: the answer rests on converged tunings alone.
  int unproven_by = -1;
};

struct SensitivityResult {
  eval::AccuracyMetric metric = eval::AccuracyMetric::Cep95;
  std::vector<double> durations, targets;  // as the spec lists them (ascending)
  std::vector<SensitivityPoint> points;    // suite by suite, candidate by candidate, duration by duration
  std::vector<SensitivityCell> cells;      // duration-major, targets ascending
  std::vector<int> considered;             // suites tuned (or retraced) for the table, in order
  int tuned_here = 0;                      // of those, suites the selection itself had not tuned
  double max_cost = std::numeric_limits<double>::infinity();
  // The first suite not considered and why: "bound" (its lower bound exceeds every cell's
  // answer), "max_cost", or "" (every suite considered).
  int stopped_at = -1;
  std::string stop_reason;
  const SensitivityCell& cell(std::size_t duration, std::size_t target) const {
    return cells.at(duration * targets.size() + target);
  }
};

struct SensitivityProgress {
  std::string suite;  // the suite being tuned or validated
  double duration = 0.0;
  int considered = 0;  // suites done so far
};

/// Runs after run_selection, on the root, in the same output directory: a suite the selection
/// tuned is retraced from its evaluation log (suites/<id>/, no new evaluations); any other is
/// tuned into sensitivity/suites/<id>/ (resumable the same way). Throws InvalidArgument when the
/// selection has no sensitivity block.
SensitivityResult run_sensitivity(const SelectionSpec& spec, const SearchOptions& options,
                                  const SelectionResult& selection,
                                  const std::function<void(const SensitivityProgress&)>& progress = {});

}  // namespace navtune::selection
