#include "navtune/selection/search.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/log/csv_reader.hpp"
#include "navtune/log/table_file.hpp"
#include "navtune/parallel/bytes.hpp"
#include "navtune/parallel/cluster.hpp"
#include "navtune/sim/trajectory.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <future>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

namespace navtune::selection {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

// What the monotonicity shortcut may infer from: a suite shown not to meet the target by converged
// tunings, or one inferred from such a suite. A tuning-limited suite proves nothing.
bool proves_infeasible(SuiteStatus s) { return s == SuiteStatus::Infeasible || s == SuiteStatus::InferredInfeasible; }

// `a` is graded at or below `b` in every kind (b's options are all at least as good).
bool graded_at_or_below(const Suite& a, const Suite& b) {
  for (std::size_t k = 0; k < kKindCount; ++k)
    if (a.options[k]->grade > b.options[k]->grade) return false;
  return true;
}

// ---- The outcome log: one line per tuned suite, so an interrupted search loses nothing. ----

const char* kOutcomeColumns =
    "id,status,period,operations_cost,total_cost,mse_x,ci_x,sd_x,n_x,mse_y,ci_y,sd_y,n_y,mse_z,ci_z,sd_z,n_z,"
    "horizontal,ci_horizontal,sd_horizontal,n_horizontal,horizontal_upper,candidates,evaluations,converged,unconverged,"
    "largest_elasticity";
// Recorded only when the target bounds one of them, so that MSE-only selections keep their files.
const char* kAccuracyColumns = ",drms2,cep50,cep95,max_error,final_error";

std::string outcome_header(bool accuracy) {
  return std::string(kOutcomeColumns) + (accuracy ? kAccuracyColumns : "") + ",criterion,optimizer_status";
}

// A free-text field, quoted (it may contain commas); a quote or line break in it is replaced.
std::string quoted(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '"', '\'');
  return '"' + text + '"';
}

void append_ci(std::string& line, const eval::MeanCi& c) {
  for (double v : {c.mean, c.half_width, c.stddev}) {
    line += ',';
    append_shortest(line, v);
  }
  line += ',' + std::to_string(c.n);
}

std::string outcome_line(const SuiteOutcome& o, bool accuracy) {
  std::string line = o.suite.id + "," + status_name(o.status);
  for (double v : {o.period, o.operations_cost, o.total_cost}) {
    line += ',';
    append_shortest(line, v);
  }
  for (const auto& c : o.mse) append_ci(line, c);
  append_ci(line, o.horizontal);
  line += ',';
  append_shortest(line, o.horizontal_upper);
  line += "," + std::to_string(o.candidates) + "," + std::to_string(o.evaluations) + "," + (o.converged ? "1" : "0") +
          "," + std::to_string(o.unconverged) + ",";
  append_shortest(line, o.largest_elasticity);
  line += ',';
  if (accuracy)
    for (double v : {o.accuracy.drms2, o.accuracy.cep50, o.accuracy.cep95, o.accuracy.max, o.accuracy.final}) {
      append_shortest(line, v);
      line += ',';
    }
  // The status last: a cut line lacks its closing quote.
  return line + quoted(o.criterion) + "," + quoted(o.optimizer_status);
}

SuiteStatus recorded_status(const log::CsvFile& csv, const log::CsvRecord& rec) {
  for (SuiteStatus s :
       {SuiteStatus::Feasible, SuiteStatus::Infeasible, SuiteStatus::TuningLimited, SuiteStatus::OverBudget})
    if (rec.fields[1] == status_name(s)) return s;
  csv.fail(rec, "column 'status': expected feasible, infeasible, tuning-limited or over-budget, found '" +
                    rec.fields[1] + "'");
}

// The log must have this version's columns. One written before the log recorded convergence
// would read its tuning-limited suites as infeasible: refused, with what to do instead.
void check_outcome_header(const log::CsvFile& csv, const std::string& header) {
  std::string found;
  for (const std::string& f : csv.header) found += (found.empty() ? "" : ",") + f;
  if (found == header) return;
  if (std::find(csv.header.begin(), csv.header.end(), "converged") == csv.header.end())
    throw DataError(csv.file, 2,
                    "these outcomes were recorded before the log said whether each suite's tuning converged, so an "
                    "'infeasible' in them cannot be told from a tuning-limited suite; start a new run (or remove this "
                    "file and run again with --resume: each suite's tuning continues from its evaluation log)");
  throw DataError(csv.file, 2, "expected the header '" + header + "', found '" + found + "'; start a new run");
}

// Reads the recorded outcomes (the tuned fields and the status of each suite, by id); `kept` receives the complete
// lines (header included), so that the file can be rewritten without a line an interruption cut short.
std::map<std::string, SuiteOutcome> read_outcomes(const fs::path& file, const std::string& hash, bool accuracy,
                                                  std::string& kept) {
  const std::string header = outcome_header(accuracy);
  std::map<std::string, SuiteOutcome> out;
  // Only complete lines count (a last line without its '\n' was cut short by an interruption and
  // that suite is tuned again, from its own evaluation log, at no cost); every complete line
  // must parse in full.
  log::CsvOptions options;
  options.preamble_lines = 1;
  options.quoted_fields = true;
  options.complete_lines_only = true;
  // The header is checked below, after the inputs: a log of other inputs is refused as such.
  const log::CsvFile csv = log::read_csv_file(file, options);
  if (csv.preamble.empty()) return out;  // killed before its first line was complete: nothing recorded
  if (csv.preamble.front().find("inputs " + hash) == std::string::npos)
    throw DataError(
        file.string(), 1,
        "these outcomes belong to other inputs (selection, catalog, scenario or filter changed); start a new run");
  if (csv.header.empty()) return out;  // the header was cut short: nothing recorded either
  check_outcome_header(csv, header);
  kept += csv.preamble.front() + "\n" + header + "\n";
  for (const log::CsvRecord& rec : csv.records) {
    const auto& f = rec.fields;
    auto number_at = [&](std::size_t i) { return csv.value(rec, i); };
    auto count_at = [&](std::size_t i) {
      const std::uint64_t v = csv.count(rec, i);
      if (v > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        csv.fail(rec, "column '" + csv.header[i] + "': " + f[i] + " is out of range");
      return v;
    };
    SuiteOutcome r;
    r.suite.id = f[0];
    r.status = recorded_status(csv, rec);
    r.period = number_at(2);
    r.operations_cost = number_at(3);
    r.total_cost = number_at(4);
    std::size_t c = 5;
    auto ci = [&] {
      eval::MeanCi m;
      m.mean = number_at(c++);
      m.half_width = number_at(c++);
      m.stddev = number_at(c++);
      m.n = static_cast<std::size_t>(count_at(c++));
      return m;
    };
    for (auto& m : r.mse) m = ci();
    r.horizontal = ci();
    r.horizontal_upper = number_at(c++);
    r.candidates = static_cast<int>(count_at(c++));
    r.evaluations = static_cast<int>(count_at(c++));
    const std::uint64_t converged = count_at(c++);
    if (converged > 1) csv.fail(rec, "column 'converged': expected 0 or 1, found '" + f[c - 1] + "'");
    r.converged = converged == 1;
    r.unconverged = static_cast<int>(count_at(c++));
    r.largest_elasticity = number_at(c++);
    // An infeasible verdict stands only on converged tunings, a tuning-limited one on others (tune_suite).
    if ((r.status == SuiteStatus::Infeasible && !r.converged) ||
        (r.status == SuiteStatus::TuningLimited && r.converged) || r.converged != (r.unconverged == 0))
      csv.fail(rec, "status '" + f[1] + "' contradicts columns 'converged' (" + f[c - 3] + ") and 'unconverged' (" +
                        f[c - 2] + ")");
    if (accuracy) {
      for (double* v : {&r.accuracy.drms2, &r.accuracy.cep50, &r.accuracy.cep95, &r.accuracy.max, &r.accuracy.final})
        *v = number_at(c++);
      r.accuracy_known = true;
    }
    r.criterion = f[c++];
    r.optimizer_status = f[c];
    kept += outcome_line(r, accuracy) + "\n";  // the same line, as written
    out[f[0]] = std::move(r);
  }
  return out;
}

}  // namespace

const char* status_name(SuiteStatus s) {
  switch (s) {
    case SuiteStatus::Feasible:
      return "feasible";
    case SuiteStatus::Infeasible:
      return "infeasible";
    case SuiteStatus::TuningLimited:
      return "tuning-limited";
    case SuiteStatus::InferredInfeasible:
      return "inferred-infeasible";
    case SuiteStatus::Pruned:
      return "pruned";
    case SuiteStatus::OverBudget:
      return "over-budget";
  }
  return "?";
}

bool is_tuned(SuiteStatus s) {
  return s == SuiteStatus::Feasible || s == SuiteStatus::Infeasible || s == SuiteStatus::TuningLimited;
}

std::vector<Suite> enumerate_suites(const SelectionSpec& spec) {
  std::array<std::vector<const SensorOption*>, kKindCount> choices;
  for (std::size_t k = 0; k < kKindCount; ++k) {
    const auto kind = static_cast<SensorKind>(k);
    const bool required = std::find(spec.required.begin(), spec.required.end(), kind) != spec.required.end();
    for (const SensorOption* o : spec.catalog.options_of(kind)) {
      const bool excluded = std::find(spec.excluded.begin(), spec.excluded.end(), o->id) != spec.excluded.end();
      if (!(required && o->none) && !excluded) choices[k].push_back(o);
    }
    if (choices[k].empty())
      throw InvalidArgument(std::string("catalog ") + spec.catalog.file.string() + ": no option for the " +
                            (required ? "required " : "") + "kind '" + kind_name(kind) + "'");
  }
  std::vector<Suite> suites;
  std::array<std::size_t, kKindCount> at{};
  while (true) {
    Suite s;
    for (std::size_t k = 0; k < kKindCount; ++k) {
      s.options[k] = choices[k][at[k]];
      s.hardware_cost += s.options[k]->price.amount;
      s.id += std::string(k ? "." : "") + kKindNames[k] + "-" + s.options[k]->id;
    }
    suites.push_back(std::move(s));
    std::size_t k = kKindCount;
    while (k > 0 && ++at[k - 1] == choices[k - 1].size()) at[--k] = 0;
    if (k == 0) break;
  }
  std::sort(suites.begin(), suites.end(), [](const Suite& a, const Suite& b) {
    return a.hardware_cost != b.hardware_cost ? a.hardware_cost < b.hardware_cost : a.id < b.id;
  });
  return suites;
}

tuning::StudySpec suite_study(const SelectionSpec& spec, const Suite& suite) {
  tuning::StudySpec s;
  s.name = spec.name + ": " + suite.id;
  s.file = spec.file;
  s.inputs = spec.inputs;
  s.scenario = spec.scenario;
  s.scenario.name = spec.scenario.name + "+" + suite.id;
  s.scenario.imu = suite.option(SensorKind::Imu).imu;
  s.scenario.dvl = suite.option(SensorKind::Dvl).dvl;
  s.scenario.depth = suite.option(SensorKind::Depth).depth;
  s.scenario.usbls.clear();
  if (const auto& u = suite.option(SensorKind::Usbl).usbl) s.scenario.usbls.push_back(*u);
  const SensorOption& surface = suite.option(SensorKind::SurfaceFix);
  s.scenario.surface_fix = surface.surface_fix;
  s.scenario.resurfacing.mode = surface.none ? sim::ResurfacingMode::None
                                : surface.surface_method == SurfaceFixMethod::VehicleGps
                                    ? sim::ResurfacingMode::Manoeuvre
                                    : sim::ResurfacingMode::Periodic;
  // The filter: the template's inputs whose sensor the suite has.
  std::set<std::string> names;
  if (s.scenario.imu) names.insert(s.scenario.imu->name);
  if (s.scenario.dvl) names.insert(s.scenario.dvl->name);
  if (s.scenario.depth) names.insert(s.scenario.depth->name);
  for (const auto& u : s.scenario.usbls) names.insert(u.name);
  if (s.scenario.surface_fix) names.insert(s.scenario.surface_fix->name);
  s.filter = spec.filter_template;
  s.filter.inputs.clear();
  for (const auto& in : spec.filter_template.inputs)
    if (names.count(in.sensor)) s.filter.inputs.push_back(in);
  for (const std::string& n : names)
    if (std::none_of(s.filter.inputs.begin(), s.filter.inputs.end(), [&](const auto& in) { return in.sensor == n; }))
      throw InvalidArgument("selection " + spec.file.string() + ": the filter template has no input for sensor '" + n +
                            "' (suite " + suite.id + ")");
  s.free = spec.free;
  s.objective = spec.objective;
  s.optimizer = spec.optimizer;
  s.training_seeds = spec.training_seeds;
  s.validation_seeds = spec.validation_seeds;
  s.period = spec.period;
  // The targets in both modes: the search judges every suite's candidates by them.
  s.period.target_horizontal_mse = spec.target.horizontal_mse.value_or(kInf);
  s.period.target_axis_mse = {spec.target.x_mse, spec.target.y_mse, spec.target.z_mse};
  s.period.target_metric = spec.target.metric;
  if (surface.none) {
    s.period.mode = tuning::PeriodSearch::Mode::Fixed;
  } else {
    s.period.mode = tuning::PeriodSearch::Mode::LongestFeasible;
    s.scenario.resurfacing.period = spec.period.upper;
  }
  return s;
}

double time_lost_per_fix(const SelectionSpec& spec, const Suite& suite) {
  const SensorOption& surface = suite.option(SensorKind::SurfaceFix);
  if (surface.none) return 0.0;
  if (surface.surface_method == SurfaceFixMethod::DroneCamera || surface.time_lost_per_fix >= 0.0)
    return std::max(0.0, surface.time_lost_per_fix);
  // The manoeuvre on this mission: the stop, ascent, dwell, descent and restart, measured as the
  // mission's extra duration per surfacing at the shortest period searched (most surfacings).
  sim::ResurfacingSpec r = spec.scenario.resurfacing;
  r.mode = sim::ResurfacingMode::Manoeuvre;
  r.period = spec.period.lower;
  const sim::Trajectory with(spec.scenario.mission, r);
  if (with.surfacings().empty())
    throw InvalidArgument("selection " + spec.file.string() + ": the mission never resurfaces at period " +
                          shortest(r.period) + " s, so the time a surfacing costs cannot be measured");
  return (with.duration() - with.nominal_duration()) / static_cast<double>(with.surfacings().size());
}

double operations_cost(const SelectionSpec& spec, const Suite& suite, double period) {
  const SensorOption& surface = suite.option(SensorKind::SurfaceFix);
  if (surface.none) return 0.0;
  const Operations& ops = spec.catalog.operations;
  const double lost_hours = period > 0.0 ? ops.planned_hours * time_lost_per_fix(spec, suite) / period : 0.0;
  return lost_hours * ops.cost_per_hour + ops.planned_hours * surface.cost_per_hour;
}

int reported_candidate(const tuning::StudyResult& result, const tuning::PeriodSearch& target, bool& feasible) {
  int pick = -1;
  for (std::size_t c = 0; c < result.candidates.size(); ++c) {
    const tuning::TuneResult& k = result.candidates[c];
    if (tuning::target_violation(target, k.validation_after) > 0.0) continue;
    if (pick < 0 || k.period > result.candidates[static_cast<std::size_t>(pick)].period) pick = static_cast<int>(c);
  }
  feasible = pick >= 0;
  if (!feasible)
    for (std::size_t c = 0; c < result.candidates.size(); ++c)
      if (pick < 0 ||
          result.candidates[c].horizontal_upper < result.candidates[static_cast<std::size_t>(pick)].horizontal_upper)
        pick = static_cast<int>(c);
  return pick;
}

double accuracy_measure(const SelectionSpec& spec, const SuiteOutcome& outcome) {
  if (spec.target.metric && outcome.accuracy_known)
    return eval::metric_value(outcome.accuracy, spec.target.metric->metric);
  return outcome.horizontal.mean;
}

std::vector<int> pareto_front(const std::vector<std::array<double, 2>>& points) {
  std::vector<int> order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) order[i] = static_cast<int>(i);
  // Ascending cost, then ascending error: a point is on the front when its error is below every
  // error seen at a strictly lower cost, and no point of equal cost has a lower error.
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (points[a][0] != points[b][0]) return points[a][0] < points[b][0];
    if (points[a][1] != points[b][1]) return points[a][1] < points[b][1];
    return a < b;
  });
  std::vector<int> front;
  double best = kInf;  // lowest error among strictly cheaper points, and equal-cost ones kept so far
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;  // the run of equal cost
    while (j < order.size() && points[order[j]][0] == points[order[i]][0]) ++j;
    const double lowest = points[order[i]][1];
    if (lowest < best) {
      for (std::size_t k = i; k < j && points[order[k]][1] == lowest; ++k) front.push_back(order[k]);
      best = lowest;
    }
    i = j;
  }
  return front;
}

namespace {

// Every suite with its cost lower bound (hardware, plus the operations at the longest period), in
// ascending order of it (ties by id).
std::vector<SuiteOutcome> outcomes_by_lower_bound(const SelectionSpec& spec, const std::vector<Suite>& suites) {
  std::vector<SuiteOutcome> out;
  for (const Suite& s : suites) {
    SuiteOutcome o;
    o.suite = s;
    o.cost_lower_bound =
        s.hardware_cost + operations_cost(spec, s, s.has(SensorKind::SurfaceFix) ? spec.period.upper : 0.0);
    o.directory = "suites/" + s.id;
    out.push_back(std::move(o));
  }
  std::stable_sort(out.begin(), out.end(), [](const SuiteOutcome& a, const SuiteOutcome& b) {
    return a.cost_lower_bound != b.cost_lower_bound ? a.cost_lower_bound < b.cost_lower_bound : a.suite.id < b.suite.id;
  });
  return out;
}

// <out>/outcomes.csv: the outcomes recorded by an earlier run (with --resume), and each new one
// appended and flushed as it is decided.
class OutcomeLog {
 public:
  OutcomeLog(const fs::path& file, const std::string& input_hash, bool resume, bool accuracy) : accuracy_(accuracy) {
    std::string kept = "# navtune selection outcomes; inputs " + input_hash + "\n" + outcome_header(accuracy) + "\n";
    if (fs::exists(file)) {
      if (!resume) throw IoError(file.string() + " exists: continue the search with --resume, or choose another --out");
      std::string lines;
      recorded_ = read_outcomes(file, input_hash, accuracy, lines);
      if (!lines.empty()) kept = lines;
    }
    // Rewritten whole (atomically) before appending: a line cut short by an interruption goes.
    log::write_text_file_atomically(file, kept);
    stream_.open(file, std::ios::app);
    if (!stream_) throw IoError("cannot write " + file.string());
  }
  const std::map<std::string, SuiteOutcome>& recorded() const { return recorded_; }
  void append(const SuiteOutcome& o) {
    stream_ << outcome_line(o, accuracy_) << "\n";
    stream_.flush();
  }

 private:
  bool accuracy_;
  std::map<std::string, SuiteOutcome> recorded_;
  std::ofstream stream_;
};

// Threads for one suite's seeds. Ipopt solves are serialised in the process and every objective
// evaluation happens inside a solve, so with Ipopt the suite that holds the solver should have
// every core: splitting them across jobs left the solving suite on one core while the others
// waited (2.4x slower at --jobs 2 on 2 cores). NLopt solves run concurrently and share the cores.
unsigned threads_per_suite(const SelectionSpec& spec, const SearchOptions& options) {
  if (options.threads) return options.threads;
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned jobs = std::max(1u, options.jobs);
  return optim::solves_serialised(spec.optimizer.optimizer) ? hardware : std::max(1u, hardware / jobs);
}

// Whether the tunings the verdict rests on converged: every candidate period's (the reported one
// is judged, and the others are why it was chosen), with the reported one's criterion.
void record_convergence(const tuning::StudyResult& r, int pick, SuiteOutcome& o) {
  o.unconverged = 0;
  o.largest_elasticity = 0.0;
  for (const tuning::TuneResult& c : r.candidates) {
    o.unconverged += c.optimizer.converged ? 0 : 1;
    o.largest_elasticity = std::fmax(o.largest_elasticity, c.optimizer.stationarity.largest);
  }
  o.converged = o.unconverged == 0;
  o.criterion = r.candidates[static_cast<std::size_t>(pick)].optimizer.criterion;
}

// Tunes one suite (continuing its evaluation log if interrupted), reports its chosen candidate
// into `o` and returns its status: the longest feasible period, or else the most accurate one.
// `dir` is where its files go: the suite's own directory, or a rank's scratch directory in an
// MPI job (the root moves the files into the suite's directory when it records the outcome).
SuiteStatus tune_suite(const SelectionSpec& spec, const SearchOptions& options, unsigned threads, SuiteOutcome& o,
                       const fs::path& dir, const tuning::ProgressCallback& progress) {
  const tuning::StudySpec study = suite_study(spec, o.suite);
  tuning::RunOptions run;
  run.out = dir;
  run.resume = true;  // an interrupted suite continues from its evaluation log (checked against the inputs)
  run.threads = threads;
  run.progress = progress;
  fs::create_directories(run.out);
  const tuning::StudyResult r = tuning::run_study(study, run);
  bool feasible = false;
  const int pick = reported_candidate(r, study.period, feasible);
  tuning::StudyResult reported = r;
  reported.chosen = pick;
  const tuning::TuneResult& k = r.candidates[static_cast<std::size_t>(pick)];
  o.period = k.period;
  o.operations_cost = operations_cost(spec, o.suite, k.period);
  o.total_cost = o.suite.hardware_cost + o.operations_cost;
  for (std::size_t a = 0; a < 3; ++a) o.mse[a] = k.validation_after.mse[a];
  o.horizontal = eval::horizontal_mse(k.validation_after);
  o.horizontal_upper = k.horizontal_upper;
  o.accuracy = k.validation_after.horizontal;
  o.accuracy_known = true;
  o.optimizer_status = k.optimizer.status;
  o.candidates = static_cast<int>(r.candidates.size());
  o.evaluations = 0;
  for (const auto& c : r.candidates) o.evaluations += static_cast<int>(c.history.size());
  record_convergence(r, pick, o);
  // A feasible suite whose total (operations at the chosen period included) exceeds the budget
  // is not a candidate answer. Missing the target proves nothing where a tuning stopped short.
  o.status = spec.budget && o.total_cost > *spec.budget ? SuiteStatus::OverBudget
             : feasible                                 ? SuiteStatus::Feasible
             : o.converged                              ? SuiteStatus::Infeasible
                                                        : SuiteStatus::TuningLimited;
  if (options.write_suite) {
    static std::mutex write_mutex;
    const std::lock_guard lock(write_mutex);
    options.write_suite(o.suite, study, reported, run.out, options.out / o.directory);
  }
  return o.status;
}

// The parallel search: jobs take suites in ascending lower-bound order, skip those over the
// budget, prune those dearer than the cheapest feasible total so far, infer infeasible those the
// monotonicity shortcut covers, and tune the rest (or take their recorded outcome).
class Search {
 public:
  Search(const SelectionSpec& spec, const SearchOptions& options, OutcomeLog& log, SelectionResult& result)
      : spec_(spec),
        options_(options),
        log_(log),
        result_(result),
        threads_(threads_per_suite(spec, options)),
        decided_(result.suites.size(), 0) {}

  void run() {
    std::vector<std::thread> pool;
    for (unsigned j = 1; j < std::max(1u, options_.jobs); ++j) pool.emplace_back([this] { work(); });
    work();
    for (auto& t : pool) t.join();
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  void work() {
    std::unique_lock lock(mutex_);
    const std::size_t n = result_.suites.size();
    while (!failure_) {
      if (next_ == n) return;
      const std::size_t i = next_++;
      SuiteOutcome& o = result_.suites[i];
      if (spec_.budget && o.cost_lower_bound > *spec_.budget) {
        decide(i, SuiteStatus::OverBudget);
        continue;
      }
      if (spec_.prune && o.cost_lower_bound > best_) {
        decide(i, SuiteStatus::Pruned);
        continue;
      }
      if (spec_.monotone_shortcut) {
        const SuiteOutcome* by = dominating_infeasible(i, lock);
        if (failure_) return;
        if (by) {
          o.inferred_from = by->status == SuiteStatus::Infeasible ? by->suite.id : by->inferred_from;
          decide(i, SuiteStatus::InferredInfeasible);
          continue;
        }
      }
      lock.unlock();
      SuiteStatus status;
      bool from_log = false;
      try {
        from_log = take_recorded(o);
        status = from_log
                     ? o.status
                     : tune_suite(spec_, options_, threads_, o, options_.out / o.directory, options_.tuning_progress);
      } catch (...) {
        lock.lock();
        if (!failure_) failure_ = std::current_exception();
        changed_.notify_all();
        return;
      }
      lock.lock();
      if (!from_log) log_.append(o);
      decide(i, status);
    }
  }

  // Waits (the mutex held) for every earlier suite graded at or above suite i, so that the
  // inference does not depend on timing; returns a proven or inferred infeasible one among them
  // (never a tuning-limited one: its sensors may still meet the target).
  const SuiteOutcome* dominating_infeasible(std::size_t i, std::unique_lock<std::mutex>& lock) {
    const Suite& suite = result_.suites[i].suite;
    const auto dominating = [&](std::size_t j) { return graded_at_or_below(suite, result_.suites[j].suite); };
    changed_.wait(lock, [&] {
      if (failure_) return true;
      for (std::size_t j = 0; j < i; ++j)
        if (!decided_[j] && dominating(j)) return false;
      return true;
    });
    for (std::size_t j = 0; j < i && !failure_; ++j) {
      const SuiteStatus sj = result_.suites[j].status;
      if (proves_infeasible(sj) && dominating(j)) return &result_.suites[j];
    }
    return nullptr;
  }

  // The outcome an earlier run recorded for this suite, if any (the suite's own fields come from
  // the enumeration).
  bool take_recorded(SuiteOutcome& o) const {
    const auto r = log_.recorded().find(o.suite.id);
    if (r == log_.recorded().end()) return false;
    SuiteOutcome x = r->second;
    x.suite = o.suite;
    x.cost_lower_bound = o.cost_lower_bound;
    x.directory = o.directory;
    o = x;
    return true;
  }

  void decide(std::size_t i, SuiteStatus status) {  // with the mutex held
    result_.suites[i].status = status;
    decided_[i] = 1;
    ++done_;
    if (status == SuiteStatus::Feasible) best_ = std::min(best_, result_.suites[i].total_cost);
    if (options_.progress)
      options_.progress({static_cast<int>(done_), static_cast<int>(result_.suites.size()), result_.suites[i].suite.id,
                         status, best_});
    changed_.notify_all();
  }

  const SelectionSpec& spec_;
  const SearchOptions& options_;
  OutcomeLog& log_;
  SelectionResult& result_;
  const unsigned threads_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<char> decided_;
  std::size_t next_ = 0, done_ = 0;
  double best_ = kInf;  // cheapest feasible total so far
  std::exception_ptr failure_;
};

// ---- The search in an MPI job: ranks tune whole suites, the root decides them in order. ----
//
// Every rank (the root too, in a thread beside its coordinating one) tunes suites in a scratch
// directory of its own and sends the root the outcome and the suite's files. The root decides
// the suites in ascending lower-bound order exactly as one process with one job does (over the
// budget, pruned by the cheapest feasible total decided so far, inferred, recorded, or tuned),
// writing a tuned suite's files and appending its outcome only when it reaches it, so every file
// is what one process writes. Idle ranks are given the next undecided suites ahead of that order;
// a suite that order then prunes was tuned for nothing and its result is dropped.

enum Tag : int { kTask = 1, kResult = 2, kFailure = 3, kStop = 4 };

// A tuned suite as a rank reports it: the outcome's tuned fields and the files of its directory.
struct TunedSuite {
  std::size_t index = 0;
  SuiteOutcome outcome;
  std::vector<std::pair<std::string, std::string>> files;  // name, contents (sorted by name)
};

void put_ci(parallel::ByteWriter& out, const eval::MeanCi& c) {
  out.put(c.mean).put(c.half_width).put(c.stddev).put(static_cast<std::uint64_t>(c.n));
}
eval::MeanCi get_ci(parallel::ByteReader& in) {
  eval::MeanCi c;
  c.mean = in.get<double>();
  c.half_width = in.get<double>();
  c.stddev = in.get<double>();
  c.n = in.get<std::uint64_t>();
  return c;
}

std::string encode_tuned(const TunedSuite& t) {
  parallel::ByteWriter out;
  const SuiteOutcome& o = t.outcome;
  out.put(static_cast<std::uint64_t>(t.index)).put(static_cast<int>(o.status));
  out.put(o.period).put(o.operations_cost).put(o.total_cost);
  for (const auto& c : o.mse) put_ci(out, c);
  put_ci(out, o.horizontal);
  out.put(o.horizontal_upper).put(o.optimizer_status).put(o.candidates).put(o.evaluations);
  out.put(std::uint8_t{o.converged}).put(o.unconverged).put(o.criterion).put(o.largest_elasticity);
  const eval::HorizontalAccuracy& a = o.accuracy;
  out.put(std::uint8_t{o.accuracy_known}).put(static_cast<std::uint64_t>(a.samples));
  out.put(a.drms2).put(a.cep50).put(a.cep95).put(a.max).put(a.final);
  out.put(static_cast<std::uint64_t>(t.files.size()));
  for (const auto& [name, bytes] : t.files) out.put(name).put(bytes);
  return out.take();
}

// `o` receives the tuned fields; the suite's own fields stay those of the enumeration.
TunedSuite decode_tuned(const std::string& bytes, const std::vector<SuiteOutcome>& suites) {
  parallel::ByteReader in(bytes);
  TunedSuite t;
  t.index = in.get<std::uint64_t>();
  if (t.index >= suites.size()) throw InvalidArgument("MPI: a result for suite " + std::to_string(t.index));
  SuiteOutcome& o = t.outcome;
  o = suites[t.index];
  o.status = static_cast<SuiteStatus>(in.get<int>());
  o.period = in.get<double>();
  o.operations_cost = in.get<double>();
  o.total_cost = in.get<double>();
  for (auto& c : o.mse) c = get_ci(in);
  o.horizontal = get_ci(in);
  o.horizontal_upper = in.get<double>();
  o.optimizer_status = in.text();
  o.candidates = in.get<int>();
  o.evaluations = in.get<int>();
  o.converged = in.get<std::uint8_t>() != 0;
  o.unconverged = in.get<int>();
  o.criterion = in.text();
  o.largest_elasticity = in.get<double>();
  o.accuracy_known = in.get<std::uint8_t>() != 0;
  eval::HorizontalAccuracy& a = o.accuracy;
  a.samples = in.get<std::uint64_t>();
  a.drms2 = in.get<double>();
  a.cep50 = in.get<double>();
  a.cep95 = in.get<double>();
  a.max = in.get<double>();
  a.final = in.get<double>();
  t.files.resize(in.get<std::uint64_t>());
  for (auto& [name, contents] : t.files) {
    name = in.text();
    contents = in.text();
  }
  return t;
}

std::string read_file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw IoError("cannot read " + file.string());
  return text.str();
}

// A rank's own scratch directory (not an output: the root writes every output file).
fs::path scratch_directory(const parallel::Cluster& cluster) {
  return fs::temp_directory_path() /
         ("navtune-select-" + std::to_string(::getpid()) + "-rank" + std::to_string(cluster.rank()));
}

// Scratch directories of ranks that were killed (their process is gone) are removed when a rank
// starts: a killed job cannot clean up after itself.
void remove_dead_scratch_directories() {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec)) {
    int pid = 0, rank = 0;
    const std::string name = e.path().filename().string();
    if (std::sscanf(name.c_str(), "navtune-select-%d-rank%d", &pid, &rank) != 2 || pid <= 0) continue;
    if (::kill(pid, 0) == -1 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
}

// A task: the suite's index and, when an earlier run left one, its evaluation log to continue.
std::string encode_task(std::size_t index, const fs::path& suite_dir) {
  parallel::ByteWriter out;
  out.put(static_cast<std::uint64_t>(index));
  const fs::path log = suite_dir / "evaluations.csv";
  const bool has_log = fs::exists(log);
  out.put(std::uint8_t{has_log});
  if (has_log) out.put(read_file_bytes(log));
  return out.take();
}

// Tunes suite `index` in `scratch`/<id> (continuing `previous_log` if given) and collects its files.
TunedSuite tune_in_scratch(const SelectionSpec& spec, const SearchOptions& options, unsigned threads,
                           const SuiteOutcome& suite, std::size_t index, const std::optional<std::string>& previous_log,
                           const fs::path& scratch, const tuning::ProgressCallback& progress) {
  const fs::path dir = scratch / suite.suite.id;
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (previous_log) log::write_text_file_atomically(dir / "evaluations.csv", *previous_log);
  TunedSuite t;
  t.index = index;
  t.outcome = suite;
  tune_suite(spec, options, threads, t.outcome, dir, progress);
  std::vector<fs::path> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  for (const fs::path& n : names) t.files.emplace_back(n.string(), read_file_bytes(dir / n));
  fs::remove_all(dir);
  return t;
}

// Test hook: NAVTUNE_TEST_FAIL_RANK="R:K" makes rank R fail (an I/O error) when given its
// (K+1)-th suite; "R:K:exit" makes it die there without a word, as a killed process would.
void maybe_inject_failure(const parallel::Cluster& cluster, int tasks_done) {
  const char* v = std::getenv("NAVTUNE_TEST_FAIL_RANK");
  if (!v) return;
  int rank = -1, after = -1;
  char mode[8] = {};
  if (std::sscanf(v, "%d:%d:%7s", &rank, &after, mode) < 2 || rank != cluster.rank() || tasks_done != after) return;
  if (std::string(mode) == "exit") std::_Exit(9);
  throw IoError("failure injected by NAVTUNE_TEST_FAIL_RANK after " + std::to_string(after) + " suites");
}

// A rank other than the root: tunes the suites the root sends until it says stop.
void serve_suites(const SelectionSpec& spec, const SearchOptions& options, const std::vector<SuiteOutcome>& suites,
                  unsigned threads) {
  const parallel::Cluster& cluster = *options.cluster;
  remove_dead_scratch_directories();
  const fs::path scratch = scratch_directory(cluster);
  int done = 0;
  while (true) {
    const parallel::Message m = cluster.receive(0);
    if (m.tag == kStop) break;
    parallel::ByteReader in(m.bytes);
    const auto index = static_cast<std::size_t>(in.get<std::uint64_t>());
    std::optional<std::string> previous;
    if (in.get<std::uint8_t>()) previous = in.text();
    try {
      if (index >= suites.size()) throw InvalidArgument("MPI: a task for suite " + std::to_string(index));
      maybe_inject_failure(cluster, done++);
      cluster.send(0, kResult,
                   encode_tuned(tune_in_scratch(spec, options, threads, suites[index], index, previous, scratch, {})));
    } catch (...) {
      cluster.send(0, kFailure,
                   parallel::ByteWriter()
                       .put(static_cast<std::uint64_t>(index))
                       .put(parallel::encode_failure(std::current_exception()))
                       .take());
    }
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
}

// The root of an MPI job: coordinates the ranks (all MPI calls happen on this thread) and tunes
// suites itself in one worker thread.
class DistributedSearch {
 public:
  DistributedSearch(const SelectionSpec& spec, const SearchOptions& options, OutcomeLog& log, SelectionResult& result,
                    unsigned threads)
      : spec_(spec),
        options_(options),
        cluster_(*options.cluster),
        log_(log),
        result_(result),
        threads_(threads),
        scratch_(scratch_directory(cluster_)),
        state_(result.suites.size(), State::Open),
        busy_(static_cast<std::size_t>(cluster_.size()), kIdle) {}

  void run() {
    remove_dead_scratch_directories();
    while (true) {
      bool progressed = collect();
      progressed = commit() || progressed;
      const bool finished = cursor_ == result_.suites.size() || failure_;
      if (finished && !any_busy()) break;
      if (!finished) progressed = dispatch() || progressed;
      if (!progressed) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    for (int r = 1; r < cluster_.size(); ++r) cluster_.send(r, kStop, {});
    std::error_code ec;
    fs::remove_all(scratch_, ec);
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  enum class State { Open, Assigned, Tuned };
  static constexpr std::size_t kIdle = static_cast<std::size_t>(-1);

  bool any_busy() const {
    return std::any_of(busy_.begin(), busy_.end(), [](std::size_t b) { return b != kIdle; });
  }

  // Results from the other ranks and from this rank's worker thread.
  bool collect() {
    bool any = false;
    while (const std::optional<parallel::Message> m = cluster_.poll()) {
      any = true;
      const auto source = static_cast<std::size_t>(m->source);
      const std::size_t index = busy_[source];
      busy_[source] = kIdle;
      if (m->tag == kResult) {
        store(decode_tuned(m->bytes, result_.suites));
      } else {
        parallel::ByteReader in(m->bytes);
        in.get<std::uint64_t>();
        fail_with(in.text(), "rank " + std::to_string(m->source) + " failed on suite " + suite_id(index));
      }
    }
    if (busy_[0] != kIdle && local_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      any = true;
      const std::size_t index = busy_[0];
      busy_[0] = kIdle;
      try {
        store(local_.get());
      } catch (...) {
        fail_with(parallel::encode_failure(std::current_exception()), "rank 0 failed on suite " + suite_id(index));
      }
    }
    return any;
  }

  std::string suite_id(std::size_t index) const {
    return index < result_.suites.size() ? result_.suites[index].suite.id : "?";
  }

  void fail_with(const std::string& failure, const std::string& context) {
    if (failure_) return;
    try {
      parallel::rethrow_failure(failure, context);
    } catch (...) {
      failure_ = std::current_exception();
    }
  }

  void store(TunedSuite t) {
    state_[t.index] = State::Tuned;
    tuned_.emplace(t.index, std::move(t));
  }

  // Decides suites in order as far as their outcomes are known; true when one was decided.
  bool commit() {
    bool any = false;
    while (cursor_ < result_.suites.size() && decide_next()) any = true;
    return any;
  }

  bool decide_next() {
    const std::size_t i = cursor_;
    SuiteOutcome& o = result_.suites[i];
    if (spec_.budget && o.cost_lower_bound > *spec_.budget) return decide(i, SuiteStatus::OverBudget);
    if (spec_.prune && o.cost_lower_bound > best_) return decide(i, SuiteStatus::Pruned);
    if (spec_.monotone_shortcut)
      for (std::size_t j = 0; j < i; ++j) {
        const SuiteOutcome& d = result_.suites[j];
        if (proves_infeasible(d.status) && graded_at_or_below(o.suite, d.suite)) {
          o.inferred_from = d.status == SuiteStatus::Infeasible ? d.suite.id : d.inferred_from;
          return decide(i, SuiteStatus::InferredInfeasible);
        }
      }
    if (const auto r = log_.recorded().find(o.suite.id); r != log_.recorded().end()) {
      SuiteOutcome x = r->second;
      x.suite = o.suite;
      x.cost_lower_bound = o.cost_lower_bound;
      x.directory = o.directory;
      o = x;
      return decide(i, o.status);
    }
    const auto t = tuned_.find(i);
    if (t == tuned_.end()) return false;
    // As one process: the suite's files first, then its outcome.
    const fs::path dir = options_.out / o.directory;
    fs::create_directories(dir);
    for (const auto& [name, contents] : t->second.files) log::write_text_file_atomically(dir / name, contents);
    o = t->second.outcome;
    tuned_.erase(t);
    log_.append(o);
    return decide(i, o.status);
  }

  bool decide(std::size_t i, SuiteStatus status) {
    result_.suites[i].status = status;
    if (status == SuiteStatus::Feasible) best_ = std::min(best_, result_.suites[i].total_cost);
    ++cursor_;
    if (options_.progress) {
      const std::lock_guard lock(print_mutex_);
      options_.progress({static_cast<int>(cursor_), static_cast<int>(result_.suites.size()), result_.suites[i].suite.id,
                         status, best_});
    }
    return true;
  }

  // The next suite worth tuning: the first open one from the cursor on that the order cannot
  // decide without tuning it as things stand (skipped ones can only be pruned or recorded later).
  std::optional<std::size_t> next_task() const {
    for (std::size_t k = cursor_; k < result_.suites.size(); ++k) {
      const SuiteOutcome& o = result_.suites[k];
      if (state_[k] != State::Open) continue;
      if (spec_.budget && o.cost_lower_bound > *spec_.budget) continue;
      if (spec_.prune && o.cost_lower_bound > best_) continue;
      if (log_.recorded().count(o.suite.id)) continue;
      return k;
    }
    return std::nullopt;
  }

  bool dispatch() {
    bool any = false;
    for (std::size_t r = 0; r < busy_.size(); ++r) {
      if (busy_[r] != kIdle) continue;
      const std::optional<std::size_t> k = next_task();
      if (!k) break;
      state_[*k] = State::Assigned;
      busy_[r] = *k;
      any = true;
      if (r == 0)
        start_local(*k);
      else
        cluster_.send(static_cast<int>(r), kTask, encode_task(*k, options_.out / result_.suites[*k].directory));
    }
    return any;
  }

  void start_local(std::size_t k) {
    std::optional<std::string> previous;
    const fs::path log = options_.out / result_.suites[k].directory / "evaluations.csv";
    if (fs::exists(log)) previous = read_file_bytes(log);
    tuning::ProgressCallback progress;
    if (options_.tuning_progress)
      progress = [this](const tuning::ProgressReport& p) {
        const std::lock_guard lock(print_mutex_);
        options_.tuning_progress(p);
      };
    // A copy: this thread goes on deciding (and writing) other suites meanwhile.
    local_ = std::async(std::launch::async, [this, k, suite = result_.suites[k], previous, progress] {
      return tune_in_scratch(spec_, options_, threads_, suite, k, previous, scratch_, progress);
    });
  }

  const SelectionSpec& spec_;
  const SearchOptions& options_;
  const parallel::Cluster& cluster_;
  OutcomeLog& log_;
  SelectionResult& result_;
  const unsigned threads_;
  const fs::path scratch_;
  std::vector<State> state_;
  std::vector<std::size_t> busy_;  // per rank: the suite it tunes, or kIdle
  std::map<std::size_t, TunedSuite> tuned_;
  std::future<TunedSuite> local_;
  std::mutex print_mutex_;
  std::size_t cursor_ = 0;  // suites before it are decided
  double best_ = kInf;      // cheapest feasible total decided so far
  std::exception_ptr failure_;
};

// The answer and the counts, independent of the order in which parallel jobs finished: with
// pruning, every suite whose lower bound exceeds the chosen cost is reported as pruned, even if a
// job tuned it before the cheaper feasible suite was known (its outcome stays in the log).
void classify(const SelectionSpec& spec, const std::map<std::string, SuiteOutcome>& recorded, SelectionResult& result) {
  result.chosen = -1;
  for (std::size_t i = 0; i < result.suites.size(); ++i) {
    const SuiteOutcome& o = result.suites[i];
    if (o.status == SuiteStatus::Feasible &&
        (result.chosen < 0 || o.total_cost < result.suites[static_cast<std::size_t>(result.chosen)].total_cost))
      result.chosen = static_cast<int>(i);
  }
  const double chosen_cost =
      result.chosen >= 0 ? result.suites[static_cast<std::size_t>(result.chosen)].total_cost : kInf;
  result.tuned_from_log = 0;
  for (auto& o : result.suites) {
    const bool decided_by_search = is_tuned(o.status) || o.status == SuiteStatus::InferredInfeasible;
    if (spec.prune && decided_by_search && o.cost_lower_bound > chosen_cost) {
      SuiteOutcome fresh;
      fresh.suite = o.suite;
      fresh.status = SuiteStatus::Pruned;
      fresh.cost_lower_bound = o.cost_lower_bound;
      fresh.directory = o.directory;
      o = fresh;
    }
    if (is_tuned(o.status)) {
      ++result.tuned;
      if (recorded.count(o.suite.id)) ++result.tuned_from_log;
      if (o.converged) ++result.converged;
    }
    if (o.status == SuiteStatus::TuningLimited) ++result.tuning_limited;
    if (o.status == SuiteStatus::Pruned) ++result.pruned;
    if (o.status == SuiteStatus::InferredInfeasible) ++result.inferred;
    if (o.status == SuiteStatus::OverBudget) ++result.over_budget;
  }
  std::vector<std::array<double, 2>> points;
  std::vector<int> index;
  for (std::size_t i = 0; i < result.suites.size(); ++i)
    if (is_tuned(result.suites[i].status)) {
      points.push_back({result.suites[i].total_cost, accuracy_measure(spec, result.suites[i])});
      index.push_back(static_cast<int>(i));
    }
  for (int p : pareto_front(points)) result.pareto.push_back(index[static_cast<std::size_t>(p)]);
}

}  // namespace

SelectionResult run_selection(const SelectionSpec& spec, const SearchOptions& options) {
  SelectionResult result;
  result.name = spec.name;
  result.currency = spec.catalog.currency;
  const std::vector<Suite> suites = enumerate_suites(spec);
  if (suites.empty()) throw InvalidArgument("selection " + spec.file.string() + ": no suite to evaluate");
  result.input_hash = tuning::input_hash(suite_study(spec, suites.front()));
  result.suites = outcomes_by_lower_bound(spec, suites);
  const parallel::Cluster& cluster = *options.cluster;
  if (cluster.distributed()) {
    if (options.jobs > 1) throw InvalidArgument("--jobs: in an MPI job every rank tunes one suite at a time");
    // The ranks on one machine share its cores.
    const unsigned threads =
        options.threads
            ? options.threads
            : std::max(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(cluster.local_size()));
    if (!cluster.is_root()) {
      serve_suites(spec, options, result.suites, threads);
      return SelectionResult{};
    }
    fs::create_directories(options.out);
    OutcomeLog log(options.out / "outcomes.csv", result.input_hash, options.resume, spec.target.metric.has_value());
    DistributedSearch(spec, options, log, result, threads).run();
    classify(spec, log.recorded(), result);
    return result;
  }
  fs::create_directories(options.out);
  OutcomeLog log(options.out / "outcomes.csv", result.input_hash, options.resume, spec.target.metric.has_value());
  Search(spec, options, log, result).run();
  classify(spec, log.recorded(), result);
  return result;
}

}  // namespace navtune::selection
