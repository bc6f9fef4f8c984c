#pragma once
#include "navtune/filter/filter_config.hpp"
#include "navtune/tuning/tuned_file.hpp"

#include <filesystem>

namespace navtune::config {

/// Reads a tuned.yaml written by `navtune tune`. Throws ConfigError naming file, line and key.
/// Its `values` must name free parameters (Q.<state>, P0.<state>, R.<part>, Rvar.<part>) with
/// finite values, non-negative for Q and P0 and positive for R.
tuning::TunedRecord load_tuned(const std::filesystem::path& file);

/// Checks that the tuned record loaded from `file` describes `filter` (its filter.yaml): every Q
/// and P0 value equals the filter's diagonal entry, every R part belongs to one of its inputs.
/// Throws ConfigError at the value in `file`.
void check_tuned_against_filter(const std::filesystem::path& file, const tuning::TunedRecord& record,
                                const filter::FilterConfig& filter, const std::filesystem::path& filter_file);

}  // namespace navtune::config
