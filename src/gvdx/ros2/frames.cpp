#include "gvdx/ros2/frames.h"

#include <algorithm>
#include <cmath>

namespace gvdx {
namespace {

bool allFinite(const FrameTransform& t) {
  for (double v : {t.stamp_s, t.tx, t.ty, t.tz, t.qx, t.qy, t.qz, t.qw}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// tf2 warns about quaternions off unit length by more than this and normalises them; one
// further off is garbage, not rounding.
constexpr double kQuaternionTolerance = 0.01;

}  // namespace

Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y,
          std::remainder(a.yaw + b.yaw, 2.0 * M_PI)};
}

Pose2 inverse(const Pose2& p) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, -p.yaw};
}

double yawOfQuaternion(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}

std::optional<std::string> FrameTree::set(const FrameTransform& t, bool is_static) {
  if (t.parent.empty() || t.child.empty()) return "a transform with an empty frame name";
  if (t.parent == t.child) return "transform from '" + t.parent + "' to itself";
  if (!allFinite(t)) return "transform " + t.parent + " -> " + t.child + ": a value is not finite";
  const double norm = std::sqrt(t.qx * t.qx + t.qy * t.qy + t.qz * t.qz + t.qw * t.qw);
  if (std::abs(norm - 1.0) > kQuaternionTolerance) {
    return "transform " + t.parent + " -> " + t.child + ": rotation quaternion of length " +
           std::to_string(norm) + ", not a unit quaternion";
  }
  const auto it = edges_.find(t.child);
  if (it != edges_.end() && it->second.parent != t.parent) {
    return "transform " + t.parent + " -> " + t.child + ": '" + t.child + "' already has parent '" +
           it->second.parent + "'";
  }
  for (auto up = edges_.find(t.parent); up != edges_.end(); up = edges_.find(up->second.parent)) {
    if (up->second.parent == t.child) {
      return "transform " + t.parent + " -> " + t.child + " closes a loop";
    }
  }
  edges_[t.child] = {
      t.parent, {t.tx, t.ty, yawOfQuaternion(t.qx, t.qy, t.qz, t.qw)}, t.stamp_s, is_static};
  return std::nullopt;
}

bool FrameTree::known(const std::string& frame) const {
  if (edges_.count(frame)) return true;
  return std::any_of(edges_.begin(), edges_.end(),
                     [&](const auto& e) { return e.second.parent == frame; });
}

FrameTree::Chain FrameTree::toRoot(const std::string& frame) const {
  Chain chain{frame, {}, std::nullopt};
  // set() keeps the tree free of loops, so every walk up ends at a root.
  for (auto it = edges_.find(frame); it != edges_.end(); it = edges_.find(it->second.parent)) {
    chain.pose = compose(it->second.pose, chain.pose);
    chain.root = it->second.parent;
    if (!it->second.is_static) {
      chain.oldest_stamp_s =
          std::min(chain.oldest_stamp_s.value_or(it->second.stamp_s), it->second.stamp_s);
    }
  }
  return chain;
}

std::variant<FrameTree::Lookup, std::string> FrameTree::lookup(const std::string& target,
                                                               const std::string& source) const {
  for (const auto* f : {&target, &source}) {
    if (!known(*f)) return "unknown frame '" + *f + "'";
  }
  const Chain t = toRoot(target), s = toRoot(source);
  if (t.root != s.root) {
    return "frames '" + target + "' and '" + source + "' are not connected (roots '" + t.root +
           "' and '" + s.root + "')";
  }
  std::optional<double> oldest = t.oldest_stamp_s;
  if (s.oldest_stamp_s) oldest = std::min(oldest.value_or(*s.oldest_stamp_s), *s.oldest_stamp_s);
  return Lookup{compose(inverse(t.pose), s.pose), oldest};
}

}  // namespace gvdx
