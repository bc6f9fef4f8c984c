#pragma once
// The ROS messages navtune decodes from recordings, as plain structs with the fields of their ROS
// definitions (ROS 1 and ROS 2 alike). Covariances are row-major fixed arrays, as in ROS.
#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace navtune::recording {

/// std_msgs/Header without ROS 1's seq. The stamp twice: nanoseconds since the epoch, and seconds
/// as ROS 1's Time::toSec() computes them (sec + 1e-9 * nsec in double precision).
struct Header {
  std::int64_t stamp_ns = 0;
  double stamp_sec = 0.0;
  std::string frame_id;
};

struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};

using Covariance3 = std::array<double, 9>;   ///< 3x3, row-major
using Covariance6 = std::array<double, 36>;  ///< 6x6, row-major: x y z, then rotation about x y z

struct Pose {
  Vector3 position;
  Quaternion orientation;
};

struct Twist {
  Vector3 linear;
  Vector3 angular;
};

struct PoseWithCovariance {
  Pose pose;
  Covariance6 covariance{};
};

struct TwistWithCovariance {
  Twist twist;
  Covariance6 covariance{};
};

/// sensor_msgs/Imu. A covariance whose first entry is -1 means "not provided" (ROS convention).
struct Imu {
  Header header;
  Quaternion orientation;
  Covariance3 orientation_covariance{};
  Vector3 angular_velocity;
  Covariance3 angular_velocity_covariance{};
  Vector3 linear_acceleration;
  Covariance3 linear_acceleration_covariance{};
};

/// nav_msgs/Odometry: pose in header.frame_id, twist in child_frame_id.
struct Odometry {
  Header header;
  std::string child_frame_id;
  PoseWithCovariance pose;
  TwistWithCovariance twist;
};

/// geometry_msgs/TwistWithCovarianceStamped.
struct TwistWithCovarianceStamped {
  Header header;
  TwistWithCovariance twist;
};

/// geometry_msgs/TwistStamped (no covariance).
struct TwistStamped {
  Header header;
  Twist twist;
};

/// geometry_msgs/PoseWithCovarianceStamped.
struct PoseWithCovarianceStamped {
  Header header;
  PoseWithCovariance pose;
};

/// sensor_msgs/FluidPressure: pascals and their variance.
struct FluidPressure {
  Header header;
  double fluid_pressure = 0.0;
  double variance = 0.0;
};

/// sensor_msgs/NavSatStatus: status -1 no fix, 0 fix, 1 SBAS, 2 GBAS; service a bit mask
/// (1 GPS, 2 GLONASS, 4 COMPASS, 8 GALILEO).
struct NavSatStatus {
  std::int8_t status = 0;
  std::uint16_t service = 0;
};

/// sensor_msgs/NavSatFix: degrees, metres above the WGS 84 ellipsoid, covariance in m^2 (ENU);
/// position_covariance_type 0 unknown, 1 approximated, 2 diagonal known, 3 known.
struct NavSatFix {
  Header header;
  NavSatStatus status;
  double latitude = 0.0;
  double longitude = 0.0;
  double altitude = 0.0;
  Covariance3 position_covariance{};
  std::uint8_t position_covariance_type = 0;
};

/// geometry_msgs/TransformStamped: the transform of child_frame_id in header.frame_id.
struct TransformStamped {
  Header header;
  std::string child_frame_id;
  Vector3 translation;
  Quaternion rotation;
};

/// tf2_msgs/TFMessage.
struct TFMessage {
  std::vector<TransformStamped> transforms;
};

/// The decoded types. Unknown: listed, not decoded (the payload is std::monostate).
enum class MessageType {
  Unknown,
  Imu,
  Odometry,
  TwistWithCovarianceStamped,
  TwistStamped,
  PoseWithCovarianceStamped,
  FluidPressure,
  NavSatFix,
  TFMessage,
};

/// A decoded message: the alternative's index is the MessageType's value.
using Payload = std::variant<std::monostate, Imu, Odometry, TwistWithCovarianceStamped, TwistStamped,
                             PoseWithCovarianceStamped, FluidPressure, NavSatFix, TFMessage>;

/// The MessageType of a normalised type name ("sensor_msgs/Imu"); Unknown for any other.
MessageType message_type_of(const std::string& normalised_type);

/// "sensor_msgs/Imu" and so on; "" for Unknown.
const char* type_name(MessageType type);

}  // namespace navtune::recording
