#include "navtune/filter/adjoint.hpp"

#include "navtune/core/error.hpp"
#include "navtune/filter/measurement_stream.hpp"

#include "ekf15_adjoint.hpp"
#include "ukf15_adjoint.hpp"

namespace navtune::filter {

void FilterAdjoint::initialize(const TapeRecord& record, MeasurementMatrix& r_bar) {
  // x_S = z_S and P_SS = R_SS were copied: their cotangents go to R, and nothing before them
  // matters (the initial values of those entries were overwritten).
  std::array<int, kStateSize> idx;
  const int m = indices_of(record.measured, idx);
  r_bar.resize(m, m);
  measurement_bar_.resize(m);
  for (int k = 0; k < m; ++k) measurement_bar_[k] = state_bar_[idx[k]];
  for (int k = 0; k < m; ++k) {
    for (int l = 0; l < m; ++l) {
      r_bar(k, l) = covariance_bar_(idx[k], idx[l]);
      covariance_bar_(idx[k], idx[l]) = 0.0;
    }
    state_bar_[idx[k]] = 0.0;
  }
}

double FilterAdjoint::add_process_noise_bar(double dt, double speed_squared) {
  const StateMatrix& g = covariance_bar_;
  const bool dynamic = params_.dynamic_process_noise_covariance;
  const double pose_rate = dynamic ? dt * speed_squared : dt;
  process_noise_bar_.topLeftCorner<6, 6>() += pose_rate * g.topLeftCorner<6, 6>();
  process_noise_bar_.topRightCorner<6, 9>() += dt * g.topRightCorner<6, 9>();
  process_noise_bar_.bottomRows<9>() += dt * g.bottomRows<9>();
  if (!dynamic) return 0.0;
  return dt * params_.process_noise_covariance.topLeftCorner<6, 6>().cwiseProduct(g.topLeftCorner<6, 6>()).sum();
}

std::unique_ptr<FilterAdjoint> make_adjoint(const FilterConfig& config) {
  if (config.type == FilterType::Ukf) return std::make_unique<Ukf15Adjoint>(config.base, config.ukf);
  return std::make_unique<Ekf15Adjoint>(config.base);
}

// Reverse mode of the callbacks' state terms: a measurement's term read the filter's state when it
// arrived and the angular acceleration of the tick before, alpha_k = (omega_k - omega_{k-1}) / dt_k
// from the states at two Differentiate steps. Backwards: a correction's z_bar on the term's
// entries becomes cotangents of those inputs, added to x_bar when the sweep reaches the arrival
// and, for alpha, when it reaches the Differentiate steps alpha came from.
class AdjointSweep::StateTermSweep {
 public:
  explicit StateTermSweep(const MeasurementFeed* feed) : feed_(feed) {
    if (feed_ && !feed_->stream().state_terms.empty()) pending_.assign(feed_->state_term_count(), StateTermInputs{});
  }

  // After correction or initialisation of measurement i was taken back.
  void fused(std::size_t i, const TapeRecord& record, const MeasurementVector& z_bar) {
    if (pending_.empty()) return;
    const MeasurementStream& stream = feed_->stream();
    const std::uint8_t terms = stream.state_terms_of(i);
    if (terms == kNoStateTerm) return;
    const MeasurementPart& part = stream.parts[stream.part[i]];
    const int first = (terms & kTwistLeverArm) ? kVx : kAx;  // the entries the term is added to
    Vec3 term_bar = Vec3::Zero();
    std::array<int, kStateSize> idx;
    const int m = indices_of(record.measured, idx);
    for (int k = 0; k < m; ++k)
      if (idx[k] >= first && idx[k] < first + 3 && !part.forced[idx[k]]) term_bar[idx[k] - first] = z_bar[k];
    pending_[feed_->term_slot(i)] = state_term_adjoint(stream, i, feed_->state_term_inputs(i), term_bar);
  }

  void arrived(std::size_t i, StateVector& x_bar) {
    if (pending_.empty()) return;
    // A measurement without terms adds zero cotangents (as exactly as before: -0 + 0 is +0).
    static const StateTermInputs none;
    const std::uint32_t slot = feed_->term_slot(i);
    const StateTermInputs& p = slot == MeasurementFeed::kNoTermSlot ? none : pending_[slot];
    x_bar.segment<3>(kRoll) += p.rpy;
    x_bar.segment<3>(kVroll) += p.rate;
    alpha_bar_ += p.angular_acceleration;
  }

  void differentiated(double dt, StateVector& x_bar) {
    if (pending_.empty()) return;
    const Vec3 d = alpha_bar_ / dt;
    x_bar.segment<3>(kVroll) += d + previous_rate_bar_;
    previous_rate_bar_ = -d;  // omega_{k-1}: the state at the Differentiate step before
    alpha_bar_.setZero();
  }

 private:
  const MeasurementFeed* feed_;
  std::vector<StateTermInputs> pending_;  // per measurement with terms: its inputs' cotangents
  Vec3 alpha_bar_ = Vec3::Zero();
  Vec3 previous_rate_bar_ = Vec3::Zero();
};

AdjointSweep::AdjointSweep(FilterAdjoint& adjoint, AdjointObserver& observer, const MeasurementFeed* feed)
    : adjoint_(adjoint), observer_(observer), terms_(std::make_unique<StateTermSweep>(feed)) {}

AdjointSweep::~AdjointSweep() = default;

void AdjointSweep::take_back(const Schedule& schedule, std::size_t first, std::size_t last, const Tape& tape) {
  std::size_t next_record = tape.size();
  auto previous_record = [&]() -> const TapeRecord& {
    if (next_record == 0) throw InvalidArgument("adjoint: the tape holds fewer records than the schedule's steps");
    return tape.record(--next_record);
  };
  for (std::size_t s = last; s-- > first;) {
    const Step& step = schedule.steps[s];
    switch (step.kind) {
      case StepKind::Arrive:
        terms_->arrived(step.index, adjoint_.state_bar());
        break;
      case StepKind::Differentiate:
        terms_->differentiated(step.dt, adjoint_.state_bar());
        break;
      case StepKind::Publish:
        observer_.published(step.index, adjoint_.state_bar(), adjoint_.covariance_bar());
        break;
      case StepKind::Predict:
        adjoint_.predict(tape, previous_record());
        break;
      case StepKind::Correct: {
        const TapeRecord& record = previous_record();
        if (record.kind != TapeEntry::Correct) break;  // x and P did not change
        adjoint_.correct(tape, record, observer_.likelihood_weights(step.index), r_bar_);
        observer_.measurement_covariance(step.index, record, r_bar_);
        terms_->fused(step.index, record, adjoint_.measurement_bar());
        break;
      }
      case StepKind::Initialize: {
        const TapeRecord& record = previous_record();
        adjoint_.initialize(record, r_bar_);
        observer_.measurement_covariance(step.index, record, r_bar_);
        terms_->fused(step.index, record, adjoint_.measurement_bar());
        break;
      }
    }
  }
  // Records left over mean the tape and the range are out of step (a range cut in the wrong place).
  if (next_record != 0) throw InvalidArgument("adjoint: the tape holds more records than the steps taken back");
}

void run_adjoint(const Schedule& schedule, const Tape& tape, FilterAdjoint& adjoint, AdjointObserver& observer,
                 const MeasurementFeed* feed) {
  AdjointSweep sweep(adjoint, observer, feed);
  sweep.take_back(schedule, 0, schedule.steps.size(), tape);
}

}  // namespace navtune::filter
