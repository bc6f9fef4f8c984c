#pragma once
// The measurement-log directory: the one format for simulated and real recorded data.
//
//   <dir>/manifest.yaml     format, scenario, seed, navtune version, one entry per sensor
//   <dir>/truth.csv         t + the 15 states (simulation only; optional for real data)
//   <dir>/truth_events.csv  faults and surfacings known only to the simulator (optional)
//   <dir>/<sensor>.csv      t + the columns of its kind (see columns_for()), then, for a
//                           recording, its per-sample covariance and its receive time
//                           (see table_columns())
//
// Nothing in a sensor file tells a filter about faults: those go to truth_events.csv only.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace navtune::log {

/// The value of `format:` in every manifest this reader accepts.
inline constexpr std::string_view kLogFormat = "navtune-log/1";
/// Fixed file names inside a log directory (truth and events may be renamed in the manifest).
inline constexpr std::string_view kManifestFile = "manifest.yaml";
inline constexpr std::string_view kTruthFile = "truth.csv";
inline constexpr std::string_view kEventsFile = "truth_events.csv";

/// The simulator's kinds (imu, dvl, depth, usbl, surface_fix) and the message kinds a
/// recording adds (odometry, pose, twist, position).
enum class SensorKind { Imu, Dvl, Depth, Usbl, SurfaceFix, Odometry, Pose, Twist, Position };

std::string_view to_string(SensorKind kind);
/// Parses a kind's name (as to_string writes it); returns nullopt otherwise.
std::optional<SensorKind> sensor_kind_from_string(std::string_view text);
/// "imu, dvl, ...": every kind's name, for error messages.
std::string sensor_kind_names();

/// The data columns (after "t") of a sensor file of this kind, in file order:
///   imu: roll pitch yaw wx wy wz ax ay az  (orientation world ENU; body rates; specific force
///        including gravity, m/s^2)
///   dvl: vx vy vz (body frame, m/s)      depth: z (m, world up)
///   usbl: x y z (world ENU, m)           surface_fix: x y (world ENU, m)
///   odometry: x y z roll pitch yaw (pose in `frame`) vx vy vz wx wy wz (twist in `child_frame`)
///   pose: x y z roll pitch yaw           twist: vx vy vz wx wy wz
///   position: x y z (a GNSS fix in a local ENU frame about a datum, m)
/// Angles are tf2's getRPY of the message's quaternion (rad).
const std::vector<std::string>& columns_for(SensorKind kind);

/// The blocks of a message's covariance, as data-column indices of the kind: an IMU has three
/// 3x3 blocks (orientation, angular velocity, linear acceleration), odometry two 6x6 (pose,
/// twist), pose and twist one 6x6, every other kind one block over all its columns.
const std::vector<std::vector<int>>& covariance_blocks(SensorKind kind);
/// The per-sample covariance columns: each block's upper triangle, row by row, named
/// "cov_<a>_<b>" after the data columns a and b.
const std::vector<std::string>& covariance_columns_for(SensorKind kind);

/// A time series with named columns: row i is t[i] followed by data[i*cols() .. (i+1)*cols()).
struct Table {
  std::vector<std::string> columns;  // data columns, without "t"
  std::vector<double> t;
  std::vector<double> data;  // row-major

  std::size_t rows() const { return t.size(); }
  std::size_t cols() const { return columns.size(); }
  double at(std::size_t row, std::size_t col) const { return data[row * cols() + col]; }
  const double* row(std::size_t r) const { return data.data() + r * cols(); }
  void append(double time, const double* values) {
    t.push_back(time);
    data.insert(data.end(), values, values + cols());
  }
  void reserve(std::size_t n) {
    t.reserve(n);
    data.reserve(n * cols());
  }
};

/// What a sensor declares about itself; read by filters to build R.
struct SensorInfo {
  std::string name;  // unique in the log; the file is "<name>.csv" unless given
  SensorKind kind = SensorKind::Imu;
  std::string file;         // relative to the log directory
  double rate_hz = 0.0;     // nominal rate
  std::string frame;        // the data's frame: "base_link" for body-frame data, "odom" (ENU) for positions
  std::string child_frame;  // odometry: the twist's frame (the message's child_frame_id);
                            // position: the receiver's frame (the fixes' header.frame_id)
  // The file carries each sample's covariance (covariance_columns_for(kind), as the message
  // gave it, the IMU's -1 "not provided" marker included) after the data columns.
  bool per_sample_covariance = false;
  // The file's last column is t_receive: when the recorder received the sample (s, same clock as
  // t, which is the message's header stamp).
  bool receive_times = false;
  // Per data column, the standard deviation of the white noise each sample carries, as the
  // simulator actually applied it (amplitude included). Real data: the datasheet figure.
  std::vector<double> noise_std;
  // Per data column, the standard deviation the device (or uuv_simulator's message) reports,
  // which may differ from the noise actually applied (uuv's noise_amplitude semantics).
  std::vector<double> reported_std;
  // Every model parameter, for the record (bias random walk, correlation times, ...).
  std::map<std::string, double> parameters;
};

/// A fault or manoeuvre interval known to the simulator only.
struct TruthEvent {
  std::string kind;    // usbl_stuck, usbl_outlier, usbl_dropout, dvl_lock_lost, surfacing, ...
  std::string sensor;  // sensor name, or "vehicle"
  double t_start = 0.0;
  double t_end = 0.0;
};

/// A static transform (a launch file's static_transform_publisher, or /tf_static): maps
/// coordinates in `child` into `parent`.
struct FrameTransform {
  std::string parent;
  std::string child;
  std::array<double, 3> translation{0.0, 0.0, 0.0};    // m
  std::array<double, 4> rotation{0.0, 0.0, 0.0, 1.0};  // quaternion x, y, z, w (unit)
};

/// Why a transform cannot join a tree of frames (tf2 holds one): its child already has another
/// parent, or its child is an ancestor of its parent (a loop). `parent_of(frame)` is a frame's
/// parent in the tree, nullptr at a root. The one rule for a filter's static_transforms, a log's
/// transforms and a recording's /tf_static.
enum class FrameTreeFault { none, second_parent, loop };
FrameTreeFault frame_tree_fault(const FrameTransform& transform,
                                const std::function<const std::string*(const std::string&)>& parent_of);

/// The first transform of `transforms` that cannot join the tree of those before it (its index
/// and why); nullopt when they form a tree.
struct FrameTreeConflict {
  std::size_t index = 0;
  FrameTreeFault fault = FrameTreeFault::none;
};
std::optional<FrameTreeConflict> first_frame_tree_conflict(const std::vector<FrameTransform>& transforms);

struct Manifest {
  std::string format = "navtune-log/1";
  std::string scenario;  // scenario name (free text for real data)
  std::optional<std::uint64_t> seed;
  std::string navtune_version;
  double duration = 0.0;                       // s
  std::map<std::string, std::string> mission;  // summary facts (overhead, surfacings, ...)
  std::vector<SensorInfo> sensors;
  std::vector<FrameTransform> transforms;  // a recording's /tf_static
};

/// The columns of a sensor's file after "t": the kind's data columns, the covariance columns
/// when per_sample_covariance, then "t_receive" when receive_times.
std::vector<std::string> table_columns(const SensorInfo& info);

struct SensorSeries {
  SensorInfo info;
  Table table;
};

struct MeasurementLog {
  Manifest manifest;
  std::vector<SensorSeries> sensors;
  std::optional<Table> truth;  // columns: the 15 state names
  std::vector<TruthEvent> events;

  const SensorSeries* find(std::string_view name) const;
};

/// The first and last sample stamps over the log's sensors. Throws InvalidArgument when no
/// sensor has a sample.
std::pair<double, double> log_span(const MeasurementLog& log);

/// Where a log's span (first row to last row over all its sensors, every stamp and receive time
/// counted: the node's schedule runs over both) exceeds limits::kMaxDuration, the log loader's
/// rule: the sensors whose rows begin and end it.
struct SpanExcess {
  std::size_t earliest = 0, latest = 0;                // indices into the sensors
  double first = 0.0, last = 0.0;                      // their first and last times
  bool first_received = false, last_received = false;  // that time is a t_receive (else a stamp t)
};
std::optional<SpanExcess> span_beyond_limit(const std::vector<SensorSeries>& sensors);

/// The log with every sample (and truth row) stamped after t_end removed: the training part of a
/// time split, or the first seconds of a log.
MeasurementLog truncate_log(const MeasurementLog& log, double t_end);

/// Writes the directory atomically: everything goes to a sibling temporary directory that is
/// renamed to `dir` at the end, so an interrupted or failed write leaves no `dir` behind.
/// `dir` must not exist (or be an empty directory) unless `overwrite` is set. Throws IoError.
/// Also throws InvalidArgument, before touching the disk, for a log that read_log() would reject
/// (non-finite values, time going backwards, table columns that do not match the kind, noise_std
/// of the wrong length, duplicate sensor names or files, unsafe file names). An empty
/// navtune_version is written as navtune::kVersion. A non-empty `dir` is only replaced if it
/// holds a manifest.yaml, so `overwrite` on a wrong path cannot wipe an unrelated directory.
void write_log(const MeasurementLog& log, const std::filesystem::path& dir, bool overwrite = false);

/// Reads and validates a log directory written by navtune or by hand from real data.
/// Throws DataError naming the file and line on: a missing or malformed manifest, missing or
/// extra columns, a field that is empty, non-numeric, NaN or infinite, time going backwards.
MeasurementLog read_log(const std::filesystem::path& dir);

}  // namespace navtune::log
