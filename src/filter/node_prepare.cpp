#include "node_prepare.hpp"

#include "navtune/core/rotation.hpp"

#include <cmath>

namespace navtune::filter::node {
namespace {

// sensor_msgs' "-1 in the first covariance entry: not provided" (RosFilter's |c + 1| < 1e-9).
bool not_provided(double first_covariance_entry) { return std::fabs(first_covariance_entry + 1.0) < 1e-9; }

std::array<bool, 3> bits_of(const StateMask& mask, int first) {
  return {mask[first], mask[first + 1], mask[first + 2]};
}

void set_bits(StateMask& mask, int first, const std::array<bool, 3>& bits) {
  for (int i = 0; i < 3; ++i) mask[first + i] = bits[i];
}

bool is_rotation_identity(const Mat3& r) { return r == Mat3::Identity(); }

}  // namespace

std::array<bool, 3> rotate_mask(const Mat3& r, const std::array<bool, 3>& bits) {
  Vec3 m(bits[0] ? 1.0 : 0.0, bits[1] ? 1.0 : 0.0, bits[2] ? 1.0 : 0.0);
  const Mat3 rotated = r * m.asDiagonal();
  return {rotated.row(0).norm() >= 1e-6, rotated.row(1).norm() >= 1e-6, rotated.row(2).norm() >= 1e-6};
}

Mat6 rotate_covariance(const Mat3& r, const Mat6& c) {
  Mat6 b = Mat6::Zero();
  b.topLeftCorner<3, 3>() = r;
  b.bottomRightCorner<3, 3>() = r;
  return b * c * b.transpose();
}

std::optional<Prepared> PartPreparer::prepare(const Sample& sample) {
  switch (setup_.kind) {
    case PartKind::Pose:
      return pose(sample);
    case PartKind::Twist:
      return twist(sample);
    case PartKind::ImuOrientation:
      return imu_orientation(sample);
    case PartKind::ImuAngularVelocity:
      if (not_provided(sample.covariance(kVroll, kVroll))) return std::nullopt;
      return angular_velocity(sample);
    case PartKind::ImuAcceleration:
      if (not_provided(sample.covariance(kAx, kAx))) return std::nullopt;
      return acceleration(sample);
  }
  return std::nullopt;
}

// preparePose for a pose message (not IMU data).
std::optional<Prepared> PartPreparer::pose(const Sample& sample) {
  const Mat6 c = sample.covariance.topLeftCorner<6, 6>();
  const RigidTransform measured{rotation_from_rpy(sample.values.segment<3>(kRoll)), sample.values.head<3>()};
  // C1: the covariance with the source frame's rotation taken out.
  const Mat6 c1 = setup_.source_from_base ? rotate_covariance(setup_.source_from_base->rotation.transpose(), c) : c;
  if (setup_.differential) {
    // Differential data are never moved into the target frame (the node looks up W <- W).
    const std::array<bool, 6> bits = {setup_.mask[kX],    setup_.mask[kY],     setup_.mask[kZ],
                                      setup_.mask[kRoll], setup_.mask[kPitch], setup_.mask[kYaw]};
    return differentiate(sample, measured, c1, c1, bits);
  }
  Prepared out;
  const RigidTransform& target = setup_.target_from_frame;
  set_bits(out.mask, kX, rotate_mask(target.rotation, bits_of(setup_.mask, kX)));
  set_bits(out.mask, kRoll, rotate_mask(target.rotation, bits_of(setup_.mask, kRoll)));
  if (target.is_identity() && !setup_.source_from_base && !setup_.relative) {
    out.z.head<6>() = sample.values.head<6>();
    out.r.topLeftCorner<6, 6>() = c;
  } else {
    RigidTransform p1 = setup_.source_from_base ? measured * *setup_.source_from_base : measured;
    if (setup_.relative) {
      if (!relative_origin_) relative_origin_ = p1;
      p1 = relative_origin_->inverse() * p1;
    }
    const RigidTransform p3 = target * p1;
    out.z.head<3>() = p3.translation;
    out.z.segment<3>(kRoll) = rpy_as_tf2(p3.rotation);
    out.r.topLeftCorner<6, 6>() = rotate_covariance(target.rotation, c1);
  }
  // The acceleration entries the node does not clear for odometry poses: fused as 0 (R 0).
  for (int k = kAx; k <= kAz; ++k) out.mask[k] = setup_.mask[k];
  force_two_d(out);
  return out;
}

// preparePose with imuData: the mount's rotation is taken off by subtracting its roll, pitch and
// yaw, then rotating the angle triple by the mount's yaw, as robot_localization does.
std::optional<Prepared> PartPreparer::imu_orientation(const Sample& sample) {
  if (not_provided(sample.covariance(kRoll, kRoll))) return std::nullopt;
  const Mat3& mount = setup_.target_from_frame.rotation;
  Prepared out;
  if (is_rotation_identity(mount) && !setup_.differential && !setup_.relative) {
    // With an unrotated mount the angles are the message's (robot_localization's round trip
    // through a quaternion changes them by a few ulp at most).
    set_bits(out.mask, kRoll, bits_of(setup_.mask, kRoll));
    out.z.segment<3>(kRoll) = sample.values.segment<3>(kRoll);
    out.r.block<3, 3>(kRoll, kRoll) = sample.covariance.block<3, 3>(kRoll, kRoll);
    force_two_d(out);
    return out;
  }
  const Vec3 mount_rpy = rpy_as_tf2(mount);
  const Mat3 yaw_only = rotation_from_rpy(0.0, 0.0, mount_rpy[2]);
  const std::array<bool, 3> bits = rotate_mask(yaw_only, bits_of(setup_.mask, kRoll));
  Mat6 c = Mat6::Zero();
  c.bottomRightCorner<3, 3>() = sample.covariance.block<3, 3>(kRoll, kRoll);
  const Mat6 c2 = rotate_covariance(yaw_only, c);
  const Vec3 rpy = sample.values.segment<3>(kRoll);
  const Vec3 offset(wrap_angle(rpy[0] - mount_rpy[0]), wrap_angle(rpy[1] - mount_rpy[1]),
                    wrap_angle(rpy[2] - mount_rpy[2]));
  RigidTransform p1{rotation_from_rpy(yaw_only * offset), Vec3::Zero()};
  if (setup_.differential) return differentiate(sample, p1, c2, c, {false, false, false, bits[0], bits[1], bits[2]});
  if (setup_.relative) {
    if (!relative_origin_) relative_origin_ = p1;
    p1 = relative_origin_->inverse() * p1;
  }
  set_bits(out.mask, kRoll, bits);
  out.z.segment<3>(kRoll) = rpy_as_tf2(p1.rotation);
  out.r.topLeftCorner<6, 6>() = c2;
  force_two_d(out);
  return out;
}

std::optional<Prepared> PartPreparer::differentiate(const Sample& sample, const RigidTransform& pose,
                                                    const Mat6& current, const Mat6& stored,
                                                    const std::array<bool, 6>& pose_bits) {
  if (!have_previous_) {
    have_previous_ = true;
    previous_pose_ = pose;
    previous_covariance_ = stored;
    previous_stamp_ = sample.stamp;
    return std::nullopt;
  }
  const RigidTransform delta = previous_pose_.inverse() * pose;
  const double dt = sample.stamp - previous_stamp_;
  // With dt = 0 these are not finite and the filter leaves them out, as robot_localization's does.
  const Vec3 linear = delta.translation / dt;
  const Vec3 angular = rpy_as_tf2(delta.rotation) / dt;
  // robot_localization's twist covariance: (C_k + C_k-1) dt (multiplied, not divided, by dt).
  const Mat6 c = (current + previous_covariance_) * dt;
  previous_pose_ = pose;
  previous_covariance_ = stored;
  previous_stamp_ = sample.stamp;

  // prepareTwist in the pose's source frame.
  const RigidTransform& frame = setup_.base_from_twist_frame;
  Prepared out;
  set_bits(out.mask, kVx, rotate_mask(frame.rotation, {pose_bits[0], pose_bits[1], pose_bits[2]}));
  set_bits(out.mask, kVroll, rotate_mask(frame.rotation, {pose_bits[3], pose_bits[4], pose_bits[5]}));
  out.z.segment<3>(kVx) = frame.rotation * linear;
  out.z.segment<3>(kVroll) = frame.rotation * angular;
  out.r.block<6, 6>(kVx, kVx) = rotate_covariance(frame.rotation, c);
  if (!frame.translation.isZero(0.0)) out.state_terms |= kTwistLeverArm;
  force_two_d(out);
  return out;
}

Prepared PartPreparer::twist(const Sample& sample) const {
  const RigidTransform& frame = setup_.target_from_frame;
  Prepared out;
  if (is_rotation_identity(frame.rotation)) {
    set_bits(out.mask, kVx, bits_of(setup_.mask, kVx));
    set_bits(out.mask, kVroll, bits_of(setup_.mask, kVroll));
    out.z.segment<6>(kVx) = sample.values.segment<6>(kVx);
    out.r.block<6, 6>(kVx, kVx) = sample.covariance.block<6, 6>(kVx, kVx);
  } else {
    set_bits(out.mask, kVx, rotate_mask(frame.rotation, bits_of(setup_.mask, kVx)));
    set_bits(out.mask, kVroll, rotate_mask(frame.rotation, bits_of(setup_.mask, kVroll)));
    out.z.segment<3>(kVx) = frame.rotation * sample.values.segment<3>(kVx);
    out.z.segment<3>(kVroll) = frame.rotation * sample.values.segment<3>(kVroll);
    out.r.block<6, 6>(kVx, kVx) = rotate_covariance(frame.rotation, sample.covariance.block<6, 6>(kVx, kVx));
  }
  // v_base = R v + t x omega_state, with the state's rate at callback time.
  if (!frame.translation.isZero(0.0)) out.state_terms |= kTwistLeverArm;
  // The acceleration entries the node does not clear for twists: fused as 0 (R 0).
  for (int k = kAx; k <= kAz; ++k) out.mask[k] = setup_.mask[k];
  force_two_d(out);
  return out;
}

Prepared PartPreparer::angular_velocity(const Sample& sample) const {
  const Mat3& r = setup_.target_from_frame.rotation;
  Prepared out;
  if (is_rotation_identity(r)) {
    set_bits(out.mask, kVroll, bits_of(setup_.mask, kVroll));
    out.z.segment<3>(kVroll) = sample.values.segment<3>(kVroll);
    out.r.block<3, 3>(kVroll, kVroll) = sample.covariance.block<3, 3>(kVroll, kVroll);
  } else {
    set_bits(out.mask, kVroll, rotate_mask(r, bits_of(setup_.mask, kVroll)));
    out.z.segment<3>(kVroll) = r * sample.values.segment<3>(kVroll);
    out.r.block<3, 3>(kVroll, kVroll) = r * sample.covariance.block<3, 3>(kVroll, kVroll) * r.transpose();
  }
  force_two_d(out);
  return out;
}

// prepareAcceleration, noetic's order: gravity off in the sensor frame, then into base_link.
Prepared PartPreparer::acceleration(const Sample& sample) const {
  const Mat3& mount = setup_.target_from_frame.rotation;
  Prepared out;
  Vec3 a = sample.values.segment<3>(kAx);
  if (setup_.remove_gravity) {
    if (not_provided(sample.covariance(kRoll, kRoll))) {
      out.state_terms |= kGravityFromState;  // no orientation: the filter's own, at callback time
    } else {
      const Mat3 orientation = rotation_from_rpy(sample.values.segment<3>(kRoll));
      const Vec3 g(0.0, 0.0, setup_.gravity);
      const Vec3 gravity_in_sensor =
          setup_.relative ? Vec3(mount.transpose() * (orientation.transpose() * g)) : Vec3(orientation.transpose() * g);
      a -= gravity_in_sensor;
    }
  }
  if (is_rotation_identity(mount)) {
    set_bits(out.mask, kAx, bits_of(setup_.mask, kAx));
    out.z.segment<3>(kAx) = a;
    out.r.block<3, 3>(kAx, kAx) = sample.covariance.block<3, 3>(kAx, kAx);
  } else {
    set_bits(out.mask, kAx, rotate_mask(mount, bits_of(setup_.mask, kAx)));
    out.z.segment<3>(kAx) = mount * a;
    out.r.block<3, 3>(kAx, kAx) = mount * sample.covariance.block<3, 3>(kAx, kAx) * mount.transpose();
  }
  // a_base += t x alpha - (t x omega) x omega, from the state at callback time.
  if (!setup_.target_from_frame.translation.isZero(0.0)) out.state_terms |= kAccelerationLeverArm;
  force_two_d(out);
  return out;
}

// forceTwoD: z, roll, pitch, vz, vroll, vpitch and az fused as 0 at variance 1e-6, on every
// part; the off-diagonal entries are left as they are.
void PartPreparer::force_two_d(Prepared& p) const {
  if (!setup_.two_d_mode) return;
  for (int k : {kZ, kRoll, kPitch, kVz, kVroll, kVpitch, kAz}) {
    p.z[k] = 0.0;
    p.r(k, k) = 1e-6;
    p.mask[k] = true;
  }
}

}  // namespace navtune::filter::node
