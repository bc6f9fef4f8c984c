// Tuning studies end to end: parameter space, evaluation log and resume, the tune and export-rl
// commands, and regression tests on the committed tuned filters.
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/config/study_loader.hpp"
#include "navtune/config/tuned_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/eval/consistency.hpp"
#include "navtune/eval/experiment.hpp"
#include "navtune/sim/simulator.hpp"
#include "navtune/tuning/tuned_file.hpp"
#include "navtune/tuning/tuner.hpp"
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace navtune::tuning {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

filter::MeasurementStream stream_with_parts(std::vector<std::string> names) {
  filter::MeasurementStream s;
  for (const auto& n : names) {
    filter::MeasurementPart p;
    p.name = n;
    s.parts.push_back(p);
  }
  return s;
}

// Q 0.3 and P0 1e-9 on every state, scales 1 and 2 on two measurement parts.
FilterParameters two_part_parameters() {
  FilterParameters p;
  p.process_noise_diagonal = StateVector::Constant(0.3);
  p.initial_covariance_diagonal = StateVector::Constant(1e-9);
  p.measurement_scale = {1.0, 2.0};
  return p;
}

TEST(ParameterSpace, ResolvesNamesAndMapsLogScaleBothWays) {
  const FilterParameters base = two_part_parameters();
  const auto stream = stream_with_parts({"imu0.orientation", "pose1"});
  std::vector<FreeGroup> groups(2);
  groups[0].kind = FreeGroup::Kind::ProcessNoise;
  groups[0].names = {"x", "vy"};
  groups[1].kind = FreeGroup::Kind::MeasurementScale;
  groups[1].names = {"pose1"};
  groups[1].lower = 1e-2;
  groups[1].upper = 1e2;
  const ParameterSpace space(base, groups, stream);
  ASSERT_EQ(space.size(), 3u);
  EXPECT_EQ(space.parameters()[0].name, "Q.x");
  EXPECT_EQ(space.parameters()[1].name, "Q.vy");
  EXPECT_EQ(space.parameters()[2].name, "R.pose1");
  const std::vector<double> x = space.start();
  EXPECT_DOUBLE_EQ(x[0], std::log(0.3));
  EXPECT_DOUBLE_EQ(x[2], std::log(2.0));
  const FilterParameters back = space.from_x({std::log(0.5), std::log(0.7), std::log(3.0)});
  EXPECT_NEAR(back.process_noise_diagonal[kX], 0.5, 1e-15);
  EXPECT_NEAR(back.process_noise_diagonal[kVy], 0.7, 1e-15);
  EXPECT_DOUBLE_EQ(back.process_noise_diagonal[kY], 0.3);  // not free: unchanged
  EXPECT_NEAR(back.measurement_scale[1], 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(back.measurement_scale[0], 1.0);
  // Chain rule: d f / d log v = v d f / d v.
  FilterParameters g = base;
  g.process_noise_diagonal.setZero();
  g.process_noise_diagonal[kX] = 2.0;
  g.measurement_scale = {5.0, 7.0};
  const std::vector<double> gx = space.gradient_in_x(x, g);
  EXPECT_NEAR(gx[0], 2.0 * 0.3, 1e-15);
  EXPECT_NEAR(gx[1], 0.0, 0.0);
  EXPECT_NEAR(gx[2], 7.0 * 2.0, 1e-14);
  EXPECT_DOUBLE_EQ(space.lower()[2], std::log(1e-2));
  groups[1].names = {"pose9"};
  EXPECT_THROW(ParameterSpace(base, groups, stream), InvalidArgument);
}

TEST(ParameterSpace, AStartValueForAnUnknownOrFixedParameterIsAnError) {
  const FilterParameters base = two_part_parameters();
  const auto stream = stream_with_parts({"imu0.orientation", "pose1"});
  std::vector<FreeGroup> groups(2);
  groups[0].kind = FreeGroup::Kind::ProcessNoise;
  groups[0].names = {"x", "vy"};
  groups[1].kind = FreeGroup::Kind::MeasurementScale;
  groups[1].names = {"all"};
  // A known, free name is taken (and clamped into its bounds).
  const ParameterSpace ok(base, groups, stream, {{"Q.vy", 0.25}, {"R.pose1", 1e9}});
  EXPECT_DOUBLE_EQ(ok.start()[1], std::log(0.25));
  EXPECT_DOUBLE_EQ(ok.start()[3], std::log(groups[1].upper));
  const auto message = [&](const std::map<std::string, double>& start) -> std::string {
    try {
      ParameterSpace(base, groups, stream, start);
    } catch (const InvalidArgument& e) {
      return e.what();
    }
    return "no error";
  };
  // A typo: named, with every valid name listed.
  const std::string typo = message({{"Q.vy", 0.25}, {"R.pose_1", 5.0}});
  EXPECT_NE(typo.find("'R.pose_1'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("no such parameter"), std::string::npos) << typo;
  EXPECT_NE(typo.find("Q.x, Q.vy, R.imu0.orientation, R.pose1"), std::string::npos) << typo;
  // A real parameter that this study keeps fixed would be ignored just as silently.
  const std::string fixed = message({{"Q.y", 0.25}});
  EXPECT_NE(fixed.find("'Q.y'"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("not free"), std::string::npos) << fixed;
  EXPECT_NE(message({{"P0.x", 1.0}}).find("not free"), std::string::npos);
}

TEST(ParameterSpace, VariancesThemselvesAreTheDeclaredVarianceTimesTheScale) {
  const FilterParameters base = two_part_parameters();
  auto stream = stream_with_parts({"imu0.orientation", "pose1"});
  stream.parts[1].indices = {kX, kY};
  stream.parts[1].variance[kX] = stream.parts[1].variance[kY] = 0.25;  // the USBL's declared 0.5 m sigma
  stream.parts[0].indices = {kRoll, kPitch};
  stream.parts[0].variance[kRoll] = 1e-4;
  stream.parts[0].variance[kPitch] = 4e-4;
  std::vector<FreeGroup> groups(1);
  groups[0].kind = FreeGroup::Kind::MeasurementVariance;
  groups[0].names = {"pose1"};
  groups[0].lower = 1e-2;
  groups[0].upper = 1e2;
  const ParameterSpace space(base, groups, stream);
  ASSERT_EQ(space.size(), 1u);
  EXPECT_EQ(space.parameters()[0].name, "Rvar.pose1");
  EXPECT_DOUBLE_EQ(space.start()[0], std::log(0.5));   // scale 2 on 0.25 m^2
  EXPECT_DOUBLE_EQ(space.lower()[0], std::log(1e-2));  // bounds in m^2
  EXPECT_NEAR(space.from_x({std::log(4.0)}).measurement_scale[1], 16.0, 1e-14);
  // d f / d log v = v (d f / d s) / 0.25 = s d f / d s, the same as for the log scale.
  FilterParameters g = base;
  g.process_noise_diagonal.setZero();
  g.measurement_scale = {0.0, 3.0};
  EXPECT_NEAR(space.gradient_in_x({std::log(4.0)}, g)[0], 16.0 * 3.0, 1e-13);
  // Start values and the tuned record are in m^2 as well, clamped into the bounds.
  EXPECT_DOUBLE_EQ(ParameterSpace(base, groups, stream, {{"Rvar.pose1", 1e3}}).start()[0], std::log(1e2));
  const auto message = [&](const std::vector<FreeGroup>& gs) -> std::string {
    try {
      ParameterSpace(base, gs, stream);
    } catch (const InvalidArgument& e) {
      return e.what();
    }
    return "no error";
  };
  // One variance cannot set entries declared with different ones.
  groups[0].names = {"imu0.orientation"};
  EXPECT_NE(message(groups).find("'imu0.orientation'"), std::string::npos) << message(groups);
  EXPECT_NE(message(groups).find("measurement_scale instead"), std::string::npos);
  // A part's scale and its variance are one parameter.
  groups[0].names = {"pose1"};
  groups.push_back(groups[0]);
  groups[1].kind = FreeGroup::Kind::MeasurementScale;
  EXPECT_NE(message(groups).find("the same parameter"), std::string::npos) << message(groups);
}

TEST(EvaluationLog, RecordsReadBackBitExactlyAndForeignLogsAreRefused) {
  TempDir dir("evallog");
  const fs::path f = dir / "evaluations.csv";
  {
    EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", false);
    log.append({0, 0.0, {0.1, -2.0 / 3.0}, 1.0 / 3.0, {}, {}, {}});
    log.append({0, 0.0, {0.1, -2.0 / 3.0}, 1.0 / 3.0, {1e-300, -0.0}, {}, {}});
    log.append({1, 5.0, {0.2, 0.3}, 4.0, {}, {}, {}});
  }
  EXPECT_THROW(EvaluationLog(f, {"Q.x", "R.pose1"}, "abc", false), IoError);
  EXPECT_THROW(EvaluationLog(f, {"Q.x", "R.pose1"}, "other-inputs", true), DataError);
  EXPECT_THROW(EvaluationLog(f, {"Q.x", "R.pose2"}, "abc", true), DataError);
  // A run killed while writing leaves a torn last line: it is dropped on resume.
  std::ofstream(f, std::ios::app) << "1,5,0.12";
  EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", true);
  EXPECT_EQ(log.recorded(), 3u);
  const Evaluation* e = log.find(0, {0.1, -2.0 / 3.0}, true);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->value, 1.0 / 3.0);
  EXPECT_EQ(e->gradient[0], 1e-300);
  EXPECT_EQ(log.find(1, {0.2, 0.3}, true), nullptr);  // recorded without gradient
  EXPECT_NE(log.find(1, {0.2, 0.3}, false), nullptr);
  EXPECT_EQ(log.find(0, {0.2, 0.3}, false), nullptr);  // another candidate
}

// A small study on a short mission, tuned by the CLI as a user would.
struct SmallStudy {
  TempDir dir{"study"};
  fs::path file;
  SmallStudy(const std::string& optimizer = "nlopt:LD_LBFGS", const std::string& extra = "") {
    std::string scenario = testing::read_file(testing::source_path("configs/scenarios/paper.yaml"));
    scenario.replace(scenario.find("waypoints: [[0, 0], [30, 0], [30, 20], [0, 20], [0, 2]]"), 55,
                     "waypoints: [[0, 0], [12, 0], [12, 8]]");
    testing::write_file(dir / "short.yaml", scenario);
    file = dir / "study.yaml";
    testing::write_file(file, "name: small\nscenario: short.yaml\npreset: as-run\nfilter: " +
                                  testing::source_path("configs/filters/paper-imu-dvl-usbl.yaml").string() +
                                  "\nfree:\n  process_noise: {entries: [x, y, vx, vy]}\n"
                                  "  measurement_scale: {entries: [pose1, twist0], bounds: [1.0e-2, 1.0e4]}\n"
                                  "optimizer: {name: " +
                                  optimizer +
                                  ", max_iterations: 6, max_evaluations: 10}\n"
                                  "training_seeds: {first: 11, count: 2}\nvalidation_seeds: {first: 21, count: 3}\n" +
                                  extra);
  }
};

TEST(TuneCli, AMultiStartRunRecordsEveryStartAndResumesToTheSameFiles) {
  SmallStudy s("ipopt", "starts: {count: 3, spread: 1.0, seed: 2}\n");
  const auto r = testing::run_cli("tune " + s.file.string() + " -q --out " + (s.dir / "a").string(), s.dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const TunedRecord rec = config::load_tuned(s.dir / "a" / "tuned.yaml");
  ASSERT_EQ(rec.search.starts.size(), 3u);
  EXPECT_EQ(rec.search.starts[0].origin, "configured");
  EXPECT_EQ(rec.search.starts[1].origin, "perturbed");
  // The chosen start has the lowest objective, and it is the recorded optimum.
  const auto& chosen = rec.search.starts[static_cast<std::size_t>(rec.search.chosen_start)];
  for (const auto& start : rec.search.starts) EXPECT_LE(chosen.value, start.value);
  EXPECT_EQ(chosen.value, rec.training_after);
  int evaluations = 0;
  for (const auto& start : rec.search.starts) evaluations += start.evaluations;
  EXPECT_EQ(rec.evaluations, evaluations);
  EXPECT_EQ(rec.search.converged, chosen.converged);
  EXPECT_EQ(rec.search.screening.size(), 6u);  // screening is on by default, every parameter listed
  // Interrupted during the other starts (their evaluations are appended after the last one, so
  // the log ends after the first start's): the resumed run writes the same files.
  const std::string log = testing::read_file(s.dir / "a" / "evaluations.csv");
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i] == '\n') ends.push_back(i);
  fs::create_directories(s.dir / "b");
  testing::write_file(s.dir / "b" / "evaluations.csv", log.substr(0, ends[2 + (ends.size() - 2) / 2] + 1));
  testing::write_file(s.dir / "b" / ".navtune-output", "tune\n");  // as the interrupted run left it
  const auto resumed =
      testing::run_cli("tune " + s.file.string() + " -q --resume --out " + (s.dir / "b").string(), s.dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  for (const char* f : {"tuned.yaml", "report.md", "evaluations.csv"})
    EXPECT_EQ(testing::read_file(s.dir / "b" / f), testing::read_file(s.dir / "a" / f)) << f;
}

TEST(TuneCli, WritesTheTunedFilesAndAResumedRunEndsTheSame) {
  SmallStudy s("ipopt");  // Ipopt also logs value-only evaluations (line searches)
  const auto r = testing::run_cli("tune " + s.file.string() + " -q --out " + (s.dir / "a").string(), s.dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"tuned.yaml", "filter.yaml", "ekf.yaml", "report.md", "evaluations.csv", "convergence.png"})
    EXPECT_TRUE(fs::exists(s.dir / "a" / f)) << f;
  const TunedRecord rec = config::load_tuned(s.dir / "a" / "tuned.yaml");
  EXPECT_EQ(rec.values.size(), 6u);
  EXPECT_LE(rec.training_after, rec.training_before);
  EXPECT_EQ(rec.validation_seeds, (std::vector<std::uint64_t>{21, 22, 23}));
  EXPECT_NE(testing::read_file(s.dir / "a" / "tuned.yaml").find("validation: {first: 21, count: 3}"),
            std::string::npos);
  EXPECT_FALSE(rec.status.empty());
  EXPECT_EQ(rec.scenario, "paper (as-run)");
  // The per-seed record is what the means were taken over.
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(rec.validation_tuned_per_seed[k].size(), 3u);
    double sum = 0;
    for (double v : rec.validation_tuned_per_seed[k]) sum += v;
    EXPECT_NEAR(sum / 3, rec.validation_tuned[k], 1e-15 * rec.validation_tuned[k]) << k;
  }
  // The consistency section is the tuned filter's on the validation seeds, pooled: the written
  // filter.yaml replayed over them gives the same tests (to rounding: its R is written as
  // variances) and verdicts; the report has the table.
  ASSERT_TRUE(rec.consistency);
  EXPECT_EQ(rec.consistency->runs, 3u);
  ASSERT_TRUE(rec.consistency->nees_horizontal && rec.consistency->nees_pose);
  EXPECT_EQ(rec.consistency->nees_pose->runs, 3u);
  {
    eval::ExperimentSpec spec;
    spec.seeds = rec.validation_seeds;
    spec.runs.push_back(
        {"tuned", "", config::load_study(s.file).scenario, config::load_filter(s.dir / "a" / "filter.yaml")});
    const eval::Consistency again = eval::run_experiment(spec).runs[0].consistency;
    ASSERT_EQ(again.inputs.size(), rec.consistency->inputs.size());
    for (std::size_t i = 0; i < again.inputs.size(); ++i) {
      const eval::InputResult &a = again.inputs[i], &b = rec.consistency->inputs[i];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.nis.updates, b.nis.updates) << a.name;
      EXPECT_NEAR(a.nis.mean, b.nis.mean, 1e-9 * b.nis.mean) << a.name;
      EXPECT_EQ(a.nis.verdict, b.nis.verdict) << a.name;
      EXPECT_EQ(a.verdict, b.verdict) << a.name;
      ASSERT_EQ(a.components.size(), b.components.size()) << a.name;
    }
    EXPECT_EQ(again.verdict, rec.consistency->verdict);
  }
  EXPECT_NE(testing::read_file(s.dir / "a" / "report.md").find("## Consistency"), std::string::npos);

  // Interrupt: keep the header and the first half of the evaluations plus a torn line.
  const std::string log = testing::read_file(s.dir / "a" / "evaluations.csv");
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i] == '\n') ends.push_back(i);
  ASSERT_GT(ends.size(), 6u);
  const std::size_t keep = ends[2 + (ends.size() - 2) / 2];
  fs::create_directories(s.dir / "b");
  testing::write_file(s.dir / "b" / "evaluations.csv", log.substr(0, keep + 1) + "0,0,0.5");
  testing::write_file(s.dir / "b" / ".navtune-output", "tune\n");  // as the interrupted run left it
  const auto again = testing::run_cli("tune " + s.file.string() + " -q --out " + (s.dir / "b").string(), s.dir);
  EXPECT_NE(again.exit_code, 0);  // an existing log without --resume is refused
  const auto resumed =
      testing::run_cli("tune " + s.file.string() + " -q --resume --out " + (s.dir / "b").string(), s.dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(testing::read_file(s.dir / "b" / "tuned.yaml"), testing::read_file(s.dir / "a" / "tuned.yaml"));
  EXPECT_EQ(testing::read_file(s.dir / "b" / "evaluations.csv"), log);
}

// The study subject to the horizontal NEES band: where the free optimum is overconfident (its
// training NEES per dof below the band), the constrained one stays inside; the record's band is
// the chi-square band of 2 seeds x 2 dof and its training value is what the tuned filter gives
// (recomputed here); and a run resumed from half its log (measures and their gradients read back)
// writes the same files.
TEST(TuneCli, AStudySubjectToTheNeesBandEndsInsideItWhereTheFreeOptimumDoesNot) {
  SmallStudy constrained("ipopt", "objective: {kind: mse, weights: {x: 1, y: 1}, subject_to: {nees: [horizontal]}}\n");
  SmallStudy free("ipopt");
  for (SmallStudy* s : {&constrained, &free}) {
    std::string text = testing::read_file(s->file);
    text.replace(text.find("max_iterations: 6, max_evaluations: 10"), 38, "max_iterations: 60, max_evaluations: 200");
    testing::write_file(s->file, text);
    const auto r =
        testing::run_cli("tune " + s->file.string() + " -q --threads 1 --out " + (s->dir / "a").string(), s->dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const TunedRecord with = config::load_tuned(constrained.dir / "a" / "tuned.yaml");
  const TunedRecord without = config::load_tuned(free.dir / "a" / "tuned.yaml");
  EXPECT_TRUE(without.constraints.empty());
  ASSERT_EQ(with.constraints.size(), 1u);
  const TunedRecord::Constraint& c = with.constraints[0];
  EXPECT_EQ(c.measure, "nees_horizontal");
  const eval::Band band = eval::chi2_mean_band(4, 4);
  EXPECT_EQ(c.band.lower, band.lower);
  EXPECT_EQ(c.band.upper, band.upper);
  EXPECT_TRUE(c.satisfied);
  EXPECT_GE(std::log(c.training), std::log(c.band.lower) - kConstraintTolerance);
  EXPECT_LE(std::log(c.training), std::log(c.band.upper) + kConstraintTolerance);

  // The training measure of each tuned filter, from its written filter.yaml.
  const StudySpec spec = config::load_study(constrained.file);
  const auto training_nees = [&](const fs::path& filter_file) {
    const TrainingObjective t(spec.scenario, config::load_filter(filter_file), spec.training_seeds, spec.objective, 1);
    return t.evaluate(t.base(), false).measures.at(0);
  };
  EXPECT_NEAR(training_nees(constrained.dir / "a" / "filter.yaml"), c.training, 1e-9 * c.training);
  const double free_nees = training_nees(free.dir / "a" / "filter.yaml");
  EXPECT_LT(free_nees, c.band.lower) << "the free optimum is inside the band: the constraint is not tested here";
  EXPECT_GE(with.training_after, without.training_after * (1 - 1e-9));  // consistency costs, it never pays

  const std::string log = testing::read_file(constrained.dir / "a" / "evaluations.csv");
  EXPECT_NE(log.find(",m:nees_horizontal,gm:nees_horizontal:Q.x,"), std::string::npos);
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i] == '\n') ends.push_back(i);
  fs::create_directories(constrained.dir / "b");
  testing::write_file(constrained.dir / "b" / "evaluations.csv", log.substr(0, ends[2 + (ends.size() - 2) / 2] + 1));
  testing::write_file(constrained.dir / "b" / ".navtune-output", "tune\n");  // as the interrupted run left it
  const auto resumed = testing::run_cli(
      "tune " + constrained.file.string() + " -q --resume --threads 1 --out " + (constrained.dir / "b").string(),
      constrained.dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  for (const char* f : {"tuned.yaml", "report.md", "evaluations.csv"})
    EXPECT_EQ(testing::read_file(constrained.dir / "b" / f), testing::read_file(constrained.dir / "a" / f)) << f;
  EXPECT_NE(
      testing::read_file(constrained.dir / "a" / "report.md").find("Subject to each measure over the 2 training seeds"),
      std::string::npos);
}

// A bound far below the tape checkpoints every gradient: the same optimiser path (every value and
// gradient bit), so the same tuned values, and the report states the bound and its segments.
TEST(TuneCli, ACheckpointedStudyTunesToTheSameValuesAndReportsItsMemory) {
  SmallStudy s("nlopt:LD_LBFGS");
  const auto plain = testing::run_cli("tune " + s.file.string() + " -q --out " + (s.dir / "plain").string(), s.dir);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  testing::write_file(s.file, testing::read_file(s.file) + "gradient: {tape_memory_mb: 0.05}\n");
  const auto cut = testing::run_cli("tune " + s.file.string() + " -q --out " + (s.dir / "cut").string(), s.dir);
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  const TunedRecord a = config::load_tuned(s.dir / "plain" / "tuned.yaml");
  const TunedRecord b = config::load_tuned(s.dir / "cut" / "tuned.yaml");
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.training_before, b.training_before);
  EXPECT_EQ(a.training_after, b.training_after);
  // The evaluation logs differ only in their header's input hash (the study file changed).
  const auto body = [](const std::string& text) { return text.substr(text.find('\n')); };
  EXPECT_EQ(body(testing::read_file(s.dir / "cut" / "evaluations.csv")),
            body(testing::read_file(s.dir / "plain" / "evaluations.csv")));
  EXPECT_EQ(testing::read_file(s.dir / "plain" / "report.md").find("Gradient memory"), std::string::npos);
  const std::string report = testing::read_file(s.dir / "cut" / "report.md");
  EXPECT_NE(report.find("Gradient memory: tape bound 0.05 MB per seed; a seed's tape takes at most 0.05 MB in "),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("checkpointed segments"), std::string::npos) << report;
}

TEST(TuneCli, ATunedVarianceIsTheVarianceTheTunedFilterDeclares) {
  SmallStudy s("nlopt:LD_LBFGS");
  std::string study = testing::read_file(s.file);
  const std::string scales = "  measurement_scale: {entries: [pose1, twist0], bounds: [1.0e-2, 1.0e4]}";
  ASSERT_NE(study.find(scales), std::string::npos);
  study.replace(study.find(scales), scales.size(),
                "  measurement_variance: {entries: [pose1], bounds: [1.0e-2, 1.0e3]}");
  testing::write_file(s.file, study);
  const auto r = testing::run_cli("tune " + s.file.string() + " -q --out " + (s.dir / "v").string(), s.dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const TunedRecord rec = config::load_tuned(s.dir / "v" / "tuned.yaml");
  ASSERT_EQ(rec.values.count("Rvar.pose1"), 1u);
  const double v = rec.values.at("Rvar.pose1");
  EXPECT_GE(v, 1e-2);
  EXPECT_LE(v, 1e3);
  const filter::FilterConfig tuned = config::load_filter(s.dir / "v" / "filter.yaml");
  for (const auto& in : tuned.inputs)
    if (in.parameter == "pose1") {
      ASSERT_GE(in.variances.size(), 2u);
      EXPECT_NEAR(in.variances[0], v, 1e-12 * v);  // x and y, the entries the USBL input fuses
      EXPECT_NEAR(in.variances[1], v, 1e-12 * v);
    }
}

TEST(RunStudy, ProgressReportsIterationsEvaluationsAndAnEta) {
  SmallStudy s("ipopt");
  const StudySpec spec = config::load_study(s.file);
  std::vector<ProgressReport> reports;
  RunOptions options;
  options.out = s.dir / "p";
  options.progress = [&](const ProgressReport& p) { reports.push_back(p); };
  const StudyResult result = run_study(spec, options);
  ASSERT_FALSE(reports.empty());
  // One report per evaluation, counted up; iterations never go back within the run and stay
  // within the limit; the ETA is finite and non-negative.
  for (std::size_t i = 0; i < reports.size(); ++i) {
    EXPECT_EQ(reports[i].evaluation, static_cast<int>(i) + 1);
    EXPECT_EQ(reports[i].max_iterations, spec.optimizer.max_iterations);
    EXPECT_LE(reports[i].iteration, spec.optimizer.max_iterations);
    EXPECT_TRUE(std::isfinite(reports[i].eta_seconds) && reports[i].eta_seconds >= 0) << i;
    if (i > 0) {
      EXPECT_GE(reports[i].iteration, reports[i - 1].iteration) << i;
    }
    EXPECT_LE(reports[i].best, reports[i].value);
  }
  // The last report comes from the last iteration's evaluations, before Ipopt counts it done.
  EXPECT_GE(reports.back().iteration, result.candidates[0].optimizer.iterations - 1);
  EXPECT_LE(reports.back().iteration, result.candidates[0].optimizer.iterations);
}

TEST(ExportRl, ReadsBackToTheSameNumbers) {
  SmallStudy s("ipopt");
  ASSERT_EQ(testing::run_cli("tune " + s.file.string() + " -q --out " + (s.dir / "t").string(), s.dir).exit_code, 0);
  const auto r = testing::run_cli(
      "export-rl " + (s.dir / "t" / "tuned.yaml").string() + " --out " + (s.dir / "rl.yaml").string(), s.dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = testing::read_file(s.dir / "rl.yaml");
  EXPECT_NE(text.find("ekf_filter_node:\n  ros__parameters:\n"), std::string::npos);
  const filter::FilterConfig tuned = config::load_filter(s.dir / "t" / "filter.yaml");
  const filter::FilterConfig rl = config::load_filter(s.dir / "rl.yaml");
  EXPECT_EQ(rl.base.process_noise_covariance, tuned.base.process_noise_covariance);
  EXPECT_EQ(rl.base.initial_estimate_covariance, tuned.base.initial_estimate_covariance);
  EXPECT_EQ(rl.frequency, tuned.frequency);
  ASSERT_EQ(rl.inputs.size(), tuned.inputs.size());
  for (std::size_t i = 0; i < rl.inputs.size(); ++i) {
    EXPECT_EQ(rl.inputs[i].config, tuned.inputs[i].config);
    EXPECT_EQ(rl.inputs[i].variances, tuned.inputs[i].variances);
    EXPECT_EQ(rl.inputs[i].rejection, tuned.inputs[i].rejection);
  }
  // 225 values for Q, as robot_localization's node reads it.
  const std::size_t start = text.find("process_noise_covariance: [");
  const std::size_t end = text.find(']', start);
  EXPECT_EQ(std::count(text.begin() + static_cast<std::ptrdiff_t>(start),
                       text.begin() + static_cast<std::ptrdiff_t>(end), ','),
            224);
}

TEST(StudyLoader, ErrorsNameTheKey) {
  TempDir dir("study");
  const std::string ok = "name: s\nscenario: " + testing::source_path("configs/scenarios/paper.yaml").string() +
                         "\nfilter: " + testing::source_path("configs/filters/paper-imu.yaml").string() +
                         "\nfree:\n  process_noise: {entries: all}\ntraining_seeds: [1, 2]\nvalidation_seeds: [3]\n";
  const auto expect_error = [&](const std::string& text, const std::string& key) {
    testing::write_file(dir / "s.yaml", text);
    try {
      config::load_study(dir / "s.yaml");
      ADD_FAILURE() << "no error for " << key;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
    }
  };
  EXPECT_NO_THROW({
    testing::write_file(dir / "s.yaml", ok);
    config::load_study(dir / "s.yaml");
  });
  expect_error(ok + "optimiser: ipopt\n", "optimiser");
  expect_error(ok + "optimizer: {name: nlopt:LD_NEWTON}\n", "optimizer.name");
  std::string overlap = ok;
  overlap.replace(overlap.find("validation_seeds: [3]"), 21, "validation_seeds: [2]");
  expect_error(overlap, "validation_seeds");
  expect_error(ok + "period_search: {target_horizontal_mse: 1}\n", "period_search");  // paper.yaml never resurfaces
  std::string bad_state = ok;
  bad_state.replace(bad_state.find("{entries: all}"), 14, "{entries: [x, speed]}");
  expect_error(bad_state, "free.process_noise.entries[1]");
}

TEST(StudyLoader, GradientTapeMemoryIsAPositiveNumberOfMegabytes) {
  TempDir dir("study-gradient");
  const std::string ok = "name: s\nscenario: " + testing::source_path("configs/scenarios/paper.yaml").string() +
                         "\nfilter: " + testing::source_path("configs/filters/paper-imu.yaml").string() +
                         "\nfree:\n  process_noise: {entries: all}\ntraining_seeds: [1, 2]\nvalidation_seeds: [3]\n";
  const auto load = [&](const std::string& text) {
    testing::write_file(dir / "s.yaml", text);
    return config::load_study(dir / "s.yaml");
  };
  const StudySpec plain = load(ok);
  EXPECT_FALSE(plain.gradient_given);
  EXPECT_EQ(plain.gradient.tape_memory_bytes, GradientOptions{}.tape_memory_bytes);
  const StudySpec set = load(ok + "gradient: {tape_memory_mb: 0.5}\n");
  EXPECT_TRUE(set.gradient_given);
  EXPECT_EQ(set.gradient.tape_memory_bytes, 500'000u);
  // Below one step's records is allowed (segments of one step), but never zero bytes (no bound).
  EXPECT_EQ(load(ok + "gradient: {tape_memory_mb: 1e-12}\n").gradient.tape_memory_bytes, 1u);
  for (const char* bad : {"0", "-200", "lots", ".nan", "2e6"}) {
    try {
      load(ok + "gradient: {tape_memory_mb: " + bad + "}\n");
      ADD_FAILURE() << "no error for " << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "gradient.tape_memory_mb") << e.what();
      EXPECT_EQ(e.line(), 8) << e.what();
      EXPECT_NE(std::string(e.what()).find("s.yaml:8:"), std::string::npos) << e.what();
    }
  }
  try {
    load(ok + "gradient: {tape_mb: 200}\n");
    ADD_FAILURE() << "no error for an unknown key";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "gradient.tape_mb") << e.what();
  }
}

TEST(StudyLoader, PeriodSearchGridKeys) {
  TempDir dir("study-grid");
  const std::string base =
      "name: s\nscenario: " + testing::source_path("configs/scenarios/paper-surface.yaml").string() +
      "\nfilter: " + testing::source_path("configs/filters/paper-imu-usbl-surface.yaml").string() +
      "\nfree:\n  process_noise: {entries: all}\ntraining_seeds: [1, 2]\nvalidation_seeds: [3]\n";
  const auto load = [&](const std::string& period_search) {
    testing::write_file(dir / "s.yaml", base + "period_search: " + period_search + "\n");
    return config::load_study(dir / "s.yaml");
  };
  const auto expect_error = [&](const std::string& period_search, const std::string& key) {
    try {
      load(period_search);
      ADD_FAILURE() << "no error for " << period_search;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  const StudySpec listed =
      load("{target_horizontal_mse: 0.05, method: grid, candidates: [2, 5, 10], refine: true, tolerance: 0.5}");
  EXPECT_EQ(listed.period.method, "grid");
  EXPECT_EQ(grid_periods(listed.period), (std::vector<double>{2, 5, 10}));
  EXPECT_TRUE(listed.period.refine);
  EXPECT_GE(listed.period.max_candidates, 3);
  const StudySpec stepped = load("{target_horizontal_mse: 0.05, method: grid, bounds: [2, 11], step: 3}");
  EXPECT_EQ(grid_periods(stepped.period), (std::vector<double>{2, 5, 8, 11}));
  EXPECT_FALSE(stepped.period.refine);
  const StudySpec ragged = load("{target_horizontal_mse: 0.05, method: grid, bounds: [2, 10], step: 3}");
  EXPECT_EQ(grid_periods(ragged.period), (std::vector<double>{2, 5, 8, 10}));  // the upper bound is always tried
  expect_error("{target_horizontal_mse: 0.05, method: grid}", "period_search.candidates");
  expect_error("{target_horizontal_mse: 0.05, method: grid, candidates: [5, 2]}", "period_search.candidates[1]");
  expect_error("{target_horizontal_mse: 0.05, method: grid, step: 2}", "period_search.bounds");
  expect_error("{target_horizontal_mse: 0.05, method: grid, candidates: [2, 5, 10], max_candidates: 2}",
               "period_search.max_candidates");
  expect_error("{target_horizontal_mse: 0.05, method: bisection, bounds: [2, 10], refine: true}",
               "period_search.refine");
  expect_error("{target_horizontal_mse: 0.05, method: golden}", "period_search.method");
}

// --- Regression: the committed tuned filters ---

// The tuned.yaml of every study committed under `dir` (tuning/tuned, or its recordings/).
std::vector<fs::path> committed_records(const std::string& dir_in_source = "tuning/tuned") {
  std::vector<fs::path> out;
  const fs::path dir = testing::source_path(dir_in_source);
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (fs::exists(e.path() / "tuned.yaml")) out.push_back(e.path() / "tuned.yaml");
  std::sort(out.begin(), out.end());
  return out;
}

// summarise-tuned never writes over what it reads: a tuned.yaml or the filter it names.
TEST(SummariseTuned, RefusesAnOutputThatIsOneOfItsInputs) {
  TempDir dir("summarise");
  fs::create_directories(dir / "tuned");
  fs::copy(testing::source_path("tuning/tuned/paper-imu"), dir / "tuned" / "paper-imu", fs::copy_options::recursive);
  for (const char* input : {"tuned.yaml", "filter.yaml"}) {
    const fs::path target = dir / "tuned" / "paper-imu" / input;
    const std::string before = testing::read_file(target);
    const auto r = testing::run_cli("summarise-tuned " + (dir / "tuned").string() + " --out " + target.string(), dir);
    EXPECT_EQ(r.exit_code, 2) << input;
    EXPECT_NE(r.err.find("it is an input of this command"), std::string::npos) << r.err;
    EXPECT_EQ(testing::read_file(target), before) << input;
  }
  const auto ok = testing::run_cli(
      "summarise-tuned " + (dir / "tuned").string() + " --out " + (dir / "tuned" / "README.md").string(), dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(testing::read_file(dir / "tuned" / "README.md").find("[paper-imu](paper-imu/report.md)"),
            std::string::npos);
}

TEST(TunedRegression, EveryCommittedFilterReproducesItsValidationMse) {
  const auto records = committed_records();
  ASSERT_GE(records.size(), 9u) << "tuning/tuned should hold a tuned filter for every row of the paper's Tables II-IV";
  for (const fs::path& f : records) {
    const TunedRecord r = config::load_tuned(f);
    const StudySpec study = config::load_study(testing::source_path(r.study));
    eval::ExperimentSpec spec;
    spec.seeds = r.validation_seeds;
    eval::ExperimentRun run{"tuned", "", study.scenario, config::load_filter(f.parent_path() / r.filter_file)};
    if (r.period > 0) run.scenario.resurfacing.period = r.period;
    spec.runs.push_back(run);
    const eval::ExperimentResult res = eval::run_experiment(spec);
    // Simulation and filter are deterministic: only the summation order could differ, so the
    // recorded mean is reproduced to a few ulps.
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(res.runs[0].mse[k].mean, r.validation_tuned[k], 1e-9 * r.validation_tuned[k])
          << r.name << " axis " << k;
      // Each seed's MSE is one deterministic replay: reproduced to rounding.
      ASSERT_EQ(r.validation_tuned_per_seed[k].size(), r.validation_seeds.size()) << r.name;
      for (std::size_t i = 0; i < r.validation_seeds.size(); ++i)
        EXPECT_NEAR(res.runs[0].per_seed[i].mse[k], r.validation_tuned_per_seed[k][i],
                    1e-12 * r.validation_tuned_per_seed[k][i])
            << r.name << " seed " << r.validation_seeds[i] << " axis " << k;
    }
    // The tuned filter is at least as good as the paper's on both horizontal axes.
    EXPECT_LE(r.validation_tuned[0], r.validation_configured[0] * (1 + 1e-12)) << r.name;
    EXPECT_LE(r.validation_tuned[1], r.validation_configured[1] * (1 + 1e-12)) << r.name;
  }
}

TEST(TunedRegression, EveryCommittedStudyConvergedOnItsCurrentInputs) {
  // A committed result must come from the study as it is now (the hash covers the study file,
  // its scenario, filter and start_from record): one edited without re-tuning is stale. And it
  // must have ended converged by a stated criterion, not at an iteration or evaluation limit.
  std::vector<fs::path> records = committed_records();
  for (const fs::path& f : committed_records("tuning/tuned/recordings")) records.push_back(f);
  ASSERT_GE(records.size(), 11u);
  for (const fs::path& f : records) {
    const TunedRecord r = config::load_tuned(f);
    const StudySpec study = config::load_study(testing::source_path(r.study));
    EXPECT_EQ(r.input_hash, input_hash(study)) << r.name << ": re-tune it (bash scripts/tune_paper.sh)";
    EXPECT_TRUE(r.search.converged) << r.name << ": " << r.status;
    ASSERT_FALSE(r.search.starts.empty()) << r.name;
    const auto& chosen = r.search.starts[static_cast<std::size_t>(r.search.chosen_start)];
    EXPECT_TRUE(chosen.converged) << r.name;
    EXPECT_EQ(r.status.find("limit"), std::string::npos) << r.name << ": " << r.status;
    // Converged means a first-order criterion, named, held at the tuned point; a stall never is.
    const bool ipopts = r.search.criterion.rfind("Ipopt's", 0) == 0;
    // navtune's own: the elasticity test, or under constraints the KKT one (on the Lagrangian).
    const bool navtunes =
        r.search.criterion.rfind("navtune's first-order test", 0) == 0 ||
        (!r.constraints.empty() && r.search.criterion.rfind("navtune's first-order (KKT) test", 0) == 0);
    EXPECT_TRUE(ipopts || navtunes) << r.name << ": criterion '" << r.search.criterion << "'";
    if (navtunes) {
      EXPECT_LE(r.search.largest_elasticity, 1e-3) << r.name;
    }
    EXPECT_EQ(r.status.find("converged: stagnation"), std::string::npos) << r.name << ": " << r.status;
  }
}

// A study subject to consistency keeps what it records: its tuned filter, replayed on the training
// seeds, gives the recorded NEES per dof of each block (to rounding: the written R is variances),
// inside the recorded band, which is the chi-square band of its seeds unless the study sets one.
TEST(TunedRegression, EveryConstrainedStudysTunedFilterStaysInItsBandOnItsTrainingSeeds) {
  std::size_t constrained = 0;
  for (const fs::path& f : committed_records()) {
    const TunedRecord r = config::load_tuned(f);
    const StudySpec study = config::load_study(testing::source_path(r.study));
    ASSERT_EQ(r.constraints.size(), study.objective.measures.size()) << r.name;
    if (r.constraints.empty()) continue;
    ++constrained;
    const std::vector<ConsistencyConstraint> expected =
        consistency_constraints(study.objective.measures, study.training_seeds.size(), study.objective.measure_band);
    const TrainingObjective training(study.scenario, config::load_filter(f.parent_path() / r.filter_file),
                                     study.training_seeds, study.objective, 0);
    const std::vector<double> measures = training.evaluate(training.base(), false).measures;
    for (std::size_t k = 0; k < r.constraints.size(); ++k) {
      const TunedRecord::Constraint& c = r.constraints[k];
      EXPECT_EQ(c.measure, measure_name(expected[k].measure)) << r.name;
      EXPECT_EQ(c.band.lower, expected[k].band.lower) << r.name << " " << c.measure;
      EXPECT_EQ(c.band.upper, expected[k].band.upper) << r.name << " " << c.measure;
      EXPECT_NEAR(measures[k], c.training, 1e-9 * c.training) << r.name << " " << c.measure;
      EXPECT_TRUE(c.satisfied) << r.name << " " << c.measure;
      EXPECT_GE(std::log(measures[k]), std::log(c.band.lower) - kConstraintTolerance) << r.name << " " << c.measure;
      EXPECT_LE(std::log(measures[k]), std::log(c.band.upper) + kConstraintTolerance) << r.name << " " << c.measure;
    }
  }
  EXPECT_GE(constrained, 6u) << "tuning/tuned should hold the -consistent and -calibrated studies";
  // On recordings (no seeds to replay here): the record says each input's NIS ended in its band.
  std::size_t on_recordings = 0;
  for (const fs::path& f : committed_records("tuning/tuned/recordings")) {
    const TunedRecord r = config::load_tuned(f);
    for (const TunedRecord::Constraint& c : r.constraints) {
      ++on_recordings;
      EXPECT_EQ(c.measure.rfind("nis_", 0), 0u) << r.name << " " << c.measure;
      EXPECT_TRUE(c.satisfied) << r.name << " " << c.measure;
    }
  }
  EXPECT_GE(on_recordings, 4u) << "sonia-auv7-nis holds the NIS of its four inputs";
}

TEST(TunedRegression, TunedImuDvlUsblIsAtLeastAsGoodAsTunedImuDvlOnEveryHorizontalAxis) {
  // The paper's hand-set filter got 22x worse in X when the USBL was added. Tuned, adding the
  // USBL must not make either horizontal axis worse on the held-out seeds (the same seeds for
  // both studies, so the comparison is paired).
  const TunedRecord both = config::load_tuned(testing::source_path("tuning/tuned/paper-imu-dvl-usbl/tuned.yaml"));
  const TunedRecord dvl = config::load_tuned(testing::source_path("tuning/tuned/paper-imu-dvl/tuned.yaml"));
  ASSERT_EQ(both.validation_seeds, dvl.validation_seeds);
  for (int k = 0; k < 2; ++k) {
    EXPECT_LE(both.validation_tuned[k], dvl.validation_tuned[k]) << "axis " << k;
  }
  EXPECT_LT(both.validation_tuned[0], both.validation_configured[0] / 5.0);  // and the 22x regression is gone
}

TEST(TunedRegression, PeriodSearchAnswerIsTheLongestFeasibleCandidate) {
  const TunedRecord r =
      config::load_tuned(testing::source_path("tuning/tuned/paper-imu-usbl-surface-longest/tuned.yaml"));
  ASSERT_FALSE(r.candidates.empty());
  bool found = false;
  for (const auto& c : r.candidates) {
    EXPECT_EQ(c.feasible, c.horizontal_upper <= r.target_horizontal_mse) << c.period;
    if (c.period == r.period) {
      found = true;
      EXPECT_TRUE(c.feasible);
    }
    if (c.feasible) {
      EXPECT_LE(c.period, r.period);
    }
  }
  EXPECT_TRUE(found);
  // Consistency with the fixed-period studies of the same filter: a dedicated study whose tuned
  // filter already meets the target proves that period feasible, so the search must not answer
  // a shorter one (the old bisection answered 3.94 s while the 10 s study met the target).
  for (const char* fixed : {"paper-imu-usbl-surface-5s", "paper-imu-usbl-surface-10s"}) {
    const TunedRecord f =
        config::load_tuned(testing::source_path(std::string("tuning/tuned/") + fixed + "/tuned.yaml"));
    const double upper_bound_x = f.validation_tuned[0] + f.validation_tuned_ci[0];
    const double upper_bound_y = f.validation_tuned[1] + f.validation_tuned_ci[1];
    // The sum of the per-axis upper bounds bounds that of the sum (sd(x + y) <= sd(x) + sd(y)).
    if (upper_bound_x + upper_bound_y <= r.target_horizontal_mse) {
      EXPECT_GE(r.period, f.period) << fixed;
    }
  }
}

TEST(TunedRegression, AShortReTuningFromThePapersQSaysItDidNotConvergeAndDoesNotBeatTheRecordedOptimum) {
  // 25 iterations are far from the recorded run's: the short run must stop at its limit, say it
  // did not converge, and (the recorded optimum being a first-order point the full run reached
  // from the same start) end no lower than it.
  const TunedRecord r = config::load_tuned(testing::source_path("tuning/tuned/paper-imu-usbl/tuned.yaml"));
  StudySpec study = config::load_study(testing::source_path(r.study));
  study.optimizer.max_iterations = 25;
  study.optimizer.max_evaluations = 400;  // the iterations bind
  study.starts.count = 1;
  TempDir dir("retune");
  RunOptions options;
  options.out = dir.path();
  const StudyResult result = run_study(study, options);
  const TuneResult& c = result.candidates[0];
  EXPECT_FALSE(c.optimizer.converged) << c.optimizer.status;
  EXPECT_NE(c.optimizer.status.find("iteration limit"), std::string::npos) << c.optimizer.status;
  EXPECT_GE(c.training_after, r.training_after * (1 - 1e-9))
      << "a 25-iteration run reached " << c.training_after << ", below the recorded optimum " << r.training_after;
  EXPECT_LT(c.training_after, c.training_before);
}

}  // namespace
}  // namespace navtune::tuning

namespace navtune::tuning_test {
namespace {

TEST(TunedFilter, CarriesTheUkfsSigmaPointParametersAndLeavesTwoDModesZerosAlone) {
  // The tuned configuration is what validation runs and export-rl writes: alpha, kappa and beta
  // must be the tuned ones, and two_d_mode's forced entries must not overwrite a sensor column.
  sim::ScenarioSpec scenario = config::load_scenario(testing::source_path("configs/scenarios/paper.yaml"));
  filter::FilterConfig config = config::load_filter(testing::source_path("configs/filters/paper-imu-dvl-usbl.yaml"));
  config.type = filter::FilterType::Ukf;
  config.two_d_mode = true;
  const log::MeasurementLog log = sim::simulate(scenario, 1);
  const filter::MeasurementStream stream = filter::prepare_measurements(config, log.sensors);
  tuning::FilterParameters p = tuning::parameters_of(config, stream);
  p.sigma_points = {0.25, 1.0, 1.5};
  for (double& s : p.measurement_scale) s = 2.0;
  const filter::FilterConfig tuned = tuning::tuned_filter(config, stream, log.sensors, p);
  EXPECT_EQ(tuned.ukf.alpha, 0.25);
  EXPECT_EQ(tuned.ukf.kappa, 1.0);
  EXPECT_EQ(tuned.ukf.beta, 1.5);
  // The depth sensor's z (pose0) is forced to 0 at 1e-6 in two_d_mode; its own variance stays
  // its declared one, doubled.
  const auto depth =
      std::find_if(tuned.inputs.begin(), tuned.inputs.end(), [](const auto& in) { return in.parameter == "pose0"; });
  ASSERT_NE(depth, tuned.inputs.end());
  ASSERT_EQ(depth->variances.size(), 1u);
  EXPECT_GT(depth->variances[0], 1e-3);
}

}  // namespace
}  // namespace navtune::tuning_test
