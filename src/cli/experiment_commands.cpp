// navtune experiment <experiment.yaml> [--out DIR] [--threads N]
// navtune reproduce [--out DIR] [--seeds N] [--configs DIR] [--threads N]
#include "commands.hpp"

#include "navtune/config/experiment_loader.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/core/rotation.hpp"
#include "navtune/eval/experiment.hpp"
#include "navtune/eval/run_filter.hpp"
#include "navtune/log/table_file.hpp"
#include "navtune/report/paper_report.hpp"
#include "navtune/report/plot.hpp"
#include "navtune/report/tables.hpp"
#include "navtune/sim/simulator.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace navtune::cli {
namespace {

namespace fs = std::filesystem;

eval::Progress progress_line(bool quiet) {
  if (quiet) return {};
  const auto start = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  const auto last = std::make_shared<double>(-1.0);
  return [start, last](std::size_t done, std::size_t total) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - *start).count();
    if (done != total && elapsed - *last < 0.5) return;  // at most two updates a second
    *last = elapsed;
    const double eta = done ? elapsed / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
    std::fprintf(stderr, "\r  %zu/%zu runs, %.1f s elapsed, ETA %.0f s   ", done, total, elapsed, eta);
    if (done == total) std::fprintf(stderr, "\n");
  };
}

void write_experiment(const eval::ExperimentResult& result, const fs::path& dir) {
  log::write_text_file_atomically(dir / "per_seed.csv", report::per_seed_csv(result));
  log::write_text_file_atomically(dir / "summary.csv", report::summary_csv(result));
  log::write_text_file_atomically(dir / "summary.md", report::summary_markdown(result));
}

struct ExperimentOptions {
  std::string file, out;
  std::string threads;
  bool quiet = false, force = false;
};

struct ReproduceOptions {
  std::string out = "reports/paper";
  std::string configs = "configs";
  std::string templates = "reports/templates";
  std::string seeds = "50";
  std::string threads;
  bool quiet = false, force = false;
};

// --- The paper reproduction ---

struct PaperJob {
  const report::PaperRow* row;
  std::string scenario;  // file under configs/scenarios
  std::string filter;    // file under configs/filters
  double period;         // resurfacing period override, 0 for none
};

std::vector<PaperJob> paper_jobs() {
  const auto& rows = report::paper_rows();
  return {
      {&rows[0], "paper.yaml", "paper-imu.yaml", 0},
      {&rows[1], "paper.yaml", "paper-imu-usbl.yaml", 0},
      {&rows[2], "paper.yaml", "paper-imu-dvl.yaml", 0},
      {&rows[3], "paper.yaml", "paper-imu-dvl-usbl.yaml", 0},
      {&rows[4], "paper.yaml", "paper-imu-usbl.yaml", 0},
      {&rows[5], "paper-surface.yaml", "paper-imu-usbl-surface.yaml", 1},
      {&rows[6], "paper-surface.yaml", "paper-imu-usbl-surface.yaml", 5},
      {&rows[7], "paper-surface.yaml", "paper-imu-usbl-surface.yaml", 10},
      {&rows[8], "paper.yaml", "paper-imu.yaml", 0},
      {&rows[9], "paper-surface.yaml", "paper-imu-surface.yaml", 30},
  };
}

eval::ExperimentRun make_run(const PaperJob& job, const std::string& preset, const fs::path& configs,
                             filter::FilterType type = filter::FilterType::Ekf) {
  eval::ExperimentRun run;
  run.label = report::run_label(*job.row, preset, type);
  run.group = "Table " + job.row->table;
  run.scenario = config::load_scenario(configs / "scenarios" / job.scenario);
  run.filter = config::load_filter(configs / "filters" / job.filter);
  run.filter.type = type;  // the same parameters in ukf_localization_node (its alpha, kappa, beta)
  config::override_scenario(run.scenario, preset, job.period);
  return run;
}

// Estimate against truth for one seed, for the figures.
struct Trajectories {
  std::vector<double> truth_t, est_t;
  std::array<std::vector<double>, 6> truth, est;
};

void unwrap(std::vector<double>& a) {
  for (std::size_t i = 1; i < a.size(); ++i) a[i] = a[i - 1] + wrap_angle(a[i] - a[i - 1]);
}

Trajectories trajectories(const eval::ExperimentRun& run, std::uint64_t seed) {
  const log::MeasurementLog log = sim::simulate(run.scenario, seed);
  const eval::FilterRun fr = eval::run_filter(run.filter, log);
  Trajectories t;
  const log::Table& truth = *log.truth;
  for (std::size_t i = 0; i < truth.rows(); i += 10) {  // 10 Hz is plenty for a plot
    t.truth_t.push_back(truth.t[i]);
    for (int k = 0; k < 6; ++k) t.truth[k].push_back(truth.at(i, k));
  }
  for (const auto& row : fr.replay.estimate) {
    t.est_t.push_back(row.t);
    for (int k = 0; k < 6; ++k) t.est[k].push_back(row.state[k]);
  }
  // Plot angles continuous rather than jumping at +-pi.
  for (int k = kRoll; k <= kYaw; ++k) {
    unwrap(t.truth[k]);
    unwrap(t.est[k]);
  }
  return t;
}

const char* kUnits[6] = {"x (m)", "y (m)", "z (m)", "roll (rad)", "pitch (rad)", "yaw (rad)"};

report::Figure pose_figure(const std::string& title, const Trajectories& t) {
  report::Figure fig;
  fig.title = title;
  fig.columns = 2;
  fig.width = 1200;
  fig.height = 1000;
  for (int k = 0; k < 6; ++k) {
    report::Panel p;
    p.xlabel = "t (s)";
    p.ylabel = kUnits[k];
    p.series.push_back({"ground truth", t.truth_t, t.truth[k], "lines lw 2 lc rgb \"#1f77b4\""});
    p.series.push_back({"estimate", t.est_t, t.est[k], "lines lw 1.5 lc rgb \"#ff7f0e\""});
    fig.panels.push_back(p);
  }
  return fig;
}

report::Figure feedback_figure(const std::string& title, const Trajectories& without, const Trajectories& with,
                               const std::string& with_label) {
  report::Figure fig;
  fig.title = title;
  fig.columns = 1;
  fig.width = 1100;
  fig.height = 800;
  for (int k = 0; k < 2; ++k) {
    report::Panel p;
    p.xlabel = "t (s)";
    p.ylabel = kUnits[k];
    p.series.push_back({"ground truth", with.truth_t, with.truth[k], "lines lw 2 lc rgb \"#1f77b4\""});
    p.series.push_back(
        {"estimate without surface feedback", without.est_t, without.est[k], "lines lw 1.5 lc rgb \"#ff7f0e\""});
    p.series.push_back({with_label, with.est_t, with.est[k], "lines lw 1.5 lc rgb \"black\""});
    fig.panels.push_back(p);
  }
  return fig;
}

std::string read_optional(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int reproduce(const ReproduceOptions& o) {
  const fs::path configs = o.configs, out = o.out;
  // At least 2 for a confidence interval.
  const std::uint64_t seeds = integer_option("--seeds", o.seeds, 2, limits::kMaxSeeds);
  const unsigned threads = threads_option("--threads", o.threads);
  check_input_directory("--configs", configs);
  const OutputDirectory claim("--out", out, "reproduce", o.force, {configs, o.templates});
  eval::ExperimentSpec spec;
  spec.name = "paper reproduction";
  for (std::size_t i = 0; i < seeds; ++i) spec.seeds.push_back(i + 1);
  const std::vector<PaperJob> jobs = paper_jobs();
  for (const char* preset : {"as-intended", "as-run"})
    for (const PaperJob& job : jobs) spec.runs.push_back(make_run(job, preset, configs));
  // Table II with robot_localization's UKF, the paper's proposed next step.
  for (const char* preset : {"as-intended", "as-run"})
    for (const PaperJob& job : jobs) {
      if (job.row->table == "II") spec.runs.push_back(make_run(job, preset, configs, filter::FilterType::Ukf));
    }
  if (!o.quiet)
    std::fprintf(stderr, "reproduce: %zu configurations x %zu seeds\n", spec.runs.size(), spec.seeds.size());
  const eval::ExperimentResult result = eval::run_experiment(spec, threads, progress_line(o.quiet));

  // Figures from seed 1 of the as-run preset (whose attitude errors match the paper's), in the
  // paper's order.
  std::vector<report::FigureRef> figures;
  const auto run_of = [&](std::size_t job) { return make_run(jobs[job], "as-run", configs); };
  const struct {
    std::size_t job;
    const char* file;
    const char* caption;
  } pose_figs[] = {
      {0, "fig3_imu", "Fig. 3: pose estimate (orange) and ground truth (blue), IMU only"},
      {2, "fig4_imu_dvl", "Fig. 4: pose estimate and ground truth, IMU+DVL"},
      {1, "fig5_imu_usbl", "Fig. 5: pose estimate and ground truth, IMU+USBL"},
      {3, "fig6_imu_dvl_usbl", "Fig. 6: pose estimate and ground truth, IMU+DVL+USBL"},
  };
  for (const auto& f : pose_figs) {
    report::render(pose_figure(f.caption + std::string(" (seed 1, as-run)"), trajectories(run_of(f.job), 1)),
                   out / f.file);
    figures.push_back({std::string(f.file) + ".png", f.caption + std::string(" (seed 1, as-run)")});
  }
  report::render(feedback_figure("Fig. 7: IMU+USBL with a surface fix every 1 s (black) and without (orange)",
                                 trajectories(run_of(4), 1), trajectories(run_of(5), 1),
                                 "estimate with surface feedback every 1 s"),
                 out / "fig7_usbl_surface");
  figures.push_back({"fig7_usbl_surface.png",
                     "Fig. 7: ground truth (blue), IMU+USBL without surface feedback (orange), with a surface fix "
                     "every 1 s (black); seed 1, as-run"});
  report::render(feedback_figure("Fig. 8: IMU with a surface fix every 30 s (black) and without (orange)",
                                 trajectories(run_of(8), 1), trajectories(run_of(9), 1),
                                 "estimate with surface feedback every 30 s"),
                 out / "fig8_imu_surface");
  figures.push_back(
      {"fig8_imu_surface.png",
       "Fig. 8: ground truth (blue), IMU only (orange), IMU with a surface fix every 30 s (black); seed 1, as-run"});

  report::PaperReportInput input;
  input.result = result;
  input.figures = figures;
  input.command = "navtune reproduce --out " + o.out + " --seeds " + std::to_string(seeds);
  input.setup =
      "**Setup.** Scenario `configs/scenarios/paper.yaml` (the rectangular mission launched at the surface) and "
      "`paper-surface.yaml` (the same with the surface sensor every T s, no manoeuvre); filters "
      "`configs/filters/paper-*.yaml`: 20 Hz, the paper's Q (equation 12), R from the covariances the sensors "
      "report (Table I), depth always fused. Presets: **as-intended** (every noise Table I lists applies) and "
      "**as-run** (uuv_simulator as shipped: no IMU noise, DVL amplitude 2, exact depth). Seeds 1.." +
      std::to_string(seeds) + "; per-seed numbers in `per_seed.csv`, summary in `summary.csv`.";
  input.discussion = read_optional(fs::path(o.templates) / "paper_discussion.md");
  write_experiment(result, out);
  log::write_text_file_atomically(out / "README.md", report::paper_report_markdown(input));
  if (!o.quiet) std::cout << "wrote " << (out / "README.md").string() << "\n";
  return kExitOk;
}

}  // namespace

void register_experiment_commands(CLI::App& app) {
  auto ex = std::make_shared<ExperimentOptions>();
  CLI::App* sub = app.add_subcommand("experiment", "Run configurations x seeds and summarise (mean, 95 % CI)");
  sub->add_option("experiment", ex->file, "Experiment YAML")->required();
  sub->add_option("--out", ex->out, "Output directory (default: out/<experiment name>)");
  sub->add_option("--threads", ex->threads, "Worker threads (default: all cores); results do not depend on it");
  sub->add_flag("-q,--quiet", ex->quiet, "No progress line");
  sub->add_flag("--force", ex->force, "Write into an existing directory that navtune experiment did not make");
  set_action(sub, [ex]() {
    const unsigned threads = threads_option("--threads", ex->threads);
    if (!ex->out.empty()) check_output_directory("--out", ex->out);
    const eval::ExperimentSpec spec = config::load_experiment(ex->file);
    const fs::path out = ex->out.empty() ? fs::path("out") / spec.name : fs::path(ex->out);
    const OutputDirectory claim("--out", out, "experiment", ex->force, {ex->file});
    const eval::ExperimentResult result = eval::run_experiment(spec, threads, progress_line(ex->quiet));
    write_experiment(result, out);
    std::cout << report::summary_markdown(result) << "\nwrote " << out.string()
              << "/{summary.md,summary.csv,per_seed.csv}\n";
    return kExitOk;
  });

  auto rep = std::make_shared<ReproduceOptions>();
  CLI::App* rsub =
      app.add_subcommand("reproduce", "Re-run the paper's Tables II-IV and Figs. 3-8 and write the report");
  rsub->add_option("--out", rep->out, "Report directory")->capture_default_str();
  rsub->add_option("--seeds", rep->seeds, "Seeds per configuration")->capture_default_str();
  rsub->add_option("--configs", rep->configs, "The configs directory (scenarios/, filters/)")->capture_default_str();
  rsub->add_option("--templates", rep->templates, "Directory with paper_discussion.md")->capture_default_str();
  rsub->add_option("--threads", rep->threads, "Worker threads (default: all cores)");
  rsub->add_flag("-q,--quiet", rep->quiet, "No progress line");
  rsub->add_flag("--force", rep->force, "Write into an existing directory that navtune reproduce did not make");
  set_action(rsub, [rep]() { return reproduce(*rep); });
}

}  // namespace navtune::cli
