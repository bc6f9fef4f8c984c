// navtune select <selection.yaml> --out DIR [--resume] [--quiet] [--jobs N] [--threads N]
#include "commands.hpp"

#include "navtune/config/selection_loader.hpp"
#include "navtune/config/tuned_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/log/table_file.hpp"
#include "navtune/parallel/cluster.hpp"
#include "navtune/report/selection_report.hpp"
#include "navtune/report/sensitivity_report.hpp"
#include "navtune/report/tables.hpp"
#include "navtune/selection/search.hpp"
#include "navtune/selection/sensitivity.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

namespace navtune::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct SelectOptions {
  std::string selection, out;
  bool resume = false, quiet = false, force = false;
  std::string jobs = "1", threads;
};

int select(const SelectOptions& o) {
  const auto jobs = static_cast<unsigned>(integer_option("--jobs", o.jobs, 1, limits::kMaxJobs));
  const unsigned threads = threads_option("--threads", o.threads);
  check_output_directory("--out", o.out);
  const parallel::Cluster& cluster = parallel::Cluster::world();
  const selection::SelectionSpec spec = config::load_selection(o.selection);
  // Only the root looks into the output directory (another rank could see the root's new files);
  // its verdict goes to every rank, so that a refusal ends them all with it (no MPI_Abort).
  std::optional<OutputDirectory> claim;
  parallel::broadcast_checked(cluster, [&] {
    claim.emplace("--out", o.out, "select", o.force, spec.inputs);
    if (!o.resume && fs::exists(fs::path(o.out) / "outcomes.csv"))
      throw InvalidArgument((fs::path(o.out) / "outcomes.csv").string() +
                            " exists: continue the search with --resume, or choose another --out");
    return std::string();
  });
  const fs::path out = o.out;
  selection::SearchOptions run;
  run.out = out;
  run.resume = o.resume;
  run.jobs = jobs;
  run.threads = threads;
  run.cluster = &cluster;
  const auto started = Clock::now();
  auto elapsed = [started] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  if (!o.quiet && cluster.is_root()) {
    auto last = std::make_shared<Clock::time_point>();
    auto line_open = std::make_shared<bool>(false);
    run.tuning_progress = [last, line_open, elapsed](const tuning::ProgressReport& p) {
      const auto now = Clock::now();
      if (now - *last < std::chrono::milliseconds(500)) return;
      *last = now;
      std::fprintf(stderr,
                   "\r    %s iteration %d  eval %d  objective %.4g  best %.4g  %.1f eval/s  %.0f s elapsed      ",
                   p.period > 0 ? ("[period " + report::sig(p.period) + " s]").c_str() : "", p.iteration, p.evaluation,
                   p.value, p.best, p.evaluations_per_second, elapsed());
      *line_open = true;
    };
    run.progress = [line_open, elapsed, currency = spec.catalog.currency](const selection::SearchProgress& p) {
      if (*line_open) std::fprintf(stderr, "\n");
      *line_open = false;
      std::fprintf(stderr, "[%d/%d %.0f s] %s: %s%s\n", p.done, p.total, elapsed(), p.suite.c_str(),
                   selection::status_name(p.status),
                   std::isfinite(p.best_cost)
                       ? ("; cheapest feasible so far " + report::sig(p.best_cost) + " " + currency).c_str()
                       : "");
    };
  }
  run.write_suite = [&o](const selection::Suite&, const tuning::StudySpec& study, const tuning::StudyResult& result,
                         const fs::path& dir,
                         const fs::path& shown) { write_study_outputs(study, result, dir, o.selection, shown); };
  const selection::SelectionResult result = selection::run_selection(spec, run);
  if (!cluster.is_root()) return kExitOk;  // the root writes and reports

  log::write_text_file_atomically(out / "suites.csv", report::selection_csv(spec, result));
  std::optional<selection::SensitivityResult> sensitivity;
  if (spec.sensitivity) {
    std::function<void(const selection::SensitivityProgress&)> progress;
    if (!o.quiet)
      progress = [elapsed](const selection::SensitivityProgress& p) {
        if (p.duration > 0)
          std::fprintf(stderr, "\r[sensitivity %.0f s] %s: validating at %s s                  ", elapsed(),
                       p.suite.c_str(), report::sig(p.duration).c_str());
        else
          std::fprintf(stderr, "\n[sensitivity %.0f s] suite %d: %s\n", elapsed(), p.considered + 1, p.suite.c_str());
      };
    sensitivity = selection::run_sensitivity(spec, run, result, progress);
    if (!o.quiet) std::fprintf(stderr, "\n");
    log::write_text_file_atomically(out / "sensitivity.csv", report::sensitivity_csv(result, *sensitivity));
  }
  // The chosen suite's consistency, as its tuned.yaml records it (a resumed run's too).
  std::optional<eval::Consistency> chosen_consistency;
  if (result.chosen >= 0) {
    const selection::SuiteOutcome& c = result.suites[static_cast<std::size_t>(result.chosen)];
    const fs::path tuned = out / (c.directory.empty() ? "suites/" + c.suite.id : c.directory) / "tuned.yaml";
    if (fs::exists(tuned)) chosen_consistency = config::load_tuned(tuned).consistency;
  }
  log::write_text_file_atomically(out / "README.md",
                                  report::selection_report(spec, result, out, sensitivity ? &*sensitivity : nullptr,
                                                           chosen_consistency ? &*chosen_consistency : nullptr));

  std::cout << "selection '" << spec.name << "': " << result.suites.size() << " suites, " << result.tuned << " tuned ("
            << result.tuned_from_log << " from a previous run), " << result.converged << " with converged tunings, "
            << result.tuning_limited << " tuning-limited, " << result.pruned << " pruned, " << result.inferred
            << " inferred infeasible, " << result.over_budget << " over budget; " << report::sig(elapsed(), 3)
            << " s\n";
  if (result.chosen < 0) {
    std::cout << "no suite meets the target; see " << (out / "README.md").string() << "\n";
  } else {
    const selection::SuiteOutcome& c = result.suites[static_cast<std::size_t>(result.chosen)];
    std::cout << "cheapest suite meeting the target: " << c.suite.id << ", " << report::sig(c.total_cost) << " "
              << spec.catalog.currency << " (hardware " << report::sig(c.suite.hardware_cost) << ", operations "
              << report::sig(c.operations_cost) << ")"
              << (c.period > 0 ? ", period " + report::sig(c.period) + " s" : "") << "; horizontal MSE "
              << report::sig(c.horizontal.mean) << " m2 (upper 95 % " << report::sig(c.horizontal_upper) << ")\n";
  }
  std::cout << "wrote " << (out / "README.md").string() << ", suites.csv, pareto.svg, pareto.png"
            << (sensitivity ? ", sensitivity.csv, sensitivity.svg, sensitivity.png" : "") << "\n";
  return kExitOk;
}

}  // namespace

void register_selection_commands(CLI::App& app) {
  auto s = std::make_shared<SelectOptions>();
  CLI::App* sub =
      app.add_subcommand("select", "Find the cheapest sensor suite whose tuned filter meets an accuracy target");
  sub->add_option("selection", s->selection, "Selection study YAML (configs/selection/*.yaml)")->required();
  sub->add_option("--out", s->out, "Output directory (README.md report, suites.csv, pareto plot, suites/<id>/)")
      ->required();
  sub->add_flag("--resume", s->resume,
                "Continue an interrupted search: recorded suites are reused, a half-tuned one continues");
  sub->add_flag("-q,--quiet", s->quiet, "No progress lines");
  sub->add_flag("--force", s->force, "Write into an existing directory that navtune select did not make");
  sub->add_option("--jobs", s->jobs,
                  "Suites tuned at once (Ipopt solves stay serialised; 1 under mpirun, where every rank tunes "
                  "suites); results do not depend on it");
  sub->add_option("--threads", s->threads,
                  "Threads per suite for the seeds (default: all cores with Ipopt, whose solves are serialised; cores "
                  "/ jobs otherwise); results do not depend on it");
  set_action(
      sub, [s]() { return select(*s); }, true);
}

}  // namespace navtune::cli
