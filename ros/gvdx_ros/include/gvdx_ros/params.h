#pragma once
// A node's private parameters. Its own (~method, ~map_frame, ...) are read through NodeParams
// with their defaults and checked; every key of the gvdx configuration tree is a private
// parameter too: key "explorer.gvd.frontiers.delta" is ~explorer/gvd/frontiers/delta. A YAML file
// given as ~config is applied first, then ~sensor, then the parameters, through the core's own
// validation (bounds, choices, unknown keys), so a parameter can never mean something different
// from the same key in a config file. A private parameter that is neither the node's own nor a
// configuration key is an error naming it.

#include <ros/node_handle.h>

#include <set>
#include <string>

#include "gvdx_ros/bridge.h"

namespace gvdx_ros {

class NodeParams {
 public:
  explicit NodeParams(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  /// The parameter, or fallback when it is not set. Throws BridgeInputError naming it when it
  /// has the wrong type or lies outside [lo, hi].
  std::string text(const std::string& name, const std::string& fallback);
  bool flag(const std::string& name, bool fallback);
  double number(const std::string& name, double fallback, double lo, double hi);
  int integer(const std::string& name, int fallback, int lo, int hi);
  /// Marks a parameter the node reads itself in another way (a list, say).
  void own(const std::string& name) { own_.insert(name); }

  /// ~config, ~sensor, ~robots (the team size, configuration key sim.robots, 1 to 8) and the
  /// configuration keys as a request for the core. Call it after the node read all of its own
  /// parameters: any other private parameter is a BridgeInputError.
  ConfigRequest config();

 private:
  template <class T>
  bool read(const std::string& name, T& value, const char* expected);

  ros::NodeHandle nh_;
  std::set<std::string> own_;
};

/// Where robot (0-based) of a team of robots lives: "" for a robot alone (today's names),
/// "robot_<robot + 1>/" in a team, before its topics, frames and action (docs/ros.md).
std::string robotPrefix(int robots, int robot);

}  // namespace gvdx_ros
