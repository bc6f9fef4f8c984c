#include "navtune/filter/frames.hpp"

#include <cmath>

#include "navtune/core/error.hpp"

namespace navtune::filter {

void FrameTree::add(const log::FrameTransform& t, const std::string& source) {
  if (t.parent == t.child) throw InvalidArgument(source + ": a transform from frame '" + t.child + "' to itself");
  const auto parent_of = [this](const std::string& frame) -> const std::string* {
    const auto it = parent_of_.find(frame);
    return it == parent_of_.end() ? nullptr : &it->second.parent;
  };
  switch (log::frame_tree_fault(t, parent_of)) {
    case log::FrameTreeFault::second_parent: {
      const Edge& existing = parent_of_.at(t.child);
      throw InvalidArgument(source + ": frame '" + t.child + "' already has the parent '" + existing.parent +
                            "' (from " + existing.source + "); a frame has one parent");
    }
    case log::FrameTreeFault::loop:
      throw InvalidArgument(source + ": the transform " + t.parent + " <- " + t.child + " closes a loop of frames");
    case log::FrameTreeFault::none:
      break;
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
