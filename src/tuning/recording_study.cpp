#include "navtune/tuning/recording_study.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/filter/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navtune::tuning {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

struct RecordingEvaluator::Model {
  filter::FilterConfig config;
  filter::MeasurementStream stream;
  filter::Schedule schedule;
  std::vector<double> ref_t, ref_x, ref_y;  // the reference samples (ENU), empty without one

  filter::FilterConfig configured(const FilterParameters& p) const {
    filter::FilterConfig c = config;
    c.base.process_noise_covariance = p.process_noise_diagonal.asDiagonal();
    c.base.initial_estimate_covariance.diagonal() = p.initial_covariance_diagonal;
    c.ukf = {p.sigma_points[0], p.sigma_points[1], p.sigma_points[2]};
    return c;
  }
};

namespace {

using Model = RecordingEvaluator::Model;

// One forward run: the published x, y per row, and the corrections' statistics in [from, to].
class WindowObserver final : public filter::ScheduleObserver {
 public:
  WindowObserver(const Model& model, double from, double to)
      : model_(model), from_(from), to_(to), parts_(model.stream.parts.size()), innovations_(model.stream) {
    x_.resize(model.schedule.publish_times.size());
    y_.resize(model.schedule.publish_times.size());
  }
  void corrected(std::size_t measurement, const filter::CorrectionResult& r) override {
    const double t = model_.stream.time[measurement];
    if (t < from_ || t > to_) return;
    parts_[model_.stream.part[measurement]].add(r.accepted, r.mahalanobis_squared, r.measured_count);
    innovations_.add(model_.stream.part[measurement], r);
    if (!r.accepted) return;
    // As ReplayObjective's InnovationNll: an accepted update without finite entries counts with 0.
    ++accepted_;
    if (r.measured_count > 0) {
      if (!std::isfinite(r.log_det_innovation_covariance)) defined_ = false;
      nll_sum_ += 0.5 * (r.log_det_innovation_covariance + r.mahalanobis_squared);
    }
  }
  void published(std::size_t row, const filter::StateFilter& f) override {
    if (!filter::healthy(f)) defined_ = false;
    x_[row] = f.state()[0];
    y_[row] = f.state()[1];
  }
  void mark_undefined() { defined_ = false; }
  bool defined() const { return defined_; }
  const std::vector<filter::PartStatistics>& parts() const { return parts_; }
  std::vector<eval::PartSums> innovations() const { return innovations_.finish(parts_); }
  std::size_t accepted() const { return accepted_; }
  double nll() const { return accepted_ > 0 ? nll_sum_ / static_cast<double>(accepted_) : 0.0; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  const Model& model_;
  double from_, to_;
  std::vector<filter::PartStatistics> parts_;
  eval::InnovationRecorder innovations_;  // the consistency tests' sums over the window
  std::vector<double> x_, y_;
  std::size_t accepted_ = 0;
  double nll_sum_ = 0.0;
  bool defined_ = true;
};

WindowObserver run(const Model& model, const FilterParameters& p, double from, double to) {
  if (p.measurement_scale.size() != model.stream.parts.size())
    throw InvalidArgument("filter parameters: expected " + std::to_string(model.stream.parts.size()) +
                          " measurement scales");
  const filter::FilterConfig config = model.configured(p);
  filter::MeasurementFeed feed(model.stream, p.measurement_scale);
  const std::unique_ptr<filter::StateFilter> f = filter::make_filter(config);
  WindowObserver observer(model, from, to);
  filter::run_schedule(model.schedule, feed, *f, observer, nullptr);
  if (f->failed_factorizations() > 0) observer.mark_undefined();
  return observer;
}

// Reference samples stamped in [from, to] within the published rows' span, with the estimate
// interpolated linearly between the rows around each stamp: (reference, estimate) pairs.
struct Pairs {
  std::vector<std::pair<double, double>> reference, estimate;
  std::vector<double> t;
};

Pairs pairs_in(const Model& model, const WindowObserver& run, double from, double to) {
  Pairs out;
  const std::vector<double>& rows = model.schedule.publish_times;
  for (std::size_t i = 0; i < model.ref_t.size(); ++i) {
    const double t = model.ref_t[i];
    if (t < from || t > to || rows.empty() || t < rows.front() || t > rows.back()) continue;
    const auto hi = static_cast<std::size_t>(std::lower_bound(rows.begin(), rows.end(), t) - rows.begin());
    double ex, ey;
    if (rows[hi] == t || hi == 0) {
      ex = run.x()[hi];
      ey = run.y()[hi];
    } else {
      const std::size_t lo = hi - 1;
      const double w = (t - rows[lo]) / (rows[hi] - rows[lo]);
      ex = run.x()[lo] + w * (run.x()[hi] - run.x()[lo]);
      ey = run.y()[lo] + w * (run.y()[hi] - run.y()[lo]);
    }
    out.reference.emplace_back(model.ref_x[i], model.ref_y[i]);
    out.estimate.emplace_back(ex, ey);
    out.t.push_back(t);
  }
  return out;
}

}  // namespace

std::pair<double, double> Alignment2D::apply(double x, double y) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * x - s * y + tx, s * x + c * y + ty};
}

Alignment2D fit_alignment(const std::vector<std::pair<double, double>>& reference,
                          const std::vector<std::pair<double, double>>& estimate) {
  const std::size_t n = reference.size();
  if (n < 2 || estimate.size() != n)
    throw InvalidArgument(
        "reference alignment: needs at least two reference samples within the estimate's span, found " +
        std::to_string(std::min(n, estimate.size())));
  double qx = 0, qy = 0, px = 0, py = 0;
  for (std::size_t i = 0; i < n; ++i) {
    qx += reference[i].first;
    qy += reference[i].second;
    px += estimate[i].first;
    py += estimate[i].second;
  }
  const double inv = 1.0 / static_cast<double>(n);
  qx *= inv;
  qy *= inv;
  px *= inv;
  py *= inv;
  // theta maximises sum <R q_i', p_i'> over the centred pairs.
  double dot = 0, cross = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = reference[i].first - qx, ay = reference[i].second - qy;
    const double bx = estimate[i].first - px, by = estimate[i].second - py;
    dot += ax * bx + ay * by;
    cross += ax * by - ay * bx;
  }
  Alignment2D a;
  a.theta = std::atan2(cross, dot);
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  a.tx = px - (c * qx - s * qy);
  a.ty = py - (s * qx + c * qy);
  return a;
}

RecordingEvaluator::RecordingEvaluator(const filter::FilterConfig& config, const log::MeasurementLog& log,
                                       std::string reference)
    : model_(std::make_unique<Model>()) {
  Model& m = *model_;
  m.config = config;
  if (!reference.empty()) {
    for (const auto& in : config.inputs)
      if (in.sensor == reference)
        throw InvalidArgument("reference: the filter fuses '" + reference + "' (" + in.parameter +
                              "), so it is no independent reference; remove that input or choose another sensor");
    const log::SensorSeries* s = log.find(reference);
    if (!s) throw InvalidArgument("reference: the log has no sensor '" + reference + "'");
    if (s->info.kind != log::SensorKind::Position)
      throw InvalidArgument("reference: sensor '" + reference + "' is not a position sensor (a NavSatFix in ENU)");
    for (std::size_t r = 0; r < s->table.rows(); ++r) {
      m.ref_t.push_back(s->table.t[r]);
      m.ref_x.push_back(s->table.at(r, 0));
      m.ref_y.push_back(s->table.at(r, 1));
    }
  }
  m.stream = filter::prepare_measurements(config, log.sensors, log.manifest.transforms);
  if (m.stream.size() == 0) throw InvalidArgument("the filter fuses no measurement of '" + log.manifest.scenario + "'");
  m.schedule = filter::make_schedule(m.stream, config.frequency, config.sensor_timeout);
}

RecordingEvaluator::~RecordingEvaluator() = default;
RecordingEvaluator::RecordingEvaluator(RecordingEvaluator&&) noexcept = default;

const filter::MeasurementStream& RecordingEvaluator::stream() const { return model_->stream; }

double RecordingEvaluator::reference_objective(const FilterParameters& p, double from, double to) const {
  const WindowObserver r = run(*model_, p, from, to);
  if (!r.defined()) return kInf;
  const Pairs pairs = pairs_in(*model_, r, from, to);
  const Alignment2D a = fit_alignment(pairs.reference, pairs.estimate);
  double sum = 0.0;
  for (std::size_t i = 0; i < pairs.t.size(); ++i) {
    const auto [x, y] = a.apply(pairs.reference[i].first, pairs.reference[i].second);
    const double dx = pairs.estimate[i].first - x, dy = pairs.estimate[i].second - y;
    sum += dx * dx + dy * dy;
  }
  const double v = sum / static_cast<double>(pairs.t.size());
  return std::isfinite(v) ? v : kInf;
}

WindowScore RecordingEvaluator::score(const FilterParameters& p, double from, double to, double align_from,
                                      double align_to) const {
  const Model& m = *model_;
  const WindowObserver r = run(m, p, from, to);
  if (!r.defined())
    throw filter::FilterDivergence("the filter diverged scoring [" + shortest(from) + ", " + shortest(to) + "]");
  WindowScore w;
  w.from = from;
  w.to = to;
  for (std::size_t k = 0; k < m.stream.parts.size(); ++k)
    w.parts.push_back(eval::part_score(m.stream.parts[k].name, r.parts()[k]));
  w.innovations = r.innovations();
  w.corrections = r.accepted();
  w.nll = r.nll();
  if (!m.ref_t.empty()) {
    const Pairs fit = pairs_in(m, r, align_from, align_to);
    const Alignment2D a = fit_alignment(fit.reference, fit.estimate);
    const Pairs scored = pairs_in(m, r, from, to);
    double sum = 0.0;
    for (std::size_t i = 0; i < scored.t.size(); ++i) {
      const auto [x, y] = a.apply(scored.reference[i].first, scored.reference[i].second);
      const double dx = scored.estimate[i].first - x, dy = scored.estimate[i].second - y;
      sum += dx * dx + dy * dy;
      if (i + 1 == scored.t.size()) w.final_horizontal_error = std::hypot(dx, dy);
    }
    w.reference_samples = scored.t.size();
    if (w.reference_samples > 0) w.horizontal_rms = std::sqrt(sum / static_cast<double>(w.reference_samples));
  }
  return w;
}

double split_time(const log::MeasurementLog& log, double train_until) {
  const auto [a, b] = log::log_span(log);
  return a + train_until * (b - a);
}

namespace {

// The samples of `sensors` in the log stamped in [from, to], or (from, to] when `after`.
std::size_t samples_in(const log::MeasurementLog& log, const std::vector<std::string>& sensors, double from, double to,
                       bool after) {
  std::size_t n = 0;
  for (const std::string& name : sensors)
    if (const log::SensorSeries* s = log.find(name))
      for (double t : s->table.t) n += (after ? t > from : t >= from) && t <= to;
  return n;
}

}  // namespace

std::vector<RecordingWindow> recording_windows(const RecordingData& data, const filter::FilterConfig& filter) {
  std::vector<std::string> fused;
  for (const auto& in : filter.inputs)
    if (std::find(fused.begin(), fused.end(), in.sensor) == fused.end()) fused.push_back(in.sensor);
  const std::vector<std::string> reference =
      data.reference.empty() ? std::vector<std::string>{} : std::vector<std::string>{data.reference};
  const auto window = [&](bool training, bool validation, std::size_t index, double from, double to, bool after) {
    const log::MeasurementLog& log = (validation ? data.validate : data.train)[index].log;
    return RecordingWindow{training,
                           validation,
                           index,
                           from,
                           to,
                           samples_in(log, fused, from, to, after),
                           samples_in(log, reference, from, to, after)};
  };
  std::vector<RecordingWindow> windows;
  if (data.train_until > 0.0 && data.train.size() == 1) {
    const auto [a, b] = log::log_span(data.train.front().log);
    const double split = split_time(data.train.front().log, data.train_until);
    windows.push_back(window(true, false, 0, a, split, false));
    windows.push_back(window(false, false, 0, split, b, true));
    return windows;
  }
  for (std::size_t i = 0; i < data.train.size(); ++i) {
    const auto [a, b] = log::log_span(data.train[i].log);
    windows.push_back(window(true, false, i, a, b, false));
  }
  for (std::size_t i = 0; i < data.validate.size(); ++i) {
    const auto [a, b] = log::log_span(data.validate[i].log);
    windows.push_back(window(false, true, i, a, b, false));
  }
  return windows;
}

std::optional<std::string> window_shortfall(const RecordingWindow& w, const RecordingData& data) {
  const bool split = data.train_until > 0.0;
  const std::string& name = (w.validation_recording ? data.validate : data.train)[w.recording].name;
  const std::string role = w.training ? "training" : "held-out";
  const std::string where = split ? "the " + role + " window " + (w.training ? "[" : "(") + shortest(w.from) + ", " +
                                        shortest(w.to) + "] s of " + name
                                  : "the " + role + " recording " + name;
  if (w.measurements < kMinWindowMeasurements)
    return where + " holds " + std::to_string(w.measurements) + " samples of the sensors the filter fuses; at least " +
           std::to_string(kMinWindowMeasurements) + " are needed to score it";
  if (!data.reference.empty() && w.reference_samples < kMinWindowReferenceSamples)
    return where + " holds " + std::to_string(w.reference_samples) + " samples of the reference '" + data.reference +
           "'; at least " + std::to_string(kMinWindowReferenceSamples) +
           " are needed (the alignment fits three parameters on the training window)";
  return std::nullopt;
}

std::string window_key(const RecordingWindow& w, const RecordingData& data) {
  if (data.train_until > 0.0) return "recordings.split.train_until";
  return std::string(w.validation_recording ? "recordings.validate[" : "recordings.train[") +
         std::to_string(w.recording) + "]";
}

RecordingStudyResult run_recording_study(const StudySpec& spec, const RunOptions& options) {
  if (!spec.recordings) throw InvalidArgument("study '" + spec.name + "' names no recordings");
  const RecordingData& rd = *spec.recordings;
  if (rd.train.empty()) throw InvalidArgument("study '" + spec.name + "': no training recording");
  RecordingStudyResult result;
  result.name = spec.name;
  result.input_hash = input_hash(spec);
  const bool reference = !rd.reference.empty();
  // The reference is aligned on training data of the recording it is scored on: only a time split
  // has that (aligning a validation recording on itself would fit its own held-out data).
  if (reference && !(rd.train_until > 0.0))
    throw InvalidArgument("study '" + spec.name + "': a reference needs a time split (train_until)");
  if (rd.train_until > 0.0 && (rd.train.size() != 1 || !rd.validate.empty() || !(rd.train_until < 1.0)))
    throw InvalidArgument("study '" + spec.name +
                          "': a time split needs one training recording, no validation "
                          "recordings and train_until in (0, 1)");
  if (!(rd.train_until > 0.0) && rd.validate.empty())
    throw InvalidArgument("study '" + spec.name + "': no held-out data (validate recordings or a time split)");
  // Before anything is written (the study loader reports these at the key's line).
  for (const RecordingWindow& w : recording_windows(rd, spec.filter))
    if (const auto problem = window_shortfall(w, rd))
      throw InvalidArgument("study '" + spec.name + "': " + window_key(w, rd) + ": " + *problem);

  // The training parts: whole recordings, or the first part of a split one (the rest removed, so
  // the training objective cannot see it).
  std::vector<log::MeasurementLog> training_logs;
  if (rd.train_until > 0.0) {
    result.split_time = split_time(rd.train.front().log, rd.train_until);
    training_logs.push_back(log::truncate_log(rd.train.front().log, result.split_time));
  } else {
    for (const auto& r : rd.train) training_logs.push_back(r.log);
  }
  std::vector<RecordingEvaluator> evaluators;
  for (const auto& l : training_logs) evaluators.emplace_back(spec.filter, l, rd.reference);
  const filter::MeasurementStream& stream = evaluators.front().stream();
  // NIS constraints: `all` stands for every part of the filter; each band over the part's fused
  // entries in every training recording.
  ObjectiveOptions objective = spec.objective;
  objective.measures.clear();
  for (const Measure& m : spec.objective.measures) {
    if (m.part != kEveryPart) {
      objective.measures.push_back(m);
      continue;
    }
    for (const filter::MeasurementPart& part : stream.parts)
      if (std::find(objective.measures.begin(), objective.measures.end(), Measure::nis(part.name)) ==
          objective.measures.end())
        objective.measures.push_back(Measure::nis(part.name));
  }
  std::vector<ReplayObjective> likelihoods;
  if (!reference)
    for (const RecordingEvaluator& e : evaluators)
      likelihoods.emplace_back(spec.filter, e.stream(), log::Table{}, objective, spec.gradient);
  std::vector<double> nis_entries(objective.measures.size(), 0.0);
  for (std::size_t k = 0; k < objective.measures.size(); ++k)
    for (const RecordingEvaluator& e : evaluators)
      for (std::size_t i = 0; i < e.stream().size(); ++i)
        if (e.stream().parts[e.stream().part[i]].name == objective.measures[k].part)
          nis_entries[k] += static_cast<double>(e.stream().parts[e.stream().part[i]].indices.size());
  result.constraints =
      consistency_constraints(objective.measures, training_logs.size(), objective.measure_band, nis_entries);
  const FilterParameters configured = parameters_of(spec.filter, stream);
  const ParameterSpace space(configured, spec.free, stream, spec.start_values);
  result.parameters = space.parameters();
  std::vector<std::string> names;
  for (const auto& p : result.parameters) names.push_back(p.name);
  std::vector<std::string> measure_names;
  for (const Measure& m : objective.measures) measure_names.push_back(measure_name(m));
  EvaluationLog elog(options.out / "evaluations.csv", names, result.input_hash, options.resume,
                     parallel::Cluster::single(), measure_names);

  result.gradient = optim::uses_gradient(spec.optimizer.optimizer);
  if (result.gradient && reference)
    throw InvalidArgument(
        "the reference objective has no exact gradient: use a derivative-free optimiser (nlopt:LN_*)");
  // The objective and the measures averaged over the training recordings (in their order), with
  // the gradients when asked.
  const double n = static_cast<double>(training_logs.size());
  const auto add_into = [](FilterParameters& sum, const FilterParameters& g) {
    sum.process_noise_diagonal += g.process_noise_diagonal;
    sum.initial_covariance_diagonal += g.initial_covariance_diagonal;
    for (std::size_t k = 0; k < sum.measurement_scale.size(); ++k) sum.measurement_scale[k] += g.measurement_scale[k];
    for (std::size_t k = 0; k < 3; ++k) sum.sigma_points[k] += g.sigma_points[k];
  };
  const auto divide = [n](FilterParameters& sum) {
    sum.process_noise_diagonal /= n;
    sum.initial_covariance_diagonal /= n;
    for (double& s : sum.measurement_scale) s /= n;
    for (double& s : sum.sigma_points) s /= n;
  };
  auto evaluate = [&](const FilterParameters& p, bool with_gradient) {
    ReplayOutputs out;
    if (reference) {
      for (std::size_t i = 0; i < training_logs.size(); ++i)
        out.value += evaluators[i].reference_objective(p, -kInf, kInf);
      out.value /= n;
      return out;
    }
    for (std::size_t i = 0; i < likelihoods.size(); ++i) {
      const ReplayOutputs one = likelihoods[i].evaluate(p, with_gradient);
      out.value += one.value;
      if (i == 0) {
        out.measures = one.measures;
        out.gradient = one.gradient;
        out.measure_gradients = one.measure_gradients;
        continue;
      }
      for (std::size_t k = 0; k < one.measures.size(); ++k) out.measures[k] += one.measures[k];
      if (!with_gradient) continue;
      add_into(out.gradient, one.gradient);
      for (std::size_t k = 0; k < one.measures.size(); ++k)
        add_into(out.measure_gradients[k], one.measure_gradients[k]);
    }
    out.value /= n;
    for (double& m : out.measures) m /= n;
    if (with_gradient) {
      divide(out.gradient);
      for (FilterParameters& g : out.measure_gradients) divide(g);
    }
    return out;
  };

  optim::Problem problem;
  problem.lower = space.lower();
  problem.upper = space.upper();
  problem.start = space.start();
  problem.has_gradient = result.gradient;
  int evaluations = 0;
  double best = kInf;
  // The evaluation at x (objective and measures), from the log or computed and logged: the
  // objective and every constraint at one x share it.
  const auto evaluation_at = [&](const std::vector<double>& x, bool need_gradient, bool& reused) {
    const Evaluation* cached = elog.find(0, x, need_gradient);
    reused = cached != nullptr;
    if (cached) return *cached;
    const Evaluation e = evaluation_record(0, 0.0, x, evaluate(space.from_x(x), need_gradient), space, need_gradient);
    elog.append(e);
    return e;
  };
  problem.objective = [&](const std::vector<double>& x, std::vector<double>* grad) {
    bool reused = false;
    const Evaluation e = evaluation_at(x, grad != nullptr, reused);
    if (reused) elog.count_replay();
    const double value = e.value;
    if (grad) *grad = e.gradient;
    ++evaluations;
    best = std::min(best, value);
    result.history.push_back({evaluations, value});
    if (options.progress) {
      ProgressReport report{0, 0.0, evaluations, spec.optimizer.max_evaluations, value, best, 0.0, 0.0};
      report.max_iterations = spec.optimizer.max_iterations;
      options.progress(report);
    }
    return value;
  };
  add_band_constraints(problem, result.constraints, [&](const std::vector<double>& x, bool with_gradient) {
    bool reused = false;
    return evaluation_at(x, with_gradient, reused);
  });
  result.training_before = problem.objective(problem.start, nullptr);
  result.search = search(problem, space.parameters(), {}, spec.screening, spec.starts, spec.optimizer);
  result.optimizer = result.search.chosen_with_totals();
  result.initial = space.from_x(problem.start);
  result.tuned = space.from_x(result.optimizer.x);
  result.training_after = result.optimizer.value;
  if (!result.constraints.empty()) {
    bool reused = false;
    const Evaluation at = evaluation_at(result.optimizer.x, false, reused);
    for (std::size_t k = 0; k < result.constraints.size(); ++k) result.constraints[k].training = at.measures[k];
  }
  result.tuned_filter = tuned_filter(spec.filter, stream, training_logs.front().sensors, result.tuned);
  filter::TunedOn on{spec.name, rd.train.front().log.manifest.scenario, "", {}};
  for (const auto& t : rd.train) on.recordings.push_back(t.name);
  result.tuned_filter.tuned_on = on;

  // Held-out parts: the rest of a split recording (the filter runs the whole recording, the
  // alignment is the training part's), or whole validation recordings.
  struct Part {
    const RecordingLog* log;
    double from, to, align_from, align_to;
  };
  std::vector<Part> held_out;
  if (rd.train_until > 0.0) {
    held_out.push_back({&rd.train.front(), std::nextafter(result.split_time, kInf), kInf, -kInf, result.split_time});
  } else {
    for (const auto& r : rd.validate) held_out.push_back({&r, -kInf, kInf, -kInf, kInf});
  }
  for (const Part& part : held_out) {
    const RecordingEvaluator ev(spec.filter, part.log->log, rd.reference);
    const FilterParameters own = parameters_of(spec.filter, ev.stream());
    FilterParameters tuned = result.tuned;
    if (tuned.measurement_scale.size() != own.measurement_scale.size())
      throw InvalidArgument("recording '" + part.log->name +
                            "' gives the filter other measurement parts than training");
    const auto [a, b] = log::log_span(part.log->log);
    const std::string label =
        part.log->name + (rd.train_until > 0.0 ? ", after the first " +
                                                     shortest(std::round((result.split_time - a) * 10.0) / 10.0) + " s"
                                               : std::string());
    WindowScore before = ev.score(own, part.from, part.to, part.align_from, part.align_to);
    WindowScore after = ev.score(tuned, part.from, part.to, part.align_from, part.align_to);
    before.label = after.label = label;
    before.from = after.from = std::max(part.from, a) - a;
    before.to = after.to = std::min(part.to, b) - a;
    result.before.push_back(std::move(before));
    result.after.push_back(std::move(after));
  }
  std::vector<const std::vector<eval::PartSums>*> held_out_sums;
  for (const WindowScore& w : result.after) held_out_sums.push_back(&w.innovations);
  result.consistency = eval::assess_innovations(held_out_sums);
  return result;
}

}  // namespace navtune::tuning
