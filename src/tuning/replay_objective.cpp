#include "navtune/tuning/replay_objective.hpp"

#include "navtune/core/error.hpp"
#include "navtune/eval/pose_error.hpp"
#include "navtune/filter/adjoint.hpp"
#include "navtune/filter/checkpoint.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/filter/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

// The objective runs the schedule's steps through the configured filter (filter::run_schedule,
// as filter::replay does) and sums the errors with eval's PoseErrorSums; its gradient records the
// run on a tape and takes the same steps back (filter::AdjointSweep), checkpointed when the tape
// would exceed its bound (filter/checkpoint.hpp). Nothing here computes a filter step.
//
// Objective terms and their cotangents (n estimate rows, e = pose error at a row, angles wrapped):
//   Mse:   sum_k w_k mse_k          ->  xbar_k += 2 w_k e_k / n
//   NEES:  nw log(M / 6)^2, M = mean e^T u, u = P_pose^-1 e, c = 2 nw log(M/6) / M:
//          xbar_pose += (2c/n) u,   Pbar_pose -= (c/n) u u^T
//   InnovationNll: mean over accepted corrections of 0.5 (log det S + d^2) (weight 1 / count)
// R of part j is s_j R0_j, so d/ds_j = sum over its measurements of <Rbar, R0_j> (R0 diagonal);
// two_d_mode's forced entries are not scaled.
namespace navtune::tuning {

struct ReplayObjective::Model {
  ObjectiveOptions options;
  filter::FilterConfig config;
  filter::MeasurementStream stream;
  filter::Schedule schedule;
  GradientOptions gradient;
  filter::SegmentPlan segments;        // of the gradient's tape under gradient.tape_memory_bytes
  std::vector<eval::Pose> truth_pose;  // per estimate row
  // Per measure: the part index of a NIS (the stream's parts), none for a NEES.
  std::vector<std::size_t> measure_parts;
  bool uses_errors = false;  // Mse or NEES: needs truth
  bool uses_nees = false;
  bool uses_nll = false;

  filter::FilterConfig configured(const FilterParameters& p) const;
};

struct ReplayObjective::TapeBuffer {
  std::mutex mutex;
  filter::Tape tape;
  GradientMemory last;
};

namespace {

using Model = ReplayObjective::Model;

void check_parameters(const Model& model, const FilterParameters& p) {
  if (p.measurement_scale.size() != model.stream.parts.size())
    throw InvalidArgument("filter parameters: expected " + std::to_string(model.stream.parts.size()) +
                          " measurement scales (one per measurement part), found " +
                          std::to_string(p.measurement_scale.size()));
  if (!p.process_noise_diagonal.allFinite() || !p.initial_covariance_diagonal.allFinite() ||
      !std::all_of(p.measurement_scale.begin(), p.measurement_scale.end(), [](double s) { return std::isfinite(s); }))
    throw InvalidArgument("filter parameters: every value must be finite");
  if (model.config.type == filter::FilterType::Ukf) {
    const double alpha = p.sigma_points[0], kappa = p.sigma_points[1];
    if (!(alpha > 0.0) || !(alpha * alpha * (kStateSize + kappa) > 0.0) || !std::isfinite(p.sigma_points[2]))
      throw InvalidArgument("filter parameters: the UKF needs alpha > 0 and alpha^2 (15 + kappa) > 0");
  }
}

// The sums of one forward run; with `record`, also each row's e and u for the backward pass.
class ForwardSums final : public filter::ScheduleObserver {
 public:
  ForwardSums(const Model& model, bool record, std::vector<bool>* decisions)
      : model_(model), record_(record), decisions_(decisions) {
    if (record_) {
      errors_.reserve(model.schedule.publish_times.size());
      if (model.uses_nees) solutions_.reserve(model.schedule.publish_times.size());
      measure_solutions_.resize(model.options.measures.size());
      for (auto& u : measure_solutions_) u.reserve(model.schedule.publish_times.size());
    }
    measure_sums_.assign(model.options.measures.size(), 0.0);
    measure_dofs_.assign(model.options.measures.size(), 0.0);
  }

  void corrected(std::size_t measurement, const filter::CorrectionResult& r) override {
    if (decisions_) decisions_->push_back(r.accepted);
    if (!r.accepted) return;
    ++accepted_;
    if (r.measured_count > 0) {
      if (!std::isfinite(r.log_det_innovation_covariance)) defined_ = false;
      nll_sum_ += 0.5 * (r.log_det_innovation_covariance + r.mahalanobis_squared);
      for (std::size_t k = 0; k < model_.measure_parts.size(); ++k) {
        if (model_.measure_parts[k] != model_.stream.part[measurement]) continue;
        if (!std::isfinite(r.mahalanobis_squared)) measures_defined_ = false;
        measure_sums_[k] += r.mahalanobis_squared;
        measure_dofs_[k] += r.measured_count;
      }
    }
  }

  void published(std::size_t row, const filter::StateFilter& filter) override {
    if (!filter::healthy(filter)) defined_ = false;  // diverged: the objective is +inf there
    if (!model_.uses_errors) return;
    const eval::Pose& truth = model_.truth_pose[row];
    const eval::Pose e = eval::pose_error(filter.state().head<6>(), truth);
    sums_.add(e);
    if (record_) errors_.push_back(e);
    if (model_.uses_nees) {
      eval::Pose u;
      if (!sums_.add_nees(e, filter.covariance().topLeftCorner<6, 6>(), &u)) defined_ = false;
      if (record_) solutions_.push_back(u);
    }
    for (std::size_t k = 0; k < model_.options.measures.size(); ++k)
      if (nees_dof(model_.options.measures[k]) > 0) add_measure(k, e, filter.covariance());
  }

  // The objective and the coefficients its backward pass needs.
  double value() {
    const ObjectiveOptions& options = model_.options;
    double value = 0.0;
    if (options.kind == ObjectiveOptions::Kind::Mse) {
      for (int k = 0; k < 6; ++k) value += options.axis_weights[static_cast<std::size_t>(k)] * sums_.mse(k);
    } else if (accepted_ > 0) {
      likelihood_weight_ = 1.0 / static_cast<double>(accepted_);
      value = nll_sum_ / static_cast<double>(accepted_);
    }
    if (model_.uses_nees) {
      const double mean_nees = sums_.nees_mean();
      const double log_ratio = std::log(mean_nees / 6.0);
      value += options.nees_weight * log_ratio * log_ratio;
      nees_coefficient_ = 2.0 * options.nees_weight * log_ratio / mean_nees;
      if (!(mean_nees > 0.0)) defined_ = false;
    }
    if (!defined_ || !std::isfinite(value)) {
      defined_ = false;
      value = std::numeric_limits<double>::infinity();
    }
    return value;
  }

  // The measures (+infinity each where undefined) and the coefficient of each sum: 1 / (rows dof)
  // for a NEES, 1 / (the part's fused entries) for a NIS.
  std::vector<double> measures() const {
    std::vector<double> out(measure_sums_.size());
    for (std::size_t k = 0; k < out.size(); ++k) {
      const double m = measure_sums_[k] * measure_coefficient(k);
      out[k] = measures_defined() && std::isfinite(m) ? m : std::numeric_limits<double>::infinity();
    }
    return out;
  }
  double measure_coefficient(std::size_t k) const {
    const int dof = nees_dof(model_.options.measures[k]);
    if (dof == 0) return 1.0 / measure_dofs_[k];  // no accepted correction of the part: infinite
    return 1.0 / (static_cast<double>(model_.schedule.publish_times.size()) * static_cast<double>(dof));
  }
  bool measures_defined() const { return defined_ && measures_defined_; }

  void mark_undefined() { defined_ = false; }
  bool defined() const { return defined_; }
  double likelihood_weight() const { return likelihood_weight_; }
  double nees_coefficient() const { return nees_coefficient_; }
  const std::vector<eval::Pose>& errors() const { return errors_; }
  const std::vector<eval::Pose>& solutions() const { return solutions_; }
  const std::vector<eval::Pose>& measure_solutions(std::size_t k) const { return measure_solutions_[k]; }

 private:
  // The row's NEES of measure k's block; u = P_B^-1 e_B kept (in a pose-sized vector) when recording.
  void add_measure(std::size_t k, const eval::Pose& e, const StateMatrix& p) {
    eval::Pose u = eval::Pose::Zero();
    double d2 = 0.0;
    bool ok = false;
    if (model_.options.measures[k].kind == Measure::Kind::NeesHorizontal) {
      Eigen::Vector2d u2;
      ok = eval::mahalanobis_squared<2>(e.head<2>(), p.topLeftCorner<2, 2>(), d2, &u2);
      u.head<2>() = u2;
    } else {
      ok = eval::mahalanobis_squared<6>(e, p.topLeftCorner<6, 6>(), d2, &u);
    }
    if (!ok) measures_defined_ = false;
    measure_sums_[k] += d2;
    if (record_) measure_solutions_[k].push_back(u);
  }

  const Model& model_;
  bool record_;
  std::vector<bool>* decisions_;
  eval::PoseErrorSums sums_;
  std::vector<eval::Pose> errors_, solutions_;
  std::vector<double> measure_sums_, measure_dofs_;
  std::vector<std::vector<eval::Pose>> measure_solutions_;
  bool measures_defined_ = true;
  std::size_t accepted_ = 0;
  double nll_sum_ = 0.0;
  bool defined_ = true;
  double likelihood_weight_ = 0.0;
  double nees_coefficient_ = 0.0;
};

// The cotangents of one output (the objective, or measure k) at each row, the likelihood weight of
// each correction, and the measurement covariances' cotangents summed into the parts' scales.
// Measure k (M = c sum_rows e_B^T u_B, c = 1 / (rows dof)): xbar_B += 2c u_B, Pbar_B -= c u_B u_B^T.
class BackwardTerms final : public filter::AdjointObserver {
 public:
  static constexpr std::size_t kObjective = static_cast<std::size_t>(-1);

  BackwardTerms(const Model& model, const ForwardSums& forward, std::size_t output = kObjective)
      : model_(model), forward_(forward), output_(output) {
    const double inverse_rows = 1.0 / static_cast<double>(model.schedule.publish_times.size());
    const bool mse = model.options.kind == ObjectiveOptions::Kind::Mse;
    for (int k = 0; k < 6; ++k)
      error_weight_[static_cast<std::size_t>(k)] =
          mse ? 2.0 * model.options.axis_weights[static_cast<std::size_t>(k)] * inverse_rows : 0.0;
    nees_weight_ = forward.nees_coefficient() * inverse_rows;
    scale_bar_.assign(model.stream.parts.size(), 0.0);
  }

  void published(std::size_t row, StateVector& x_bar, StateMatrix& p_bar) override {
    if (output_ != kObjective) {
      if (nees_dof(model_.options.measures[output_]) == 0) return;  // a NIS: its terms are the corrections'
      const double c = forward_.measure_coefficient(output_);
      const eval::Pose& u = forward_.measure_solutions(output_)[row];
      x_bar.head<6>() += (2.0 * c) * u;
      p_bar.topLeftCorner<6, 6>().noalias() -= c * (u * u.transpose());
      return;
    }
    if (!model_.uses_errors) return;
    const eval::Pose& e = forward_.errors()[row];
    for (int k = 0; k < 6; ++k) x_bar[k] += error_weight_[static_cast<std::size_t>(k)] * e[k];
    if (model_.uses_nees) {
      const eval::Pose& u = forward_.solutions()[row];
      x_bar.head<6>() += (2.0 * nees_weight_) * u;
      p_bar.topLeftCorner<6, 6>().noalias() -= nees_weight_ * (u * u.transpose());
    }
  }

  // The objective's likelihood, or a NIS measure's d^2 terms (M = c sum d^2: weight 2c on 0.5 d^2).
  filter::LikelihoodWeights likelihood_weights(std::size_t measurement) override {
    if (output_ == kObjective) {
      if (!model_.uses_nll) return {};
      return {forward_.likelihood_weight(), forward_.likelihood_weight()};
    }
    if (model_.measure_parts[output_] != model_.stream.part[measurement]) return {};
    return {0.0, 2.0 * forward_.measure_coefficient(output_)};
  }

  void measurement_covariance(std::size_t measurement, const filter::TapeRecord& record,
                              const filter::MeasurementMatrix& r_bar) override {
    const std::size_t part = model_.stream.part[measurement];
    const filter::MeasurementPart& spec = model_.stream.parts[part];
    std::array<int, kStateSize> idx;
    const int m = filter::indices_of(record.measured, idx);
    // R = scale R0 but for two_d_mode's forced variances: dR/dscale = R0 on the rest.
    double bar = 0.0;
    if (!spec.per_sample_covariance) {
      for (int k = 0; k < m; ++k)
        if (!spec.forced[idx[k]]) bar += r_bar(k, k) * spec.variance[idx[k]];
    } else {
      const double* r0 = model_.stream.covariance_of(measurement);
      const std::size_t n = spec.indices.size();
      std::array<std::size_t, kStateSize> position{};
      for (std::size_t a = 0; a < n; ++a) position[static_cast<std::size_t>(spec.indices[a])] = a;
      for (int k = 0; k < m; ++k) {
        for (int l = 0; l < m; ++l) {
          if (k == l && spec.forced[idx[k]]) continue;
          bar += r_bar(k, l) *
                 r0[position[static_cast<std::size_t>(idx[k])] * n + position[static_cast<std::size_t>(idx[l])]];
        }
      }
    }
    scale_bar_[part] += bar;
  }

  std::vector<double>& scale_bar() { return scale_bar_; }

 private:
  const Model& model_;
  const ForwardSums& forward_;
  std::size_t output_;
  std::array<double, 6> error_weight_{};
  double nees_weight_ = 0.0;
  std::vector<double> scale_bar_;
};

// One forward run of the configured filter (recording on `tape` when given; keeping the
// checkpoints of `segments` instead when given); a failed factorisation (the UKF's Cholesky)
// makes it undefined.
void run_forward(const Model& model, filter::StateFilter& filter, filter::MeasurementFeed& feed, ForwardSums& sums,
                 filter::Tape* tape, const filter::SegmentPlan* segments = nullptr,
                 std::vector<filter::Checkpoint>* checkpoints = nullptr) {
  if (segments) {
    *checkpoints = filter::run_with_checkpoints(model.schedule, *segments, feed, filter, sums);
  } else {
    filter::run_schedule(model.schedule, feed, filter, sums, tape);
  }
  if (filter.failed_factorizations() > 0) sums.mark_undefined();
}

void run_forward(const Model& model, const FilterParameters& p, filter::MeasurementFeed& feed, ForwardSums& sums) {
  const std::unique_ptr<filter::StateFilter> filter = filter::make_filter(model.configured(p));
  run_forward(model, *filter, feed, sums, nullptr);
}

void set_undefined(const FilterParameters& p, FilterParameters& gradient) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  gradient.process_noise_diagonal.setConstant(nan);
  gradient.initial_covariance_diagonal.setConstant(nan);
  gradient.measurement_scale.assign(p.measurement_scale.size(), nan);
  gradient.sigma_points = {nan, nan, nan};
}

}  // namespace

namespace {

// The measure's quantity and what it is of: ("nees", "horizontal"), ("nis", "pose1").
std::pair<std::string, std::string> measure_parts_of(const Measure& m) {
  if (m.kind == Measure::Kind::Nis) return {"nis", m.part};
  return {"nees", m.kind == Measure::Kind::NeesHorizontal ? "horizontal" : "pose"};
}

}  // namespace

std::string measure_name(const Measure& m) {
  const auto [quantity, of] = measure_parts_of(m);
  return quantity + "_" + of;
}

std::string measure_label(const Measure& m) {
  const auto [quantity, of] = measure_parts_of(m);
  return (quantity == "nis" ? "NIS/dof " : "NEES/dof ") + of;
}

int nees_dof(const Measure& m) {
  return m.kind == Measure::Kind::NeesHorizontal ? 2 : m.kind == Measure::Kind::NeesPose ? 6 : 0;
}

filter::FilterConfig ReplayObjective::Model::configured(const FilterParameters& p) const {
  filter::FilterConfig c = config;
  c.base.process_noise_covariance = p.process_noise_diagonal.asDiagonal();
  c.base.initial_estimate_covariance.diagonal() = p.initial_covariance_diagonal;
  c.ukf = {p.sigma_points[0], p.sigma_points[1], p.sigma_points[2]};
  return c;
}

ReplayObjective::ReplayObjective(const filter::FilterConfig& config, const filter::MeasurementStream& stream,
                                 const log::Table& truth, ObjectiveOptions options, GradientOptions gradient)
    : tape_(std::make_unique<TapeBuffer>()) {
  auto model = std::make_unique<Model>();
  Model& md = *model;
  md.options = options;
  for (double w : options.axis_weights) {
    if (!std::isfinite(w)) throw InvalidArgument("objective: axis weights must be finite");
  }
  if (!std::isfinite(options.nees_weight) || options.nees_weight < 0.0)
    throw InvalidArgument("objective: nees_weight must be finite and >= 0");
  const StateMatrix& q = config.base.process_noise_covariance;
  if (!(q - StateMatrix(q.diagonal().asDiagonal())).isZero(0.0))
    throw InvalidArgument("objective: process_noise_covariance must be diagonal to be tuned");
  if (stream.size() == 0) throw InvalidArgument("objective: the measurement stream is empty");
  md.uses_nll = options.kind == ObjectiveOptions::Kind::InnovationNll;
  md.uses_nees = options.nees_weight > 0.0;
  const bool nees_measures =
      std::any_of(options.measures.begin(), options.measures.end(), [](const Measure& m) { return nees_dof(m) > 0; });
  md.uses_errors = !md.uses_nll || md.uses_nees || nees_measures;
  for (const Measure& m : options.measures) {
    if (nees_dof(m) > 0) {
      md.measure_parts.push_back(static_cast<std::size_t>(-1));
      continue;
    }
    std::size_t part = 0;
    while (part < stream.parts.size() && stream.parts[part].name != m.part) ++part;
    if (part == stream.parts.size()) {
      std::string list;
      for (const auto& q : stream.parts) list += (list.empty() ? "" : ", ") + q.name;
      throw InvalidArgument("objective: no measurement part '" + m.part + "' for its NIS (the filter has " + list +
                            ")");
    }
    md.measure_parts.push_back(part);
  }
  if (md.uses_errors && truth.rows() == 0)
    throw InvalidArgument(std::string("objective: ") +
                          (!md.uses_nll   ? "the MSE objective"
                           : md.uses_nees ? "the NEES term"
                                          : "a consistency measure") +
                          " needs truth");
  if (md.uses_errors && truth.cols() != kStateSize) throw DataError("truth", 0, "expected the 15 state columns");
  md.config = config;
  md.stream = stream;
  md.schedule = filter::make_schedule(stream, config.frequency, config.sensor_timeout);
  if (md.schedule.publish_times.empty()) throw InvalidArgument("objective: the replay produces no estimate rows");
  md.gradient = gradient;
  md.segments = filter::plan_segments(md.schedule, md.stream, config.type, gradient.tape_memory_bytes);
  if (md.uses_errors) {
    md.truth_pose.reserve(md.schedule.publish_times.size());
    for (double t : md.schedule.publish_times) md.truth_pose.push_back(eval::truth_at(truth, t).head<6>());
  }
  model_ = std::move(model);
  tape_->last.bound_bytes = gradient.tape_memory_bytes;
}

ReplayObjective::~ReplayObjective() = default;
ReplayObjective::ReplayObjective(ReplayObjective&&) noexcept = default;
ReplayObjective& ReplayObjective::operator=(ReplayObjective&&) noexcept = default;

double ReplayObjective::value(const FilterParameters& p) const { return evaluate(p, false).value; }

double ReplayObjective::value_and_gradient(const FilterParameters& p, FilterParameters& gradient) const {
  ReplayOutputs out = evaluate(p, true);
  gradient = std::move(out.gradient);
  return out.value;
}

std::vector<bool> ReplayObjective::gate_decisions(const FilterParameters& p) const {
  check_parameters(*model_, p);
  std::vector<bool> decisions;
  ForwardSums sums(*model_, false, &decisions);
  filter::MeasurementFeed feed(model_->stream, p.measurement_scale);
  run_forward(*model_, p, feed, sums);
  return decisions;
}

namespace {

void take_gradient(filter::FilterAdjoint& adjoint, BackwardTerms& terms, FilterParameters& gradient) {
  gradient.process_noise_diagonal = adjoint.process_noise_bar().diagonal();
  gradient.initial_covariance_diagonal = adjoint.covariance_bar().diagonal();
  gradient.measurement_scale = std::move(terms.scale_bar());
  gradient.sigma_points = adjoint.sigma_point_bar();
}

}  // namespace

ReplayOutputs ReplayObjective::evaluate(const FilterParameters& p, bool with_gradients) const {
  check_parameters(*model_, p);
  const Model& model = *model_;
  ReplayOutputs out;
  if (!with_gradients) {
    ForwardSums sums(model, false, nullptr);
    filter::MeasurementFeed feed(model.stream, p.measurement_scale);
    run_forward(model, p, feed, sums);
    out.value = sums.value();
    out.measures = sums.measures();
    return out;
  }
  // The shared tape stays allocated between calls; a concurrent call records into its own.
  std::unique_lock<std::mutex> lock(tape_->mutex, std::try_to_lock);
  filter::Tape local;
  filter::Tape& tape = lock.owns_lock() ? tape_->tape : local;
  tape.clear();
  // Reserved once at the plan's bound: a whole tape never regrows (nor doubles past what it needs).
  tape.reserve(model.segments.max_records, model.segments.max_doubles);
  GradientMemory memory;
  memory.bound_bytes = model.gradient.tape_memory_bytes;
  memory.segments = model.segments.segments();
  const bool checkpointed = memory.segments > 1;
  ForwardSums sums(model, true, nullptr);
  // The feed outlives the forward run: the adjoint takes back its state terms' inputs.
  filter::MeasurementFeed feed(model.stream, p.measurement_scale);
  const filter::FilterConfig config = model.configured(p);
  const std::unique_ptr<filter::StateFilter> filter = filter::make_filter(config);
  std::vector<filter::Checkpoint> checkpoints;
  run_forward(model, *filter, feed, sums, &tape, checkpointed ? &model.segments : nullptr, &checkpoints);
  memory.checkpoint_bytes = checkpoints.size() * sizeof(filter::Checkpoint);
  out.value = sums.value();
  out.measures = sums.measures();
  out.measure_gradients.resize(out.measures.size());
  memory.peak_tape_bytes = tape.bytes();
  // One backward sweep per output on the same run (a checkpointed run re-records its segments).
  const auto sweep_back = [&](std::size_t output, FilterParameters& gradient) {
    const std::unique_ptr<filter::FilterAdjoint> adjoint = filter::make_adjoint(config);
    BackwardTerms terms(model, sums, output);
    filter::AdjointSweep sweep(*adjoint, terms, &feed);
    if (checkpointed) {
      memory.peak_tape_bytes =
          filter::take_back_segments(model.schedule, model.segments, checkpoints, feed, *filter, tape, sweep);
    } else {
      sweep.take_back(model.schedule, 0, model.schedule.steps.size(), tape);
    }
    take_gradient(*adjoint, terms, gradient);
  };
  if (sums.defined()) {
    sweep_back(BackwardTerms::kObjective, out.gradient);
  } else {
    set_undefined(p, out.gradient);
  }
  for (std::size_t k = 0; k < out.measures.size(); ++k) {
    if (sums.measures_defined()) {
      sweep_back(k, out.measure_gradients[k]);
    } else {
      set_undefined(p, out.measure_gradients[k]);
    }
  }
  if (lock.owns_lock()) tape_->last = memory;
  return out;
}

const ObjectiveOptions& ReplayObjective::options() const { return model_->options; }
std::size_t ReplayObjective::measurement_count() const { return model_->stream.size(); }
std::size_t ReplayObjective::estimate_row_count() const { return model_->schedule.publish_times.size(); }
std::size_t ReplayObjective::part_count() const { return model_->stream.parts.size(); }
std::size_t ReplayObjective::tape_bytes() const { return gradient_memory().peak_tape_bytes; }
GradientMemory ReplayObjective::planned_memory() const {
  const filter::SegmentPlan& plan = model_->segments;
  GradientMemory m;
  m.bound_bytes = model_->gradient.tape_memory_bytes;
  m.peak_tape_bytes = plan.tape_bytes();
  m.segments = plan.segments();
  m.checkpoint_bytes = m.segments > 1 ? m.segments * sizeof(filter::Checkpoint) : 0;
  return m;
}

GradientMemory ReplayObjective::gradient_memory() const {
  std::lock_guard<std::mutex> lock(tape_->mutex);
  return tape_->last;
}

}  // namespace navtune::tuning
