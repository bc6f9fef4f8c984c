#pragma once
// Turning a measurement log into the measurements robot_localization's node would fuse, and
// replaying them through Ekf15 with the node's timer semantics. Only sensor data goes in: the
// filter never sees truth.
#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/filter_config.hpp"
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
  StateMask mask{};                            // enabled state entries (after robot_localization's zeroing)
  std::vector<int> indices;                    // the enabled entries, increasing
  StateVector variance = StateVector::Zero();  // diagonal of R on the enabled entries
  double rejection_threshold = kNoRejection;
};

/// The measurements of a log, in the order the node would process them: by stamp, and for equal
/// stamps by input order in the configuration, then part order (robot_localization leaves that
/// order unspecified; navtune fixes it).
struct MeasurementStream {
  std::vector<MeasurementPart> parts;
  std::vector<double> time;           // per measurement
  std::vector<std::uint16_t> part;    // per measurement
  std::vector<std::uint32_t> offset;  // per measurement, into values
  std::vector<double> values;         // the enabled entries' values, part.indices order

  std::size_t size() const { return time.size(); }
};

/// The state each data column of a sensor kind measures (robot_localization's message fields),
/// in file column order.
std::vector<int> column_states(log::SensorKind kind);

/// Builds the stream. Throws InvalidArgument naming the input parameter when the log lacks the
/// sensor, the sensor's kind does not fit the input type, or the config enables a state the
/// sensor does not provide.
MeasurementStream prepare_measurements(const FilterConfig& config, const std::vector<log::SensorSeries>& sensors);

struct EstimateRow {
  double t = 0.0;  // the estimate's stamp (the filter's last measurement or predict time)
  StateVector state;
  StateVector variance;                         // diagonal of P
  Eigen::Matrix<double, 6, 6> pose_covariance;  // P[0:6, 0:6]
};

struct TraceRow {
  double time = 0.0;
  int part = 0;
  bool initialized_filter = false;  // this measurement initialised the filter
  bool accepted = false;
  double mahalanobis_squared = 0.0;
  int measured = 0;
  StateVector values = StateVector::Zero();  // on the part's mask
  StateVector variances = StateVector::Zero();
  StateVector innovation = StateVector::Zero();           // on the part's mask, angles wrapped
  StateVector innovation_variance = StateVector::Zero();  // diag(S)
};

struct PartStatistics {
  std::uint64_t updates = 0;   // corrections attempted (initialisation excluded)
  std::uint64_t rejected = 0;  // failed the gate
  double nis_sum = 0.0;        // sum of d^2 over attempted corrections
  std::uint64_t dof_sum = 0;   // sum of m over attempted corrections
};

struct ReplayResult {
  std::vector<EstimateRow> estimate;
  std::vector<TraceRow> trace;             // filled when requested
  std::vector<PartStatistics> statistics;  // per MeasurementStream::parts entry
};

/// The node's loop: a timer at `frequency` processes every queued measurement with stamp <= now
/// (ticks at k / frequency, k >= 1, until every measurement is processed); when a tick found
/// none and now - t_last >= sensor_timeout, it predicts to now. After each tick the estimate is
/// recorded, stamped t_last; a tick that left t_last unchanged adds no row.
ReplayResult replay(const FilterConfig& config, const MeasurementStream& stream, bool keep_trace = false);

}  // namespace navtune::filter
