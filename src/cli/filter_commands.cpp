// navtune run <filter.yaml> --log DIR [--out FILE] [--trace FILE]
// navtune evaluate --log DIR [--filter FILE | --estimate FILE] [--json FILE]
#include "commands.hpp"

#include "navtune/config/filter_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/eval/metrics.hpp"
#include "navtune/eval/run_filter.hpp"
#include "navtune/log/table_file.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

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
  std::printf("\nNEES (6-dof pose%s) mean %.4g (consistent: %d)\n", m.nees_from_diagonal ? ", diagonal P" : "",
              m.nees_mean, m.nees_dof);
  if (!m.parts.empty()) {
    std::printf("%-28s %9s %12s %10s %10s\n", "part", "updates", "NIS mean", "NIS dof", "rejected");
    for (const auto& p : m.parts)
      std::printf("%-28s %9llu %12.4g %10.3g %9.2f%%\n", p.name.c_str(), static_cast<unsigned long long>(p.updates),
                  p.nis_mean, p.nis_dof, 100.0 * p.rejected_fraction);
  }
}

struct RunOptions {
  std::string filter, log_dir, out, trace;
  bool quiet = false;
};

struct EvaluateOptions {
  std::string log_dir, filter, estimate, json;
};

}  // namespace

void register_filter_commands(CLI::App& app) {
  auto run = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Run a filter configuration over a measurement log");
  sub->add_option("filter", run->filter, "Filter YAML (configs/filters/*.yaml)")->required();
  sub->add_option("--log", run->log_dir, "Measurement-log directory")->required();
  sub->add_option("--out", run->out, "Estimate CSV (default: <log>/estimate.csv)");
  sub->add_option("--trace", run->trace,
                  "Also write every measurement as fed to the filter, with innovation, d^2 and the gate's decision");
  sub->add_flag("-q,--quiet", run->quiet, "Print nothing on success");
  set_action(sub, [run]() {
    const filter::FilterConfig config = config::load_filter(run->filter);
    const log::MeasurementLog log = log::read_log(run->log_dir);
    const eval::FilterRun result = eval::run_filter(config, log, !run->trace.empty());
    const fs::path out = run->out.empty() ? fs::path(run->log_dir) / "estimate.csv" : fs::path(run->out);
    log::write_table_file(out, eval::estimate_table(result.replay.estimate));
    eval::write_part_statistics(stats_path_for(out), result.stream, result.replay.statistics);
    if (!run->trace.empty()) eval::write_trace(run->trace, result.stream, result.replay.trace);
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
  set_action(esub, [ev]() {
    const log::MeasurementLog log = log::read_log(ev->log_dir);
    if (!log.truth)
      throw DataError((fs::path(ev->log_dir) / "truth.csv").string(), 0, "the log has no truth to evaluate against");
    eval::Metrics metrics;
    if (!ev->filter.empty()) {
      const eval::FilterRun result = eval::run_filter(config::load_filter(ev->filter), log);
      if (!result.metrics) throw DataError(ev->log_dir, 0, "the filter produced no estimate");
      metrics = *result.metrics;
    } else {
      const fs::path est = ev->estimate.empty() ? fs::path(ev->log_dir) / "estimate.csv" : fs::path(ev->estimate);
      const log::Table table = log::read_table_file(est, log::estimate_columns());
      std::vector<filter::MeasurementPart> parts;
      std::vector<filter::PartStatistics> stats;
      if (fs::exists(stats_path_for(est))) eval::read_part_statistics(stats_path_for(est), parts, stats);
      metrics = eval::score(eval::estimate_rows_from_table(table), *log.truth, parts, stats);
    }
    print_metrics(metrics);
    if (!ev->json.empty()) log::write_text_file_atomically(ev->json, eval::to_json(metrics));
    return kExitOk;
  });
}

}  // namespace navtune::cli
