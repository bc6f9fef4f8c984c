// navtune run <filter.yaml> --log DIR [--out FILE] [--trace FILE]
// navtune evaluate --log DIR [--filter FILE | --estimate FILE] [--json FILE]
#include "commands.hpp"

#include "navtune/check/preflight.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/eval/metrics.hpp"
#include "navtune/eval/run_filter.hpp"
#include "navtune/log/table_file.hpp"

#include "navtune/core/number_text.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace navtune::cli {
namespace {

namespace fs = std::filesystem;

fs::path stats_path_for(const fs::path& estimate) {
  fs::path p = estimate;
  return p.replace_extension(".parts.csv");
}

void print_metrics(const eval::Metrics& m) {
  std::printf("%-8s %14s %14s %14s\n", "axis", "MSE", "RMSE", "max |error|");
  for (int k = 0; k < 6; ++k)
    std::printf("%-8s %14.6g %14.6g %14.6g\n", eval::kPoseAxes[k], m.mse[k], m.rmse[k], m.max_abs[k]);
  std::printf("final position error %.4g m over %zu estimates", m.final_position_error, m.samples);
  if (m.interpolated) std::printf(" (%zu against interpolated truth)", m.interpolated);
  std::printf("\nNEES (6-dof pose%s) mean %.4g (expected %d for a consistent filter; the verdict is below)\n",
              m.nees_from_diagonal ? ", diagonal P" : "", m.nees_mean, m.nees_dof);
  const eval::HorizontalAccuracy& h = m.horizontal;
  std::printf("horizontal error (m): 2DRMS %.4g, CEP50 %.4g, CEP95 %.4g, max %.4g, final %.4g\n", h.drms2, h.cep50,
              h.cep95, h.max, h.final);
  if (!m.parts.empty()) {
    std::printf("%-28s %9s %12s %10s %10s\n", "part", "updates", "NIS mean", "NIS dof", "rejected");
    for (const auto& p : m.parts)
      std::printf("%-28s %9llu %12.4g %10.3g %9.2f%%\n", p.name.c_str(), static_cast<unsigned long long>(p.updates),
                  p.nis_mean, p.nis_dof, 100.0 * p.rejected_fraction);
  }
}

// The consistency tests of one run (docs/consistency.md).
void print_consistency(const eval::Consistency& c) {
  std::printf("consistency: %s", eval::verdict_name(c.verdict));
  if (!c.innovations) std::printf(" (from an estimate file: NIS only; mean and whiteness need --filter)");
  std::printf("\n%-28s %9s %8s %10s %21s %9s\n", "input", "verdict", "updates", "NIS mean", "95 % band", "NIS");
  for (const auto& in : c.inputs)
    std::printf("%-28s %9s %8llu %10.4g %10.4g..%-10.4g %8s\n", in.name.c_str(), eval::verdict_name(in.verdict),
                static_cast<unsigned long long>(in.nis.updates), in.nis.mean, in.nis.band.lower, in.nis.band.upper,
                eval::verdict_name(in.nis.verdict));
  if (c.innovations) {
    std::printf("%-28s %-6s %10s %8s %8s %10s %9s %10s\n", "input", "entry", "mean (sd)", "+-limit", "mean",
                "lag-1 rho", "L-B", "whiteness");
    for (const auto& in : c.inputs)
      for (const auto& x : in.components)
        std::printf("%-28s %-6s %10.3g %8.2g %8s %10.3g %9.4g %10s\n", in.name.c_str(), x.component.c_str(),
                    x.mean_sigma, x.mean_limit, eval::verdict_name(x.mean), x.rho.empty() ? 0.0 : x.rho.front(),
                    x.ljung_box, eval::verdict_name(x.whiteness));
  }
  for (const auto* e : {&c.nees_horizontal, &c.nees_pose}) {
    if (!*e) continue;
    const eval::NeesResult& n = **e;
    std::printf(
        "NEES %s (%d dof): %.1f%% of %zu times inside %.4g..%.4g (%.1f%% below, %.1f%% above; a time average "
        "has no valid band): %s\n",
        n.block.c_str(), n.dof, 100.0 * n.inside, n.times, n.band.lower, n.band.upper, 100.0 * n.below, 100.0 * n.above,
        eval::verdict_name(n.verdict));
  }
}

// The first score that is not finite ("mse.x", "nees", "nis.pose1"), or nothing: evaluate never
// prints NaN or infinity as a score.
std::optional<std::string> non_finite_score(const eval::Metrics& m) {
  for (int k = 0; k < 6; ++k) {
    if (!std::isfinite(m.mse[k])) return std::string("mse.") + eval::kPoseAxes[k];
    if (!std::isfinite(m.rmse[k])) return std::string("rmse.") + eval::kPoseAxes[k];
    if (!std::isfinite(m.max_abs[k])) return std::string("max_abs.") + eval::kPoseAxes[k];
  }
  if (!std::isfinite(m.final_position_error)) return std::string("final_position_error");
  if (!std::isfinite(m.nees_mean)) return std::string("nees");
  for (const auto& p : m.parts)
    if (!std::isfinite(p.nis_mean) || !std::isfinite(p.nis_dof) || !std::isfinite(p.rejected_fraction))
      return "nis." + p.name;
  return std::nullopt;
}

// The first estimate row holding a non-finite value, as "t = ...".
std::optional<double> first_non_finite_row(const std::vector<filter::EstimateRow>& rows) {
  for (const auto& row : rows)
    if (!std::isfinite(row.t) || !row.state.allFinite() || !row.variance.allFinite() ||
        !row.pose_covariance.allFinite())
      return row.t;
  return std::nullopt;
}

// Every file of a log directory: an estimate or trace written over one would destroy the data.
std::vector<fs::path> log_files(const fs::path& dir, const log::MeasurementLog& log) {
  std::vector<fs::path> files = {dir / "manifest.yaml", dir / "truth.csv", dir / "truth_events.csv"};
  for (const auto& s : log.sensors) files.push_back(dir / s.info.file);
  return files;
}

// Writes a set of paired files (estimate, part statistics, trace) as a unit: each to a temporary
// sibling first, renamed into place only once all of them are written, so that a failure (a
// full disk) leaves none of them half-written or out of step with the others.
class PairedFiles {
 public:
  ~PairedFiles() {
    std::error_code ignored;
    for (const auto& [tmp, target] : files_) fs::remove(tmp, ignored);
  }
  fs::path add(const fs::path& target) {
    const fs::path tmp = target.string() + ".partial-" + std::to_string(::getpid());
    files_.emplace_back(tmp, target);
    return tmp;
  }
  void commit() {
    for (const auto& [tmp, target] : files_) {
      std::error_code ec;
      fs::rename(tmp, target, ec);
      if (ec) throw IoError("cannot write " + target.string() + ": " + ec.message());
    }
    files_.clear();
  }

 private:
  std::vector<std::pair<fs::path, fs::path>> files_;
};

struct RunOptions {
  std::string filter, log_dir, out, trace;
  bool quiet = false, force = false;
};

struct EvaluateOptions {
  std::string log_dir, filter, estimate, json;
  std::vector<double> at;  // times (s) to report the horizontal error at
  bool force = false;
};

// How an estimate file begins: its header's time and the first state columns (an existing file
// that begins otherwise is a user's; check_replaceable_file).
std::string estimate_start() {
  std::string start = "t";
  for (std::size_t k = 0; k < 6; ++k) start += "," + log::estimate_columns()[k];
  return start + ",";
}

}  // namespace

double time_span(const log::MeasurementLog& log) {
  const bool any =
      std::any_of(log.sensors.begin(), log.sensors.end(), [](const auto& s) { return s.table.rows() > 0; });
  if (!any) return 0.0;
  const auto [first, last] = log::log_span(log);
  return last - first;
}

void register_filter_commands(CLI::App& app) {
  auto run = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Run a filter configuration over a measurement log");
  sub->add_option("filter", run->filter, "Filter YAML (configs/filters/*.yaml)")->required();
  sub->add_option("--log", run->log_dir, "Measurement-log directory")->required();
  sub->add_option("--out", run->out, "Estimate CSV (default: <log>/estimate.csv)");
  sub->add_option("--trace", run->trace,
                  "Also write every measurement as fed to the filter, with innovation, d^2 and the gate's decision");
  sub->add_flag("-q,--quiet", run->quiet, "Print nothing on success");
  sub->add_flag("--force", run->force, "Replace output files that navtune did not write");
  set_action(sub, [run]() {
    const fs::path out = run->out.empty() ? fs::path(run->log_dir) / "estimate.csv" : fs::path(run->out);
    check_input_directory("--log", run->log_dir);
    const filter::FilterConfig config = config::load_filter(run->filter);
    const log::MeasurementLog log = log::read_log(run->log_dir);
    std::vector<fs::path> inputs = log_files(run->log_dir, log);
    inputs.push_back(run->filter);
    check_output_file("--out", out, inputs);
    check_output_file("--out", stats_path_for(out), inputs);
    check_replaceable_file("--out", out, {estimate_start()}, run->force);
    check_replaceable_file("--out", stats_path_for(out), {std::string(eval::kPartStatisticsHeader) + "\n"}, run->force);
    if (!run->trace.empty()) {
      check_output_file("--trace", run->trace, inputs);
      check_replaceable_file("--trace", run->trace, {std::string(eval::kTraceHeaderStart) + ","}, run->force);
      if (fs::path(run->trace).lexically_normal() == out.lexically_normal() ||
          fs::path(run->trace).lexically_normal() == stats_path_for(out).lexically_normal())
        throw InvalidArgument("--trace '" + run->trace + "': it is also the estimate's file; choose another");
    }
    config::check_filter_fits(run->filter, config, log.sensors, time_span(log), "the log " + run->log_dir,
                              log.manifest.transforms);
    if (const auto why = eval::tuned_elsewhere(config, log.manifest)) std::cerr << "navtune: warning: " << *why << "\n";
    // The pre-flight checks' failures as warnings: the run goes ahead (navtune check explains them).
    try {
      for (const check::Finding& f : check::check_log(config, log).failures())
        std::cerr << "navtune: warning: pre-flight check failed: " << finding_line(f) << "\n";
    } catch (const Error& e) {  // the run itself reports what is wrong with the input
      std::cerr << "navtune: warning: pre-flight checks not run: " << e.what() << "\n";
    }
    const eval::FilterRun result = eval::run_filter(config, log, !run->trace.empty());
    PairedFiles files;
    log::write_table_file(files.add(out), eval::estimate_table(result.replay.estimate));
    eval::write_part_statistics(files.add(stats_path_for(out)), result.stream, result.replay.statistics);
    if (!run->trace.empty()) eval::write_trace(files.add(run->trace), result.stream, result.replay.trace);
    files.commit();
    if (!run->quiet) {
      std::cout << "filter '" << config.name << "' over " << result.stream.size()
                << " measurements: " << result.replay.estimate.size() << " estimates at " << config.frequency
                << " Hz -> " << out.string() << "\n";
      if (result.metrics) print_metrics(*result.metrics);
    }
    return kExitOk;
  });

  auto ev = std::make_shared<EvaluateOptions>();
  CLI::App* esub = app.add_subcommand("evaluate", "Score an estimate against the log's truth");
  esub->add_option("--log", ev->log_dir, "Measurement-log directory (with truth.csv)")->required();
  auto* f = esub->add_option("--filter", ev->filter,
                             "Run this filter configuration in-process (full pose covariance for NEES)");
  esub->add_option("--estimate", ev->estimate, "Estimate CSV to score (default: <log>/estimate.csv)")->excludes(f);
  esub->add_option("--json", ev->json, "Also write the metrics as JSON");
  esub->add_flag("--force", ev->force, "Replace a --json file that navtune did not write");
  esub->add_option("--at", ev->at, "Also print the horizontal error at these times (s; comma-separated)")
      ->delimiter(',')
      ->check(finite_number());
  set_action(esub, [ev]() {
    check_input_directory("--log", ev->log_dir);
    const log::MeasurementLog log = log::read_log(ev->log_dir);
    if (!ev->json.empty()) {
      std::vector<fs::path> inputs = log_files(ev->log_dir, log);
      if (!ev->filter.empty()) inputs.push_back(ev->filter);
      const fs::path est = ev->estimate.empty() ? fs::path(ev->log_dir) / "estimate.csv" : fs::path(ev->estimate);
      if (ev->filter.empty()) inputs.insert(inputs.end(), {est, stats_path_for(est)});
      check_output_file("--json", ev->json, inputs);
      check_replaceable_file("--json", ev->json, {std::string(eval::kMetricsJsonStart)}, ev->force);
    }
    if (!log.truth)
      throw DataError((fs::path(ev->log_dir) / "truth.csv").string(), 0, "the log has no truth to evaluate against");
    eval::Metrics metrics;
    if (!ev->filter.empty()) {
      const filter::FilterConfig config = config::load_filter(ev->filter);
      config::check_filter_fits(ev->filter, config, log.sensors, time_span(log), "the log " + ev->log_dir,
                                log.manifest.transforms);
      if (const auto why = eval::tuned_elsewhere(config, log.manifest))
        std::cerr << "navtune: warning: " << *why << "\n";
      const eval::FilterRun result = eval::run_filter(config, log);
      if (const auto t = first_non_finite_row(result.replay.estimate))
        throw Error("filter '" + config.name + "' over " + ev->log_dir + ": the estimate is not finite from t = " +
                    shortest(*t) + " s on (the filter diverged); there is nothing to score");
      if (!result.metrics) throw DataError(ev->log_dir, 0, "the filter produced no estimate");
      metrics = *result.metrics;
    } else {
      const fs::path est = ev->estimate.empty() ? fs::path(ev->log_dir) / "estimate.csv" : fs::path(ev->estimate);
      if (!fs::exists(est))
        throw InvalidArgument("--estimate '" + est.string() +
                              "': no such file (write one with navtune run, or score a filter with --filter)");
      const log::Table table = log::read_table_file(est, log::estimate_columns());
      std::vector<filter::MeasurementPart> parts;
      std::vector<filter::PartStatistics> stats;
      if (fs::exists(stats_path_for(est))) eval::read_part_statistics(stats_path_for(est), parts, stats);
      metrics = eval::score(eval::estimate_rows_from_table(table), *log.truth, parts, stats);
    }
    if (const auto name = non_finite_score(metrics))
      throw Error("evaluate over " + ev->log_dir + ": the score " + *name +
                  " is not finite (a singular or diverged estimate); nothing is printed rather than NaN");
    // Checked before anything is printed: a time before the first estimate is a usage error.
    std::vector<double> at_errors;
    for (double t : ev->at) at_errors.push_back(eval::horizontal_error_at(metrics, t));
    print_metrics(metrics);
    print_consistency(eval::consistency({&metrics}));
    for (std::size_t i = 0; i < ev->at.size(); ++i)
      std::printf("horizontal error at t = %.6g s: %.4g m\n", ev->at[i], at_errors[i]);
    if (!ev->json.empty()) log::write_text_file_atomically(ev->json, eval::to_json(metrics));
    return kExitOk;
  });
}

}  // namespace navtune::cli
