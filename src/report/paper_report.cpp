#include "navtune/report/paper_report.hpp"

#include "navtune/report/tables.hpp"

#include <cmath>
#include <limits>

namespace navtune::report {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

const eval::RunSummary* find_run(const eval::ExperimentResult& r, const std::string& label) {
  for (const auto& run : r.runs)
    if (run.label == label) return &run;
  return nullptr;
}

std::string ratio(double ours, double paper) {
  if (!std::isfinite(paper) || paper == 0.0) return "";
  return sig(ours / paper, 2) + "×";
}

}  // namespace

const std::vector<PaperRow>& paper_rows();

namespace {

// Table II again with robot_localization's UKF beside the EKF, when the experiment ran it.
std::string ukf_section(const eval::ExperimentResult& result) {
  std::string out;
  for (const PaperRow& row : paper_rows()) {
    if (row.table != "II") continue;
    const eval::RunSummary* ekf[2] = {find_run(result, run_label(row, "as-intended")),
                                      find_run(result, run_label(row, "as-run"))};
    const eval::RunSummary* ukf[2] = {find_run(result, run_label(row, "as-intended", filter::FilterType::Ukf)),
                                      find_run(result, run_label(row, "as-run", filter::FilterType::Ukf))};
    if (!ukf[0] && !ukf[1]) continue;
    if (out.empty())
      out =
          "\n## Table II with the UKF (not in the paper)\n\nThe paper names the UKF as the next step. The same "
          "configurations (the paper's Q, R, 20 Hz) in robot_localization's `ukf_localization_node` with its "
          "defaults alpha = 0.001, kappa = 0, beta = 2, and its quirks (`docs/filter.md`), beside the EKF on "
          "the same seeds. Neither filter is tuned here; `tuning/tuned/README.md` compares the tuned ones.\n\n"
          "| configuration | axis | paper (EKF) | EKF, as-intended | UKF, as-intended | EKF, as-run | UKF, as-run "
          "|\n|---|---|---|---|---|---|---|\n";
    for (int k = 0; k < 6; ++k) {
      out += "| " + row.label + " | " + eval::kPoseAxes[k] + " | " + sig(row.mse[k], 5);
      for (int p = 0; p < 2; ++p) {
        out += " | " + (ekf[p] ? mean_pm(ekf[p]->mse[k]) : std::string("—"));
        out += " | " + (ukf[p] ? mean_pm(ukf[p]->mse[k]) : std::string("—"));
      }
      out += " |\n";
    }
  }
  return out;
}

}  // namespace

const std::vector<PaperRow>& paper_rows() {
  static const std::vector<PaperRow> rows = {
      {"II", "IMU", {18.384, 15.963, 0.031155, 9.72e-09, 9.1397e-09, 0.0090529}},
      {"II", "IMU+USBL", {2.4513, 1.1686, 0.031155, 9.9215e-09, 9.2075e-09, 0.014226}},
      {"II", "IMU+DVL", {0.041847, 0.14544, 0.03108, 9.9407e-09, 9.202e-09, 0.0090492}},
      {"II", "IMU+DVL+USBL", {0.93606, 0.28376, 0.03108, 9.888e-09, 9.3111e-09, 0.01228}},
      {"III", "IMU+USBL, no feedback", {3.5328, 2.3847, 0.0311469, kNone, kNone, kNone}},
      {"III", "IMU+USBL, surface fix every 1 s", {0.01391, 0.018928, 0.031146, kNone, kNone, kNone}},
      {"III", "IMU+USBL, surface fix every 5 s", {3.0389, 2.466, 0.031146, kNone, kNone, kNone}},
      {"III", "IMU+USBL, surface fix every 10 s", {3.3012, 2.5037, 0.031146, kNone, kNone, kNone}},
      {"IV", "IMU only", {13.236, 18.773, 0.031273, kNone, kNone, kNone}},
      {"IV", "IMU, surface fix every 30 s", {2.5694, 0.96057, 0.031273, kNone, kNone, kNone}},
  };
  return rows;
}

std::string run_label(const PaperRow& row, const std::string& preset, filter::FilterType type) {
  return "Table " + row.table + ": " + row.label + " [" + preset + (type == filter::FilterType::Ukf ? ", UKF" : "") +
         "]";
}

std::string paper_report_markdown(const PaperReportInput& in) {
  std::string out = "# The paper's experiments, reproduced\n\n";
  out +=
      "Maer, Tamás, Buşoniu, *Underwater Robot Pose Estimation Using Acoustic Methods and Intermittent "
      "Position Measurements at the Surface* (2022), Tables II-IV and Figs. 3-8, re-run with navtune's simulator "
      "and its robot_localization-compatible EKF.\n\n";
  out += "Regenerate with `" + in.command + "`.\n\n" + in.setup + "\n";
  const std::size_t seeds = in.result.seeds.size();
  out +=
      "\nEvery cell: the paper's single run, then navtune's mean ± half-width of the 95 % confidence interval "
      "of the mean over " +
      std::to_string(seeds) +
      " seeds, and the ratio of our mean to the paper's value. "
      "MSE in m² for X/Y/Z and rad² for the angles; the paper omits the angles in Tables III and IV.\n";
  const char* titles[] = {"II", "III", "IV"};
  const char* names[] = {"Table II: underwater-only estimation", "Table III: IMU+USBL with surface feedback",
                         "Table IV: IMU with surface fixes"};
  for (int t = 0; t < 3; ++t) {
    out += "\n## " + std::string(names[t]) + "\n\n";
    out +=
        "| configuration | axis | paper | ours, as-intended | ratio | ours, as-run | ratio "
        "|\n|---|---|---|---|---|---|---|\n";
    for (const PaperRow& row : paper_rows()) {
      if (row.table != titles[t]) continue;
      const eval::RunSummary* a = find_run(in.result, run_label(row, "as-intended"));
      const eval::RunSummary* b = find_run(in.result, run_label(row, "as-run"));
      for (int k = 0; k < 6; ++k) {
        if (std::isnan(row.mse[k])) continue;
        out += "| " + row.label + " | " + eval::kPoseAxes[k] + " | " + sig(row.mse[k], 5);
        out +=
            " | " + (a ? mean_pm(a->mse[k]) : std::string("—")) + " | " + (a ? ratio(a->mse[k].mean, row.mse[k]) : "");
        out += " | " + (b ? mean_pm(b->mse[k]) : std::string("—")) + " | " +
               (b ? ratio(b->mse[k].mean, row.mse[k]) : "") + " |\n";
      }
    }
  }
  out += ukf_section(in.result);
  out +=
      "\n## Consistency (not in the paper)\n\nMean NEES of the 6-dof pose over the run (a consistent filter gives 6) "
      "and "
      "the final position error.\n\n| configuration [preset] | NEES | final position error (m) |\n|---|---|---|\n";
  for (const auto& run : in.result.runs)
    out += "| " + run.label + " | " + mean_pm(run.nees) + " | " + mean_pm(run.final_position_error) + " |\n";
  if (!in.discussion.empty()) out += "\n" + in.discussion + "\n";
  if (!in.figures.empty()) {
    out += "\n## Figures\n";
    for (const auto& f : in.figures) out += "\n![" + f.caption + "](" + f.file + ")\n\n*" + f.caption + "*\n";
  }
  return out;
}

}  // namespace navtune::report
