#pragma once
// The Markdown report of a tuning study, with its convergence plot and, when the period was
// searched, the MSE-versus-period plot.
#include "navtune/eval/consistency.hpp"
#include "navtune/tuning/tuned_file.hpp"
#include "navtune/tuning/tuner.hpp"

#include <filesystem>
#include <string>

namespace navtune::report {

/// "## Convergence": converged or not (by which criterion), every start, and the screening (which
/// parameters were frozen, with every elasticity). Shared by the simulated and recording reports.
std::string convergence_section(const tuning::SearchRecord& search);
/// objective.subject_to: each measure's band and its training value at the tuned point, as a table
/// ("" without constraints); `over` says what the training data are.
std::string subject_to_text(const std::vector<tuning::ConsistencyConstraint>& constraints, const std::string& over,
                            bool band_given);

/// "## Consistency": per input the NIS against its band, each component's mean and whiteness
/// tests, the verdicts, and the NEES blocks when there was truth; `what` says on which data.
std::string consistency_section(const eval::Consistency& consistency, const std::string& what);

/// Draws the figures into `dir` and returns the report's Markdown (figure links relative).
std::string tuning_report(const tuning::StudySpec& spec, const tuning::StudyResult& result,
                          const std::filesystem::path& dir);

}  // namespace navtune::report
