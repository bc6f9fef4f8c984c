#include "navtune/filter/frames.hpp"

#include <cmath>

#include "navtune/core/error.hpp"

namespace navtune::filter {

std::array<double, 4> quaternion_from_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(0.5 * roll), sr = std::sin(0.5 * roll);
  const double cp = std::cos(0.5 * pitch), sp = std::sin(0.5 * pitch);
  const double cy = std::cos(0.5 * yaw), sy = std::sin(0.5 * yaw);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

Mat3 rotation_from_quaternion(double x, double y, double z, double w) {
  const double d = x * x + y * y + z * z + w * w;
  const double s = 2.0 / d;
  const double xs = x * s, ys = y * s, zs = z * s;
  const double wx = w * xs, wy = w * ys, wz = w * zs;
  const double xx = x * xs, xy = x * ys, xz = x * zs;
  const double yy = y * ys, yz = y * zs, zz = z * zs;
  Mat3 r;
  // clang-format off
  r << 1.0 - (yy + zz), xy - wz,         xz + wy,
       xy + wz,         1.0 - (xx + zz), yz - wx,
       xz - wy,         yz + wx,         1.0 - (xx + yy);
  // clang-format on
  return r;
}

void FrameTree::add(const log::FrameTransform& t, const std::string& source) {
  if (t.parent == t.child) throw InvalidArgument(source + ": a transform from frame '" + t.child + "' to itself");
  const auto existing = parent_of_.find(t.child);
  if (existing != parent_of_.end())
    throw InvalidArgument(source + ": frame '" + t.child + "' already has the parent '" + existing->second.parent +
                          "' (from " + existing->second.source + "); a frame has one parent");
  // A loop would make the new parent a descendant of the child.
  for (std::string frame = t.parent;;) {
    if (frame == t.child)
      throw InvalidArgument(source + ": the transform " + t.parent + " <- " + t.child + " closes a loop of frames");
    const auto up = parent_of_.find(frame);
    if (up == parent_of_.end()) break;
    frame = up->second.parent;
  }
  RigidTransform transform;
  transform.rotation = rotation_from_quaternion(t.rotation[0], t.rotation[1], t.rotation[2], t.rotation[3]);
  transform.translation = Vec3(t.translation[0], t.translation[1], t.translation[2]);
  parent_of_.emplace(t.child, Edge{t.parent, transform, source});
}

std::pair<std::string, RigidTransform> FrameTree::to_root(const std::string& frame) const {
  RigidTransform root_from_frame;
  std::string at = frame;
  for (auto up = parent_of_.find(at); up != parent_of_.end(); up = parent_of_.find(at)) {
    root_from_frame = up->second.parent_from_child * root_from_frame;
    at = up->second.parent;
  }
  return {at, root_from_frame};
}

std::optional<RigidTransform> FrameTree::lookup(const std::string& target, const std::string& source) const {
  if (target == source) return RigidTransform::identity();
  const auto [target_root, root_from_target] = to_root(target);
  const auto [source_root, root_from_source] = to_root(source);
  if (target_root != source_root) return std::nullopt;
  return root_from_target.inverse() * root_from_source;
}

}  // namespace navtune::filter
