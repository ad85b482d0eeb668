// gvdx-ros2: gvdx on ROS 2 robots at the DDS level (docs/ros2.md). Subcommands: explore (the
// explorer for a SLAM + Nav2 robot), sim (the simulator as a ROS 2 world for tests), config
// (the effective configuration), wire (serialised messages, QoS and bad input for the checks of
// ros2/test.sh).
// Exit codes: 0 done, 1 gave up (explore --max-wall-s) or DDS failed, 2 bad input.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>

#include "dds.h"
#include "explorer.h"
#include "gvdx/common/error.h"
#include "gvdx/io/config.h"
#include "gvdx_ros/bridge.h"
#include "log.h"
#include "sim.h"
#include "wire.h"

namespace {

struct ConfigArgs {
  std::string file;
  std::vector<std::string> settings;
  void add(CLI::App* cmd) {
    cmd->add_option("--config", file, "YAML configuration (gvdx config sections and ros2:)");
    cmd->add_option("--set", settings, "section.key=value, after the file (repeatable)");
  }
};

// Adds --config and --set to cmd; when cmd is chosen, the action loads the configuration into
// the request and runs it.
template <class Request>
void onRun(CLI::App* cmd, std::function<int()>& action, std::shared_ptr<Request> req,
           int (*run)(const Request&)) {
  auto cfg = std::make_shared<ConfigArgs>();
  cfg->add(cmd);
  cmd->callback([&action, req, cfg, run] {
    action = [req, cfg, run] {
      req->config = gvdx::loadRos2Config(cfg->file, cfg->settings);
      return run(*req);
    };
  });
}

void addExplore(CLI::App& app, std::function<int()>& action) {
  auto* cmd = app.add_subcommand("explore", "explore with a SLAM + Nav2 robot over DDS");
  auto req = std::make_shared<gvdx_ros2::ExploreRequest>();
  cmd->add_option("--method", req->method, "exploration method (gvdx methods)");
  cmd->add_option("--seed", req->seed, "seed of the method's randomness");
  cmd->add_option("--max-wall-s", req->max_wall_s, "give up after this long (exit 1); 0: never");
  onRun(cmd, action, req, gvdx_ros2::explore);
}

void addSim(CLI::App& app, std::function<int()>& action) {
  auto* cmd = app.add_subcommand("sim", "the gvdx simulator as a ROS 2 world (tests)");
  auto req = std::make_shared<gvdx_ros2::SimRequest>();
  cmd->add_option("--env", req->env, "built-in environment (gvdx envs)");
  cmd->add_option("--map", req->map_yaml, "map_server YAML");
  cmd->add_option("--seed", req->seed, "laser noise seed");
  cmd->add_option("--real-time-factor", req->real_time_factor, "simulated s per wall s")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--map-period-s", req->map_period_s, "simulated s between maps")
      ->check(CLI::Range(0.01, 1000.0));
  onRun(cmd, action, req, gvdx_ros2::simulate);
}

void addConfig(CLI::App& app, std::function<int()>& action) {
  auto* cmd = app.add_subcommand("config", "print the effective configuration (ros2 section too)");
  auto cfg = std::make_shared<ConfigArgs>();
  cfg->add(cmd);
  cmd->callback([&action, cfg] {
    action = [cfg] {
      gvdx::Ros2Config c = gvdx::loadRos2Config(cfg->file, cfg->settings);
      std::printf("%s", gvdx::configToYaml(c).c_str());
      return 0;
    };
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gvdx-ros2: gvdx exploration on ROS 2 robots, at the DDS level (no rclcpp)"};
  app.require_subcommand(1);
  std::function<int()> action;
  addExplore(app, action);
  addSim(app, action);
  addConfig(app, action);
  gvdx_ros2::addWireCommand(app, action);
  try {
    app.parse(argc, argv);
    gvdx_ros2::installStopHandlers();
    return action();
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const gvdx::InputError& e) {
    std::fprintf(stderr, "gvdx-ros2: %s\n", e.what());
    return 2;
  } catch (const gvdx_ros::BridgeInputError& e) {
    std::fprintf(stderr, "gvdx-ros2: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gvdx-ros2: %s\n", e.what());
    return 1;
  }
}
