#pragma once
// The node's front end: a measurement log turned into the measurements robot_localization's node
// would fuse (its message parts, masks, R and gates), in the order it would process them. Only
// sensor data goes in: the filter never sees truth.
#include "navtune/core/state.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/measurement.hpp"
#include "navtune/log/measurement_log.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace navtune::filter {

/// Terms robot_localization adds to a measurement in its callback from the filter's state at
/// that moment (callbacks run between timer ticks, so: the state after the last tick). Bits of
/// MeasurementStream::state_terms.
enum StateTerm : std::uint8_t {
  kNoStateTerm = 0,
  kTwistLeverArm = 1,         // v_base += t x omega_state (a twist sensor mounted away from base_link)
  kAccelerationLeverArm = 2,  // a_base += t x alpha - (t x omega_state) x omega_state
  kGravityFromState = 4,      // a_base -= R_m (R(state rpy) R_m)^T g (an IMU without orientation)
};

/// One message part as the node splits it: an IMU gives orientation, angular velocity and
/// linear acceleration parts, odometry a pose and a twist part, each with its own mask and
/// threshold; a twist or pose input one.
struct MeasurementPart {
  int input = 0;             // index into FilterConfig::inputs
  std::string name;          // e.g. "imu0.orientation", "odom0.twist", "pose1"
  StateMask mask{};          // the entries fused (rotated into the target frame, two_d_mode's included)
  std::vector<int> indices;  // the entries of mask, increasing
  StateVector variance = StateVector::Zero();  // diagonal of R on mask, when R is the same for every sample
  /// R differs per sample (a message's own covariance, a differential pose's dt, a rotated
  /// mount): each measurement's block is in MeasurementStream::covariances.
  bool per_sample_covariance = false;
  /// two_d_mode's entries: value 0 at variance 1e-6, whatever the sensor says; never scaled.
  StateMask forced{};
  double rejection_threshold = kNoRejection;
  Vec3 lever_arm = Vec3::Zero();  // t of T_base<-sensor, for the lever-arm state terms
  Mat3 mount = Mat3::Identity();  // R of T_base<-sensor, for kGravityFromState
};

/// The measurements of a log, in the order the node's callbacks would receive them: by arrival
/// (the log's receive time, or the stamp when it has none), and for equal arrivals by input order
/// in the configuration, then part order. The schedule then processes them by stamp as the node's
/// queue does.
struct MeasurementStream {
  std::vector<MeasurementPart> parts;
  std::vector<double> time;           // per measurement: the stamp
  std::vector<double> arrival;        // per measurement; empty when every arrival is the stamp
  std::vector<std::uint16_t> part;    // per measurement
  std::vector<std::uint32_t> offset;  // per measurement, into values
  std::vector<double> values;         // the part's indices' values, in indices order
  // Per measurement of a per_sample_covariance part: the m x m block of R (row-major, indices
  // order) at covariance_offset[i]; empty when no part has per-sample R.
  std::vector<std::uint32_t> covariance_offset;
  std::vector<double> covariances;
  std::vector<std::uint8_t> state_terms;  // per measurement, StateTerm bits; empty when none
  double gravitational_acceleration = 9.80665;

  std::size_t size() const { return time.size(); }
  const double* values_of(std::size_t i) const { return values.data() + offset[i]; }
  const double* covariance_of(std::size_t i) const { return covariances.data() + covariance_offset[i]; }
  double arrival_of(std::size_t i) const { return arrival.empty() ? time[i] : arrival[i]; }
  std::uint8_t state_terms_of(std::size_t i) const {
    return state_terms.empty() ? std::uint8_t{kNoStateTerm} : state_terms[i];
  }
};

/// The state each data column of a sensor kind measures (robot_localization's message fields),
/// in file column order.
std::vector<int> column_states(log::SensorKind kind);

/// Builds the stream: robot_localization's callbacks and prepare functions (see docs/filter.md,
/// "The node's front end") over every sample. `recorded_transforms` are the log's /tf_static,
/// beside the configuration's static_transforms. Throws InvalidArgument naming the input
/// parameter when the log lacks the sensor, the sensor's kind does not fit the input type, the
/// config enables a state the sensor does not provide, or a frame cannot be transformed.
MeasurementStream prepare_measurements(const FilterConfig& config, const std::vector<log::SensorSeries>& sensors,
                                       const std::vector<log::FrameTransform>& recorded_transforms = {});

/// What measurement i's state term was computed from at its callback (the filter's attitude and
/// angular rate, the node's angular acceleration); also the cotangents of those, in reverse mode.
struct StateTermInputs {
  Vec3 rpy = Vec3::Zero();
  Vec3 rate = Vec3::Zero();
  Vec3 angular_acceleration = Vec3::Zero();
};

/// The stream's measurements as a filter takes them: one Measurement per part (mask, R, gate)
/// whose stamp and values are filled per sample, so feeding one never copies a covariance.
class MeasurementFeed {
 public:
  /// R of part k is its declared (or sample's) R times scales[k] (every scale 1 when `scales` is
  /// empty); two_d_mode's forced variances keep 1e-6. Throws InvalidArgument for a scales vector
  /// of the wrong size.
  explicit MeasurementFeed(const MeasurementStream& stream, const std::vector<double>& scales = {});
  /// The callback of measurement i: its state terms from the filter's state now and the node's
  /// angular acceleration (RosFilter's angular_acceleration_).
  void arrive(std::size_t i, const StateVector& state, const Vec3& angular_acceleration);
  /// Measurement i of the stream (valid until the next call for the same part).
  const Measurement& at(std::size_t i);
  /// What arrive(i, ...) computed measurement i's state term from (for the gradient), for a
  /// measurement with state terms.
  const StateTermInputs& state_term_inputs(std::size_t i) const { return inputs_[term_slot_[i]]; }
  /// The measurements with state terms, and measurement i's place among them (kNoTermSlot for
  /// one without): what is kept per such measurement is stored compactly (a survey's lever-arm
  /// DVL is a few percent of its measurements, and the feed lives as long as a gradient).
  static constexpr std::uint32_t kNoTermSlot = 0xffffffffu;
  std::size_t state_term_count() const { return inputs_.size(); }
  std::uint32_t term_slot(std::size_t i) const { return term_slot_.empty() ? kNoTermSlot : term_slot_[i]; }
  const MeasurementStream& stream() const { return stream_; }

 private:
  const MeasurementStream& stream_;
  std::vector<double> scales_;
  std::vector<Measurement> parts_;
  std::vector<std::uint32_t> term_slot_;  // per measurement (empty without state terms)
  std::vector<Vec3> state_term_;          // per measurement with state terms, set by arrive()
  std::vector<StateTermInputs> inputs_;
};

/// The state term of measurement i (the vector added to its linear velocity or linear
/// acceleration entries) for a filter state and angular acceleration.
Vec3 state_term(const MeasurementStream& stream, std::size_t i, const StateVector& state,
                const Vec3& angular_acceleration);

/// Reverse mode of state_term(): the cotangents of its inputs `at` for the cotangent `term_bar`
/// of the term.
StateTermInputs state_term_adjoint(const MeasurementStream& stream, std::size_t i, const StateTermInputs& at,
                                   const Vec3& term_bar);

}  // namespace navtune::filter
