#pragma once
// Reverse mode through the steps a filter recorded on a Tape: the exact gradient of anything
// computed from the estimates of a run (an MSE against truth, an innovation likelihood) with
// respect to Q, P0 and every measurement's R, at about the cost of a few runs whatever the number
// of parameters. Each filter's step adjoints sit here beside the filter they differentiate; the
// tape was written by the filter's own predict, correct and initialise.
//
// Conventions: for a forward quantity y, ybar = d objective / d y. P is symmetric in exact
// arithmetic and every perturbation the parameters cause in it is symmetric, so only the
// symmetric part of Pbar matters: the adjoints keep Pbar symmetric. Gate decisions are held fixed
// (the objective is piecewise smooth; the gradient is that of the branch taken) and angle
// wrapping has derivative 1.
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/schedule.hpp"
#include "navtune/filter/tape.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>

namespace navtune::filter {

using MeasurementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kStateSize, kStateSize>;
using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kStateSize, 1>;

class MeasurementFeed;

/// The weights of a correction's terms 0.5 log det S and 0.5 d^2 in the objective: both 1 / count
/// for the innovation likelihood; the d^2 term alone for a NIS.
struct LikelihoodWeights {
  double log_det = 0.0;
  double mahalanobis = 0.0;
};

class FilterAdjoint {
 public:
  explicit FilterAdjoint(const FilterBaseParams& params) : params_(params) {}
  virtual ~FilterAdjoint() = default;

  /// Cotangents of the current x and P; objective terms are added to them where they arise.
  StateVector& state_bar() { return state_bar_; }
  StateMatrix& covariance_bar() { return covariance_bar_; }
  /// d objective / d Q accumulated over the predicts taken back so far.
  const StateMatrix& process_noise_bar() const { return process_noise_bar_; }
  /// d objective / d (alpha, kappa, beta), the UKF's sigma-point parameters (zero for the EKF).
  virtual std::array<double, 3> sigma_point_bar() const { return {0.0, 0.0, 0.0}; }

  /// Takes back one predict.
  virtual void predict(const Tape& tape, const TapeRecord& record) = 0;
  /// Takes back an accepted correction whose terms 0.5 log det S and 0.5 d^2 (d^2 = nu^T S^-1 nu)
  /// have the weights `likelihood` in the objective; r_bar (m x m, in the record's measured
  /// order) gets d objective / d R_S as given to the filter (before the repair of its diagonal).
  virtual void correct(const Tape& tape, const TapeRecord& record, const LikelihoodWeights& likelihood,
                       MeasurementMatrix& r_bar) = 0;
  /// Takes back the initialisation; r_bar as for correct().
  void initialize(const TapeRecord& record, MeasurementMatrix& r_bar);
  /// d objective / d z of the correction or initialisation taken back last, in the record's
  /// measured order (the values as fused, state terms included).
  const MeasurementVector& measurement_bar() const { return measurement_bar_; }

 protected:
  /// The cotangent of + dt Q' (covariance_bar() holding that of the predicted P): adds to Qbar and
  /// returns d/d speed^2 of the dynamic Q's pose block (0 without it).
  double add_process_noise_bar(double dt, double speed_squared);

  FilterBaseParams params_;
  StateVector state_bar_ = StateVector::Zero();
  StateMatrix covariance_bar_ = StateMatrix::Zero();
  StateMatrix process_noise_bar_ = StateMatrix::Zero();
  MeasurementVector measurement_bar_;
};

/// The adjoint of the filter `config` selects (its Q and dynamic setting; the UKF's weights).
std::unique_ptr<FilterAdjoint> make_adjoint(const FilterConfig& config);

/// What the backward sweep asks of the objective, and hands it.
class AdjointObserver {
 public:
  virtual ~AdjointObserver() = default;
  /// Add d objective / d (x, P) at estimate row `row` to the cotangents.
  virtual void published(std::size_t /*row*/, StateVector& /*x_bar*/, StateMatrix& /*p_bar*/) {}
  /// The weights of measurement i's likelihood terms in the objective (0: none).
  virtual LikelihoodWeights likelihood_weights(std::size_t /*measurement*/) { return {}; }
  /// d objective / d R of measurement i (its measured entries `record.measured`, R as given).
  virtual void measurement_covariance(std::size_t /*measurement*/, const TapeRecord& /*record*/,
                                      const MeasurementMatrix& /*r_bar*/) {}
};

/// The schedule backwards, in step with the tape a run of it recorded, in one or several sweeps
/// over consecutive step ranges (last range first). What the sweep carries from one step back to
/// the one before it (the adjoint's cotangents, the state terms' pending cotangents) lives in the
/// adjoint and here, so ranges taken back one after the other give the whole sweep bit for bit.
/// `feed` is the forward run's: when its stream has state terms (lever arms, gravity from the
/// state), their dependence on the filter's state at each callback, and on the angular
/// acceleration differentiated at the ticks, is taken back too.
class AdjointSweep {
 public:
  AdjointSweep(FilterAdjoint& adjoint, AdjointObserver& observer, const MeasurementFeed* feed = nullptr);
  ~AdjointSweep();
  AdjointSweep(const AdjointSweep&) = delete;
  AdjointSweep& operator=(const AdjointSweep&) = delete;

  /// Takes back steps [first, last), last first; `tape` holds exactly the records those steps
  /// wrote (InvalidArgument otherwise). Ranges must be taken back from the end of the schedule
  /// down to its first step.
  void take_back(const Schedule& schedule, std::size_t first, std::size_t last, const Tape& tape);

 private:
  class StateTermSweep;
  FilterAdjoint& adjoint_;
  AdjointObserver& observer_;
  std::unique_ptr<StateTermSweep> terms_;
  MeasurementMatrix r_bar_;
};

/// The whole schedule back in one sweep. On return the adjoint's state_bar() and
/// covariance_bar() are the cotangents of the initial state and covariance.
void run_adjoint(const Schedule& schedule, const Tape& tape, FilterAdjoint& adjoint, AdjointObserver& observer,
                 const MeasurementFeed* feed = nullptr);

}  // namespace navtune::filter
