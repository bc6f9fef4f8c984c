#pragma once
// The sensitivity section of a selection report: the cheapest suite for each survey duration and
// bound on the target's statistic, as a table, a CSV of every validated point and a plot.
#include "navtune/selection/search.hpp"
#include "navtune/selection/selection.hpp"
#include "navtune/selection/sensitivity.hpp"

#include <filesystem>
#include <string>

namespace navtune::report {

/// One row per validated point, in the result's order: id, period, total_cost, duration,
/// samples, drms2, cep50, cep95, max_error, final_error (m; shortest round-trip numbers),
/// converged (yes/no: the candidate's tuning).
std::string sensitivity_csv(const selection::SelectionResult& selection, const selection::SensitivityResult& sens);

/// Draws <stem>.svg and <stem>.png: the total cost of the cheapest suite meeting each bound
/// against the survey duration (log axes), one line per bound, each point labelled with its suite.
void write_sensitivity_plot(const selection::SelectionSpec& spec, const selection::SelectionResult& selection,
                            const selection::SensitivityResult& sens, const std::filesystem::path& stem);

/// Draws the plot into out_dir/sensitivity.{svg,png} and returns the report's Markdown section
/// (links relative to out_dir: sensitivity.png/.svg, sensitivity.csv).
std::string sensitivity_section(const selection::SelectionSpec& spec, const selection::SelectionResult& selection,
                                const selection::SensitivityResult& sens, const std::filesystem::path& out_dir);

}  // namespace navtune::report
