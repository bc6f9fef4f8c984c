#pragma once
// A filter configuration with robot_localization's parameter names and meaning (so a tuned
// result drops into an ekf_localization_node or ukf_localization_node launch), plus navtune's
// own keys: which log sensor each input reads and where its R comes from.
#include "navtune/core/state.hpp"
#include "navtune/filter/measurement.hpp"
#include "navtune/log/measurement_log.hpp"

#include <optional>
#include <string>
#include <vector>

namespace navtune::filter {

/// robot_localization's FilterBase default Q (per-second variance rates).
StateMatrix default_process_noise_covariance();

/// What robot_localization's FilterBase holds for both of its filters: Q, P0, x0, dynamic Q.
struct FilterBaseParams {
  /// Q, added as dt * Q at every predict (a rate, not a per-step variance).
  StateMatrix process_noise_covariance = default_process_noise_covariance();
  /// P before the first measurement; only the measured block is replaced by it.
  StateMatrix initial_estimate_covariance = 1e-9 * StateMatrix::Identity();
  StateVector initial_state = StateVector::Zero();
  /// Scale the pose block (x..yaw) of Q by s^2, s = |(vx, vy, vz, vroll, vpitch, vyaw)| (the EKF
  /// takes s from the state before the predict, the UKF from the predicted mean).
  bool dynamic_process_noise_covariance = false;
};

/// ekf_localization_node or ukf_localization_node.
enum class FilterType { Ekf, Ukf };

/// ukf_localization_node's sigma-point parameters (its defaults).
struct UkfParams {
  double alpha = 0.001;
  double kappa = 0.0;
  double beta = 2.0;
};

/// robot_localization's input families: odomN (nav_msgs/Odometry: a pose part and a twist
/// part), poseN, twistN, imuN (orientation, angular velocity and linear acceleration parts).
enum class InputType { Odom, Pose, Twist, Imu };

/// Where an input's measurement covariance R comes from.
enum class CovarianceSource {
  Automatic,    // Message when the sensor's log carries each sample's covariance, NoiseStd otherwise
  NoiseStd,     // the manifest's noise_std (the noise the simulator applied; datasheet for real data)
  ReportedStd,  // the manifest's reported_std (what the device's message would carry)
  Variances,    // the variances given in the filter configuration
  Message       // each sample's covariance, as its message carried it (recordings)
};

struct InputConfig {
  std::string parameter;  // "imu0", "twist0", "pose1", ...
  InputType type = InputType::Pose;
  std::string sensor;  // the log sensor it reads (robot_localization: the topic)
  StateMask config{};  // <in>_config
  // Mahalanobis thresholds in sigmas (robot_localization's *_rejection_threshold). Pose and
  // twist inputs use `rejection`; odometry and an IMU have one per part.
  double rejection = kNoRejection;                      // poseN / twistN
  double pose_rejection = kNoRejection;                 // odomN pose, imuN orientation
  double twist_rejection = kNoRejection;                // odomN twist, imuN angular velocity
  double linear_acceleration_rejection = kNoRejection;  // imuN linear acceleration
  bool remove_gravitational_acceleration = false;       // imuN only
  bool differential = false;                            // odomN, poseN, imuN: pose changes fused as velocities
  bool relative = false;                                // odomN, poseN, imuN: poses relative to the first one
  bool pose_use_child_frame = false;                    // odomN: the pose's source frame is the child frame
  int queue_size = 1;                                   // accepted; a replay drops nothing
  CovarianceSource covariance_source = CovarianceSource::Automatic;
  std::vector<double> variances;  // per data column of the sensor's file, when Variances
  double covariance_scale = 1.0;  // multiplies every variance of R
};

/// robot_localization's frame parameters.
struct FrameNames {
  std::string map = "map";
  std::string odom = "odom";
  std::string base_link = "base_link";
  std::string world = "odom";  // world_frame: = odom_frame unless given
};

/// Where navtune tuned a configuration (its `tuned_on` key, which robot_localization's parameter
/// files never carry), so that a run on other data can say the tuning may not carry over.
struct TunedOn {
  std::string study;
  std::string scenario;                 // the scenario's (or the training recording's) name
  std::string preset;                   // the scenario's preset; "" for recordings
  std::vector<std::string> recordings;  // the training recordings' files; empty for a scenario
};

struct FilterConfig {
  std::string name;
  FilterType type = FilterType::Ekf;
  double frequency = 30.0;             // Hz, the node's timer and the estimate's output rate
  double sensor_timeout = 1.0 / 30.0;  // s without measurements before a timer predict
  bool two_d_mode = false;
  double gravitational_acceleration = 9.80665;
  FilterBaseParams base;  // Q, P0, initial state, dynamic_process_noise_covariance
  UkfParams ukf;          // used when type == Ukf
  std::vector<InputConfig> inputs;
  FrameNames frames;
  // The launch file's static_transform_publisher equivalents, beside a log's own /tf_static.
  std::vector<log::FrameTransform> static_transforms;
  std::optional<TunedOn> tuned_on;  // set in a tuned configuration
};

}  // namespace navtune::filter
