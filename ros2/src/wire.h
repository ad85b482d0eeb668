#pragma once
// `gvdx-ros2 wire`: the serialised form of every message type gvdx sends or reads, for the wire
// checks against independent ROS 2 implementations (ros2/wire/check.js): encode writes
// canonical samples as CDR files, decode reads CDR files into JSON, qos prints the names and
// QoS of every gvdx endpoint as Cyclone reports them.

#include <CLI/CLI.hpp>
#include <functional>

namespace gvdx_ros2 {

void addWireCommand(CLI::App& app, std::function<int()>& action);

}  // namespace gvdx_ros2
