#pragma once
// The comparison of committed tuned studies (tuning/tuned/README.md): each tuned filter against
// the configured (hand-set) one, and, for every pair of studies where one adds sensors to the
// other on the same scenario, period and validation seeds, the seed-by-seed (paired) difference
// of their tuned filters' MSE: does adding the sensor help once both filters are tuned? And for
// every study also tuned subject to consistency, what that costs.
#include "navtune/eval/statistics.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/tuning/tuned_file.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace navtune::report {

struct TunedEntry {
  std::string dir;  // folder name, for links
  tuning::TunedRecord record;
  filter::FilterConfig filter;  // the tuned filter (its inputs decide which study nests in which)
};

struct SensorAddition {
  std::size_t base = 0, extended = 0;  // indices into the entries
  std::vector<std::string> added;      // sensors the extended study's filter fuses in addition
  // Per horizontal axis (x, y): mean and 95 % CI of extended - base over the validation seeds.
  std::array<eval::MeanCi, 2> difference;
};

/// Every (base, extended) pair where the extended filter fuses every input of the base filter
/// (same sensor, same fused variables) and more, on the same scenario and preset, period and
/// validation seeds, with per-seed validation MSE recorded for both. Base order, then extended.
std::vector<SensorAddition> sensor_additions(const std::vector<TunedEntry>& entries);

struct FilterComparison {
  std::size_t ekf = 0, ukf = 0;            // indices into the entries
  std::array<eval::MeanCi, 2> difference;  // UKF - EKF, per horizontal axis, seed by seed
};

/// Every (EKF, UKF) pair of studies fusing the same inputs on the same scenario and preset,
/// period and validation seeds. Sensor additions pair studies of the same filter only.
std::vector<FilterComparison> ukf_against_ekf(const std::vector<TunedEntry>& entries);

struct ConsistencyCost {
  std::size_t free = 0, constrained = 0;   // indices into the entries
  std::array<eval::MeanCi, 2> difference;  // constrained - free, per horizontal axis, seed by seed
};

/// Every (free, constrained) pair of studies of the same filter (same node and inputs) on the same
/// scenario, period and validation seeds, the second tuned subject to consistency
/// (objective.subject_to) and the first not: what consistency costs in MSE.
std::vector<ConsistencyCost> consistency_costs(const std::vector<TunedEntry>& entries);

/// The summary's first line: what tells it from a user's Markdown file of the same name.
inline constexpr std::string_view kTunedSummaryTitle = "# Tuned filters against the paper's hand-set filter";

/// The Markdown of tuning/tuned/README.md.
std::string tuned_summary(const std::vector<TunedEntry>& entries);

}  // namespace navtune::report
