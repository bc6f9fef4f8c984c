// navtune tune <study.yaml> --out DIR [--resume] [--quiet] [--threads N]
// navtune export-rl <tuned.yaml> --out ekf.yaml
#include "commands.hpp"

#include "navtune/check/preflight.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/filter_writer.hpp"
#include "navtune/config/study_loader.hpp"
#include "navtune/config/tuned_loader.hpp"
#include "navtune/config/tuned_writer.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/version.hpp"
#include "navtune/log/table_file.hpp"
#include "navtune/parallel/cluster.hpp"
#include "navtune/report/recording_report.hpp"
#include "navtune/report/tables.hpp"
#include "navtune/report/tuned_summary.hpp"
#include "navtune/report/tuning_report.hpp"
#include "navtune/tuning/recording_study.hpp"
#include "navtune/tuning/tuned_file.hpp"
#include "navtune/tuning/tuner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace navtune::cli {
namespace {

namespace fs = std::filesystem;

struct TuneOptions {
  std::string study, out;
  bool resume = false, quiet = false, ignore_check = false, force = false;
  std::string threads;
};

// The pre-flight checks of every training and validation recording: their failures, one line each
// ("recording: input (parameter) check: evidence; fix: ...").
std::vector<std::string> failed_checks(const tuning::StudySpec& spec) {
  std::vector<std::string> out;
  for (const auto* set : {&spec.recordings->train, &spec.recordings->validate})
    for (const tuning::RecordingLog& r : *set)
      for (const check::Finding& f : check::check_log(spec.filter, r.log).failures())
        out.push_back(r.name + ": " + finding_line(f));
  return out;
}

// The robot_localization parameter file beside a tuned result: ekf.yaml or ukf.yaml, after the node.
std::string rl_file_name(const filter::FilterConfig& cfg) {
  return cfg.type == filter::FilterType::Ukf ? "ukf.yaml" : "ekf.yaml";
}

// A filter tuned on recordings reads the recordings' topics: the exported file names them in
// place of the log's sensor names, so it drops into the recording's own launch.
filter::FilterConfig with_topics(filter::FilterConfig cfg, const std::map<std::string, std::string>& topics) {
  for (auto& in : cfg.inputs)
    if (const auto t = topics.find(in.sensor); t != topics.end()) in.sensor = t->second;
  return cfg;
}

// The export's first words (its first comment line): what tells it from a user's file.
std::string rl_export_title(bool ukf) {
  return std::string("robot_localization ") + (ukf ? "ukf" : "ekf") +
         "_localization_node parameters exported by navtune";
}

std::string rl_export(const filter::FilterConfig& cfg, const std::string& source, bool topics = false) {
  const bool ukf = cfg.type == filter::FilterType::Ukf;
  return config::filter_to_yaml(cfg,
                                rl_export_title(ukf) + " " + std::string(kVersion) + " from " + source +
                                    (topics ? ".\nThe inputs name the recording's topics."
                                            : ".\nThe sensor names stand for the topics; remap them to yours."),
                                ukf ? "ukf_filter_node" : "ekf_filter_node");
}

// ROS 1 reads the node's parameters flat from a file loaded inside its <node> element: the ROS 2
// file without its `<node>: ros__parameters:` nesting (robot_localization's names are the same).
std::string ros1_flat(const std::string& ros2) {
  std::string out;
  bool nested = false;
  for (std::size_t start = 0; start < ros2.size();) {
    const std::size_t end = ros2.find('\n', start);
    std::string line = ros2.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? ros2.size() : end + 1;
    if (!nested && !line.empty() && line[0] != '#') {  // the node's name; its ros__parameters follow
      nested = true;
      continue;
    }
    if (line == "  ros__parameters:") continue;
    if (line.rfind("    ", 0) == 0) line.erase(0, 4);
    if (const auto at = line.find("ros2 run tf2_ros"); at != std::string::npos) line.replace(at, 8, "rosrun");
    out += line + "\n";
  }
  return out;
}

}  // namespace

void write_study_outputs(const tuning::StudySpec& spec, const tuning::StudyResult& result, const fs::path& out,
                         const std::string& study_source, const fs::path& shown) {
  const fs::path& named = shown.empty() ? out : shown;
  log::write_text_file_atomically(out / "report.md", report::tuning_report(spec, result, out));
  if (result.chosen < 0) return;
  const tuning::TuneResult& c = result.candidates[static_cast<std::size_t>(result.chosen)];
  log::write_text_file_atomically(
      out / "filter.yaml", config::filter_to_yaml(c.tuned_filter, "navtune filter configuration tuned by study '" +
                                                                      spec.name + "' (navtune " + kVersion + ")"));
  log::write_text_file_atomically(out / rl_file_name(c.tuned_filter),
                                  rl_export(c.tuned_filter, (named / "tuned.yaml").string()));
  const tuning::TunedRecord record = tuning::make_record(spec, result, study_source, "filter.yaml");
  log::write_text_file_atomically(out / "tuned.yaml", config::tuned_to_yaml(record));
}

namespace {

// objective.subject_to: each measure at the tuned point against its band, on the summary line.
void print_constraints(const std::vector<tuning::ConsistencyConstraint>& constraints) {
  for (const tuning::ConsistencyConstraint& k : constraints)
    std::cout << "; training " << tuning::measure_label(k.measure) << " " << report::sig(k.training, 3)
              << (k.satisfied() ? " inside " : " OUTSIDE ") << "its band " << report::sig(k.band.lower, 3) << "-"
              << report::sig(k.band.upper, 3);
}

int tune(const TuneOptions& o) {
  const unsigned threads = threads_option("--threads", o.threads);
  check_output_directory("--out", o.out);
  const tuning::StudySpec spec = config::load_study(o.study);
  const fs::path out = o.out;
  const parallel::Cluster& cluster = parallel::Cluster::world();
  // Only the root looks into the output directory (another rank could see the root's new files);
  // its verdict goes to every rank, so that a refusal ends them all with it (no MPI_Abort).
  std::optional<OutputDirectory> claim;
  parallel::broadcast_checked(cluster, [&] {
    claim.emplace("--out", out, "tune", o.force, spec.inputs);
    if (!o.resume && fs::exists(out / "evaluations.csv"))
      throw InvalidArgument((out / "evaluations.csv").string() +
                            " exists: continue the run with --resume, or choose another --out");
    return std::string();
  });
  tuning::RunOptions run;
  run.out = out;
  run.resume = o.resume;
  run.threads = threads;
  run.cluster = &cluster;  // under mpirun the ranks split the seeds; the root writes and reports
  if (!o.quiet && cluster.is_root()) {
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    run.progress = [last](const tuning::ProgressReport& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - *last < std::chrono::milliseconds(500) && p.evaluation != 1) return;
      *last = now;
      std::fprintf(stderr, "\r  %s iteration %d/%d  eval %d  objective %.6g  best %.6g  %.1f eval/s  ETA %.0f s      ",
                   p.period > 0 ? ("[period " + report::sig(p.period) + " s]").c_str() : "", p.iteration,
                   p.max_iterations, p.evaluation, p.value, p.best, p.evaluations_per_second, p.eta_seconds);
    };
  }
  if (spec.recordings) {
    // A recording that breaks the filter's conventions would have Q fitted to the error: refused
    // unless the user says to go on, and then the result says so.
    std::vector<std::string> failed;
    if (cluster.is_root()) failed = failed_checks(spec);
    if (!failed.empty() && !o.ignore_check) {
      std::string message = "study '" + spec.name + "': pre-flight checks failed (navtune check explains them; " +
                            "--ignore-check tunes anyway):";
      for (const auto& f : failed) message += "\n  " + f;
      throw InvalidArgument(message);
    }
    for (const auto& f : failed)
      std::cerr << "navtune: warning: pre-flight check failed, tuning anyway (--ignore-check): " << f << "\n";
    tuning::RecordingStudyResult result = tuning::run_recording_study(spec, run);
    result.checks_overridden = failed;
    if (!o.quiet) std::fprintf(stderr, "\n");
    log::write_text_file_atomically(out / "report.md", report::recording_tuning_report(spec, result, o.study));
    log::write_text_file_atomically(
        out / "filter.yaml",
        config::filter_to_yaml(result.tuned_filter, "navtune filter configuration tuned by study '" + spec.name +
                                                        "' (navtune " + kVersion + ")"));
    log::write_text_file_atomically(
        out / rl_file_name(result.tuned_filter),
        rl_export(with_topics(result.tuned_filter, spec.recordings->topics), (out / "tuned.yaml").string(), true));
    log::write_text_file_atomically(out / "tuned.yaml",
                                    config::recording_tuned_to_yaml(spec, result, o.study, "filter.yaml"));
    std::cout << "study '" << spec.name << "': " << result.optimizer.status << "; training objective "
              << report::sig(result.training_before, 6) << " -> " << report::sig(result.training_after, 6);
    for (std::size_t i = 0; i < result.before.size(); ++i) {
      const auto& b = result.before[i];
      const auto& a = result.after[i];
      std::cout << "\nheld out " << b.label << ": NLL " << report::sig(b.nll, 4) << " -> " << report::sig(a.nll, 4);
      if (b.reference_samples > 0)
        std::cout << ", horizontal RMS " << report::sig(b.horizontal_rms, 4) << " -> "
                  << report::sig(a.horizontal_rms, 4) << " m, final " << report::sig(b.final_horizontal_error, 4)
                  << " -> " << report::sig(a.final_horizontal_error, 4) << " m";
      for (std::size_t k = 0; k < b.parts.size(); ++k)
        std::cout << "\n  NIS " << b.parts[k].name << " " << report::sig(b.parts[k].nis_mean, 4) << " -> "
                  << report::sig(a.parts[k].nis_mean, 4) << " (dof " << report::sig(b.parts[k].nis_dof, 3) << ")";
    }
    if (!result.constraints.empty()) std::cout << "\nsubject to";
    print_constraints(result.constraints);
    std::cout << "\nwrote " << (out / "tuned.yaml").string() << ", filter.yaml, " << rl_file_name(result.tuned_filter)
              << ", report.md\n";
    return kExitOk;
  }
  const tuning::StudyResult result = tuning::run_study(spec, run);
  if (!cluster.is_root()) return kExitOk;
  if (!o.quiet) std::fprintf(stderr, "\n");
  write_study_outputs(spec, result, out, o.study);
  if (result.chosen < 0) {
    std::cout << "study '" << spec.name << "': no resurfacing period met the target; see "
              << (out / "report.md").string() << "\n";
    return kExitOk;
  }
  const tuning::TuneResult& c = result.candidates[static_cast<std::size_t>(result.chosen)];
  std::cout << "study '" << spec.name << "': " << c.optimizer.status << "; validation MSE x "
            << report::sig(c.validation_before.mse[0].mean) << " -> " << report::sig(c.validation_after.mse[0].mean)
            << ", y " << report::sig(c.validation_before.mse[1].mean) << " -> "
            << report::sig(c.validation_after.mse[1].mean)
            << (c.period > 0 ? ", period " + report::sig(c.period) + " s" : std::string());
  print_constraints(c.constraints);
  std::cout << "\nwrote " << (out / "tuned.yaml").string() << ", filter.yaml, " << rl_file_name(c.tuned_filter)
            << ", report.md\n";
  return kExitOk;
}

// The comparison of every tuned study under a directory against the configured (hand-set) filter
// and, where one study adds sensors to another, against each other.
int summarise_tuned(const std::string& dir, const std::string& out_file, bool force) {
  check_input_directory("summarise-tuned: the directory", dir);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / "tuned.yaml")) files.push_back(e.path() / "tuned.yaml");
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InvalidArgument("no */tuned.yaml under " + dir);
  check_output_file("--out", out_file, files);
  std::vector<report::TunedEntry> entries;
  std::vector<fs::path> filters;  // every file the summary reads is protected from --out
  for (const auto& f : files) {
    report::TunedEntry e;
    e.dir = f.parent_path().filename().string();
    e.record = config::load_tuned(f);
    e.filter = config::load_filter(f.parent_path() / e.record.filter_file);
    config::check_tuned_against_filter(f, e.record, e.filter, f.parent_path() / e.record.filter_file);
    filters.push_back(f.parent_path() / e.record.filter_file);
    entries.push_back(std::move(e));
  }
  check_output_file("--out", out_file, filters);
  check_replaceable_file("--out", out_file, {std::string(report::kTunedSummaryTitle)}, force);
  const std::string md = report::tuned_summary(entries);
  log::write_text_file_atomically(out_file, md);
  std::cout << md;
  return kExitOk;
}

}  // namespace

void register_tuning_commands(CLI::App& app) {
  auto t = std::make_shared<TuneOptions>();
  CLI::App* sub = app.add_subcommand("tune", "Tune a filter's Q/R (and the resurfacing period) with Ipopt or NLopt");
  sub->add_option("study", t->study, "Study YAML (tuning/studies/*.yaml)")->required();
  sub->add_option("--out", t->out, "Output directory (evaluation log, tuned.yaml, filter.yaml, ekf.yaml, report)")
      ->required();
  sub->add_flag("--resume", t->resume, "Continue an interrupted run from its evaluation log");
  sub->add_flag("--force", t->force, "Write into an existing directory that navtune tune did not make");
  sub->add_flag("-q,--quiet", t->quiet, "No progress line");
  sub->add_flag("--ignore-check", t->ignore_check,
                "Tune a recording study although a pre-flight check fails (recorded in tuned.yaml and the report)");
  sub->add_option("--threads", t->threads, "Worker threads (default: all cores); results do not depend on it");
  set_action(
      sub, [t]() { return tune(*t); }, true);

  auto sdir = std::make_shared<std::string>();
  auto sout = std::make_shared<std::string>();
  CLI::App* sm =
      app.add_subcommand("summarise-tuned", "Compare every tuned study in a directory with its configured filter");
  sm->add_option("dir", *sdir, "Directory of tuned study folders (tuning/tuned)")->required();
  sm->add_option("--out", *sout, "Markdown file to write")->required();
  auto sforce = std::make_shared<bool>(false);
  sm->add_flag("--force", *sforce, "Replace an --out file that navtune did not write");
  set_action(sm, [sdir, sout, sforce]() { return summarise_tuned(*sdir, *sout, *sforce); });

  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto ros1 = std::make_shared<bool>(false);
  CLI::App* ex = app.add_subcommand("export-rl", "Write a tuned filter as a robot_localization parameter file");
  ex->add_option("tuned", *in, "tuned.yaml written by navtune tune")->required();
  ex->add_option("--out", *out, "robot_localization parameter file to write")->required();
  ex->add_flag("--ros1", *ros1,
               "The same parameters flat, for a ROS 1 launch (<rosparam command=\"load\" file=...> inside the node)");
  auto eforce = std::make_shared<bool>(false);
  ex->add_flag("--force", *eforce, "Replace an --out file that navtune did not export");
  set_action(ex, [in, out, ros1, eforce]() {
    const tuning::TunedRecord record = config::load_tuned(*in);
    const fs::path filter_file = fs::path(*in).parent_path() / record.filter_file;
    check_output_file("--out", *out, {*in, filter_file});
    check_replaceable_file("--out", *out, {"# " + rl_export_title(false), "# " + rl_export_title(true)}, *eforce);
    const filter::FilterConfig cfg = config::load_filter(filter_file);
    config::check_tuned_against_filter(*in, record, cfg, filter_file);
    const std::string text = rl_export(with_topics(cfg, record.topics), *in, !record.topics.empty());
    log::write_text_file_atomically(*out, *ros1 ? ros1_flat(text) : text);
    std::cout << "wrote " << *out << "\n";
    return kExitOk;
  });
}

}  // namespace navtune::cli
