// The sensor-suite search: enumeration, costs, the Pareto front against its definition, and whole
// searches on a small synthetic catalog whose answer is known by construction (pruned,
// exhaustive, monotonicity shortcut, parallel jobs, resumed).
#include "navtune/selection/search.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/rng.hpp"
#include "navtune/eval/experiment.hpp"
#include "navtune/report/selection_report.hpp"
#include "navtune/report/sensitivity_report.hpp"
#include "navtune/selection/sensitivity.hpp"
#include "navtune/sim/survey.hpp"
#include "navtune/sim/trajectory.hpp"
#include "navtune/tuning/tuner.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>

namespace navtune::selection {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

SensorOption none_of(SensorKind kind) {
  SensorOption o;
  o.kind = kind;
  o.id = "none";
  o.none = true;
  return o;
}

SensorOption imu_option(const std::string& id, int grade, double price, double noise_scale) {
  SensorOption o;
  o.kind = SensorKind::Imu;
  o.id = id;
  o.grade = grade;
  o.price.amount = price;
  sim::ImuSpec s;
  s.gyroscope_noise_density *= noise_scale;
  s.accelerometer_noise_density *= noise_scale;
  s.orientation_noise *= noise_scale;
  o.imu = s;
  return o;
}

SensorOption usbl_option(const std::string& id, int grade, double price, double sigma) {
  SensorOption o;
  o.kind = SensorKind::Usbl;
  o.id = id;
  o.grade = grade;
  o.price.amount = price;
  sim::UsblSpec s;
  s.noise_sigma = sigma;
  s.stuck_probability = 0.0;
  o.usbl = s;
  return o;
}

// Two IMUs (the better one is the cheaper, so that the monotonicity shortcut has something to
// infer), and USBLs from none through useless (sigma 20 m) and good (0.05 m) to premium. Without
// a USBL nothing bounds the horizontal drift (tuned MSE far above the target); a 20 m USBL
// cannot give an MSE near 1 m^2 either (its fixes scatter by 20 m, and a 40 s mission averages
// at most 40 of them: the estimate's variance is at least 400/40 = 10 m^2 per axis); a 0.05 m
// one gives a few 1e-3 m^2. Target 1 m^2: the answer is the better IMU with the good USBL.
Catalog synthetic_catalog() {
  Catalog c;
  c.file = "synthetic";
  c.currency = "EUR";
  c.options.push_back(imu_option("grade1", 1, 10, 2.0));
  c.options.push_back(imu_option("grade2", 2, 5, 1.0));
  c.options.push_back(none_of(SensorKind::Dvl));
  c.options.push_back(none_of(SensorKind::Usbl));
  c.options.push_back(usbl_option("useless", 1, 100, 20.0));
  c.options.push_back(usbl_option("good", 2, 1000, 0.05));
  c.options.push_back(usbl_option("premium", 3, 5000, 0.04));
  SensorOption depth;
  depth.kind = SensorKind::Depth;
  depth.id = "bar30";
  depth.grade = 1;
  depth.price.amount = 1;
  depth.depth = sim::DepthSpec{};
  c.options.push_back(depth);
  c.options.push_back(none_of(SensorKind::SurfaceFix));
  return c;
}

SelectionSpec synthetic_spec() {
  SelectionSpec s;
  s.name = "synthetic";
  s.file = testing::source_path("configs/filters/paper-imu-usbl-surface.yaml");  // any readable file: hashed
  s.inputs = {s.file};
  s.scenario.name = "line";
  s.scenario.mission.waypoints = {{0, 0}, {16, 0}};
  s.scenario.mission.depth = 5;
  s.scenario.mission.speed = 0.5;
  s.filter_template = config::load_filter(testing::source_path("configs/filters/paper-imu-usbl-surface.yaml"));
  s.catalog = synthetic_catalog();
  s.target.horizontal_mse = 1.0;
  s.required = {SensorKind::Imu, SensorKind::Depth};
  tuning::FreeGroup q;
  q.kind = tuning::FreeGroup::Kind::ProcessNoise;
  q.names = {"x", "y", "vx", "vy", "yaw"};
  q.lower = 1e-8;
  q.upper = 1e2;
  tuning::FreeGroup r;
  r.kind = tuning::FreeGroup::Kind::MeasurementScale;
  r.names = {"all"};
  r.lower = 1e-3;
  r.upper = 1e4;
  s.free = {q, r};
  s.objective.axis_weights = {1, 1, 0, 0, 0, 0};
  s.optimizer.optimizer = "ipopt";
  s.optimizer.max_iterations = 8;
  s.optimizer.max_evaluations = 20;
  s.training_seeds = {101, 102};
  s.validation_seeds = {1001, 1002, 1003, 1004, 1005, 1006};
  return s;
}

TEST(Suites, EveryCombinationOnceRequiredKindsWithoutNoneAscendingCost) {
  SelectionSpec spec = synthetic_spec();
  const std::vector<Suite> suites = enumerate_suites(spec);
  ASSERT_EQ(suites.size(), 2u * 1u * 4u * 1u * 1u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < suites.size(); ++i) {
    ids.insert(suites[i].id);
    EXPECT_TRUE(suites[i].has(SensorKind::Imu));
    EXPECT_TRUE(suites[i].has(SensorKind::Depth));
    double sum = 0;
    for (const SensorOption* o : suites[i].options) sum += o->price.amount;
    EXPECT_EQ(suites[i].hardware_cost, sum);
    if (i) {
      EXPECT_LE(suites[i - 1].hardware_cost, suites[i].hardware_cost);
    }
  }
  EXPECT_EQ(ids.size(), suites.size());
  EXPECT_EQ(suites.front().id, "imu-grade2.dvl-none.usbl-none.depth-bar30.surface_fix-none");
  // Making the USBL required removes its "none".
  spec.required.push_back(SensorKind::Usbl);
  EXPECT_EQ(enumerate_suites(spec).size(), 2u * 3u);
  // A required kind with only "none" cannot be satisfied.
  spec.required.push_back(SensorKind::Dvl);
  EXPECT_THROW(enumerate_suites(spec), InvalidArgument);
}

TEST(Suites, ExcludedOptionsAreInNoSuite) {
  SelectionSpec spec = synthetic_spec();
  const std::size_t all = enumerate_suites(spec).size();
  spec.excluded = {"useless"};
  const std::vector<Suite> suites = enumerate_suites(spec);
  EXPECT_EQ(suites.size(), all - all / 4);  // one of the four USBL options
  for (const Suite& s : suites) EXPECT_NE(s.option(SensorKind::Usbl).id, "useless") << s.id;
  spec.excluded = {"grade1", "grade2"};  // every IMU, and the IMU is required
  EXPECT_THROW(enumerate_suites(spec), InvalidArgument);
}

TEST(Suites, StudyHasTheSuitesSensorsAndOnlyTheirInputs) {
  const SelectionSpec spec = synthetic_spec();
  const std::vector<Suite> suites = enumerate_suites(spec);
  const Suite& s = *std::find_if(suites.begin(), suites.end(), [](const Suite& x) {
    return x.id == "imu-grade1.dvl-none.usbl-good.depth-bar30.surface_fix-none";
  });
  const tuning::StudySpec study = suite_study(spec, s);
  ASSERT_TRUE(study.scenario.imu);
  EXPECT_EQ(study.scenario.imu->gyroscope_noise_density, 2.0 * sim::ImuSpec{}.gyroscope_noise_density);
  EXPECT_FALSE(study.scenario.dvl);
  ASSERT_EQ(study.scenario.usbls.size(), 1u);
  EXPECT_EQ(study.scenario.usbls[0].noise_sigma, 0.05);
  EXPECT_FALSE(study.scenario.surface_fix);
  EXPECT_EQ(study.scenario.resurfacing.mode, sim::ResurfacingMode::None);
  EXPECT_EQ(study.period.mode, tuning::PeriodSearch::Mode::Fixed);
  std::set<std::string> sensors;
  for (const auto& in : study.filter.inputs) sensors.insert(in.sensor);
  EXPECT_EQ(sensors, (std::set<std::string>{"imu", "depth", "usbl"}));  // the template's surface_fix input is dropped
}

TEST(Costs, ManoeuvreTimeLostAndOperationsCostFollowTheirDefinitions) {
  SelectionSpec spec = synthetic_spec();
  spec.scenario.mission.waypoints = {{0, 0}, {120, 0}};
  spec.scenario.resurfacing.ascent_rate = 0.5;
  spec.scenario.resurfacing.descent_rate = 0.25;
  spec.scenario.resurfacing.dwell = 12;
  spec.period.lower = 30;
  spec.period.upper = 90;
  spec.catalog.operations.cost_per_hour = 200;
  spec.catalog.operations.planned_hours = 100;
  SensorOption gps;
  gps.kind = SensorKind::SurfaceFix;
  gps.id = "gps";
  gps.surface_fix = sim::SurfaceFixSpec{};
  gps.surface_method = SurfaceFixMethod::VehicleGps;
  gps.time_lost_per_fix = -1;  // from the manoeuvre
  SensorOption drone = gps;
  drone.id = "drone";
  drone.surface_method = SurfaceFixMethod::DroneCamera;
  drone.time_lost_per_fix = 0;
  drone.cost_per_hour = 7;
  spec.catalog.options.push_back(gps);
  spec.catalog.options.push_back(drone);
  const std::vector<Suite> suites = enumerate_suites(spec);
  auto find = [&](const std::string& surface) {
    return *std::find_if(suites.begin(), suites.end(),
                         [&](const Suite& x) { return x.option(SensorKind::SurfaceFix).id == surface; });
  };
  const Suite with_gps = find("gps"), with_drone = find("drone"), without = find("none");
  // At least the vertical travel at the rates plus the dwell; the stop and the restart add a
  // few seconds more (smooth speed profiles), not minutes.
  const double lost = time_lost_per_fix(spec, with_gps);
  const double vertical = 5.0 / 0.5 + 12.0 + 5.0 / 0.25;
  EXPECT_GT(lost, vertical);
  EXPECT_LT(lost, vertical + 30.0);
  EXPECT_DOUBLE_EQ(operations_cost(spec, with_gps, 45.0), 100.0 * lost / 45.0 * 200.0);
  EXPECT_GT(operations_cost(spec, with_gps, 30.0),
            operations_cost(spec, with_gps, 60.0));  // a short period is not free
  EXPECT_DOUBLE_EQ(operations_cost(spec, with_drone, 45.0), 100.0 * 7.0);
  EXPECT_EQ(operations_cost(spec, without, 45.0), 0.0);
  const tuning::StudySpec study = suite_study(spec, with_gps);
  EXPECT_EQ(study.scenario.resurfacing.mode, sim::ResurfacingMode::Manoeuvre);
  EXPECT_EQ(study.period.mode, tuning::PeriodSearch::Mode::LongestFeasible);
  EXPECT_EQ(study.period.target_horizontal_mse, 1.0);
  EXPECT_EQ(suite_study(spec, with_drone).scenario.resurfacing.mode, sim::ResurfacingMode::Periodic);
}

// The front by its definition: a point is on it iff no other point dominates it.
std::vector<int> brute_force_front(const std::vector<std::array<double, 2>>& p) {
  std::vector<int> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < p.size() && !dominated; ++j)
      dominated = j != i && p[j][0] <= p[i][0] && p[j][1] <= p[i][1] && (p[j][0] < p[i][0] || p[j][1] < p[i][1]);
    if (!dominated) out.push_back(static_cast<int>(i));
  }
  return out;
}

TEST(ParetoFront, KeepsNoDominatedPointAndMissesNone) {
  RngStream rng(7, "pareto");
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 40;
    std::vector<std::array<double, 2>> p(static_cast<std::size_t>(n));
    for (auto& q : p) {
      // Coarse values so that ties in cost, in error and whole duplicates occur.
      q = {std::floor(rng.uniform() * 8.0), std::floor(rng.uniform() * 8.0)};
    }
    std::vector<int> got = pareto_front(p);
    std::vector<int> want = brute_force_front(p);
    for (std::size_t k = 1; k < got.size(); ++k) EXPECT_LE(p[got[k - 1]][0], p[got[k]][0]);  // ascending cost
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want) << "trial " << trial;
  }
}

void expect_same_outcomes(const SelectionResult& a, const SelectionResult& b) {
  ASSERT_EQ(a.suites.size(), b.suites.size());
  EXPECT_EQ(a.chosen, b.chosen);
  EXPECT_EQ(a.pareto, b.pareto);
  for (std::size_t i = 0; i < a.suites.size(); ++i) {
    const SuiteOutcome &x = a.suites[i], &y = b.suites[i];
    EXPECT_EQ(x.suite.id, y.suite.id);
    EXPECT_EQ(x.status, y.status) << x.suite.id;
    EXPECT_EQ(x.total_cost, y.total_cost) << x.suite.id;
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(x.mse[k].mean, y.mse[k].mean) << x.suite.id;  // bit-identical
      EXPECT_EQ(x.mse[k].half_width, y.mse[k].half_width) << x.suite.id;
    }
    EXPECT_EQ(x.horizontal_upper, y.horizontal_upper) << x.suite.id;
  }
}

const SuiteOutcome& outcome(const SelectionResult& r, const std::string& imu, const std::string& usbl) {
  const std::string id = "imu-" + imu + ".dvl-none.usbl-" + usbl + ".depth-bar30.surface_fix-none";
  for (const auto& o : r.suites)
    if (o.suite.id == id) return o;
  throw std::runtime_error("no suite " + id);
}

const SuiteOutcome& outcome_of(const SelectionResult& r, const std::string& suffix) {
  for (const auto& o : r.suites)
    if (o.suite.id.size() >= suffix.size() &&
        o.suite.id.compare(o.suite.id.size() - suffix.size(), suffix.size(), suffix) == 0)
      return o;
  throw std::runtime_error("no suite ending in " + suffix);
}

// A tuned suite that misses the target: infeasible when every tuning it was judged on converged,
// tuning-limited otherwise.
void expect_miss(const SuiteOutcome& o) {
  EXPECT_EQ(o.status, o.converged ? SuiteStatus::Infeasible : SuiteStatus::TuningLimited) << o.suite.id;
  EXPECT_EQ(o.converged, o.unconverged == 0) << o.suite.id;
}

const char* kAnswer = "imu-grade2.dvl-none.usbl-good.depth-bar30.surface_fix-none";

SelectionResult run(const SelectionSpec& spec, const fs::path& out, unsigned jobs = 1, unsigned threads = 2) {
  SearchOptions o;
  o.out = out;
  o.jobs = jobs;
  o.threads = threads;
  return run_selection(spec, o);
}

// (ctest runs every test in its own process, so each test runs the searches it compares.)
TEST(SyntheticSearch, KnownAnswerAndPruningGivesTheExhaustiveAnswerAndFront) {
  TempDir dir("selection");
  SelectionSpec spec = synthetic_spec();
  const SelectionResult p = run(spec, dir / "pruned");
  spec.prune = false;
  const SelectionResult e = run(spec, dir / "exhaustive");

  // The exhaustive search finds the answer known by construction.
  ASSERT_GE(e.chosen, 0);
  EXPECT_EQ(e.suites[static_cast<std::size_t>(e.chosen)].suite.id, kAnswer);
  for (const char* imu : {"grade1", "grade2"}) {
    expect_miss(outcome(e, imu, "none"));
    expect_miss(outcome(e, imu, "useless"));
    // The useless USBL's bound from its scatter (see synthetic_catalog).
    EXPECT_GT(outcome(e, imu, "useless").horizontal.mean, 1.0) << imu;
    EXPECT_EQ(outcome(e, imu, "good").status, SuiteStatus::Feasible) << imu;
    EXPECT_LT(outcome(e, imu, "good").horizontal_upper, 1.0) << imu;
  }
  EXPECT_EQ(e.tuned, 8);
  EXPECT_EQ(e.pruned, 0);
  EXPECT_TRUE(fs::exists(dir / "exhaustive" / outcome(e, "grade1", "good").directory / "evaluations.csv"));

  // Its Pareto front is the front by definition over the tuned suites.
  {
    std::vector<std::array<double, 2>> points;
    for (const auto& o : e.suites) points.push_back({o.total_cost, o.horizontal.mean});
    std::vector<int> got = e.pareto;
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, brute_force_front(points));
  }

  // Pruning: the same answer, only suites dearer than it skipped, the rest unchanged.
  ASSERT_GE(p.chosen, 0);
  EXPECT_EQ(p.suites[static_cast<std::size_t>(p.chosen)].suite.id, kAnswer);
  const double chosen_cost = p.suites[static_cast<std::size_t>(p.chosen)].total_cost;
  for (std::size_t i = 0; i < p.suites.size(); ++i) {
    const SuiteOutcome& o = p.suites[i];
    EXPECT_EQ(o.status == SuiteStatus::Pruned, o.cost_lower_bound > chosen_cost) << o.suite.id;
    if (o.status != SuiteStatus::Pruned) {
      EXPECT_EQ(o.status, e.suites[i].status) << o.suite.id;
      EXPECT_EQ(o.horizontal_upper, e.suites[i].horizontal_upper) << o.suite.id;
    }
  }
  EXPECT_EQ(p.pruned, 3);  // grade1+good (1011), and both premium suites
  // The front of the pruned search is the exhaustive front cut at the chosen cost.
  std::vector<int> cut;
  for (int i : e.pareto)
    if (e.suites[static_cast<std::size_t>(i)].total_cost <= chosen_cost) cut.push_back(i);
  EXPECT_EQ(p.pareto, cut);
}

TEST(SyntheticSearch, ParallelJobsAndResumedRunsGiveBitIdenticalOutcomes) {
  TempDir dir("selection");
  const SelectionSpec spec = synthetic_spec();
  const SelectionResult one = run(spec, dir / "one");
  expect_same_outcomes(run(spec, dir / "two", 2, 1), one);

  SearchOptions o;
  o.out = dir / "one";
  EXPECT_THROW(run_selection(spec, o), IoError);  // outcomes.csv exists: --resume or another directory
  o.resume = true;
  const SelectionResult again = run_selection(spec, o);
  expect_same_outcomes(again, one);
  EXPECT_EQ(again.tuned_from_log, again.tuned);
  // An interruption that cut the last outcome line short: that suite is tuned again from its
  // evaluation log, with the same result.
  const fs::path file = o.out / "outcomes.csv";
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  text.resize(text.size() - 20);
  std::ofstream(file, std::ios::trunc) << text;
  const SelectionResult cut = run_selection(spec, o);
  expect_same_outcomes(cut, one);
  EXPECT_EQ(cut.tuned_from_log, cut.tuned - 1);
  // A log written for other inputs is refused.
  SelectionSpec other = spec;
  other.inputs = {testing::source_path("configs/filters/paper-imu-usbl.yaml")};
  EXPECT_THROW(run_selection(other, o), DataError);
}

TEST(SyntheticSearch, Cep95TargetChoosesByThePooledQuantileAndResumesIt) {
  // CEP95 <= 2 m: the good USBL's fixes (0.05 m) keep the error at centimetres; a 20 m USBL's
  // estimate scatters by metres (its variance is at least 10 m^2 per axis, see
  // synthetic_catalog), and without a USBL the drift is unbounded. Same answer as the MSE target.
  TempDir dir("selection");
  SelectionSpec spec = synthetic_spec();
  spec.target = {};
  spec.target.metric = eval::AccuracyBound{eval::AccuracyMetric::Cep95, 2.0};
  const SelectionResult r = run(spec, dir / "cep");
  ASSERT_GE(r.chosen, 0);
  EXPECT_EQ(r.suites[static_cast<std::size_t>(r.chosen)].suite.id, kAnswer);
  for (const SuiteOutcome& o : r.suites) {
    if (!is_tuned(o.status)) continue;
    ASSERT_TRUE(o.accuracy_known) << o.suite.id;
    EXPECT_EQ(o.status == SuiteStatus::Feasible, o.accuracy.cep95 <= 2.0) << o.suite.id;
  }
  // The outcome log records the statistics, and a resumed run reads them back unchanged.
  std::ifstream in(dir / "cep" / "outcomes.csv");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(",drms2,cep50,cep95,max_error,final_error,criterion,optimizer_status"), std::string::npos);
  SearchOptions o;
  o.out = dir / "cep";
  o.resume = true;
  const SelectionResult again = run_selection(spec, o);
  EXPECT_EQ(again.tuned_from_log, again.tuned);
  for (std::size_t i = 0; i < r.suites.size(); ++i) {
    EXPECT_EQ(again.suites[i].status, r.suites[i].status);
    EXPECT_EQ(again.suites[i].accuracy.cep95, r.suites[i].accuracy.cep95);
    EXPECT_EQ(again.suites[i].accuracy_known, r.suites[i].accuracy_known);
  }
}

TEST(SyntheticSearch, MonotonicityShortcutInfersAndKeepsTheAnswer) {
  TempDir dir("selection");
  SelectionSpec spec = synthetic_spec();
  spec.monotone_shortcut = true;
  spec.prune = false;
  // Enough iterations for the tunings of the suites it infers from to converge: only a proven
  // miss is inferred from.
  spec.optimizer.max_iterations = 100;
  spec.optimizer.max_evaluations = 200;
  const SelectionResult m = run(spec, dir / "monotone");
  ASSERT_GE(m.chosen, 0);
  EXPECT_EQ(m.suites[static_cast<std::size_t>(m.chosen)].suite.id, kAnswer);
  // grade2 (cheaper, better) is tuned first; the grade1 suites it dominates inherit its
  // infeasibility where it is proven (its tuning converged), and are tuned where it is not.
  const SuiteOutcome &none2 = outcome(m, "grade2", "none"), &useless2 = outcome(m, "grade2", "useless");
  ASSERT_EQ(none2.status, SuiteStatus::Infeasible) << none2.optimizer_status;  // the premise: a proven miss
  expect_miss(useless2);
  EXPECT_EQ(outcome(m, "grade1", "none").status, SuiteStatus::InferredInfeasible);
  EXPECT_EQ(outcome(m, "grade1", "none").inferred_from, none2.suite.id);
  const bool proven = useless2.status == SuiteStatus::Infeasible;
  EXPECT_EQ(outcome(m, "grade1", "useless").status == SuiteStatus::InferredInfeasible, proven);
  if (!proven) expect_miss(outcome(m, "grade1", "useless"));  // tuned, and its own verdict
  EXPECT_EQ(m.inferred, proven ? 2 : 1);
  EXPECT_EQ(outcome(m, "grade1", "good").status, SuiteStatus::Feasible);  // not dominated by an infeasible suite
  // Parallel jobs wait for the dominating suites, so the inference does not depend on timing.
  expect_same_outcomes(run(spec, dir / "monotone2", 2, 1), m);
}

TEST(SyntheticSearch, SuitesWithASurfaceFixGetThePeriodSearchAndItsCost) {
  TempDir dir("selection");
  SelectionSpec spec = synthetic_spec();
  // One IMU, no USBL; surface fixes from a drone (no time lost, an hourly cost) or the vehicle's
  // GPS after a manoeuvre (time lost).
  Catalog& c = spec.catalog;
  c.options.erase(std::remove_if(c.options.begin(), c.options.end(),
                                 [](const SensorOption& o) {
                                   return o.id == "grade1" || (o.kind == SensorKind::Usbl && !o.none) ||
                                          o.kind == SensorKind::SurfaceFix;
                                 }),
                  c.options.end());
  SensorOption drone;
  drone.kind = SensorKind::SurfaceFix;
  drone.id = "drone";
  drone.grade = 1;
  drone.price.amount = 50;
  drone.surface_fix = sim::SurfaceFixSpec{};
  drone.surface_method = SurfaceFixMethod::DroneCamera;
  drone.time_lost_per_fix = 0;
  drone.cost_per_hour = 2;
  SensorOption gps = drone;
  gps.id = "gps";
  gps.surface_method = SurfaceFixMethod::VehicleGps;
  gps.time_lost_per_fix = -1;
  gps.cost_per_hour = 0;
  c.options.push_back(none_of(SensorKind::SurfaceFix));
  c.options.push_back(drone);
  c.options.push_back(gps);
  c.operations.cost_per_hour = 100;
  c.operations.planned_hours = 10;
  spec.prune = false;
  spec.period.lower = 6;
  spec.period.upper = 18;
  spec.period.tolerance = 6;
  spec.period.max_candidates = 4;
  spec.optimizer.max_iterations = 4;
  const SelectionResult r = run(spec, dir / "surface");
  ASSERT_EQ(r.suites.size(), 3u);
  for (const SuiteOutcome& o : r.suites) {
    SCOPED_TRACE(o.suite.id);
    ASSERT_TRUE(is_tuned(o.status));
    if (o.status != SuiteStatus::Feasible) expect_miss(o);
    EXPECT_EQ(o.total_cost, o.suite.hardware_cost + o.operations_cost);
    if (!o.suite.has(SensorKind::SurfaceFix)) {
      EXPECT_EQ(o.period, 0.0);
      EXPECT_EQ(o.candidates, 1);
      EXPECT_EQ(o.operations_cost, 0.0);
      continue;
    }
    // Bisection tunes the shortest period first; when even that misses the target no longer
    // one is tried, and the suite is reported at it (its most accurate candidate).
    EXPECT_GE(o.candidates, 1);
    if (o.status != SuiteStatus::Feasible && o.candidates == 1) {
      EXPECT_EQ(o.period, spec.period.lower);
    }
    if (o.status == SuiteStatus::Feasible) {
      EXPECT_LE(o.horizontal_upper, 1.0);
    }
    EXPECT_GE(o.period, spec.period.lower);
    EXPECT_LE(o.period, spec.period.upper);
    EXPECT_EQ(o.operations_cost, operations_cost(spec, o.suite, o.period));
    EXPECT_GE(o.cost_lower_bound, o.suite.hardware_cost);
    EXPECT_LE(o.cost_lower_bound, o.total_cost);  // the bound holds at the period found
    if (o.suite.option(SensorKind::SurfaceFix).id == "gps") {
      EXPECT_GT(o.operations_cost, 0.0);  // mission time lost
    }
    if (o.suite.option(SensorKind::SurfaceFix).id == "drone") {
      EXPECT_EQ(o.operations_cost, 10.0 * 2.0);
    }
  }
  // Fixes every few seconds at 5 cm bound the drift that the IMU alone cannot.
  EXPECT_LT(outcome_of(r, "surface_fix-drone").horizontal.mean, outcome_of(r, "surface_fix-none").horizontal.mean);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::trunc) << text; }

// One Ipopt iteration per suite: no tuning can reach a first-order point, so every miss is
// tuning-limited, and the monotonicity shortcut (on) has no proven infeasible suite to infer from.
TEST(TuningLimited, AMissWhoseTuningDidNotConvergeIsNotInfeasibleAndProvesNothingToTheShortcut) {
  TempDir dir("selection");
  SelectionSpec spec = synthetic_spec();
  spec.optimizer.max_iterations = 1;
  spec.monotone_shortcut = true;
  spec.prune = false;
  SearchOptions o;
  o.out = dir / "limited";
  o.threads = 2;
  const SelectionResult r = run_selection(spec, o);
  int limited = 0, converged = 0;
  for (const SuiteOutcome& x : r.suites) {
    SCOPED_TRACE(x.suite.id);
    ASSERT_TRUE(is_tuned(x.status)) << status_name(x.status);  // nothing to infer from: everything tuned
    // The verdict follows from the target and the convergence recorded with it.
    const bool met = x.horizontal_upper <= 1.0;
    EXPECT_EQ(x.status == SuiteStatus::Feasible, met);
    if (!met) {
      EXPECT_EQ(x.status, x.converged ? SuiteStatus::Infeasible : SuiteStatus::TuningLimited);
    }
    EXPECT_EQ(x.converged, x.unconverged == 0);
    EXPECT_EQ(x.criterion.empty(), !x.converged);  // one period: the reported one is every one
    EXPECT_FALSE(x.optimizer_status.empty());
    EXPECT_GE(x.largest_elasticity, 0.0);
    limited += x.status == SuiteStatus::TuningLimited ? 1 : 0;
    converged += x.converged ? 1 : 0;
  }
  EXPECT_EQ(r.tuning_limited, limited);
  EXPECT_EQ(r.converged, converged);
  EXPECT_EQ(r.inferred, 0);
  // Without a USBL nothing bounds the drift: a miss, and after one iteration not a proven one. With
  // the shortcut its grade1 twin would be inferred from a proven miss; here it is tuned.
  EXPECT_EQ(outcome(r, "grade2", "none").status, SuiteStatus::TuningLimited);
  EXPECT_FALSE(outcome(r, "grade2", "none").converged);
  EXPECT_NE(outcome(r, "grade1", "none").status, SuiteStatus::InferredInfeasible);

  // Resumed: every status and its convergence read back from the outcome log.
  o.resume = true;
  const SelectionResult again = run_selection(spec, o);
  EXPECT_EQ(again.tuned_from_log, again.tuned);
  expect_same_outcomes(again, r);
  for (std::size_t i = 0; i < r.suites.size(); ++i) {
    const SuiteOutcome &a = again.suites[i], &b = r.suites[i];
    EXPECT_EQ(a.converged, b.converged) << b.suite.id;
    EXPECT_EQ(a.unconverged, b.unconverged) << b.suite.id;
    EXPECT_EQ(a.criterion, b.criterion) << b.suite.id;
    EXPECT_EQ(a.largest_elasticity, b.largest_elasticity) << b.suite.id;
    EXPECT_EQ(a.optimizer_status, b.optimizer_status) << b.suite.id;
  }
  EXPECT_EQ(again.tuning_limited, r.tuning_limited);

  // The report and the CSV say so.
  const std::string md = report::selection_report(spec, r, dir / "limited");
  EXPECT_NE(md.find("**tuning-limited**: its tuning did not converge"), std::string::npos);
  EXPECT_NE(md.find("no (tuning-limited)"), std::string::npos);
  EXPECT_NE(report::selection_csv(spec, r).find(",tuning-limited,no,"), std::string::npos);

  // A log whose status contradicts its convergence column is corrupt.
  const fs::path file = o.out / "outcomes.csv";
  const std::string log = read_text(file);
  const auto at = log.find(",tuning-limited,");
  ASSERT_NE(at, std::string::npos);
  write_text(file, log.substr(0, at) + ",infeasible," + log.substr(at + 16));
  EXPECT_THROW(run_selection(spec, o), DataError);
  // A log from before convergence was recorded (no 'converged' column) is refused, not misread.
  const auto header_end = log.find('\n', log.find('\n') + 1);
  std::string old_header = log.substr(log.find('\n') + 1, header_end - log.find('\n') - 1);
  for (const char* column : {",converged", ",unconverged", ",largest_elasticity", ",criterion"})
    old_header.erase(old_header.find(column), std::string(column).size());
  write_text(file, log.substr(0, log.find('\n') + 1) + old_header + "\n");
  try {
    run_selection(spec, o);
    ADD_FAILURE() << "an old outcome log was read";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("whether each suite's tuning converged"), std::string::npos) << e.what();
  }
}

// The synthetic search on a small survey (16 m lanes 8 m apart, flown for `duration` s) with a
// CEP95 target of 2 m and a sensitivity table over two durations and three bounds.
SelectionSpec survey_spec(double duration) {
  SelectionSpec spec = synthetic_spec();
  sim::SurveySpec survey;
  survey.area = sim::rectangle_area({0, -4}, 16, 16, 0);
  survey.lane_spacing = 8;
  survey.duration = duration;
  spec.scenario.mission.survey = survey;
  spec.scenario.mission.waypoints = sim::survey_waypoints(survey, spec.scenario.mission.speed);
  spec.target = {};
  spec.target.metric = eval::AccuracyBound{eval::AccuracyMetric::Cep95, 2.0};
  spec.sensitivity = SensitivitySpec{{40, 80}, {0.5, 2, 50}, std::nullopt};
  return spec;
}

// The search's options for a table's run into `out` (two threads).
SearchOptions table_options(const fs::path& out) {
  SearchOptions o;
  o.out = out;
  o.threads = 2;
  return o;
}

TEST(Sensitivity, EveryCellIsTheCheapestPointMeetingItsBoundAndTheSelectionsOwnCellIsItsAnswer) {
  TempDir dir("selection");
  const SelectionSpec spec = survey_spec(80);
  SearchOptions o = table_options(dir / "s");
  const SelectionResult sel = run_selection(spec, o);
  ASSERT_GE(sel.chosen, 0);
  const SensitivityResult sens = run_sensitivity(spec, o, sel);
  ASSERT_EQ(sens.cells.size(), 6u);
  ASSERT_FALSE(sens.points.empty());
  // By definition, against every point considered: an answer meets its bound and nothing cheaper
  // does; a cell without one has no point meeting it.
  for (const SensitivityCell& c : sens.cells) {
    double cheapest = std::numeric_limits<double>::infinity();
    for (const SensitivityPoint& p : sens.points)
      if (p.duration == c.duration && p.value <= c.target) cheapest = std::min(cheapest, p.total_cost);
    if (c.point < 0) {
      EXPECT_FALSE(std::isfinite(cheapest)) << c.duration << " s, " << c.target << " m";
      continue;
    }
    const SensitivityPoint& a = sens.points[static_cast<std::size_t>(c.point)];
    EXPECT_EQ(a.duration, c.duration);
    EXPECT_LE(a.value, c.target);
    EXPECT_EQ(a.total_cost, cheapest);
  }
  // The 50 m bound is met by the IMU alone over 40 s; the 0.5 m one needs the good USBL: the
  // table must differ across bounds (else it could be a copy of the answer).
  EXPECT_NE(sens.cell(0, 0).point, sens.cell(0, 2).point);
  // The selection's own duration and bound (80 s, 2 m) give the selection's answer, and the points
  // at its own duration are its validation results, bit for bit.
  const SensitivityCell& own = sens.cell(1, 1);
  ASSERT_GE(own.point, 0);
  EXPECT_EQ(sens.points[static_cast<std::size_t>(own.point)].suite, sel.chosen);
  for (const SensitivityPoint& p : sens.points)
    if (p.duration == 80 && p.period == 0) {
      EXPECT_EQ(p.accuracy.cep95, sel.suites[static_cast<std::size_t>(p.suite)].accuracy.cep95);
    }
  // Exact: every suite cheaper (lower bound) than the dearest answer was considered, in order.
  double dearest = 0;
  for (const SensitivityCell& c : sens.cells)
    dearest = c.point < 0 ? std::numeric_limits<double>::infinity()
                          : std::max(dearest, sens.points[static_cast<std::size_t>(c.point)].total_cost);
  for (std::size_t i = 0; i < sel.suites.size(); ++i) {
    const bool considered =
        std::find(sens.considered.begin(), sens.considered.end(), static_cast<int>(i)) != sens.considered.end();
    if (sel.suites[i].cost_lower_bound <= dearest) {
      EXPECT_TRUE(considered) << sel.suites[i].suite.id;
    }
  }
  EXPECT_TRUE(std::is_sorted(sens.considered.begin(), sens.considered.end()));
}

TEST(Sensitivity, AnotherDurationIsTheTunedFilterValidatedOnThatSurveyAndAResumedRunRepeatsIt) {
  TempDir dir("selection");
  const SelectionSpec spec = survey_spec(80);
  SearchOptions o = table_options(dir / "s");
  const SelectionResult sel = run_selection(spec, o);
  const SensitivityResult sens = run_sensitivity(spec, o, sel);
  // A 40 s point, recomputed from the suite's tuned filter on the 40 s survey: the same bits.
  const SensitivityPoint* p = nullptr;
  for (const SensitivityPoint& q : sens.points)
    if (q.duration == 40 && sel.suites[static_cast<std::size_t>(q.suite)].status == SuiteStatus::Feasible) p = &q;
  ASSERT_NE(p, nullptr);
  const SuiteOutcome& s = sel.suites[static_cast<std::size_t>(p->suite)];
  tuning::StudySpec study = suite_study(spec, s.suite);
  study.scenario.mission = sim::with_survey_duration(study.scenario.mission, 40);
  eval::ExperimentSpec e;
  e.name = "check";
  e.seeds = spec.validation_seeds;
  tuning::RunOptions retrace;  // the suite's tuned filter, from its evaluation log (no new evaluations)
  retrace.out = o.out / s.directory;
  retrace.resume = true;
  const tuning::StudyResult tuned = tuning::run_study(suite_study(spec, s.suite), retrace);
  e.runs.push_back({"tuned", "", study.scenario, tuned.candidates.front().tuned_filter});
  const eval::RunSummary r = eval::run_experiment(e, 1).runs.front();
  EXPECT_EQ(r.horizontal.cep95, p->accuracy.cep95);
  EXPECT_EQ(r.horizontal.samples, p->accuracy.samples);
  EXPECT_LT(r.horizontal.samples, s.accuracy.samples);  // a shorter survey has fewer estimate rows
  // Resumed (every tuning retraced from its log, with one thread): the same table, bit for bit.
  o.resume = true;
  o.threads = 1;
  const SelectionResult again = run_selection(spec, o);
  const SensitivityResult twice = run_sensitivity(spec, o, again);
  ASSERT_EQ(twice.points.size(), sens.points.size());
  for (std::size_t i = 0; i < sens.points.size(); ++i) EXPECT_EQ(twice.points[i].value, sens.points[i].value);
  for (std::size_t i = 0; i < sens.cells.size(); ++i) EXPECT_EQ(twice.cells[i].point, sens.cells[i].point);
  EXPECT_EQ(twice.tuned_here, sens.tuned_here);
}

TEST(Sensitivity, MaxCostStopsTheTableAndSaysSo) {
  TempDir dir("selection");
  SelectionSpec spec = survey_spec(80);
  spec.sensitivity->max_cost = 50;  // below every USBL suite: only the IMU-only suites are considered
  SearchOptions o = table_options(dir / "s");
  const SelectionResult sel = run_selection(spec, o);
  const SensitivityResult sens = run_sensitivity(spec, o, sel);
  EXPECT_EQ(sens.stop_reason, "max_cost");
  for (int i : sens.considered) EXPECT_LE(sel.suites[static_cast<std::size_t>(i)].cost_lower_bound, 50.0);
  EXPECT_LT(sens.cell(1, 0).point, 0);  // 0.5 m needs a USBL
}

// One iteration per suite: a cell whose cheaper candidates missed their bound without converging
// is only the cheapest known, and says so.
TEST(Sensitivity, AnAnswerRestingOnATuningThatDidNotConvergeIsTheCheapestKnown) {
  TempDir dir("selection");
  SelectionSpec spec = survey_spec(80);
  spec.optimizer.max_iterations = 1;
  SearchOptions o = table_options(dir / "s");
  const SelectionResult sel = run_selection(spec, o);
  const SensitivityResult sens = run_sensitivity(spec, o, sel);
  int unproven = 0;
  for (const SensitivityCell& c : sens.cells) {
    SCOPED_TRACE(std::to_string(c.duration) + " s, " + std::to_string(c.target) + " m");
    const double answer = c.point < 0 ? std::numeric_limits<double>::infinity()
                                      : sens.points[static_cast<std::size_t>(c.point)].total_cost;
    // By definition: the cheapest unconverged point missing the bound below the answer's cost.
    double cheapest = std::numeric_limits<double>::infinity();
    for (const SensitivityPoint& p : sens.points)
      if (!p.converged && p.duration == c.duration && !(p.value <= c.target) && p.total_cost < answer)
        cheapest = std::min(cheapest, p.total_cost);
    if (c.unproven_by < 0) {
      EXPECT_FALSE(std::isfinite(cheapest));
      continue;
    }
    ++unproven;
    const SensitivityPoint& by = sens.points[static_cast<std::size_t>(c.unproven_by)];
    EXPECT_EQ(by.total_cost, cheapest);
    EXPECT_FALSE(by.converged);
  }
  // The 0.5 m bound needs the good USBL, dearer than suites whose one-iteration tunings missed it.
  EXPECT_GT(unproven, 0);
  const std::string md = report::sensitivity_section(spec, sel, sens, dir / "s");
  EXPECT_NE(md.find("cheapest known"), std::string::npos) << md;
  EXPECT_NE(md.find("tuning did not converge"), std::string::npos);
  EXPECT_NE(report::sensitivity_csv(sel, sens).find(",no\n"), std::string::npos);
}

}  // namespace
}  // namespace navtune::selection
