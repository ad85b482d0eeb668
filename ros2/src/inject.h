#pragma once
// `gvdx-ros2 wire inject`: publishes, on the explorer's topics, one message of every kind of bad
// input the explorer must reject (ros2/test.sh checks its log names each and that it lives on).

#include <CLI/CLI.hpp>
#include <functional>

namespace gvdx_ros2 {

void addInjectCommand(CLI::App& wire, std::function<int()>& action);

}  // namespace gvdx_ros2
