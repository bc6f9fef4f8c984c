// Tuning on recordings: the study loader's refusals, the reference objective against a hand
// computation on a synthetic log, the training part of a time split hidden from the training
// objective, and the committed results reproduced from their filter files.
#include "support/cli_runner.hpp"
#include "support/test_paths.hpp"

#include "navtune/config/filter_loader.hpp"
#include "navtune/config/study_loader.hpp"
#include "navtune/config/tuned_loader.hpp"
#include "navtune/config/tuned_writer.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/tuning/recording_study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace navtune {
namespace {

namespace fs = std::filesystem;
using tuning::RecordingEvaluator;

// A constant-velocity track: a body-frame twist of 1 m/s along x at 10 Hz from t = 0.1 s (the
// node drops samples stamped 0), and a position "reference" at 1 Hz.
log::MeasurementLog synthetic_log(const std::vector<std::array<double, 3>>& reference) {
  log::MeasurementLog log;
  log.manifest.scenario = "synthetic";
  log::SensorSeries vel;
  vel.info.name = "vel";
  vel.info.kind = log::SensorKind::Twist;
  vel.info.frame = "base_link";
  vel.info.rate_hz = 10;
  vel.table.columns = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int k = 1; k <= 60; ++k) {
    const double row[6] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    vel.table.append(0.1 * k, row);
  }
  log::SensorSeries ref;
  ref.info.name = "ref";
  ref.info.kind = log::SensorKind::Position;
  ref.info.frame = "local_enu";
  ref.info.rate_hz = 1;
  ref.table.columns = {"x", "y", "z"};
  for (const auto& r : reference) {
    const double row[3] = {r[1], r[2], 0.0};
    ref.table.append(r[0], row);
  }
  log.sensors = {vel, ref};
  return log;
}

filter::FilterConfig twist_filter(const testing::TempDir& dir) {
  testing::write_file(dir / "f.yaml",
                      "frequency: 10\nsensor_timeout: 0.1\ntwo_d_mode: false\n"
                      "process_noise_covariance: [1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, "
                      "1e-3, 1e-3, 1e-3, 1e-3]\n"
                      "twist0: vel\ntwist0_config: [false, false, false, false, false, false, true, true, true, "
                      "false, false, false, false, false, false]\n"
                      "twist0_covariance_source: variances\ntwist0_variances: [1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2]\n");
  return config::load_filter(dir / "f.yaml");
}

// The estimate is x = t - 0.1, y = 0. The reference at t = 1, 2, 3, 4 is that track offset
// sideways by +a, -a, -a, +a (centred: sum of offsets 0, sum of offset * x 0, so the best
// rotation is the one that undoes the reference's own), then rotated by 0.4 rad and moved: after
// the alignment the residual is a at every sample, so the objective is a^2.
TEST(RecordingStudy, ReferenceObjectiveMatchesAHandComputation) {
  const testing::TempDir dir("recording-ref");
  const double a = 0.25, theta = 0.4, c = std::cos(theta), s = std::sin(theta);
  const double offsets[4] = {a, -a, -a, a};
  std::vector<std::array<double, 3>> reference;
  for (int i = 0; i < 4; ++i) {
    const double t = 1.0 + i, x = t - 0.1, y = offsets[i];
    reference.push_back({t, c * x - s * y + 7.0, s * x + c * y - 3.0});
  }
  const filter::FilterConfig cfg = twist_filter(dir);
  const RecordingEvaluator ev(cfg, synthetic_log(reference), "ref");
  const tuning::FilterParameters p = tuning::parameters_of(cfg, ev.stream());
  EXPECT_NEAR(ev.reference_objective(p, -1e9, 1e9), a * a, 1e-9);
  // Only the samples in the window count: t = 1, 2 are offset +a, -a about a line, so the best
  // alignment tilts it and the objective drops below a^2.
  EXPECT_LT(ev.reference_objective(p, 0.0, 2.5), a * a - 1e-3);

  // Scoring with the alignment fitted on t <= 4 and applied to the same samples: RMS a, and the
  // last sample's error a.
  const tuning::WindowScore w = ev.score(p, -1e9, 1e9, -1e9, 1e9);
  EXPECT_EQ(w.reference_samples, 4u);
  EXPECT_NEAR(w.horizontal_rms, a, 1e-9);
  EXPECT_NEAR(w.final_horizontal_error, a, 1e-9);
  ASSERT_EQ(w.parts.size(), 1u);
  EXPECT_EQ(w.parts[0].updates, 59u);  // 60 samples, the first initialises
  EXPECT_NEAR(w.parts[0].nis_dof, 3.0, 0.0);
}

TEST(RecordingStudy, AlignmentRecoversARigidTransform) {
  std::vector<std::pair<double, double>> q = {{0, 0}, {1, 0}, {3, 2}, {-1, 4}}, p;
  tuning::Alignment2D truth;
  truth.theta = -1.1;
  truth.tx = 2.5;
  truth.ty = -4.0;
  for (const auto& v : q) p.push_back(truth.apply(v.first, v.second));
  const tuning::Alignment2D fit = tuning::fit_alignment(q, p);
  EXPECT_NEAR(fit.theta, truth.theta, 1e-12);
  EXPECT_NEAR(fit.tx, truth.tx, 1e-12);
  EXPECT_NEAR(fit.ty, truth.ty, 1e-12);
  EXPECT_THROW(tuning::fit_alignment({{0, 0}}, {{1, 1}}), InvalidArgument);
}

TEST(RecordingStudy, ReferenceMustNotBeFused) {
  const testing::TempDir dir("recording-fused");
  const filter::FilterConfig cfg = twist_filter(dir);
  EXPECT_THROW(RecordingEvaluator(cfg, synthetic_log({{1, 0, 0}}), "vel"), InvalidArgument);
  EXPECT_THROW(RecordingEvaluator(cfg, synthetic_log({{1, 0, 0}}), "nothing"), InvalidArgument);
}

// A time split: the training objective runs on the log cut at the split, so reference samples
// after it cannot change the training value; they do change the held-out score.
TEST(RecordingStudy, TrainingSeesOnlyTheTrainingWindow) {
  const testing::TempDir dir("recording-split");
  // At 10 Hz, between the twist's stamps (0.15 .. 5.95 s): 45 samples before the split at 4.6 s,
  // 14 after it (at least kMinWindowReferenceSamples each).
  auto reference = [](double late_offset) {
    std::vector<std::array<double, 3>> r;
    for (int i = 1; i <= 59; ++i) {
      const double t = 0.1 * i + 0.05;
      r.push_back({t, t - 0.1, i >= 46 ? late_offset : 0.1 * (i % 2)});
    }
    return r;
  };
  tuning::StudySpec spec;
  spec.name = "split";
  spec.file = dir / "study.yaml";
  spec.filter = twist_filter(dir);
  tuning::FreeGroup g;
  g.kind = tuning::FreeGroup::Kind::ProcessNoise;
  g.names = {"x", "vx"};
  g.lower = 1e-6;
  g.upper = 1.0;
  spec.free = {g};
  spec.optimizer.optimizer = "nlopt:LN_BOBYQA";
  spec.optimizer.max_evaluations = 6;
  auto run = [&](double late_offset, const std::string& out) {
    tuning::RecordingData d;
    d.mapping = "m.yaml";
    d.train = {{"synthetic", synthetic_log(reference(late_offset))}};
    d.train_until = 4.5 / 5.9;  // the span is 0.1 .. 6 s: the split falls at 4.6 s
    d.reference = "ref";
    spec.recordings = d;
    tuning::RunOptions options;
    options.out = dir / out;
    fs::create_directories(options.out);
    return tuning::run_recording_study(spec, options);
  };
  const tuning::RecordingStudyResult a = run(0.0, "a"), b = run(3.0, "b");
  EXPECT_NEAR(a.split_time, 4.6, 1e-12);
  EXPECT_EQ(a.training_before, b.training_before);
  EXPECT_EQ(a.training_after, b.training_after);
  EXPECT_EQ(a.history, b.history);
  ASSERT_EQ(a.after.size(), 1u);
  EXPECT_EQ(a.after[0].reference_samples, 14u);  // t = 4.65 .. 5.95
  EXPECT_GT(b.after[0].horizontal_rms, a.after[0].horizontal_rms + 1.0);

  // The library refuses what the loader refuses: a reference on whole validation recordings.
  tuning::StudySpec bad = spec;
  bad.recordings->train_until = 0.0;
  bad.recordings->validate = bad.recordings->train;
  tuning::RunOptions none;
  none.out = dir / "bad";
  EXPECT_THROW(tuning::run_recording_study(bad, none), InvalidArgument);

  // A held-out window too thin to score is refused at the split before anything is written: the
  // reference stops at 4.55 s but for t = 5 and 6, 2 samples after the split at 4.6 s.
  tuning::StudySpec thin = spec;
  std::vector<std::array<double, 3>> sparse;
  for (const auto& r : reference(0.0))
    if (r[0] < 4.6) sparse.push_back(r);
  sparse.push_back({5.0, 4.9, 0.0});
  sparse.push_back({6.0, 5.9, 0.0});
  thin.recordings->train.front().log = synthetic_log(sparse);
  tuning::RunOptions thin_out;
  thin_out.out = dir / "thin";
  fs::create_directories(thin_out.out);
  try {
    tuning::run_recording_study(thin, thin_out);
    ADD_FAILURE() << "a held-out window of 2 reference samples was scored";
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("recordings.split.train_until: the held-out window (4.6"), std::string::npos) << what;
    EXPECT_NE(what.find("s of synthetic holds 2 samples of the reference 'ref'; at least 10"), std::string::npos)
        << what;
  }
  EXPECT_TRUE(fs::is_empty(thin_out.out));

  // Resumable as scenario studies: a second run into the same directory is refused without
  // --resume, and with it retraces the recorded evaluations to the same result.
  EXPECT_THROW(run(0.0, "a"), IoError);
  tuning::RunOptions resume;
  resume.out = dir / "a";
  resume.resume = true;
  spec.recordings->train = {{"synthetic", synthetic_log(reference(0.0))}};
  const tuning::RecordingStudyResult c = tuning::run_recording_study(spec, resume);
  EXPECT_EQ(c.history, a.history);
  EXPECT_EQ(c.optimizer.x, a.optimizer.x);
  EXPECT_EQ(c.after[0].horizontal_rms, a.after[0].horizontal_rms);
}

// Study files: what makes no sense on recordings is refused at its key.
struct LoaderCase {
  const char* name;
  const char* yaml;  // after the common head
  const char* expected;
};

class RecordingStudyLoader : public ::testing::TestWithParam<LoaderCase> {};

TEST_P(RecordingStudyLoader, Refuses) {
  const testing::TempDir dir("recording-loader");
  const std::string head = "name: x\nfilter: " + testing::source_path("configs/filters/rl-bag1-ekf.yaml").string() +
                           "\nfree: {process_noise: {entries: all}}\n";
  const std::string mapping = testing::source_path("configs/recordings/test1.yaml").string();
  const std::string bag = testing::source_path("tests/data/recordings/test1.bag").string();
  std::string body = GetParam().yaml;
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"MAPPING", mapping}, {"BAG", bag}})
    for (std::size_t at; (at = body.find(from)) != std::string::npos;) body.replace(at, from.size(), to);
  testing::write_file(dir / "s.yaml", head + body);
  try {
    config::load_study(dir / "s.yaml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().expected), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RecordingStudyLoader,
    ::testing::Values(
        LoaderCase{"seeds",
                   "recordings: {mapping: MAPPING, train: [BAG], split: {train_until: 0.5}}\n"
                   "objective: {kind: innovation_nll}\ntraining_seeds: [1]\n",
                   "'training_seeds'"},
        LoaderCase{"no_held_out", "recordings: {mapping: MAPPING, train: [BAG]}\nobjective: {kind: innovation_nll}\n",
                   "'recordings.validate'"},
        LoaderCase{"split_and_validate",
                   "recordings: {mapping: MAPPING, train: [BAG], validate: [other.bag], split: {train_until: 0.5}}\n"
                   "objective: {kind: innovation_nll}\n",
                   "either validate recordings or a time split"},
        LoaderCase{"split_out_of_range",
                   "recordings: {mapping: MAPPING, train: [BAG], split: {train_until: 1}}\nobjective: {kind: "
                   "innovation_nll}\n",
                   "'recordings.split.train_until'"},
        LoaderCase{"mse_without_reference", "recordings: {mapping: MAPPING, train: [BAG], split: {train_until: 0.5}}\n",
                   "a recording has no truth"},
        LoaderCase{"reference_with_gradient",
                   "recordings: {mapping: MAPPING, train: [BAG], split: {train_until: 0.5}, reference: {sensor: gps}}\n"
                   "optimizer: {name: ipopt}\n",
                   "'optimizer.name'"},
        LoaderCase{"reference_fused",
                   "recordings: {mapping: MAPPING, train: [BAG], split: {train_until: 0.5}, reference: {sensor: imu}}\n"
                   "optimizer: {name: \"nlopt:LN_BOBYQA\"}\n",
                   "the filter fuses 'imu'"},
        LoaderCase{"reference_unknown",
                   "recordings: {mapping: MAPPING, train: [BAG], split: {train_until: 0.5}, reference: {sensor: "
                   "gnss}}\noptimizer: {name: \"nlopt:LN_BOBYQA\"}\n",
                   "has no sensor 'gnss'"},
        LoaderCase{"split_training_window_empty",
                   "recordings: {mapping: MAPPING, train: [BAG], split: {train_until: 1e-9}}\n"
                   "objective: {kind: innovation_nll}\n",
                   "'recordings.split.train_until': the training window"},
        LoaderCase{"split_held_out_window_empty",
                   "recordings: {mapping: MAPPING, train: [BAG], split: {train_until: 0.999999999}}\n"
                   "objective: {kind: innovation_nll}\n",
                   "samples of the sensors the filter fuses; at least 10 are needed to score it"},
        LoaderCase{"reference_without_split",
                   "recordings: {mapping: MAPPING, train: [BAG], validate: [other.bag], reference: {sensor: gps}}\n"
                   "optimizer: {name: \"nlopt:LN_BOBYQA\"}\n",
                   "on the training part of the same recording"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RecordingStudyLoader, RefusesATunedR) {
  const testing::TempDir dir("recording-loader-r");
  testing::write_file(dir / "s.yaml",
                      "name: x\nfilter: " + testing::source_path("configs/filters/rl-bag1-ekf.yaml").string() +
                          "\nfree: {measurement_scale: {entries: all}}\nobjective: {kind: innovation_nll}\n"
                          "recordings: {mapping: " +
                          testing::source_path("configs/recordings/test1.yaml").string() +
                          ", train: [a.bag], split: {train_until: 0.5}}\n");
  try {
    config::load_study(dir / "s.yaml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("free process_noise"), std::string::npos) << e.what();
  }
}

// navtune tune on a study naming a bag (a short budget), then export-rl: the exported file is the
// tuned Q with the recording's topics as the inputs, and it reads back as the tuned filter.
TEST(RecordingStudyCli, TuneAndExport) {
  const testing::TempDir dir("recording-cli");
  testing::write_file(
      dir / "study.yaml",
      "name: mini\nfilter: " + testing::source_path("configs/filters/sonia-auv7-ekf.yaml").string() +
          "\nrecordings:\n  mapping: " + testing::source_path("configs/recordings/sonia-auv7.yaml").string() +
          "\n  train: [" + testing::source_path("tests/data/recordings/x15_2017-11-18-22-17-01.bag").string() +
          "]\n  split: {train_until: 0.5}\nfree: {process_noise: {entries: [vx, vy, vz]}}\n"
          "objective: {kind: innovation_nll}\noptimizer: {name: ipopt, max_iterations: 3}\n");
  const auto t = testing::run_cli("tune " + (dir / "study.yaml").string() + " -q --out " + (dir / "t").string(), dir);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("held out"), std::string::npos) << t.out;
  const auto e = testing::run_cli(
      "export-rl " + (dir / "t" / "tuned.yaml").string() + " --out " + (dir / "rl.yaml").string(), dir);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::string text = testing::read_file(dir / "rl.yaml");
  EXPECT_NE(text.find("twist0: /provider_dvl/dvl_twist\n"), std::string::npos) << text;
  EXPECT_NE(text.find("imu0: /provider_imu/imu\n"), std::string::npos) << text;
  EXPECT_EQ(text, testing::read_file(dir / "t" / "ekf.yaml"));
  const filter::FilterConfig tuned = config::load_filter(dir / "t" / "filter.yaml");
  const filter::FilterConfig rl = config::load_filter(dir / "rl.yaml");
  EXPECT_EQ(rl.base.process_noise_covariance, tuned.base.process_noise_covariance);
  const tuning::TunedRecord record = config::load_tuned(dir / "t" / "tuned.yaml");
  ASSERT_EQ(record.values.count("Q.vx"), 1u);
  EXPECT_EQ(record.values.at("Q.vx"), tuned.base.process_noise_covariance(6, 6));
  EXPECT_EQ(record.topics.at("depth"), "/provider_dvl/dvl_pressure");
  // The tuned filter's consistency on the held-out part: the innovation tests, no NEES (no truth);
  // and the report's table.
  ASSERT_TRUE(record.consistency);
  EXPECT_TRUE(record.consistency->innovations);
  EXPECT_FALSE(record.consistency->nees_horizontal || record.consistency->nees_pose);
  ASSERT_FALSE(record.consistency->inputs.empty());
  EXPECT_FALSE(record.consistency->inputs.front().components.empty());
  EXPECT_GT(record.consistency->inputs.front().nis.updates, 0u);
  EXPECT_NE(testing::read_file(dir / "t" / "report.md").find("## Consistency"), std::string::npos);

  // --ros1: the same parameters flat, as a ROS 1 launch loads them inside the node.
  const auto f = testing::run_cli(
      "export-rl " + (dir / "t" / "tuned.yaml").string() + " --ros1 --out " + (dir / "rl1.yaml").string(), dir);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const std::string flat = testing::read_file(dir / "rl1.yaml");
  EXPECT_EQ(flat.find("ros__parameters"), std::string::npos) << flat;
  EXPECT_NE(flat.find("\nfrequency: 30\n"), std::string::npos) << flat;
  EXPECT_NE(flat.find("\ntwist0: /provider_dvl/dvl_twist\n"), std::string::npos) << flat;
  EXPECT_NE(flat.find("rosrun tf2_ros static_transform_publisher"), std::string::npos) << flat;
  const filter::FilterConfig rl1 = config::load_filter(dir / "rl1.yaml");
  EXPECT_EQ(rl1.base.process_noise_covariance, tuned.base.process_noise_covariance);
  ASSERT_EQ(rl1.inputs.size(), tuned.inputs.size());
  for (std::size_t i = 0; i < rl1.inputs.size(); ++i) EXPECT_EQ(rl1.inputs[i].config, tuned.inputs[i].config);
}

// The committed results: the held-out scores of the configured filter and of the committed tuned
// filter (filter.yaml), recomputed, must be the committed tuned.yaml's to the last digit.
class CommittedRecordingStudy : public ::testing::TestWithParam<const char*> {};

TEST_P(CommittedRecordingStudy, Reproduces) {
  const std::string name = GetParam();
  const fs::path tuned_dir = testing::source_path("tuning/tuned/recordings/" + name);
  const tuning::StudySpec spec = config::load_study(testing::source_path("tuning/studies/" + name + ".yaml"));
  const tuning::TunedRecord record = config::load_tuned(tuned_dir / "tuned.yaml");
  const filter::FilterConfig tuned = config::load_filter(tuned_dir / record.filter_file);
  config::check_tuned_against_filter(tuned_dir / "tuned.yaml", record, tuned, tuned_dir / record.filter_file);
  const tuning::RecordingData& d = *spec.recordings;
  std::vector<tuning::WindowScore> before, after;
  auto score = [&](const tuning::RecordingLog& r, double from, double split) {
    const RecordingEvaluator configured(spec.filter, r.log, d.reference);
    const RecordingEvaluator own(tuned, r.log, d.reference);
    const auto [a, b] = log::log_span(r.log);
    const double inf = std::numeric_limits<double>::infinity();
    tuning::WindowScore x =
        configured.score(tuning::parameters_of(spec.filter, configured.stream()), from, inf, -inf, split);
    tuning::WindowScore y = own.score(tuning::parameters_of(tuned, own.stream()), from, inf, -inf, split);
    x.label = y.label =
        r.name +
        (d.train_until > 0.0 ? ", after the first " + shortest(std::round((split - a) * 10.0) / 10.0) + " s" : "");
    x.from = y.from = std::max(from, a) - a;
    x.to = y.to = b - a;
    before.push_back(x);
    after.push_back(y);
  };
  if (d.train_until > 0.0) {
    const auto [a, b] = log::log_span(d.train.front().log);
    const double split = a + d.train_until * (b - a);
    score(d.train.front(), std::nextafter(split, std::numeric_limits<double>::infinity()), split);
  } else {
    for (const auto& r : d.validate)
      score(r, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  }
  const std::string committed = testing::read_file(tuned_dir / "tuned.yaml");
  EXPECT_NE(committed.find(config::recording_held_out_yaml(before, after)), std::string::npos)
      << config::recording_held_out_yaml(before, after);
  // The committed robot_localization files are what export-rl writes from the committed tuned.yaml.
  const testing::TempDir scratch("recording-committed");
  const std::string rel = "tuning/tuned/recordings/" + name + "/tuned.yaml";
  for (const auto& [flag, file] : {std::pair<std::string, std::string>{"", "ekf.yaml"}, {" --ros1", "ekf-ros1.yaml"}}) {
    const auto r = testing::run_cli("export-rl " + rel + flag + " --out " + (scratch / file).string(), scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(testing::read_file(scratch / file), testing::read_file(tuned_dir / file)) << file;
  }
  // Tuning helped where it was scored: the held-out likelihood (or the reference error) is lower.
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (d.reference.empty())
      EXPECT_LT(after[i].nll, before[i].nll);
    else
      EXPECT_LT(after[i].horizontal_rms, before[i].horizontal_rms);
  }
}

INSTANTIATE_TEST_SUITE_P(Studies, CommittedRecordingStudy, ::testing::Values("sonia-auv7-likelihood", "rl-test1-gps"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace navtune
