#pragma once
// Static frames as tf2 holds them for robot_localization's node: a tree of parent <- child
// transforms (a launch file's static_transform_publisher, a recording's /tf_static), and the
// lookups the node makes to bring a message into its target frame.
#include "navtune/core/rotation.hpp"
#include "navtune/core/state.hpp"
#include "navtune/log/measurement_log.hpp"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace navtune::filter {

/// Maps coordinates in a source frame into a target frame: p_target = rotation p_source + translation.
struct RigidTransform {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();

  static RigidTransform identity() { return {}; }
  bool is_identity() const { return rotation == Mat3::Identity() && translation.isZero(0.0); }
  RigidTransform operator*(const RigidTransform& other) const {
    return {rotation * other.rotation, rotation * other.translation + translation};
  }
  RigidTransform inverse() const {
    const Mat3 rt = rotation.transpose();
    return {rt, -(rt * translation)};
  }
};

class FrameTree {
 public:
  /// Adds parent <- child. Throws InvalidArgument when the child already has another parent or
  /// the transform would close a loop (tf2 holds a tree).
  void add(const log::FrameTransform& transform, const std::string& source);
  /// T_target<-source, composed through the tree; identity when the frames are the same; nullopt
  /// when they are not connected.
  std::optional<RigidTransform> lookup(const std::string& target, const std::string& source) const;

 private:
  struct Edge {
    std::string parent;
    RigidTransform parent_from_child;
    std::string source;  // where the transform came from, for errors
  };
  // The chain to the root: T_root<-frame and the root's name.
  std::pair<std::string, RigidTransform> to_root(const std::string& frame) const;
  std::map<std::string, Edge> parent_of_;
};

}  // namespace navtune::filter
