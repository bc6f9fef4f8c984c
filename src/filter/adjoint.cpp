#include "navtune/filter/adjoint.hpp"

#include "navtune/core/error.hpp"

#include "ekf15_adjoint.hpp"
#include "ukf15_adjoint.hpp"

namespace navtune::filter {

void FilterAdjoint::initialize(const TapeRecord& record, MeasurementMatrix& r_bar) {
  // x_S = z_S and P_SS = R_SS were copied: their cotangents go to R, and nothing before them
  // matters (the initial values of those entries were overwritten).
  std::array<int, kStateSize> idx;
  const int m = indices_of(record.measured, idx);
  r_bar.resize(m, m);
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

void run_adjoint(const Schedule& schedule, const Tape& tape, FilterAdjoint& adjoint, AdjointObserver& observer) {
  std::size_t next_record = tape.size();
  auto previous_record = [&]() -> const TapeRecord& {
    if (next_record == 0) throw InvalidArgument("adjoint: the tape holds fewer records than the schedule's steps");
    return tape.record(--next_record);
  };
  MeasurementMatrix r_bar;
  for (std::size_t s = schedule.steps.size(); s-- > 0;) {
    const Step& step = schedule.steps[s];
    switch (step.kind) {
      case StepKind::Arrive:
      case StepKind::Differentiate:
        break;
      case StepKind::Publish:
        observer.published(step.index, adjoint.state_bar(), adjoint.covariance_bar());
        break;
      case StepKind::Predict:
        adjoint.predict(tape, previous_record());
        break;
      case StepKind::Correct: {
        const TapeRecord& record = previous_record();
        if (record.kind != TapeEntry::Correct) break;  // x and P did not change
        adjoint.correct(tape, record, observer.likelihood_weight(step.index), r_bar);
        observer.measurement_covariance(step.index, record, r_bar);
        break;
      }
      case StepKind::Initialize: {
        const TapeRecord& record = previous_record();
        adjoint.initialize(record, r_bar);
        observer.measurement_covariance(step.index, record, r_bar);
        break;
      }
    }
  }
}

}  // namespace navtune::filter
