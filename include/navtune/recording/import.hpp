#pragma once
// A recording (ROS 1 bag, rosbag2, MCAP) into navtune's measurement log, driven by a mapping from
// topics to log sensors (config::load_import_mapping reads it from YAML; docs/recordings.md).
//
//   const ImportMapping mapping = config::load_import_mapping("configs/recordings/test1.yaml");
//   const ImportResult result = import_recording("test1.bag", mapping);
//   log::write_log(result.log, "out/test1");
//
// The log's kind follows from each topic's message type (sensor_msgs/Imu -> imu, nav_msgs/Odometry
// -> odometry, ...); every sensor carries each sample's covariance and its receive time, `t` is
// the header stamp. Nothing is written here: the caller writes the log (atomically).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "navtune/log/measurement_log.hpp"
#include "navtune/recording/messages.hpp"

namespace navtune::recording {

/// Where a key of the mapping file was written (1-based; 0 when unknown), so that the errors
/// only the recording reveals (a key that does not apply to the topic's type) point at it.
struct MappingLocation {
  int line = 0;
  int column = 0;
};

/// The origin of a local ENU frame (WGS 84): degrees, metres above the ellipsoid.
struct GeodeticDatum {
  double latitude = 0.0;
  double longitude = 0.0;
  double altitude = 0.0;
};

/// One topic to one log sensor. Which of the optional settings apply depends on the topic's
/// message type, known only once the recording is open: import_recording() refuses a setting
/// given for a type it does not apply to, and a missing one that the type needs.
struct SensorMapping {
  std::string topic;
  std::string name;           ///< log sensor name: the file is <name>.csv
  std::string expected_type;  ///< "" or the type the topic must have ("sensor_msgs/Imu")

  /// TwistStamped (6 values, required: the message has no covariance) and FluidPressure (1 value,
  /// m^2, optional: replaces a variance of 0, which the message defines as "unknown").
  std::vector<double> variances;
  /// NavSatFix: the ENU origin; nullopt = the topic's first fix (status >= 0).
  std::optional<GeodeticDatum> datum;
  /// FluidPressure: z = -(p - surface_pressure) * pascals_per_unit / (water_density * gravity).
  double water_density = 0.0;     ///< kg/m^3
  double surface_pressure = 0.0;  ///< in the messages' unit
  double pascals_per_unit = 1.0;  ///< the messages' pressure unit in Pa (1 for Pa, 1e5 for bar)
  double gravity = 9.80665;       ///< m/s^2

  std::string key_path;                            ///< "sensors[2]", for errors
  MappingLocation location;                        ///< of the entry
  std::map<std::string, MappingLocation> written;  ///< every key the entry gives, and where
};

struct ImportMapping {
  std::string file;      ///< the mapping's file, named in errors
  std::string scenario;  ///< the manifest's scenario text; "" = the recording's file name
  std::vector<SensorMapping> sensors;
  /// The tf2_msgs/TFMessage topic whose transforms become the manifest's static transforms.
  /// nullopt: "/tf_static" if the recording has it; "" (the mapping's `none`): no transforms.
  std::optional<std::string> transforms_topic;
  MappingLocation transforms_location;
};

/// A topic of the recording that the log does not hold.
struct UnmappedTopic {
  std::string topic;
  std::string type;
  std::uint64_t messages = 0;
  bool decodable = false;  ///< navtune decodes its type (it could be mapped)
};

/// What became of one mapped topic.
struct SensorImport {
  std::string sensor;
  std::string topic;
  std::string type;
  std::uint64_t messages = 0;     ///< on the topic
  std::uint64_t rows = 0;         ///< in the log
  std::uint64_t no_fix = 0;       ///< NavSatFix with status -1 (no fix): skipped
  std::uint64_t zero_stamps = 0;  ///< stamped 0 and kept (robot_localization drops them; so must a filter)
};

struct ImportReport {
  std::vector<SensorImport> sensors;    ///< in the mapping's order
  std::vector<UnmappedTopic> unmapped;  ///< sorted by topic
  std::string transforms_topic;         ///< "" when none was read
  std::uint64_t transforms = 0;         ///< static transforms in the manifest
};

struct ImportResult {
  log::MeasurementLog log;
  ImportReport report;
};

/// Reads the whole recording and converts the mapped topics (docs/recordings.md, "Importing").
/// Throws ConfigError naming the mapping's file, line:column and key for a mapped topic the
/// recording lacks or whose type does not fit, and for a setting that does not apply to the
/// topic's type (or is missing); RecordingError (a DataError) naming the recording, topic and
/// message index for a malformed recording, a NaN or infinite field of a mapped message (the
/// field named), a header stamp that goes backwards or a frame id that changes within a topic;
/// IoError when the recording cannot be read.
ImportResult import_recording(const std::filesystem::path& recording, const ImportMapping& mapping);

/// The log kind a message type imports to (nullopt for TFMessage, which feeds the transforms,
/// and for Unknown).
std::optional<log::SensorKind> kind_for(MessageType type);

}  // namespace navtune::recording
