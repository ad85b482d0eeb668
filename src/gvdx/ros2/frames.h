#pragma once
// The robot's transform tree as tf2 keeps it, reduced to what an explorer needs: the latest
// transform of every child frame, composed into the pose of one frame in another
// (map -> odom -> base_link). Every transform from the network is checked before it is kept.

#include <map>
#include <optional>
#include <string>
#include <variant>

#include "gvdx/grid/geometry.h"

namespace gvdx {

/// One geometry_msgs/TransformStamped: child's pose in parent (translation, unit quaternion).
struct FrameTransform {
  std::string parent, child;
  double stamp_s = 0.0;
  double tx = 0.0, ty = 0.0, tz = 0.0;
  double qx = 0.0, qy = 0.0, qz = 0.0, qw = 1.0;
};

class FrameTree {
 public:
  /// Keeps t as the latest transform of t.child; nothing when accepted, else why not (empty or
  /// equal frame names, a non-finite value, a quaternion far from unit length, a loop, or a
  /// child that already has another parent: tf2 allows one parent per frame).
  std::optional<std::string> set(const FrameTransform& t, bool is_static);

  /// The planar pose of source in target (yaw about z; roll and pitch are dropped), with the
  /// stamp of the oldest dynamic transform it is composed of (static ones never age): an error
  /// naming the unknown frame, or the frames when they are not connected.
  struct Lookup {
    Pose2 pose;
    std::optional<double> oldest_stamp_s;  ///< none: only static transforms
  };
  std::variant<Lookup, std::string> lookup(const std::string& target,
                                           const std::string& source) const;

 private:
  struct Edge {
    std::string parent;
    Pose2 pose;
    double stamp_s = 0.0;
    bool is_static = false;
  };
  struct Chain {
    std::string root;
    Pose2 pose;  // the frame in root
    std::optional<double> oldest_stamp_s;
  };
  Chain toRoot(const std::string& frame) const;
  bool known(const std::string& frame) const;

  std::map<std::string, Edge> edges_;  // by child
};

/// a * b: b given in a's frame, expressed in the frame a is given in.
Pose2 compose(const Pose2& a, const Pose2& b);
Pose2 inverse(const Pose2& p);
/// The yaw of a unit quaternion.
double yawOfQuaternion(double qx, double qy, double qz, double qw);

}  // namespace gvdx
