#include "navtune/core/error.hpp"
#include "navtune/core/rng.hpp"
#include "navtune/core/version.hpp"
#include "navtune/eval/statistics.hpp"
#include "navtune/parallel/bytes.hpp"
#include "navtune/tuning/multistart.hpp"
#include "navtune/tuning/tuner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

namespace navtune::tuning {
namespace {

using Clock = std::chrono::steady_clock;

/// A start for one candidate: values by name, and where they came from.
struct WarmStart {
  double period;
  std::map<std::string, double> values;
};

void put_metrics(parallel::ByteWriter& out, const eval::Metrics& m) {
  out.put(static_cast<std::uint64_t>(m.samples)).put(static_cast<std::uint64_t>(m.interpolated));
  for (const auto* a : {&m.mse, &m.rmse, &m.max_abs})
    for (double v : *a) out.put(v);
  out.put(m.final_position_error).put(m.nees_mean).put(m.nees_dof).put(std::uint8_t{m.nees_from_diagonal});
  out.put(static_cast<std::uint64_t>(m.parts.size()));
  for (const auto& p : m.parts) out.put(p.name).put(p.updates).put(p.nis_mean).put(p.nis_dof).put(p.rejected_fraction);
  // The horizontal errors: pooled over seeds into the summary's accuracy (CEP, 2DRMS, ...).
  out.put(m.horizontal_errors).put(m.error_times);
  const eval::HorizontalAccuracy& h = m.horizontal;
  out.put(static_cast<std::uint64_t>(h.samples)).put(h.drms2).put(h.cep50).put(h.cep95).put(h.max).put(h.final);
  // The consistency sums, pooled over the seeds after the gather.
  out.put(m.nees_horizontal).put(m.nees_pose).put(static_cast<std::uint64_t>(m.innovations.size()));
  for (const auto& p : m.innovations) {
    out.put(p.name).put(p.nis.updates).put(p.nis.rejected).put(p.nis.nis_sum).put(p.nis.dof_sum);
    out.put(std::uint8_t{p.innovations}).put(static_cast<std::uint64_t>(p.components.size()));
    for (const auto& c : p.components) {
      out.put(c.state)
          .put(c.skipped)
          .put(c.samples)
          .put(c.sum)
          .put(c.squares)
          .put(c.lag_products)
          .put(c.first_sums)
          .put(c.last_sums);
      out.put(static_cast<std::uint64_t>(c.lag_pairs.size()));
      for (std::uint64_t n : c.lag_pairs) out.put(n);
    }
  }
}

eval::Metrics get_metrics(parallel::ByteReader& in) {
  eval::Metrics m;
  m.samples = in.get<std::uint64_t>();
  m.interpolated = in.get<std::uint64_t>();
  for (auto* a : {&m.mse, &m.rmse, &m.max_abs})
    for (double& v : *a) v = in.get<double>();
  m.final_position_error = in.get<double>();
  m.nees_mean = in.get<double>();
  m.nees_dof = in.get<int>();
  m.nees_from_diagonal = in.get<std::uint8_t>() != 0;
  m.parts.resize(in.get<std::uint64_t>());
  for (auto& p : m.parts) {
    p.name = in.text();
    p.updates = in.get<std::uint64_t>();
    p.nis_mean = in.get<double>();
    p.nis_dof = in.get<double>();
    p.rejected_fraction = in.get<double>();
  }
  m.horizontal_errors = in.doubles();
  m.error_times = in.doubles();
  eval::HorizontalAccuracy& h = m.horizontal;
  h.samples = in.get<std::uint64_t>();
  h.drms2 = in.get<double>();
  h.cep50 = in.get<double>();
  h.cep95 = in.get<double>();
  h.max = in.get<double>();
  h.final = in.get<double>();
  m.nees_horizontal = in.doubles();
  m.nees_pose = in.doubles();
  m.innovations.resize(in.get<std::uint64_t>());
  for (auto& p : m.innovations) {
    p.name = in.text();
    p.nis.updates = in.get<std::uint64_t>();
    p.nis.rejected = in.get<std::uint64_t>();
    p.nis.nis_sum = in.get<double>();
    p.nis.dof_sum = in.get<std::uint64_t>();
    p.innovations = in.get<std::uint8_t>() != 0;
    p.components.resize(in.get<std::uint64_t>());
    for (auto& c : p.components) {
      c.state = in.get<int>();
      c.skipped = in.get<std::uint64_t>();
      c.samples = in.get<std::uint64_t>();
      c.sum = in.get<double>();
      c.squares = in.get<double>();
      c.lag_products = in.doubles();
      c.first_sums = in.doubles();
      c.last_sums = in.doubles();
      c.lag_pairs.resize(in.get<std::uint64_t>());
      for (std::uint64_t& n : c.lag_pairs) n = in.get<std::uint64_t>();
    }
  }
  return m;
}

// The validation experiment (two runs over the same seeds). In an MPI job every rank runs the
// seeds i with i % size == rank and the per-seed metrics are gathered to every rank and
// summarised in seed order, which is what one process computes.
std::array<eval::RunSummary, 2> validate(const eval::ExperimentSpec& spec, const parallel::Cluster& cluster,
                                         unsigned threads) {
  if (!cluster.distributed()) {
    const eval::ExperimentResult v = eval::run_experiment(spec, threads);
    return {v.runs[0], v.runs[1]};
  }
  const std::size_t n = spec.seeds.size(), size = static_cast<std::size_t>(cluster.size());
  const std::vector<std::string> all = parallel::gather_checked(cluster, [&] {
    eval::ExperimentSpec mine = spec;
    mine.seeds.clear();
    for (std::size_t i = static_cast<std::size_t>(cluster.rank()); i < n; i += size)
      mine.seeds.push_back(spec.seeds[i]);
    parallel::ByteWriter out;
    if (mine.seeds.empty()) return out.take();
    const eval::ExperimentResult v = eval::run_experiment(mine, threads);
    for (const auto& run : v.runs)
      for (const auto& m : run.per_seed) put_metrics(out, m);
    return out.take();
  });
  std::array<std::vector<eval::Metrics>, 2> per_seed{std::vector<eval::Metrics>(n), std::vector<eval::Metrics>(n)};
  for (std::size_t r = 0; r < size; ++r) {
    parallel::ByteReader in(all[r]);
    for (std::size_t run = 0; run < 2; ++run)
      for (std::size_t i = r; i < n; i += size) per_seed[run][i] = get_metrics(in);
  }
  return {eval::summarise(spec.runs[0].label, spec.runs[0].group, std::move(per_seed[0])),
          eval::summarise(spec.runs[1].label, spec.runs[1].group, std::move(per_seed[1]))};
}

// One start's new evaluations (for the log) and every objective call (for the history), as one
// start of a spread search leaves them on its rank.
struct StartBuffer {
  std::vector<Evaluation> records;
  std::vector<std::pair<std::vector<double>, double>> calls;

  const Evaluation* find(const std::vector<double>& x, bool need_gradient) const {
    for (auto it = records.rbegin(); it != records.rend(); ++it)
      if (it->x == x && (!need_gradient || !it->gradient.empty())) return &*it;
    return nullptr;
  }
  std::string bytes() const {
    parallel::ByteWriter out;
    out.put(static_cast<std::uint64_t>(records.size()));
    for (const Evaluation& e : records) {
      out.put(e.candidate).put(e.period).put(e.x).put(e.value).put(e.gradient).put(e.measures);
      out.put(static_cast<std::uint64_t>(e.measure_gradients.size()));
      for (const auto& g : e.measure_gradients) out.put(g);
    }
    out.put(static_cast<std::uint64_t>(calls.size()));
    for (const auto& [x, v] : calls) out.put(x).put(v);
    return out.take();
  }
  static StartBuffer from(const std::string& bytes) {
    parallel::ByteReader in(bytes);
    StartBuffer b;
    b.records.resize(in.get<std::uint64_t>());
    for (Evaluation& e : b.records) {
      e.candidate = in.get<int>();
      e.period = in.get<double>();
      e.x = in.doubles();
      e.value = in.get<double>();
      e.gradient = in.doubles();
      e.measures = in.doubles();
      e.measure_gradients.resize(in.get<std::uint64_t>());
      for (auto& g : e.measure_gradients) g = in.doubles();
    }
    b.calls.resize(in.get<std::uint64_t>());
    for (auto& [x, v] : b.calls) {
      x = in.doubles();
      v = in.get<double>();
    }
    return b;
  }
};

// The study's parameter space over the training objective's stream. Which names are free is
// known only once the stream is prepared, so a start value naming no free parameter is found
// here and reported as the study's configuration error, where the study gave it.
ParameterSpace study_space(const StudySpec& spec, const TrainingObjective& training) {
  try {
    return ParameterSpace(training.base(), spec.free, training.stream(), spec.start_values);
  } catch (const UnknownStartValue& e) {
    const auto mark = spec.start_value_marks.find(e.name());
    if (mark == spec.start_value_marks.end()) throw;
    throw ConfigError(mark->second.file, mark->second.line, mark->second.column, "start_values." + e.name(),
                      e.problem());
  }
}

// Tunes Q/R at one resurfacing period and validates before/after on the held-out seeds.
class CandidateTuner {
 public:
  CandidateTuner(const StudySpec& spec, const RunOptions& options, EvaluationLog*& log, const std::string& hash,
                 std::vector<FreeParameter>& parameters)
      : spec_(spec), options_(options), log_(log), hash_(hash), parameters_(parameters) {}

  /// `warm`: the tuned values of other periods. The objective is multimodal in the variances and
  /// which basin the local optimiser from the study's own start ends in changes erratically with
  /// the period, so every warm start is screened with one objective evaluation at this period,
  /// and the optimiser runs from the best of them and from the study's own start; the better
  /// optimum is kept.
  TuneResult tune(int candidate, double period, const std::vector<WarmStart>& warm = {}) {
    sim::ScenarioSpec scenario = spec_.scenario;
    const bool resurfaces = scenario.resurfacing.mode != sim::ResurfacingMode::None;
    if (resurfaces && period > 0.0) scenario.resurfacing.period = period;
    TuneResult r;
    r.period = resurfaces ? scenario.resurfacing.period : 0.0;
    const parallel::Cluster& cluster = *options_.cluster;
    // Several starts run spread over the ranks (one process takes the same path), each rank
    // replaying every training seed; a single start shares each evaluation's seeds among them.
    const bool spread_starts = spec_.starts.count > 1 || !warm.empty();
    const TrainingObjective training(scenario, spec_.filter, spec_.training_seeds, spec_.objective, options_.threads,
                                     spread_starts ? parallel::Cluster::single() : cluster, spec_.gradient);
    const ParameterSpace space = study_space(spec_, training);
    if (!log_) {
      parameters_ = space.parameters();
      std::vector<std::string> names;
      for (const auto& p : parameters_) names.push_back(p.name);
      std::vector<std::string> measures;
      for (const Measure& m : spec_.objective.measures) measures.push_back(measure_name(m));
      owned_ = std::make_unique<EvaluationLog>(options_.out / "evaluations.csv", names, hash_, options_.resume, cluster,
                                               measures);
      log_ = owned_.get();
    }
    optim::Problem problem;
    problem.lower = space.lower();
    problem.upper = space.upper();
    problem.start = space.start();
    problem.has_gradient = true;
    int evaluations = 0, calls_here = 0;
    int iteration = 0, calls_at_run_start = 0;
    auto run_started = Clock::now();
    double best = std::numeric_limits<double>::infinity();
    std::map<std::vector<double>, double> value_at;
    const auto started = Clock::now();
    // While a start of a spread search runs: its new evaluations and every call, merged into the
    // log and the history in start order afterwards (so every rank count writes the same).
    std::optional<StartBuffer> buffer;
    const auto note_call = [&](const std::vector<double>& x, double value) {
      ++evaluations;
      value_at.emplace(x, value);
      r.history.push_back({evaluations, value});
      if (r.constraints.empty()) return;
      // The call's measures are in the log by now (merged or appended before the call returned).
      const Evaluation* e = log_->find(candidate, x, false);
      bool feasible = e != nullptr;
      for (std::size_t k = 0; feasible && k < r.constraints.size(); ++k) {
        ConsistencyConstraint at = r.constraints[k];
        at.training = e->measures[k];
        feasible = at.satisfied();
      }
      r.history_feasible.push_back(feasible);
    };
    const auto report_progress = [&](double value) {
      ++calls_here;
      best = std::min(best, value);
      if (!options_.progress) return;
      const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
      const double rate = elapsed > 0 ? calls_here / elapsed : 0.0;
      const int budget = spec_.optimizer.max_evaluations;
      const int max_iterations = spec_.optimizer.max_iterations;
      // The run ends at whichever limit comes first, the evaluations (counted per run) or,
      // for Ipopt, the iterations at the pace so far in this run.
      const int run_evaluations = calls_here - calls_at_run_start;
      double eta = rate > 0 ? std::max(0, budget - run_evaluations) / rate : 0.0;
      if (optim::has_iteration_limit(spec_.optimizer.optimizer) && iteration > 0) {
        const double per_iteration = std::chrono::duration<double>(Clock::now() - run_started).count() / iteration;
        eta = std::min(eta, std::max(0, max_iterations - iteration) * per_iteration);
      }
      ProgressReport report{candidate, r.period, calls_here, budget, value, best, rate, eta};
      report.iteration = iteration;
      report.max_iterations = max_iterations;
      options_.progress(report);
    };
    // The evaluation at x (objective and measures): recorded in the log or this start's buffer, or
    // computed and recorded there. The objective and every constraint at one x share it.
    const auto evaluation_at = [&](const std::vector<double>& x, bool need_gradient, bool& reused) {
      const Evaluation* cached = log_->find(candidate, x, need_gradient);
      if (!cached && buffer) cached = buffer->find(x, need_gradient);
      reused = cached != nullptr;
      if (cached) return *cached;
      const Evaluation e = evaluation_record(candidate, r.period, x, training.evaluate(space.from_x(x), need_gradient),
                                             space, need_gradient);
      if (buffer)
        buffer->records.push_back(e);
      else
        log_->append(e);
      return e;
    };
    problem.objective = [&](const std::vector<double>& x, std::vector<double>* grad) {
      bool reused = false;
      const Evaluation e = evaluation_at(x, grad != nullptr, reused);
      if (reused) log_->count_replay();
      const double value = e.value;
      if (grad) *grad = e.gradient;
      if (buffer)
        buffer->calls.push_back({x, value});
      else
        note_call(x, value);
      report_progress(value);
      return value;
    };
    r.constraints =
        consistency_constraints(spec_.objective.measures, spec_.training_seeds.size(), spec_.objective.measure_band);
    add_band_constraints(problem, r.constraints, [&](const std::vector<double>& x, bool with_gradient) {
      bool reused = false;
      return evaluation_at(x, with_gradient, reused);
    });
    // The best warm start at this period (one evaluation each; the first of equals wins).
    std::vector<double> warm_x;
    double warm_value = std::numeric_limits<double>::infinity();
    for (const WarmStart& w : warm) {
      std::map<std::string, double> values = spec_.start_values;
      for (const auto& [k, v] : w.values) values[k] = v;
      const std::vector<double> x = ParameterSpace(training.base(), spec_.free, training.stream(), values).start();
      const double value = problem.objective(x, nullptr);
      if (value < warm_value) {
        warm_value = value;
        warm_x = x;
      }
    }
    // A new run starts when the iteration count goes back (Ipopt starts each at 0, NLopt at 1).
    const optim::Observer observer = [&](int it, double, double) {
      if (it <= iteration) {
        calls_at_run_start = calls_here;
        run_started = Clock::now();
      }
      iteration = it;
      return true;
    };
    StartSpread spread;
    spread.cluster = &cluster;
    spread.begin = [&](std::size_t) { buffer.emplace(); };
    spread.finish = [&](std::size_t) {
      const std::string bytes = buffer->bytes();
      buffer.reset();
      return bytes;
    };
    spread.merge = [&](std::size_t, const std::string& bytes) {
      const StartBuffer b = StartBuffer::from(bytes);
      for (const Evaluation& e : b.records) log_->append(e);
      for (const auto& [x, value] : b.calls) note_call(x, value);
    };
    std::vector<std::vector<double>> warm_starts;
    if (!warm_x.empty()) warm_starts.push_back(warm_x);
    r.search = search(problem, space.parameters(), warm_starts, spec_.screening, spec_.starts, spec_.optimizer,
                      observer, spread_starts ? &spread : nullptr);
    r.optimizer = r.search.chosen_with_totals();
    const std::vector<double> chosen_start = r.search.best().start;
    r.initial = space.from_x(chosen_start);
    r.tuned = space.from_x(r.optimizer.x);
    const auto before = value_at.find(chosen_start);
    r.training_before = before != value_at.end() ? before->second : problem.objective(chosen_start, nullptr);
    r.training_after = r.optimizer.value;
    if (!r.constraints.empty()) {
      bool reused = false;
      const Evaluation at = evaluation_at(r.optimizer.x, false, reused);
      for (std::size_t k = 0; k < r.constraints.size(); ++k) r.constraints[k].training = at.measures[k];
    }
    r.gradient_memory = training.planned_memory();
    r.tuned_filter = tuned_filter(spec_.filter, training.stream(), training.sensors(), r.tuned);
    r.tuned_filter.tuned_on = filter::TunedOn{spec_.name, scenario.name, scenario.preset, {}};

    // Held-out validation: the configured (hand-set) filter and the tuned one, same seeds.
    eval::ExperimentSpec validation;
    validation.name = spec_.name + " validation";
    validation.seeds = spec_.validation_seeds;
    validation.runs.push_back({"configured", "", scenario, spec_.filter});
    validation.runs.push_back({"tuned", "", scenario, r.tuned_filter});
    const std::array<eval::RunSummary, 2> v = validate(validation, cluster, options_.threads);
    r.validation_before = v[0];
    r.validation_after = v[1];
    r.horizontal_upper = eval::upper_bound(eval::horizontal_mse(r.validation_after));
    r.feasible = target_violation(spec_.period, r.validation_after) <= 0.0;
    return r;
  }

 private:
  const StudySpec& spec_;
  const RunOptions& options_;
  EvaluationLog*& log_;
  const std::string& hash_;
  std::vector<FreeParameter>& parameters_;
  std::unique_ptr<EvaluationLog> owned_;
};

double readable_period(double t) { return std::round(t * 1000.0) / 1000.0; }

}  // namespace

double target_violation(const PeriodSearch& ps, const eval::RunSummary& validation) {
  double v = -std::numeric_limits<double>::infinity();
  if (std::isfinite(ps.target_horizontal_mse))
    v = (eval::upper_bound(eval::horizontal_mse(validation)) - ps.target_horizontal_mse) / ps.target_horizontal_mse;
  for (std::size_t a = 0; a < 3; ++a)
    if (const auto& t = ps.target_axis_mse[a]) v = std::max(v, (eval::upper_bound(validation.mse[a]) - *t) / *t);
  if (const auto& b = ps.target_metric)
    v = std::max(v, (eval::metric_value(validation.horizontal, b->metric) - b->max) / b->max);
  return v;
}

std::vector<double> grid_periods(const PeriodSearch& search) {
  std::vector<double> g = search.grid;
  if (g.empty()) {
    if (!(search.step > 0.0)) throw InvalidArgument("period search: method grid needs a list of periods or a step");
    for (std::int64_t k = 0;; ++k) {
      const double t = readable_period(search.lower + static_cast<double>(k) * search.step);
      if (t > search.upper + 1e-9) break;
      g.push_back(t);
    }
    if (g.back() < search.upper) g.push_back(search.upper);
  }
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  for (double t : g)
    if (!(t > 0.0)) throw InvalidArgument("period search: grid periods must be positive");
  return g;
}

std::string input_hash(const StudySpec& spec) {
  std::string all = std::string("navtune ") + kVersion + "\n";
  for (const auto& f : spec.inputs) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    all += f.filename().string() + "\n" + ss.str() + "\n";
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(all)));
  return buf;
}

filter::FilterConfig tuned_filter(const filter::FilterConfig& base, const filter::MeasurementStream& stream,
                                  const std::vector<log::SensorSeries>& sensors, const FilterParameters& tuned) {
  filter::FilterConfig cfg = base;
  cfg.base.process_noise_covariance = tuned.process_noise_diagonal.asDiagonal();
  cfg.ukf = {tuned.sigma_points[0], tuned.sigma_points[1], tuned.sigma_points[2]};
  for (int k = 0; k < kStateSize; ++k)
    cfg.base.initial_estimate_covariance(k, k) = tuned.initial_covariance_diagonal[k];
  for (std::size_t i = 0; i < cfg.inputs.size(); ++i) {
    filter::InputConfig& in = cfg.inputs[i];
    const auto s =
        std::find_if(sensors.begin(), sensors.end(), [&](const auto& x) { return x.info.name == in.sensor; });
    if (s == sensors.end()) throw InvalidArgument(in.parameter + ": the log has no sensor '" + in.sensor + "'");
    const std::vector<int> states = filter::column_states(s->info.kind);
    // R from each message (a recording): per sample even when every message happens to carry the
    // same covariance (the stream then keeps one variance per part).
    const bool from_messages =
        in.covariance_source == filter::CovarianceSource::Message ||
        (in.covariance_source == filter::CovarianceSource::Automatic && s->info.per_sample_covariance);
    const bool per_sample =
        from_messages || std::any_of(stream.parts.begin(), stream.parts.end(), [&](const auto& part) {
          return part.input == static_cast<int>(i) && part.per_sample_covariance;
        });
    if (per_sample) {
      // R varies per sample (each message's covariance, a differential pose's dt): navtune has no
      // variances to write, and robot_localization takes R from the messages anyway.
      for (std::size_t p = 0; p < stream.parts.size(); ++p)
        if (stream.parts[p].input == static_cast<int>(i) && tuned.measurement_scale[p] != 1.0)
          throw InvalidArgument("R of " + stream.parts[p].name +
                                " varies per sample, so a tuned scale of it cannot be written as variances; "
                                "free process_noise (Q) instead, which robot_localization's parameters hold");
      continue;
    }
    // Base variances per column, as prepare_measurements derived them...
    std::vector<double> var(states.size(), 0.0);
    const std::vector<double>* stds = in.covariance_source == filter::CovarianceSource::NoiseStd ? &s->info.noise_std
                                      : in.covariance_source == filter::CovarianceSource::ReportedStd
                                          ? &s->info.reported_std
                                          : nullptr;
    for (std::size_t c = 0; c < var.size(); ++c)
      var[c] = (stds ? (*stds)[c] * (*stds)[c] : in.variances[c]) * in.covariance_scale;
    // ... then each part's tuned scale on the columns it measures.
    for (std::size_t p = 0; p < stream.parts.size(); ++p) {
      const filter::MeasurementPart& part = stream.parts[p];
      if (part.input != static_cast<int>(i)) continue;
      for (int k : part.indices) {
        if (part.forced[k]) continue;  // two_d_mode's zeros: not the sensor's column
        const auto c = std::find(states.begin(), states.end(), k);
        if (c != states.end())
          var[static_cast<std::size_t>(c - states.begin())] = part.variance[k] * tuned.measurement_scale[p];
      }
    }
    in.covariance_source = filter::CovarianceSource::Variances;
    in.variances = var;
    in.covariance_scale = 1.0;
  }
  return cfg;
}

StudyResult run_study(const StudySpec& spec, const RunOptions& requested) {
  RunOptions options = requested;
  // The ranks of a job on one machine share its cores (each would take them all by default).
  if (options.threads == 0 && options.cluster->local_size() > 1)
    options.threads =
        std::max(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(options.cluster->local_size()));
  if (spec.recordings)
    throw InvalidArgument("study '" + spec.name + "' is on recordings: run it with run_recording_study");
  StudyResult result;
  result.name = spec.name;
  result.input_hash = input_hash(spec);
  EvaluationLog* log = nullptr;
  CandidateTuner tuner(spec, options, log, result.input_hash, result.parameters);
  if (spec.period.mode == PeriodSearch::Mode::Fixed) {
    result.candidates.push_back(tuner.tune(0, 0.0));
    result.candidates.back().feasible = true;
    result.chosen = 0;
    return result;
  }
  result.period_searched = true;
  result.period_method = spec.period.method;
  result.target_horizontal_mse = spec.period.target_horizontal_mse;
  const PeriodSearch& ps = spec.period;
  auto tune_at = [&](double period) -> const TuneResult& {
    for (const auto& c : result.candidates)
      if (c.period == period) return c;
    if (static_cast<int>(result.candidates.size()) >= ps.max_candidates)
      throw InvalidArgument("period search: more than " + std::to_string(ps.max_candidates) +
                            " candidates (raise max_candidates)");
    // Every period tuned so far offers its optimum as a start, the nearest first (ties: the
    // shorter); the tuner screens them at this period and optimises from the best.
    std::vector<const TuneResult*> order;
    for (const auto& c : result.candidates) order.push_back(&c);
    std::stable_sort(order.begin(), order.end(), [&](const TuneResult* a, const TuneResult* b) {
      const double da = std::abs(a->period - period), db = std::abs(b->period - period);
      return da != db ? da < db : a->period < b->period;
    });
    std::vector<WarmStart> warm;
    for (const TuneResult* c : order) {
      const std::vector<double> flat = to_vector(c->tuned);
      WarmStart w{c->period, {}};
      for (const auto& p : result.parameters) w.values[p.name] = p.value_in(flat);
      warm.push_back(std::move(w));
    }
    result.candidates.push_back(tuner.tune(static_cast<int>(result.candidates.size()), period, warm));
    return result.candidates.back();
  };
  auto bisect = [&](double lo, double hi) {
    while (hi - lo > ps.tolerance && static_cast<int>(result.candidates.size()) < ps.max_candidates) {
      const double mid = readable_period(0.5 * (lo + hi));
      if (mid <= lo || mid >= hi) break;
      (tune_at(mid).feasible ? lo : hi) = mid;
    }
  };
  if (ps.method == "bisection") {
    // Brackets the longest feasible period and halves the bracket: relies on feasibility being
    // monotone in the period, which the tuned MSE is only roughly (see the README; `grid` does not).
    // The shortest period first: its tuned values are the warm start for the longer ones.
    if (!tune_at(ps.lower).feasible) {
    } else if (tune_at(ps.upper).feasible) {
    } else {
      bisect(ps.lower, ps.upper);
    }
  } else if (ps.method == "grid") {
    // Every grid period, shortest first (each screened against the optima of all shorter ones);
    // the answer is the longest feasible one, whatever the candidates between.
    const std::vector<double> grid = grid_periods(ps);
    int longest = -1;
    for (std::size_t i = 0; i < grid.size(); ++i)
      if (tune_at(grid[i]).feasible) longest = static_cast<int>(i);
    if (ps.refine && longest >= 0 && longest + 1 < static_cast<int>(grid.size()))
      bisect(grid[static_cast<std::size_t>(longest)], grid[static_cast<std::size_t>(longest) + 1]);
  } else {
    // Derivative-free: maximise the period subject to the targets (one tuning per evaluation).
    optim::Problem p;
    p.lower = {ps.lower};
    p.upper = {ps.upper};
    p.start = {0.5 * (ps.lower + ps.upper)};
    p.has_gradient = false;
    p.objective = [&](const std::vector<double>& x, std::vector<double>*) { return -x[0] / ps.upper; };
    p.constraints.push_back([&](const std::vector<double>& x, std::vector<double>*) {
      return target_violation(ps, tune_at(readable_period(x[0])).validation_after);
    });
    optim::Settings s;
    s.optimizer = ps.method;
    s.max_evaluations = ps.max_candidates;
    s.relative_tolerance = ps.tolerance / ps.upper;
    optim::minimise(p, s);
  }
  result.chosen = -1;
  for (std::size_t i = 0; i < result.candidates.size(); ++i) {
    const auto& c = result.candidates[i];
    if (c.feasible && (result.chosen < 0 || c.period > result.candidates[result.chosen].period))
      result.chosen = static_cast<int>(i);
  }
  return result;
}

}  // namespace navtune::tuning
