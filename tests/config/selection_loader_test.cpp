// The sensor catalog and selection-study loaders: the shipped files, and one bad input of each
// class reported with file, line:column and key.
#include "navtune/config/selection_loader.hpp"
#include "navtune/config/catalog_loader.hpp"
#include "navtune/core/error.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace navtune::config {
namespace {

using selection::SensorKind;
using testing::TempDir;

const selection::SensorOption& option(const selection::Catalog& c, SensorKind kind, const std::string& id) {
  for (const auto* o : c.options_of(kind))
    if (o->id == id) return *o;
  throw std::runtime_error("no option " + id);
}

TEST(CatalogLoader, ShippedCatalogHasTheIssuesOptions) {
  const selection::Catalog c = load_catalog(testing::source_path("configs/sensors/catalog.yaml"));
  EXPECT_EQ(c.currency, "USD");
  EXPECT_DOUBLE_EQ(c.operations.cost_per_hour, 150.0);
  EXPECT_DOUBLE_EQ(c.operations.planned_hours, 300.0);
  EXPECT_NE(c.operations.source.find("estimate"), std::string::npos);
  const std::size_t counts[] = {3, 3, 3, 1, 3};
  std::size_t suites = 1;
  for (std::size_t k = 0; k < selection::kKindCount; ++k) {
    const auto options = c.options_of(static_cast<SensorKind>(k));
    EXPECT_EQ(options.size(), counts[k]) << selection::kKindNames[k];
    suites *= options.size();
    std::set<int> grades;
    for (const auto* o : options) {
      EXPECT_EQ(o->kind, static_cast<SensorKind>(k));
      EXPECT_EQ(o->none, o->id == "none");
      if (o->none) {
        EXPECT_EQ(o->grade, 0);
        EXPECT_EQ(o->price.amount, 0.0);
        continue;
      }
      EXPECT_GE(o->grade, 1) << o->id;
      EXPECT_TRUE(grades.insert(o->grade).second) << o->id << ": grades within a kind are distinct here";
      EXPECT_FALSE(o->price.source.empty()) << o->id;
      EXPECT_FALSE(o->accuracy_source.empty()) << o->id;
      // Exactly the spec of its kind is set.
      const int set = o->imu.has_value() + o->dvl.has_value() + o->usbl.has_value() + o->depth.has_value() +
                      o->surface_fix.has_value();
      EXPECT_EQ(set, 1) << o->id;
    }
  }
  EXPECT_EQ(suites, 81u);
  EXPECT_EQ(c.options_of(SensorKind::Dvl)[0]->id, "none");  // file order kept

  // The paper's MEMS is uuv_simulator's default IMU, i.e. the ImuSpec defaults, amplitude 1.
  const auto& adis = option(c, SensorKind::Imu, "mems-adis16448");
  ASSERT_TRUE(adis.imu);
  const sim::ImuSpec defaults;
  EXPECT_EQ(adis.imu->gyroscope_noise_density, defaults.gyroscope_noise_density);
  EXPECT_EQ(adis.imu->gyroscope_random_walk, defaults.gyroscope_random_walk);
  EXPECT_EQ(adis.imu->accelerometer_noise_density, defaults.accelerometer_noise_density);
  EXPECT_EQ(adis.imu->accelerometer_turn_on_bias_sigma, defaults.accelerometer_turn_on_bias_sigma);
  EXPECT_EQ(adis.imu->orientation_noise, defaults.orientation_noise);
  EXPECT_EQ(adis.imu->noise_amplitude, 1.0);
  EXPECT_FALSE(adis.imu->orientation_noise_uuv_quirk);
  EXPECT_EQ(adis.imu->name, "imu");
  EXPECT_FALSE(adis.accuracy_verified);  // its heading errors are estimates
  EXPECT_FALSE(adis.price.verified);

  // Grades improve the noise: better IMUs have lower noise densities and orientation noise.
  const auto& mti = option(c, SensorKind::Imu, "mems-xsens-mti");
  const auto& fog = option(c, SensorKind::Imu, "fog-kvh1775");
  EXPECT_NEAR(mti.imu->gyroscope_noise_density, 0.007 * M_PI / 180.0, 1e-8);         // 0.007 deg/s/sqrt(Hz)
  EXPECT_NEAR(fog.imu->gyroscope_noise_density, 0.012 / 60.0 * M_PI / 180.0, 1e-9);  // ARW 0.012 deg/sqrt(h)
  EXPECT_LT(fog.imu->gyroscope_noise_density, mti.imu->gyroscope_noise_density);
  EXPECT_LT(mti.imu->gyroscope_noise_density, adis.imu->gyroscope_noise_density);
  EXPECT_LT(fog.imu->orientation_noise, mti.imu->orientation_noise);
  EXPECT_LT(mti.imu->orientation_noise, adis.imu->orientation_noise);
  EXPECT_LT(adis.price.amount, mti.price.amount);
  EXPECT_LT(mti.price.amount, fog.price.amount);
  // Survey heading models: the magnetometer AHRS classes carry a bias, a deviation curve and a
  // wander, worse for the cheaper one; the FOG gyrocompasses (0.05 deg/h / 15.041 deg/h).
  EXPECT_GT(adis.imu->heading_deviation_one_cycle_sigma, mti.imu->heading_deviation_one_cycle_sigma);
  EXPECT_GT(adis.imu->heading_bias_sigma, mti.imu->heading_bias_sigma);
  EXPECT_GT(mti.imu->heading_deviation_one_cycle_sigma, 0.0);
  EXPECT_NEAR(fog.imu->gyrocompass_heading_sigma, 0.05 / 15.041, 1e-6);
  EXPECT_EQ(fog.imu->heading_deviation_one_cycle_sigma, 0.0);

  // DVLs: the long-term "% of velocity" as a per-run scale factor, per-ping noise, amplitude 1
  // (not uuv's 2); the better one is better in each.
  const auto& a50 = option(c, SensorKind::Dvl, "dvl-a50");
  const auto& nortek = option(c, SensorKind::Dvl, "dvl-nortek-dvl1000");
  ASSERT_TRUE(a50.dvl);
  EXPECT_EQ(a50.dvl->scale_factor_sigma, 0.0101);  // +-1.01 %
  EXPECT_EQ(a50.dvl->noise_sigma, 0.01);
  EXPECT_EQ(a50.dvl->noise_amplitude, 1.0);
  EXPECT_LT(nortek.dvl->noise_sigma, a50.dvl->noise_sigma);
  EXPECT_LT(nortek.dvl->scale_factor_sigma, a50.dvl->scale_factor_sigma);
  EXPECT_LT(nortek.dvl->misalignment_yaw_sigma, a50.dvl->misalignment_yaw_sigma);

  // USBLs: bearing x slant range dominates (2 deg against 1 deg); the paper's stuck fixes stay on
  // the cheap one.
  const auto& cheap = option(c, SensorKind::Usbl, "usbl-low-cost");
  const auto& good = option(c, SensorKind::Usbl, "usbl-seatrac-x150");
  EXPECT_NEAR(cheap.usbl->bearing_sigma, 2.0 * M_PI / 180.0, 1e-4);
  EXPECT_NEAR(good.usbl->bearing_sigma, 1.0 * M_PI / 180.0, 1e-4);
  EXPECT_EQ(cheap.usbl->stuck_probability, 0.05);
  EXPECT_EQ(cheap.usbl->stuck_duration, 10.0);
  EXPECT_LT(good.usbl->range_sigma, cheap.usbl->range_sigma);
  EXPECT_LT(good.usbl->stuck_probability, cheap.usbl->stuck_probability);

  // Depth: a few cm of noise (pressure sigma x amplitude / kPa per metre), amplitude not uuv's 0.
  const auto& bar30 = option(c, SensorKind::Depth, "bar30");
  ASSERT_TRUE(bar30.depth);
  const double depth_std = bar30.depth->noise_sigma * bar30.depth->noise_amplitude / bar30.depth->kpa_per_meter;
  EXPECT_GT(depth_std, 0.01);
  EXPECT_LT(depth_std, 0.06);
  EXPECT_TRUE(bar30.price.verified);

  // Surface fixes: vehicle GPS loses the manoeuvre's time (auto = -1), the drone none but costs per hour.
  const auto& rtk = option(c, SensorKind::SurfaceFix, "gps-rtk");
  const auto& drone = option(c, SensorKind::SurfaceFix, "drone-camera");
  EXPECT_EQ(rtk.surface_method, selection::SurfaceFixMethod::VehicleGps);
  EXPECT_EQ(rtk.time_lost_per_fix, -1.0);
  EXPECT_EQ(drone.surface_method, selection::SurfaceFixMethod::DroneCamera);
  EXPECT_EQ(drone.time_lost_per_fix, 0.0);
  EXPECT_GT(drone.cost_per_hour, 0.0);
  EXPECT_EQ(drone.surface_fix->noise_sigma, 0.05);
  EXPECT_EQ(drone.surface_fix->name, "surface_fix");
}

TEST(SelectionLoader, DefaultSelectionIsTheHourLongSurveyWithItsSensitivityTable) {
  const selection::SelectionSpec s = load_selection(testing::source_path("configs/selection/default.yaml"));
  EXPECT_EQ(s.name, "default");
  EXPECT_EQ(s.inputs[1].filename(), "litter-survey-1h.yaml");
  ASSERT_TRUE(s.scenario.mission.survey);
  EXPECT_EQ(s.scenario.mission.survey->duration, 3600.0);
  EXPECT_EQ(s.scenario.mission.depth, 27.0);
  EXPECT_FALSE(s.scenario.imu || s.scenario.dvl || s.scenario.depth || s.scenario.surface_fix);
  EXPECT_EQ(s.excluded, (std::vector<std::string>{"drone-camera"}));
  ASSERT_TRUE(s.target.metric);
  EXPECT_EQ(s.target.metric->metric, eval::AccuracyMetric::Cep95);
  EXPECT_EQ(s.target.metric->max, 2.0);
  EXPECT_FALSE(s.target.horizontal_mse);
  ASSERT_TRUE(s.sensitivity);
  EXPECT_EQ(s.sensitivity->durations, (std::vector<double>{600, 1800, 3600, 10800}));
  EXPECT_EQ(s.sensitivity->targets, (std::vector<double>{0.5, 1, 2, 5}));
  EXPECT_EQ(s.sensitivity->max_cost, 16000.0);
  // The quick selection is the same but for its 10-minute survey, periods and table.
  const selection::SelectionSpec q = load_selection(testing::source_path("configs/selection/quick.yaml"));
  EXPECT_EQ(q.scenario.mission.survey->duration, 600.0);
  EXPECT_FALSE(q.sensitivity);
  EXPECT_EQ(q.excluded, s.excluded);
  EXPECT_EQ(q.target.metric->max, s.target.metric->max);
  EXPECT_EQ(q.training_seeds, s.training_seeds);
  EXPECT_EQ(q.validation_seeds, s.validation_seeds);
  EXPECT_EQ(q.optimizer.max_iterations, s.optimizer.max_iterations);
}

TEST(SelectionLoader, PaperSelectionLoadsEverything) {
  const auto file = testing::source_path("configs/selection/paper.yaml");
  const selection::SelectionSpec s = load_selection(file);
  EXPECT_EQ(s.name, "paper");
  ASSERT_EQ(s.inputs.size(), 4u);
  EXPECT_EQ(s.inputs[0], file);
  EXPECT_EQ(s.inputs[1].filename(), "paper.yaml");
  EXPECT_EQ(s.inputs[2].filename(), "selection-template.yaml");
  EXPECT_EQ(s.inputs[3].filename(), "catalog.yaml");
  // The mission is the paper's; its sensors and preset are dropped (the catalog supplies them).
  EXPECT_EQ(s.scenario.mission.waypoints.size(), 5u);
  EXPECT_FALSE(s.scenario.imu || s.scenario.dvl || s.scenario.depth || s.scenario.surface_fix);
  EXPECT_TRUE(s.scenario.usbls.empty());
  EXPECT_TRUE(s.scenario.preset.empty());
  EXPECT_EQ(s.scenario.resurfacing.mode, sim::ResurfacingMode::None);
  EXPECT_EQ(s.scenario.resurfacing.ascent_rate, 0.5);
  EXPECT_EQ(s.scenario.resurfacing.descent_rate, 0.5);
  EXPECT_EQ(s.scenario.resurfacing.dwell, 10.0);
  // The template has an input for every sensor a suite can carry.
  std::set<std::string> sensors;
  for (const auto& in : s.filter_template.inputs) sensors.insert(in.sensor);
  EXPECT_EQ(sensors, (std::set<std::string>{"imu", "depth", "dvl", "usbl", "surface_fix"}));
  EXPECT_EQ(s.filter_template.frequency, 20.0);
  EXPECT_EQ(s.catalog.options.size(), 13u);
  ASSERT_TRUE(s.target.horizontal_mse);
  EXPECT_EQ(*s.target.horizontal_mse, 0.5);
  EXPECT_FALSE(s.target.x_mse || s.target.y_mse || s.target.z_mse);
  EXPECT_FALSE(s.budget);
  EXPECT_EQ(s.required, (std::vector<SensorKind>{SensorKind::Imu, SensorKind::Depth}));
  EXPECT_TRUE(s.prune);
  EXPECT_FALSE(s.monotone_shortcut);
  ASSERT_EQ(s.free.size(), 2u);
  EXPECT_EQ(s.free[0].kind, tuning::FreeGroup::Kind::ProcessNoise);
  EXPECT_EQ(s.free[0].lower, 1e-8);
  EXPECT_EQ(s.free[1].upper, 1e4);
  EXPECT_EQ(s.objective.axis_weights, (std::array<double, 6>{1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(s.optimizer.optimizer, "ipopt");
  EXPECT_EQ(s.optimizer.max_iterations, 60);
  EXPECT_EQ(s.optimizer.max_evaluations, 800);
  EXPECT_EQ(s.training_seeds, (std::vector<std::uint64_t>{101, 102, 103, 104}));
  ASSERT_EQ(s.validation_seeds.size(), 20u);
  EXPECT_EQ(s.validation_seeds.front(), 1001u);
  // The period search meets the selection's target.
  EXPECT_EQ(s.period.mode, tuning::PeriodSearch::Mode::LongestFeasible);
  EXPECT_EQ(s.period.target_horizontal_mse, 0.5);
  EXPECT_FALSE(s.period.target_axis_mse[0] || s.period.target_axis_mse[1] || s.period.target_axis_mse[2]);
  EXPECT_EQ(s.period.lower, 10.0);
  EXPECT_EQ(s.period.upper, 80.0);
  EXPECT_EQ(s.period.method, "grid");
  EXPECT_EQ(s.period.grid, (std::vector<double>{10, 20, 40, 80}));
  EXPECT_FALSE(s.period.refine);
}

// A small valid catalog and selection, written beside each other; the cases below break one line.
const char* kCatalog = R"(currency: EUR
operations: {cost_per_hour: 100, planned_hours: 50, source: estimate}
imu:
  - id: cheap
    grade: 1
    price: {amount: 10, source: estimate, verified: false}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1}
dvl:
  - {id: none}
  - id: d1
    grade: 1
    price: {amount: 100, source: estimate, verified: false}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1, noise_sigma: 0.01}
usbl:
  - {id: none}
depth:
  - id: p
    grade: 1
    price: {amount: 5, source: estimate, verified: true}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1, noise_sigma: 0.2}
surface_fix:
  - {id: none}
  - id: gps
    grade: 1
    method: vehicle_gps
    price: {amount: 50, source: estimate, verified: false}
    accuracy: {source: estimate, verified: false}
    model: {noise_sigma: 3}
)";

std::string selection_text(const std::string& dir_of_sources) {
  return "name: t\nscenario: " + dir_of_sources +
         "/configs/scenarios/paper.yaml\n"
         "filter: " +
         dir_of_sources +
         "/configs/filters/selection-template.yaml\n"
         "catalog: catalog.yaml\n"
         "target: {x: 0.2, z: 0.1}\n"
         "budget: 1000\n"
         "required: [depth, imu]\n"
         "free:\n  process_noise: {entries: all}\n"
         "training_seeds: [1, 2]\n"
         "validation_seeds: [3]\n";
}

TEST(SelectionLoader, SmallFilesLoadWithTheirValues) {
  TempDir dir("selection");
  testing::write_file(dir / "catalog.yaml", kCatalog);
  const std::string sources = testing::source_path("").string();
  testing::write_file(dir / "s.yaml", selection_text(sources));
  const selection::SelectionSpec s = load_selection(dir / "s.yaml");
  EXPECT_EQ(s.catalog.currency, "EUR");
  EXPECT_EQ(s.catalog.options.size(), 7u);
  EXPECT_EQ(s.inputs[3], dir / "catalog.yaml");
  const auto& imu = *s.catalog.options_of(SensorKind::Imu)[0];
  EXPECT_EQ(imu.label, "cheap");                                                        // label defaults to the id
  EXPECT_EQ(imu.imu->gyroscope_noise_density, sim::ImuSpec{}.gyroscope_noise_density);  // omitted: default
  const auto& gps = *s.catalog.options_of(SensorKind::SurfaceFix)[1];
  EXPECT_EQ(gps.time_lost_per_fix, -1.0);  // vehicle_gps defaults to auto
  EXPECT_EQ(gps.surface_fix->noise_sigma, 3.0);
  ASSERT_TRUE(s.budget);
  EXPECT_EQ(*s.budget, 1000.0);
  EXPECT_EQ(s.required, (std::vector<SensorKind>{SensorKind::Depth, SensorKind::Imu}));
  EXPECT_FALSE(s.target.horizontal_mse);
  EXPECT_TRUE(std::isinf(s.period.target_horizontal_mse));
  EXPECT_EQ(s.period.target_axis_mse[0], 0.2);
  EXPECT_FALSE(s.period.target_axis_mse[1]);
  EXPECT_EQ(s.period.target_axis_mse[2], 0.1);
  EXPECT_EQ(s.period.mode, tuning::PeriodSearch::Mode::Fixed);  // no period_search
}

TEST(SelectionLoader, MetricTargetBoundsAPooledStatistic) {
  TempDir dir("selection");
  testing::write_file(dir / "catalog.yaml", kCatalog);
  std::string text = selection_text(testing::source_path("").string());
  text.replace(text.find("target: {x: 0.2, z: 0.1}"), 24, "target: {metric: cep95, max: 2.0}");
  testing::write_file(dir / "s.yaml", text);
  const selection::SelectionSpec s = load_selection(dir / "s.yaml");
  ASSERT_TRUE(s.target.metric);
  EXPECT_EQ(s.target.metric->metric, eval::AccuracyMetric::Cep95);
  EXPECT_EQ(s.target.metric->max, 2.0);
  EXPECT_FALSE(s.target.horizontal_mse || s.target.x_mse);
  ASSERT_TRUE(s.period.target_metric);  // the period search meets it too
  EXPECT_EQ(s.period.target_metric->max, 2.0);
}

TEST(SelectionLoader, PeriodSearchTakesTheStudyMethodsIncludingGrid) {
  TempDir dir("selection");
  testing::write_file(dir / "catalog.yaml", kCatalog);
  const std::string sources = testing::source_path("").string();
  testing::write_file(dir / "s.yaml", selection_text(sources) +
                                          "period_search: {method: grid, candidates: [10, 20, 40], refine: true}\n");
  const selection::SelectionSpec s = load_selection(dir / "s.yaml");
  EXPECT_EQ(s.period.mode, tuning::PeriodSearch::Mode::LongestFeasible);
  EXPECT_EQ(s.period.method, "grid");
  EXPECT_EQ(s.period.grid, (std::vector<double>{10, 20, 40}));
  EXPECT_TRUE(s.period.refine);
  EXPECT_EQ(s.period.lower, 10.0);
  EXPECT_EQ(s.period.upper, 40.0);
  EXPECT_EQ(s.period.target_axis_mse[0], 0.2);  // the target still comes from `target`
}

struct ErrorCase {
  friend void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.label; }
  const char* label;
  bool in_catalog;   // the broken file: the catalog, or the selection
  std::string from;  // replaced text (empty: append `to`)
  std::string to;
  int line;
  int column;
  const char* key;
  const char* says;
};

class SelectionErrors : public ::testing::TestWithParam<ErrorCase> {};

std::string edit(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text + to;
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("test text lacks '" + from + "'");
  text.replace(at, from.size(), to);
  return text;
}

TEST_P(SelectionErrors, NameFileLineColumnKeyAndExpectation) {
  const ErrorCase& c = GetParam();
  TempDir dir("selection");
  const std::string sources = testing::source_path("").string();
  testing::write_file(dir / "catalog.yaml", c.in_catalog ? edit(kCatalog, c.from, c.to) : kCatalog);
  testing::write_file(dir / "s.yaml",
                      c.in_catalog ? selection_text(sources) : edit(selection_text(sources), c.from, c.to));
  const auto broken = dir / (c.in_catalog ? "catalog.yaml" : "s.yaml");
  try {
    load_selection(dir / "s.yaml");
    FAIL() << "no error for " << c.label;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.file(), broken.string()) << msg;
    EXPECT_EQ(e.line(), c.line) << msg;
    EXPECT_EQ(e.column(), c.column) << msg;
    EXPECT_EQ(e.key(), c.key) << msg;
    EXPECT_NE(msg.find(broken.string() + ":" + std::to_string(c.line) + ":" + std::to_string(c.column)),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find(c.key), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.says), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SelectionErrors,
    ::testing::Values(
        // catalog
        ErrorCase{"unknown catalog key", true, "currency: EUR\n", "currency: EUR\nsonar: []\n", 2, 1, "sonar",
                  "unknown key"},
        ErrorCase{"unknown option key", true, "  - id: d1\n    grade: 1\n",
                  "  - id: d1\n    grade: 1\n    colour: red\n", 13, 5, "dvl[1].colour", "unknown key"},
        ErrorCase{"unknown model key", true, "noise_sigma: 0.01}", "noise_sigma: 0.01, name: dvl2}", 15, 52,
                  "dvl[1].model.name", "unknown key"},
        ErrorCase{"duplicate none", true, "usbl:\n  - {id: none}\n", "usbl:\n  - {id: none}\n  - {id: none}\n", 18, 10,
                  "usbl[1].id", "'none' may appear only once per kind (first at usbl[0])"},
        ErrorCase{"duplicate device id", true, "  - id: p\n",
                  "  - id: p\n    grade: 1\n    price: {amount: 5, source: e, verified: true}\n"
                  "    accuracy: {source: e, verified: true}\n    model: {noise_amplitude: 1}\n  - id: p\n",
                  24, 9, "depth[1].id", "duplicate id 'p' (first at depth[0])"},
        ErrorCase{"negative price", true, "{amount: 100,", "{amount: -100,", 13, 21, "dvl[1].price.amount",
                  "expected a number >= 0"},
        ErrorCase{"zero sigma", true, "noise_sigma: 0.01}", "noise_sigma: 0}", 15, 46, "dvl[1].model.noise_sigma",
                  "expected a number > 0"},
        ErrorCase{"missing amplitude", true, "model: {noise_amplitude: 1, noise_sigma: 0.2}",
                  "model: {noise_sigma: 0.2}", 23, 12, "depth[0].model.noise_amplitude", "missing"},
        ErrorCase{"fractional grade", true, "  - id: cheap\n    grade: 1\n", "  - id: cheap\n    grade: 1.5\n", 5, 12,
                  "imu[0].grade", "expected an integer >= 1"},
        ErrorCase{"unverified marker", true, "{amount: 10, source: estimate, verified: false}",
                  "{amount: 10, source: estimate}", 6, 12, "imu[0].price.verified", "missing; expected true or false"},
        ErrorCase{"bad method", true, "method: vehicle_gps", "method: carrier_pigeon", 28, 13, "surface_fix[1].method",
                  "expected vehicle_gps or drone_camera"},
        ErrorCase{"auto for a drone", true, "method: vehicle_gps", "method: drone_camera\n    time_lost_per_fix: auto",
                  29, 24, "surface_fix[1].time_lost_per_fix", "applies to vehicle_gps only"},
        ErrorCase{"none with extras", true, "usbl:\n  - {id: none}", "usbl:\n  - {id: none, grade: 2}", 17, 16,
                  "usbl[0].grade", "unknown key"},
        ErrorCase{
            "no depth device", true,
            "  - id: p\n    grade: 1\n    price: {amount: 5, source: estimate, verified: true}\n"
            "    accuracy: {source: estimate, verified: false}\n    model: {noise_amplitude: 1, noise_sigma: 0.2}\n",
            "  - {id: none}\n", 19, 3, "depth", "at least one depth sensor besides none"},
        ErrorCase{"missing kind", true, "usbl:\n  - {id: none}\n", "", 1, 1, "usbl",
                  "missing; expected a list of options"},
        // selection
        ErrorCase{"unknown selection key", false, "budget: 1000\n", "budget: 1000\nbudjet: 5\n", 7, 1, "budjet",
                  "unknown key"},
        ErrorCase{"missing target", false, "target: {x: 0.2, z: 0.1}\n", "", 1, 1, "target", "missing"},
        ErrorCase{"empty target", false, "target: {x: 0.2, z: 0.1}\n", "target: {}\n", 5, 9, "target",
                  "no bound given"},
        ErrorCase{"unknown target metric", false, "target: {x: 0.2, z: 0.1}\n", "target: {metric: cep90, max: 2}\n", 5,
                  18, "target.metric", "expected 2drms, cep50, cep95, max_error or final_error, found 'cep90'"},
        ErrorCase{"metric without max", false, "target: {x: 0.2, z: 0.1}\n", "target: {metric: cep95}\n", 5, 9,
                  "target.max", "needs both metric"},
        ErrorCase{"unknown kind in required", false, "required: [depth, imu]", "required: [depth, sonar]", 7, 19,
                  "required[1]", "expected a sensor kind (imu, dvl, usbl, depth, surface_fix), found 'sonar'"},
        ErrorCase{"required kind without device", false, "required: [depth, imu]", "required: [usbl]", 7, 12,
                  "required[0]", "no usbl option besides none"},
        ErrorCase{"bad period method", false, "", "period_search: {bounds: [10, 80], method: golden}\n", 12, 43,
                  "period_search.method", "expected bisection, grid, nlopt:LN_COBYLA or nlopt:GN_ISRES"},
        ErrorCase{"target in period search", false, "", "period_search: {target_horizontal_mse: 1}\n", 12, 40,
                  "period_search.target_horizontal_mse", "the selection's target"},
        ErrorCase{"negative budget", false, "budget: 1000", "budget: -1", 6, 9, "budget", "expected a number > 0"},
        ErrorCase{"bad search option", false, "", "search: {prune: maybe}\n", 12, 17, "search.prune",
                  "expected true or false"},
        ErrorCase{"shared study field", false, "validation_seeds: [3]", "validation_seeds: [2]", 11, 19,
                  "validation_seeds", "also a training seed"}),
    [](const ::testing::TestParamInfo<ErrorCase>& info) {
      std::string name = info.param.label;
      for (char& ch : name)
        if (ch == ' ') ch = '_';
      return name;
    });

}  // namespace
}  // namespace navtune::config
