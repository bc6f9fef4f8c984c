#pragma once
// The report of a sensor-suite selection: every suite as CSV, the cost-versus-accuracy (Pareto)
// plot, and the Markdown report with the chosen suite and why. Everything here depends only on
// the specification and the result (no timings), so a re-run writes identical bytes.
#include "navtune/eval/consistency.hpp"
#include "navtune/selection/search.hpp"
#include "navtune/selection/selection.hpp"
#include "navtune/selection/sensitivity.hpp"

#include <filesystem>
#include <string>

namespace navtune::report {

/// One row per suite, in the result's order (every combination, also those not evaluated):
///   id, one column per kind (the option id), hardware_cost, operations_cost, total_cost,
///   cost_lower_bound, period, mse_x, ci95_x, mse_y, ci95_y, mse_z, ci95_z, horizontal_mse,
///   ci95_horizontal, horizontal_upper95, [with a metric target: drms2, cep50, cep95, max_error,
///   final_error (m, pooled over the validation seeds)], status (selection::status_name), meets_target (yes/no),
///   pareto (yes/no), chosen (yes/no), optimizer_status, converged (yes/no: every period's tuning),
///   unconverged (periods whose tuning did not), largest_elasticity, criterion, candidates,
///   evaluations, directory.
/// Cells that were not evaluated (suites not tuned; the period of a suite without a surface fix)
/// are empty; meets_target is empty for suites that were not tuned. Numbers are in shortest
/// round-trip form.
std::string selection_csv(const selection::SelectionSpec& spec, const selection::SelectionResult& result);

/// Draws <stem>.svg and <stem>.png: total cost against the mean horizontal MSE (log axis; the
/// cost axis is logarithmic too when the costs span more than a factor of 50) of every tuned suite,
/// feasible, infeasible and tuning-limited ones in different styles, the Pareto front as a staircase with its
/// points labelled (the chosen one in bold and circled), and the horizontal target as a line.
/// Labels are the suites' short names where they all fit without overlapping; otherwise the
/// front's points are numbered (1-based position in result.pareto, as in the report's front
/// table) and the numbers listed beside the plot. Throws IoError when gnuplot fails.
void write_pareto_plot(const selection::SelectionSpec& spec, const selection::SelectionResult& result,
                       const std::filesystem::path& stem);

/// Draws the Pareto plot into out_dir/pareto.{svg,png} and returns the report's Markdown, whose
/// links are relative to out_dir: pareto.png/.svg, suites.csv (the caller writes selection_csv
/// there) and each tuned suite's <directory>/{tuned.yaml,ekf.yaml,report.md}. With a sensitivity
/// result, its section (report/sensitivity_report.hpp) follows the Pareto front. The chosen suite's
/// consistency tests (its tuned.yaml's, which the caller reads) follow its answer; without them the
/// report says they were not recorded.
std::string selection_report(const selection::SelectionSpec& spec, const selection::SelectionResult& result,
                             const std::filesystem::path& out_dir,
                             const selection::SensitivityResult* sensitivity = nullptr,
                             const eval::Consistency* chosen_consistency = nullptr);

/// The short name of a suite used in the report and the plot: the ids of its options that are
/// not "none", joined by '+', leaving out kinds whose option is the same in every suite of the
/// result (e.g. a depth sensor every suite has); when nothing remains, all its options that are
/// not "none"; "none" for a suite without any sensor.
std::string suite_short_name(const selection::SelectionResult& result, const selection::Suite& suite);

}  // namespace navtune::report
