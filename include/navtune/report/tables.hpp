#pragma once
// Experiment results as CSV and Markdown.
#include "navtune/eval/experiment.hpp"

#include <string>

namespace navtune::report {

/// One row per (run, seed): label, group, seed, MSE per axis, final position error, NEES.
std::string per_seed_csv(const eval::ExperimentResult& result);
/// One row per run: label, group, seeds, mean and 95 % CI half-width of MSE per axis, ...
std::string summary_csv(const eval::ExperimentResult& result);
/// A Markdown table per group: MSE per axis as mean +- CI half-width.
std::string summary_markdown(const eval::ExperimentResult& result);

/// A number for a Markdown table with `digits` significant digits (1.23e-05, 0.0123, 12.3).
std::string sig(double v, int digits = 3);
/// An amount of money: whole units with thousands separators (12,345), or two decimals below 100.
std::string money(double v);
/// "mean +- half" with matching precision.
std::string mean_pm(const eval::MeanCi& v, int digits = 3);

}  // namespace navtune::report
