#pragma once
// The 15-state layout of robot_localization, used everywhere in navtune: truth, estimates,
// measurement masks. World frame ENU (z up), body frame x forward / y left / z up.
#include <Eigen/Core>

#include <array>
#include <string_view>

namespace navtune {

inline constexpr int kStateSize = 15;

enum StateIndex : int {
  kX = 0,
  kY,
  kZ,  // world position (m)
  kRoll,
  kPitch,
  kYaw,  // world fixed-axis RPY, R = Rz(yaw) Ry(pitch) Rx(roll) (rad)
  kVx,
  kVy,
  kVz,  // body-frame linear velocity (m/s)
  kVroll,
  kVpitch,
  kVyaw,  // body-frame angular velocity (rad/s)
  kAx,
  kAy,
  kAz  // body-frame linear acceleration, gravity excluded (m/s^2)
};

inline constexpr std::array<std::string_view, kStateSize> kStateNames = {
    "x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "vroll", "vpitch", "vyaw", "ax", "ay", "az"};

/// True for the three angle states, whose differences must be wrapped.
constexpr bool is_angle_state(int i) { return i == kRoll || i == kPitch || i == kYaw; }

using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace navtune
