#pragma once
// Shared by the bridge's translation units (C++20, core headers, never ROS headers).

#include <stdexcept>

#include "gvdx/common/error.h"
#include "gvdx/config/run_config.h"
#include "gvdx/explore/explorer.h"
#include "gvdx/grid/geometry.h"
#include "gvdx_ros/bridge.h"

namespace gvdx_ros::detail {

/// The full configuration tree with the request applied (file first, then settings).
gvdx::RunConfig makeConfig(const ConfigRequest& request);

/// ExplorerCore::create and SimCore::create over a configuration tree built elsewhere (gvdx-ros2
/// reads one with a ros2 section of its own).
std::unique_ptr<ExplorerCore> makeExplorerCore(const gvdx::RunConfig& config,
                                               const ExplorerCore::Options& options);
std::unique_ptr<SimCore> makeSimCore(const gvdx::RunConfig& config,
                                     const SimCore::Options& options);

/// An ExplorerCore over any explorer (tests drive one of their own through it).
std::unique_ptr<ExplorerCore> makeExplorerCore(const gvdx::RunConfig& config,
                                               std::unique_ptr<gvdx::Explorer> explorer);
/// A team's: one explorer per robot, over one map.
std::unique_ptr<ExplorerCore> makeExplorerCore(
    const gvdx::RunConfig& config, std::vector<std::unique_ptr<gvdx::Explorer>> explorers);

inline gvdx::Pose2 toCore(const Pose& p) {
  return {p.x, p.y, p.yaw};
}
inline Pose fromCore(const gvdx::Pose2& p) {
  return {p.x, p.y, p.yaw};
}

/// Runs f, turning the core's input errors (and invalid arguments) into BridgeInputError.
template <class F>
auto translateErrors(const char* what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const gvdx::InputError& e) {
    throw BridgeInputError(std::string(what) + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw BridgeInputError(std::string(what) + ": " + e.what());
  }
}

}  // namespace gvdx_ros::detail
