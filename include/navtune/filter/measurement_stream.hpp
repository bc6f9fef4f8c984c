#pragma once
// The node's front end: a measurement log turned into the measurements robot_localization's node
// would fuse (its message parts, masks, R and gates), in the order it would process them. Only
// sensor data goes in: the filter never sees truth.
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/measurement.hpp"
#include "navtune/log/measurement_log.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace navtune::filter {

/// One message part as the node splits it: an IMU gives orientation, angular velocity and
/// linear acceleration parts, each with its own mask and threshold; a twist or pose input one.
struct MeasurementPart {
  int input = 0;                               // index into FilterConfig::inputs
  std::string name;                            // e.g. "imu0.orientation", "twist0", "pose1"
  StateMask mask{};                            // the entries fused (the input's own, plus two_d_mode's forced ones)
  std::vector<int> indices;                    // the entries of mask, increasing
  StateVector variance = StateVector::Zero();  // diagonal of R on mask
  /// two_d_mode's entries: value 0 at variance 1e-6, whatever the sensor says; never scaled.
  StateMask forced{};
  double rejection_threshold = kNoRejection;
};

/// The measurements of a log, in the order the node would process them: by stamp, and for equal
/// stamps by input order in the configuration, then part order (robot_localization leaves that
/// order to its heap; navtune fixes it).
struct MeasurementStream {
  std::vector<MeasurementPart> parts;
  std::vector<double> time;           // per measurement
  std::vector<std::uint16_t> part;    // per measurement
  std::vector<std::uint32_t> offset;  // per measurement, into values
  std::vector<double> values;         // the part's indices' values, in indices order

  std::size_t size() const { return time.size(); }
  const double* values_of(std::size_t i) const { return values.data() + offset[i]; }
};

/// The state each data column of a sensor kind measures (robot_localization's message fields),
/// in file column order.
std::vector<int> column_states(log::SensorKind kind);

/// Builds the stream. Throws InvalidArgument naming the input parameter when the log lacks the
/// sensor, the sensor's kind does not fit the input type, or the config enables a state the
/// sensor does not provide.
MeasurementStream prepare_measurements(const FilterConfig& config, const std::vector<log::SensorSeries>& sensors);

/// The stream's measurements as a filter takes them: one Measurement per part (mask, R, gate)
/// whose stamp and values are filled per sample, so feeding one never copies a covariance.
class MeasurementFeed {
 public:
  /// R of part k is its declared variance times scales[k] (every scale 1 when `scales` is
  /// empty); two_d_mode's forced entries keep 1e-6. Throws InvalidArgument for a scales vector of
  /// the wrong size.
  explicit MeasurementFeed(const MeasurementStream& stream, const std::vector<double>& scales = {});
  /// Measurement i of the stream (valid until the next call for the same part).
  const Measurement& at(std::size_t i);

 private:
  const MeasurementStream& stream_;
  std::vector<Measurement> parts_;
};

}  // namespace navtune::filter
