#pragma once
// The paper-reproduction report: the paper's Tables II-IV beside navtune's Monte Carlo means for
// both presets, figures like the paper's Figs. 3-8, and a discussion of the differences.
#include "navtune/eval/experiment.hpp"
#include "navtune/filter/filter_config.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace navtune::report {

/// One cell group of the paper: a configuration with its published MSE per axis (NaN where the
/// paper omits the axis).
struct PaperRow {
  std::string table;  // "II", "III", "IV"
  std::string label;  // configuration as the paper names it
  std::array<double, 6> mse;
};

/// The values published in the paper (Tables II, III and IV).
const std::vector<PaperRow>& paper_rows();

/// Label of the experiment run that reproduces a paper row under a preset (with the EKF, as the
/// paper ran it, or the UKF).
std::string run_label(const PaperRow& row, const std::string& preset,
                      filter::FilterType type = filter::FilterType::Ekf);

struct FigureRef {
  std::string file;  // relative to the report
  std::string caption;
};

struct PaperReportInput {
  eval::ExperimentResult result;  // runs labelled by run_label()
  std::vector<FigureRef> figures;
  std::string command;     // how to regenerate
  std::string setup;       // Markdown paragraph on scenario, filters, seeds
  std::string discussion;  // Markdown, from reports/templates/paper_discussion.md
};

/// The report as Markdown.
std::string paper_report_markdown(const PaperReportInput& input);

}  // namespace navtune::report
