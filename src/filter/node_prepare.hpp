#pragma once
// Private to the filter module: robot_localization's RosFilter prepare functions (preparePose
// with its differential and relative modes and the IMU orientation step, prepareTwist,
// prepareAcceleration, forceTwoD), restated over one sample at a time. A sample is a message's
// fields placed at the states they measure, and its covariance at the same places.
#include "navtune/filter/frames.hpp"
#include "navtune/filter/measurement.hpp"
#include "navtune/filter/measurement_stream.hpp"

#include <array>
#include <optional>

namespace navtune::filter::node {

using Mat6 = Eigen::Matrix<double, 6, 6>;

/// A message's fields in state coordinates: pose at x..yaw, twist at vx..vyaw, linear
/// acceleration at ax..az (an IMU's orientation at roll..yaw, its rates at vroll..vyaw), and the
/// message's covariance blocks at the same entries.
struct Sample {
  double stamp = 0.0;
  StateVector values = StateVector::Zero();
  StateMatrix covariance = StateMatrix::Zero();
};

/// What a prepare function hands to the queue: z, R and the mask over the 15 states, and the
/// state terms the callback adds.
struct Prepared {
  StateMask mask{};
  StateVector z = StateVector::Zero();
  StateMatrix r = StateMatrix::Zero();
  std::uint8_t state_terms = kNoStateTerm;
};

/// The part kinds robot_localization's callbacks produce.
enum class PartKind { Pose, Twist, ImuOrientation, ImuAngularVelocity, ImuAcceleration };

/// A part's fixed set-up: its mask as configured (after the callback cleared what the part does
/// not carry) and the transforms of its frames.
struct PartSetup {
  PartKind kind = PartKind::Pose;
  StateMask mask{};
  bool differential = false;
  bool relative = false;
  bool two_d_mode = false;
  bool remove_gravity = false;
  double gravity = 9.80665;
  RigidTransform target_from_frame;                // pose: world <- frame; others: base_link <- frame
  std::optional<RigidTransform> source_from_base;  // pose: T_S<-base_link when S is not base_link
  RigidTransform base_from_twist_frame;            // differential pose: base_link <- S
};

/// The per-part state robot_localization keeps between messages of one topic key.
class PartPreparer {
 public:
  explicit PartPreparer(PartSetup setup) : setup_(std::move(setup)) {}
  /// The measurement the node enqueues for this sample, or nullopt when it enqueues none (the
  /// first differential message, an IMU part whose covariance says "not provided").
  std::optional<Prepared> prepare(const Sample& sample);
  const PartSetup& setup() const { return setup_; }

 private:
  std::optional<Prepared> pose(const Sample& sample);
  std::optional<Prepared> imu_orientation(const Sample& sample);
  Prepared twist(const Sample& sample) const;
  Prepared angular_velocity(const Sample& sample) const;
  Prepared acceleration(const Sample& sample) const;
  // Differential mode of a pose (or IMU orientation, with its rotated covariance `current`):
  // the change since the previous message as a twist in base_link.
  std::optional<Prepared> differentiate(const Sample& sample, const RigidTransform& pose, const Mat6& current,
                                        const Mat6& stored, const std::array<bool, 6>& pose_bits);
  void force_two_d(Prepared& p) const;

  PartSetup setup_;
  bool have_previous_ = false;
  double previous_stamp_ = 0.0;
  RigidTransform previous_pose_;
  Mat6 previous_covariance_ = Mat6::Zero();
  std::optional<RigidTransform> relative_origin_;
};

/// The node's mask rotation: bit i of the rotated triple is set iff row i of R diag(m) has a
/// norm of at least 1e-6.
std::array<bool, 3> rotate_mask(const Mat3& r, const std::array<bool, 3>& bits);

/// blockdiag(R, R) C blockdiag(R, R)^T.
Mat6 rotate_covariance(const Mat3& r, const Mat6& c);

}  // namespace navtune::filter::node
