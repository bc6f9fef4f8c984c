// The selection report: CSV of every suite, the Pareto plot, and the Markdown report's structure,
// on a hand-built result whose numbers and statuses are known.
#include "navtune/report/selection_report.hpp"

#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cstdlib>
#include <sstream>

namespace navtune::report {
namespace {

namespace fs = std::filesystem;
using selection::Catalog;
using selection::SelectionResult;
using selection::SelectionSpec;
using selection::SensorKind;
using selection::SensorOption;
using selection::Suite;
using selection::SuiteOutcome;
using selection::SuiteStatus;
using testing::TempDir;

SensorOption option(SensorKind kind, const std::string& id, double price, bool verified, int grade,
                    const std::string& label) {
  SensorOption o;
  o.kind = kind;
  o.id = id;
  o.none = id == "none";
  o.grade = grade;
  o.label = o.none ? "" : label;
  o.price = {price, verified ? "https://example.org/" + id : "estimate", verified};
  o.accuracy_source = verified ? "datasheet" : "estimate";
  o.accuracy_verified = verified;
  if (kind == SensorKind::SurfaceFix) o.surface_method = selection::SurfaceFixMethod::VehicleGps;
  return o;
}

// The study: a small catalog (the options live in spec.catalog, which the suites point into).
SelectionSpec make_spec() {
  SelectionSpec spec;
  spec.name = "unit-selection";
  spec.file = "configs/selection/unit.yaml";
  spec.scenario.name = "unit-rectangle";
  spec.scenario.mission.waypoints = {{0, 0}, {30, 0}, {30, 20}, {0, 20}, {0, 2}};
  spec.catalog.file = "configs/selection/../sensors/unit_catalog.yaml";  // shown normalised
  spec.catalog.currency = "USD";
  spec.catalog.operations = {500.0, 100.0, "estimate"};
  spec.catalog.options = {
      option(SensorKind::Imu, "mems", 100, true, 1, "paper MEMS"),
      option(SensorKind::Imu, "fog", 20000, false, 3, "tactical FOG"),
      option(SensorKind::Dvl, "none", 0, true, 0, ""),
      option(SensorKind::Dvl, "a50", 5000, true, 2, "Water Linked DVL A50 class"),
      option(SensorKind::Usbl, "none", 0, true, 0, ""),
      option(SensorKind::Usbl, "nano_usbl", 1000, false, 1, "low-cost USBL | nano"),
      option(SensorKind::Usbl, "seatrac", 3000, true, 2, "Blueprint SeaTrac X150"),
      option(SensorKind::Depth, "bar30", 70, true, 1, "Bar30"),
      option(SensorKind::SurfaceFix, "none", 0, true, 0, ""),
      option(SensorKind::SurfaceFix, "gps", 500, false, 1, "vehicle GPS"),
  };
  spec.target.horizontal_mse = 1.0;
  spec.budget = 25000.0;
  spec.required = {SensorKind::Imu, SensorKind::Depth};
  tuning::FreeGroup q;
  q.names = {"x", "y", "vx", "vy"};
  spec.free = {q};
  spec.optimizer.optimizer = "ipopt";
  spec.training_seeds = {1, 2, 3, 4};
  spec.validation_seeds = {101, 102, 103, 104, 105};
  spec.period.mode = tuning::PeriodSearch::Mode::LongestFeasible;
  spec.period.lower = 10;
  spec.period.upper = 300;
  return spec;
}

Suite make_suite(const Catalog& catalog, const std::array<std::string, selection::kKindCount>& ids) {
  Suite s;
  for (std::size_t k = 0; k < selection::kKindCount; ++k) {
    for (const auto& o : catalog.options)
      if (static_cast<std::size_t>(o.kind) == k && o.id == ids[k]) s.options[k] = &o;
    if (!s.options[k]) throw std::logic_error("no option " + ids[k]);
    s.id += (k ? "." : "") + std::string(selection::kKindNames[k]) + "-" + ids[k];
    s.hardware_cost += s.options[k]->price.amount;
  }
  return s;
}

SuiteOutcome tuned(const Suite& s, bool feasible, double period, double ops, double mx, double cx, double my, double cy,
                   double hci) {
  SuiteOutcome o;
  o.suite = s;
  o.status = feasible ? SuiteStatus::Feasible : SuiteStatus::Infeasible;
  o.cost_lower_bound = s.hardware_cost + ops * 0.5;
  o.period = period;
  o.operations_cost = ops;
  o.total_cost = s.hardware_cost + ops;
  o.mse[0] = {mx, cx, cx, 5};
  o.mse[1] = {my, cy, cy, 5};
  o.mse[2] = {0.02, 0.001, 0.001, 5};
  o.horizontal = {mx + my, hci, hci, 5};
  o.horizontal_upper = o.horizontal.mean + o.horizontal.half_width;
  o.optimizer_status = "Solve_Succeeded";
  o.converged = true;
  o.criterion = "Ipopt's optimality (scaled KKT error below 1e-06)";
  o.largest_elasticity = 2.5e-4;
  o.candidates = period > 0 ? 4 : 1;
  o.evaluations = period > 0 ? 120 : 30;
  o.directory = "suites/" + s.id;
  return o;
}

SuiteOutcome untuned(const Suite& s, SuiteStatus status, double lower_bound, const std::string& from = "") {
  SuiteOutcome o;
  o.suite = s;
  o.status = status;
  o.cost_lower_bound = lower_bound;
  o.inferred_from = from;
  return o;
}

// Seven suites in ascending cost lower bound:
//   0 mems                 tuned, infeasible  170      h = 50
//   1 mems+gps             tuned, infeasible  1070     h = 1.5 +- 0.4 (period 60)
//   2 mems+nano_usbl       inferred infeasible from 3
//   3 mems+seatrac         tuned, infeasible  3170     h = 3 +- 0.5 (dominated by 1)
//   4 mems+a50             tuned, feasible    5170     h = 0.3 +- 0.2, chosen
//   5 mems+a50+seatrac     pruned
//   6 fog+a50+seatrac+gps  over budget
// Pareto front: 0, 1, 4.
struct Fixture {
  SelectionSpec spec = make_spec();
  SelectionResult result;
  std::vector<std::string> ids;

  Fixture() {
    const Catalog& c = spec.catalog;
    const Suite s0 = make_suite(c, {"mems", "none", "none", "bar30", "none"});
    const Suite s1 = make_suite(c, {"mems", "none", "none", "bar30", "gps"});
    const Suite s2 = make_suite(c, {"mems", "none", "nano_usbl", "bar30", "none"});
    const Suite s3 = make_suite(c, {"mems", "none", "seatrac", "bar30", "none"});
    const Suite s4 = make_suite(c, {"mems", "a50", "none", "bar30", "none"});
    const Suite s5 = make_suite(c, {"mems", "a50", "seatrac", "bar30", "none"});
    const Suite s6 = make_suite(c, {"fog", "a50", "seatrac", "bar30", "gps"});
    result.name = spec.name;
    result.input_hash = "0123456789abcdef";
    result.currency = "USD";
    result.suites = {tuned(s0, false, 0, 0, 30, 4, 20, 3, 10), tuned(s1, false, 60, 400, 0.9, 0.3, 0.6, 0.2, 0.4),
                     untuned(s2, SuiteStatus::InferredInfeasible, s2.hardware_cost, s3.id),
                     tuned(s3, false, 0, 0, 1.75, 0.3, 1.25, 0.2, 0.5),
                     // 0.1 + 0.2 is 0.30000000000000004: only a shortest round-trip form keeps it.
                     tuned(s4, true, 0, 0, 0.1 + 0.2, 0.05, 0.1, 0.04, 0.2),
                     untuned(s5, SuiteStatus::Pruned, s5.hardware_cost),
                     untuned(s6, SuiteStatus::OverBudget, s6.hardware_cost + 200)};
    result.chosen = 4;
    result.pareto = {0, 1, 4};
    result.tuned = 4;
    result.converged = 4;
    result.pruned = 1;
    result.inferred = 1;
    result.over_budget = 1;
    result.tuned_from_log = 2;
    for (const auto& o : result.suites) ids.push_back(o.suite.id);
  }

  // Nothing meets the target: the former answer misses it too.
  void make_infeasible() {
    SuiteOutcome& o = result.suites[4];
    o.status = SuiteStatus::Infeasible;
    o.mse[0].mean = 0.7;
    o.mse[1].mean = 0.5;
    o.horizontal.mean = 1.2;
    o.horizontal_upper = 1.4;
    result.suites[5] = tuned(result.suites[5].suite, false, 0, 0, 1.0, 0.2, 0.9, 0.2, 0.3);  // was pruned
    result.chosen = -1;
    result.pareto = {0, 1, 4};
    result.tuned = 5;
    result.converged = 5;
    result.pruned = 0;
  }
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The text of a "## title" section, up to the next "## ".
std::string section(const std::string& md, const std::string& title) {
  const std::string head = "\n## " + title + "\n";
  const auto start = md.find(head);
  if (start == std::string::npos) return "";
  const auto end = md.find("\n## ", start + head.size());
  return md.substr(start + head.size(), end == std::string::npos ? std::string::npos : end - start - head.size());
}

// Rows of the table of every suite: lines starting with "| <n> |".
std::vector<std::string> suite_rows(const std::string& md) {
  std::vector<std::string> rows;
  for (const auto& line : lines_of(section(md, "Every suite")))
    if (line.size() > 2 && line[0] == '|' && line[2] >= '0' && line[2] <= '9') rows.push_back(line);
  return rows;
}

double parse(const std::string& text) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  EXPECT_TRUE(r.ec == std::errc() && r.ptr == text.data() + text.size()) << "not a number: '" << text << "'";
  return v;
}

const std::vector<std::string> kHeader = {"id",
                                          "imu",
                                          "dvl",
                                          "usbl",
                                          "depth",
                                          "surface_fix",
                                          "hardware_cost",
                                          "operations_cost",
                                          "total_cost",
                                          "cost_lower_bound",
                                          "period",
                                          "mse_x",
                                          "ci95_x",
                                          "mse_y",
                                          "ci95_y",
                                          "mse_z",
                                          "ci95_z",
                                          "horizontal_mse",
                                          "ci95_horizontal",
                                          "horizontal_upper95",
                                          "status",
                                          "meets_target",
                                          "pareto",
                                          "chosen",
                                          "optimizer_status",
                                          "converged",
                                          "unconverged",
                                          "largest_elasticity",
                                          "criterion",
                                          "candidates",
                                          "evaluations",
                                          "directory"};

std::size_t column(const std::string& name) {
  const auto it = std::find(kHeader.begin(), kHeader.end(), name);
  EXPECT_NE(it, kHeader.end()) << name;
  return static_cast<std::size_t>(it - kHeader.begin());
}

// Set NAVTUNE_KEEP_PLOTS=DIR to keep the plots of these tests for viewing.
void keep(const fs::path& dir, std::initializer_list<const char*> files) {
  if (const char* to = std::getenv("NAVTUNE_KEEP_PLOTS"))
    for (const char* file : files) fs::copy_file(dir / file, fs::path(to) / file, fs::copy_options::overwrite_existing);
}

TEST(SelectionCsv, HeaderAndOneRowPerSuiteWithFlags) {
  const Fixture f;
  const auto lines = lines_of(selection_csv(f.spec, f.result));
  ASSERT_EQ(lines.size(), 1 + f.result.suites.size());
  EXPECT_EQ(split(lines[0], ','), kHeader);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    rows.push_back(split(lines[i], ','));
    ASSERT_EQ(rows.back().size(), kHeader.size()) << lines[i];
    EXPECT_EQ(rows.back()[0], f.ids[i - 1]);
  }
  const char* status[] = {"infeasible", "infeasible", "inferred-infeasible", "infeasible",
                          "feasible",   "pruned",     "over-budget"};
  const char* meets[] = {"no", "no", "", "no", "yes", "", ""};
  const char* pareto[] = {"yes", "yes", "no", "no", "yes", "no", "no"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][column("status")], selection::status_name(f.result.suites[i].status)) << i;
    EXPECT_EQ(rows[i][column("status")], status[i]) << i;
    EXPECT_EQ(rows[i][column("meets_target")], meets[i]) << i;
    EXPECT_EQ(rows[i][column("pareto")], pareto[i]) << i;
    EXPECT_EQ(rows[i][column("chosen")], i == 4 ? "yes" : "no") << i;
  }
  // The options of each kind.
  EXPECT_EQ(rows[6][column("imu")], "fog");
  EXPECT_EQ(rows[6][column("surface_fix")], "gps");
  EXPECT_EQ(rows[2][column("usbl")], "nano_usbl");
  // Not evaluated: empty numeric cells, but the hardware cost and the lower bound are known.
  for (std::size_t r : {2u, 5u, 6u}) {
    for (const char* c : {"operations_cost", "total_cost", "period", "mse_x", "ci95_x", "mse_y", "mse_z",
                          "horizontal_mse", "horizontal_upper95", "optimizer_status", "converged", "unconverged",
                          "largest_elasticity", "criterion", "candidates", "evaluations", "directory"})
      EXPECT_EQ(rows[r][column(c)], "") << r << " " << c;
    EXPECT_EQ(parse(rows[r][column("hardware_cost")]), f.result.suites[r].suite.hardware_cost);
    EXPECT_EQ(parse(rows[r][column("cost_lower_bound")]), f.result.suites[r].cost_lower_bound);
  }
  // A suite without a surface fix has no period; one with a surface fix has its period.
  EXPECT_EQ(rows[0][column("period")], "");
  EXPECT_EQ(parse(rows[1][column("period")]), 60.0);
  // Numbers round-trip bit-exactly.
  const SuiteOutcome& c = f.result.suites[4];
  EXPECT_EQ(rows[4][column("mse_x")], "0.30000000000000004");
  EXPECT_EQ(parse(rows[4][column("mse_x")]), c.mse[0].mean);
  EXPECT_EQ(parse(rows[4][column("horizontal_mse")]), c.horizontal.mean);
  EXPECT_EQ(parse(rows[4][column("horizontal_upper95")]), c.horizontal_upper);
  EXPECT_EQ(parse(rows[1][column("total_cost")]), f.result.suites[1].total_cost);
  EXPECT_EQ(parse(rows[1][column("operations_cost")]), 400.0);
  EXPECT_EQ(rows[4][column("optimizer_status")], "Solve_Succeeded");
  EXPECT_EQ(rows[4][column("converged")], "yes");
  EXPECT_EQ(rows[4][column("unconverged")], "0");
  EXPECT_EQ(parse(rows[4][column("largest_elasticity")]), 2.5e-4);
  EXPECT_EQ(rows[4][column("criterion")], "Ipopt's optimality (scaled KKT error below 1e-06)");
  EXPECT_EQ(rows[1][column("candidates")], "4");
  EXPECT_EQ(rows[1][column("evaluations")], "120");
  EXPECT_EQ(rows[4][column("directory")], "suites/" + f.ids[4]);
}

TEST(SelectionCsv, QuotesFieldsWithCommas) {
  Fixture f;
  f.result.suites[4].optimizer_status = "stopped, limit \"max_iter\"";
  const auto lines = lines_of(selection_csv(f.spec, f.result));
  EXPECT_NE(lines[5].find(",\"stopped, limit \"\"max_iter\"\"\","), std::string::npos) << lines[5];
}

TEST(SelectionReport, SectionsAnswerAndTables) {
  const Fixture f;
  const TempDir dir("selection-report");
  const std::string md = selection_report(f.spec, f.result, dir.path());
  std::cout << md.substr(0, md.find("\n## Pareto front")) << "\n[...]\n";

  EXPECT_EQ(md.rfind("# Sensor-suite selection: unit-selection\n", 0), 0u);
  for (const char* s : {"What was searched", "The answer", "Cost versus accuracy", "Pareto front", "Every suite",
                        "Counts", "Catalog", "Files"})
    EXPECT_FALSE(section(md, s).empty()) << s;

  const std::string searched = section(md, "What was searched");
  for (const char* s : {"`unit-rectangle`", "5 waypoints", "`configs/sensors/unit_catalog.yaml`",
                        "horizontal MSE (mse_x + mse_y) ≤ 1 m²", "upper bound of the 95 % confidence interval",
                        "5 held-out validation seeds", "25,000 USD", "imu, depth", "`ipopt`", "4 training seeds (1-4)",
                        "5 validation seeds (101-105)", "[10, 300] s", "Q diagonal (x, y, vx, vy)"})
    EXPECT_NE(searched.find(s), std::string::npos) << s;

  // The answer names the chosen suite, splits its cost, and says what the cheaper ones missed by.
  const std::string answer = section(md, "The answer");
  EXPECT_NE(answer.find("**mems+a50** (`" + f.ids[4] +
                        "`) is the cheapest suite that meets the target: 5,170 USD in "
                        "total, 5,170 USD of hardware and 0 USD of operations"),
            std::string::npos)
      << answer;
  EXPECT_NE(answer.find("| dvl | a50 | Water Linked DVL A50 class | 5,000 | verified: https://example.org/a50 |"),
            std::string::npos);
  EXPECT_NE(answer.find("| horizontal (mse_x + mse_y) | 0.4 ± 0.2 | 0.6 | ≤ 1 |"), std::string::npos);
  EXPECT_NE(
      answer.find(
          "4 suites cost less (3 tuned and missing the target, 1 inferred infeasible); the 1 pruned suite costs more"),
      std::string::npos);
  // The next cheaper ones, nearest first: mems+seatrac, then the inferred one, then mems+gps.
  const auto seatrac = answer.find("| mems+seatrac | 3,170 | horizontal 3.5 m² > 1 m² (3.5×) |");
  const auto nano = answer.find("| mems+nano_usbl | ≥ 1,170 | inferred infeasible, not tuned |");
  const auto gps = answer.find("| mems+gps | 1,070 | horizontal 1.9 m² > 1 m² (1.9×) |");
  ASSERT_NE(seatrac, std::string::npos) << answer;
  ASSERT_NE(nano, std::string::npos) << answer;
  ASSERT_NE(gps, std::string::npos) << answer;
  EXPECT_LT(seatrac, nano);
  EXPECT_LT(nano, gps);
  EXPECT_EQ(answer.find("No suite meets"), std::string::npos);

  // The plot is embedded and linked, with the target line.
  const std::string plot = section(md, "Cost versus accuracy");
  EXPECT_NE(plot.find("![Total cost versus horizontal MSE of every tuned suite](pareto.png)"), std::string::npos);
  EXPECT_NE(plot.find("[SVG](pareto.svg)"), std::string::npos);
  EXPECT_NE(plot.find("The dashed line is the horizontal target."), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "pareto.png"));
  EXPECT_TRUE(fs::exists(dir / "pareto.svg"));

  // The front: three rows, in ascending cost, the chosen one marked.
  std::vector<std::string> front;
  for (const auto& line : lines_of(section(md, "Pareto front")))
    if (line.size() > 2 && line[0] == '|' && line[2] >= '1' && line[2] <= '9') front.push_back(line);
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0].rfind("| 1 | mems | ", 0), 0u);
  EXPECT_EQ(front[1].rfind("| 2 | mems+gps | 670 | 400 | 1,070 | 1.5 ± 0.4 | 1.9 | 60 | no |", 0), 0u) << front[1];
  EXPECT_EQ(front[2].rfind("| 3 | **mems+a50** (chosen) | ", 0), 0u);

  // Every suite: one row each, in the result's order, with its status.
  const auto rows = suite_rows(md);
  ASSERT_EQ(rows.size(), f.result.suites.size());
  const char* names[] = {"mems",     "mems+gps",         "mems+nano_usbl",     "mems+seatrac",
                         "mems+a50", "mems+a50+seatrac", "fog+a50+seatrac+gps"};
  for (std::size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(rows[i].rfind("| " + std::to_string(i + 1) + " | " + names[i] + " | ", 0), 0u) << rows[i];
  EXPECT_NE(rows[0].find("| mems | none | none | bar30 | none | 170 |"), std::string::npos) << rows[0];
  EXPECT_NE(rows[2].find("inferred infeasible (every option at or below those of mems+seatrac"), std::string::npos)
      << rows[2];
  EXPECT_NE(rows[2].find("| no (inferred) |"), std::string::npos);
  EXPECT_NE(rows[4].find("tuned, **chosen**"), std::string::npos) << rows[4];
  EXPECT_NE(rows[4].find("| yes |"), std::string::npos);
  EXPECT_NE(rows[5].find("pruned: costs at least 8,170 USD, more than the chosen suite's 5,170"), std::string::npos)
      << rows[5];
  EXPECT_NE(rows[5].find("| ≥ 8,170 |"), std::string::npos) << rows[5];
  EXPECT_NE(rows[6].find("over budget: costs at least 28,770 USD > 25,000"), std::string::npos) << rows[6];
  for (std::size_t i : {0u, 1u, 3u})
    EXPECT_NE(rows[i].find("| no | tuned, infeasible (its tuning converged) |"), std::string::npos) << rows[i];

  // Counts.
  EXPECT_NE(section(md, "Counts").find("| 7 | 4 | 2 | 4 | 0 | 1 | 1 | 1 | 7 | 210 |"), std::string::npos)
      << section(md, "Counts");

  // The catalog, with its estimates flagged and the '|' of a label escaped.
  const std::string catalog = section(md, "Catalog");
  EXPECT_NE(catalog.find("| imu | fog | tactical FOG | 20,000 | **estimate** | estimate |"), std::string::npos);
  EXPECT_NE(catalog.find("| usbl | nano_usbl | low-cost USBL \\| nano |"), std::string::npos);
  EXPECT_NE(catalog.find("Prices marked estimate were not read in a public source: check them"), std::string::npos);
  int catalog_rows = 0;
  for (const auto& line : lines_of(catalog))
    if (line.rfind("| imu |", 0) == 0 || line.rfind("| dvl |", 0) == 0 || line.rfind("| usbl |", 0) == 0 ||
        line.rfind("| depth |", 0) == 0 || line.rfind("| surface_fix |", 0) == 0)
      ++catalog_rows;
  EXPECT_EQ(catalog_rows, static_cast<int>(f.spec.catalog.options.size()));

  // Files: the CSV, and the three files of every tuned suite (and of no other).
  const std::string files = section(md, "Files");
  EXPECT_NE(files.find("[suites.csv](suites.csv)"), std::string::npos);
  for (std::size_t i = 0; i < f.ids.size(); ++i) {
    const bool tuned = i == 0 || i == 1 || i == 3 || i == 4;
    for (const char* file : {"tuned.yaml", "ekf.yaml", "report.md"})
      EXPECT_EQ(files.find("(suites/" + f.ids[i] + "/" + file + ")") != std::string::npos, tuned) << i << " " << file;
  }

  // No machine paths.
  EXPECT_EQ(md.find(dir.path().string()), std::string::npos);
  EXPECT_EQ(md.find(fs::temp_directory_path().string()), std::string::npos);
}

TEST(SelectionReport, IdenticalAcrossRuns) {
  const Fixture f;
  const TempDir a("selection-a"), b("selection-b");
  EXPECT_EQ(selection_report(f.spec, f.result, a.path()), selection_report(f.spec, f.result, b.path()));
}

// mems+seatrac (cheaper than the answer) missed the target with a tuning that stopped at a limit,
// and the chosen suite's own tuning did not converge at its one period either.
TEST(SelectionReport, TuningLimitedSuitesAreShownAsSuchAndTheAnswerIsTheCheapestFound) {
  Fixture f;
  for (const int i : {3, 4}) {
    SuiteOutcome& o = f.result.suites[static_cast<std::size_t>(i)];
    o.converged = false;
    o.unconverged = 1;
    o.criterion.clear();
    o.largest_elasticity = 0.31;
    o.optimizer_status = "Ipopt: Maximum_Iterations_Exceeded";
  }
  f.result.suites[3].status = SuiteStatus::TuningLimited;
  f.result.converged = 2;
  f.result.tuning_limited = 1;
  const TempDir dir("selection-limited");
  const std::string md = selection_report(f.spec, f.result, dir.path());
  const std::string answer = section(md, "The answer");
  EXPECT_NE(answer.find("is the cheapest suite found to meet the target"), std::string::npos) << answer;
  EXPECT_NE(answer.find("3 tuned and missing the target, 1 of them tuning-limited, 1 inferred infeasible"),
            std::string::npos)
      << answer;
  EXPECT_NE(answer.find("**One cheaper suite is tuning-limited**"), std::string::npos) << answer;
  EXPECT_NE(answer.find("| mems+seatrac | 3,170 | horizontal 3.5 m² > 1 m² (3.5×), tuning-limited |"),
            std::string::npos)
      << answer;
  // The chosen suite's tuning: not converged, why, and the elasticity left.
  EXPECT_NE(answer.find("Optimiser: Ipopt: Maximum_Iterations_Exceeded;"), std::string::npos) << answer;
  EXPECT_NE(answer.find("Its tuning **did not converge** (no first-order criterion held at the tuned point; the run's "
                        "end is the optimiser's status above); largest remaining elasticity |d log J / d log θ| of a "
                        "parameter free to move: 0.31. It met the target on the held-out seeds all the same"),
            std::string::npos)
      << answer;
  const auto rows = suite_rows(md);
  ASSERT_EQ(rows.size(), f.result.suites.size());
  EXPECT_NE(rows[3].find("| no (tuning-limited) | tuned, **tuning-limited**: its tuning did not converge (largest "
                         "elasticity 0.31), so it may still meet the target |"),
            std::string::npos)
      << rows[3];
  EXPECT_NE(rows[4].find("tuned, **chosen**; its tuning did not converge"), std::string::npos) << rows[4];
  EXPECT_NE(section(md, "Every suite").find("**Tuning-limited**: the suite missed the target, but"), std::string::npos);
  EXPECT_NE(section(md, "Counts").find("| 7 | 4 | 2 | 2 | 1 | 1 | 1 | 1 | 7 | 210 |"), std::string::npos)
      << section(md, "Counts");
  EXPECT_NE(section(md, "Cost versus accuracy").find("orange triangles miss it with a tuning that did not converge"),
            std::string::npos);
  EXPECT_NE(testing::read_file(dir / "pareto.svg").find("tuned, misses it, tuning-limited"), std::string::npos);
  const auto lines = lines_of(selection_csv(f.spec, f.result));
  const auto row = split(lines[4], ',');
  EXPECT_EQ(row[column("status")], "tuning-limited");
  EXPECT_EQ(row[column("meets_target")], "no");
  EXPECT_EQ(row[column("converged")], "no");
  EXPECT_EQ(row[column("unconverged")], "1");
  EXPECT_EQ(row[column("criterion")], "");
  // A converged chosen suite names its criterion instead.
  f.result.suites[4].converged = true;
  f.result.suites[4].criterion = "navtune's first-order test";
  EXPECT_NE(section(selection_report(f.spec, f.result, dir.path()), "The answer")
                .find("Its tuning **converged**, by navtune's first-order test; largest remaining elasticity"),
            std::string::npos);
}

TEST(SelectionReport, NoFeasibleSuite) {
  Fixture f;
  f.make_infeasible();
  const TempDir dir("selection-none");
  const std::string md = selection_report(f.spec, f.result, dir.path());
  const std::string answer = section(md, "The answer");
  EXPECT_NE(answer.find("**No suite meets the target.**"), std::string::npos) << answer;
  EXPECT_NE(answer.find("Of 7 suites, 5 were tuned and all miss it, 1 was inferred infeasible"), std::string::npos);
  EXPECT_NE(answer.find("1 suite is over the budget and was not evaluated"), std::string::npos) << answer;
  EXPECT_EQ(answer.find("is the cheapest suite"), std::string::npos);
  // The most accurate first (by the upper bound against the target), at most five.
  ASSERT_NE(answer.find("The most accurate tuned suites"), std::string::npos);
  const auto a50 = answer.find("| mems+a50 | 5,170 |"), a50_seatrac = answer.find("| mems+a50+seatrac | 8,170 |"),
             gps = answer.find("| mems+gps | 1,070 |"), seatrac = answer.find("| mems+seatrac |"),
             mems = answer.find("| mems | 170 |");
  ASSERT_NE(a50, std::string::npos) << answer;
  ASSERT_NE(a50_seatrac, std::string::npos);
  ASSERT_NE(gps, std::string::npos);
  ASSERT_NE(seatrac, std::string::npos);
  ASSERT_NE(mems, std::string::npos);
  // Upper bounds 1.4, 1.9, 2.2, 3.5 and 60 m².
  EXPECT_LT(a50, gps);
  EXPECT_LT(gps, a50_seatrac);
  EXPECT_LT(a50_seatrac, seatrac);
  EXPECT_LT(seatrac, mems);
  EXPECT_NE(answer.find("horizontal 1.4 m² > 1 m² (1.4×)"), std::string::npos);
  EXPECT_EQ(md.find("(chosen)"), std::string::npos);
  EXPECT_EQ(md.find("**chosen**"), std::string::npos);
  EXPECT_EQ(suite_rows(md).size(), f.result.suites.size());
  EXPECT_TRUE(fs::exists(dir / "pareto.png"));
  const auto lines = lines_of(selection_csv(f.spec, f.result));
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto row = split(lines[i], ',');
    EXPECT_EQ(row[column("chosen")], "no");
    EXPECT_NE(row[column("meets_target")], "yes");
  }
}

TEST(SelectionReport, PerAxisTargetDrawsNoLineAndSaysSo) {
  Fixture f;
  f.spec.target.horizontal_mse.reset();
  f.spec.target.x_mse = 0.5;
  f.spec.target.y_mse = 0.5;
  const TempDir dir("selection-axis");
  const std::string md = selection_report(f.spec, f.result, dir.path());
  EXPECT_NE(section(md, "What was searched").find("mse_x ≤ 0.5 m² and mse_y ≤ 0.5 m²"), std::string::npos);
  EXPECT_NE(section(md, "Cost versus accuracy").find("no target line is drawn"), std::string::npos);
  // What the cheaper suites missed by is per axis now: mems+seatrac's x bound is 2.05.
  EXPECT_NE(section(md, "The answer").find("x 2.05 m² > 0.5 m² (4.1×); y 1.45 m² > 0.5 m² (2.9×)"), std::string::npos)
      << section(md, "The answer");
  const std::string svg = testing::read_file(dir / "pareto.svg");
  EXPECT_EQ(svg.find("target: upper"), std::string::npos);
}

TEST(ParetoPlot, WritesSvgAndPngWithFrontLabelsOnly) {
  const Fixture f;
  const TempDir dir("selection-plot");
  write_pareto_plot(f.spec, f.result, dir / "front");
  const std::string svg = testing::read_file(dir / "front.svg"), png = testing::read_file(dir / "front.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  ASSERT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("mems+gps"), std::string::npos);          // a front point's label
  EXPECT_NE(svg.find("chosen: mems+a50"), std::string::npos);  // the chosen one in the key
  EXPECT_EQ(svg.find("mems+seatrac"), std::string::npos);      // dominated: no label
  EXPECT_EQ(svg.find("mems+nano"), std::string::npos);         // not tuned: not drawn
  EXPECT_NE(svg.find("target: upper 95 % bound"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "front.svg.partial"));
  keep(dir.path(), {"front.png"});
}

TEST(ParetoPlot, ManySuitesAndNoTunedSuite) {
  // 81 tuned suites (3 IMUs x 3 DVLs x 3 USBLs x 3 surface fixes) with a long front, and a result
  // with nothing tuned: both draw.
  Fixture f;
  f.result.suites.clear();  // they point into the catalog, which grows now
  f.result.pareto.clear();
  auto& options = f.spec.catalog.options;
  options.push_back(option(SensorKind::Imu, "mems_plus", 1500, true, 2, "better MEMS"));
  options.push_back(option(SensorKind::Dvl, "pathfinder", 18000, true, 3, "high-end DVL"));
  options.push_back(option(SensorKind::SurfaceFix, "drone", 9000, false, 2, "drone camera"));
  const char* imus[] = {"mems", "mems_plus", "fog"};
  const char* dvls[] = {"none", "a50", "pathfinder"};
  const char* usbls[] = {"none", "nano_usbl", "seatrac"};
  const char* fixes[] = {"none", "gps", "drone"};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) {
          const Suite s = make_suite(f.spec.catalog, {imus[a], dvls[b], usbls[c], "bar30", fixes[d]});
          const double quality = 1.0 + 1.5 * a + 4.0 * b + 1.2 * c + 2.0 * d + 0.3 * ((a * 7 + b * 5 + c * 3 + d) % 4);
          const double h = 60.0 / (quality * quality);
          const double ops = d == 1 ? 800.0 : d == 2 ? 2500.0 : 0.0;
          f.result.suites.push_back(tuned(s, h * 1.2 <= 1.0,
                                          d == 1   ? 90.0
                                          : d == 2 ? 30.0
                                                   : 0.0,
                                          ops, h / 2, 0.1 * h, h / 2, 0.1 * h, 0.2 * h));
        }
  std::vector<std::array<double, 2>> points;
  for (const auto& o : f.result.suites) points.push_back({o.total_cost, o.horizontal.mean});
  f.result.pareto = selection::pareto_front(points);
  ASSERT_GT(f.result.pareto.size(), 5u);
  f.result.chosen = -1;
  for (int i : f.result.pareto)
    if (f.result.suites[static_cast<std::size_t>(i)].status == SuiteStatus::Feasible) {
      f.result.chosen = i;
      break;
    }
  ASSERT_GE(f.result.chosen, 0);
  const TempDir dir("selection-many");
  write_pareto_plot(f.spec, f.result, dir / "many");
  EXPECT_TRUE(fs::exists(dir / "many.png"));
  const std::string svg = testing::read_file(dir / "many.svg");
  // Labels only on the front: the chosen suite's name appears (label and key), a dominated one not.
  EXPECT_NE(svg.find(suite_short_name(f.result, f.result.suites[static_cast<std::size_t>(f.result.chosen)].suite)),
            std::string::npos);

  SelectionResult empty;
  empty.name = "nothing";
  write_pareto_plot(f.spec, empty, dir / "empty");
  EXPECT_TRUE(fs::exists(dir / "empty.png"));
  EXPECT_TRUE(fs::exists(dir / "empty.svg"));
  keep(dir.path(), {"many.png", "many.svg", "empty.png"});
}

}  // namespace
}  // namespace navtune::report
