#include "inject.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "dds.h"
#include "gvdx/ros2/ros2_config.h"
#include "log.h"
#include "messages.h"

namespace gvdx_ros2 {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct BadMap {
  const char* what;
  std::function<void(nav_msgs_msg_dds__OccupancyGrid_&)> spoil;  // on a good 20 x 20 map
};

// The first map is good: the later ones are judged against it (shrinks, moves).
std::vector<BadMap> badMaps() {
  return {
      {"a good map", [](auto&) {}},
      {"data shorter than width * height", [](auto& m) { m.data._length = 10; }},
      {"an absurd size", [](auto& m) { m.info.width = m.info.height = 200000; }},
      {"a NaN resolution", [](auto& m) { m.info.resolution = float(kNaN); }},
      {"another frame", [](auto& m) { m.header.frame_id = const_cast<char*>("odom"); }},
      {"a shrunk map", [](auto& m) { m.info.width = 10, m.data._length = 200; }},
      {"a map moved by a fraction of a cell", [](auto& m) { m.info.origin.position.x = 0.01; }},
      {"a rotated map",
       [](auto& m) {
         m.info.origin.orientation = {0.0, 0.0, 0.5, 0.8660254037844386};
       }},
      {"a cell value of 120", [](auto& m) { m.data._buffer[3] = 120; }},
  };
}

void pause() {
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

// Waits up to 20 s for a reader (the explorer) on writer's topic.
void awaitReader(const Entity& writer, const std::string& topic) {
  for (int k = 0; k < 200 && matchedCount(writer) == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (matchedCount(writer) == 0) throw DdsError("no reader on " + topic + " within 20 s");
}

void injectMaps(const Entity& participant, const gvdx::Ros2Options& o, Log& log) {
  const Entity w =
      makeWriter(participant, nav_msgs_msg_dds__OccupancyGrid__desc, o.map_topic, qos::kMap);
  awaitReader(w, o.map_topic);
  for (const auto& bad : badMaps()) {
    gvdx_ros::Grid grid{20, 20, 0.05, 0.0, 0.0, std::vector<std::int8_t>(400, 0)};
    OccupancyGridOut out(o.map_frame, wallSeconds(), grid);
    auto msg = out.msg();  // a copy: its buffers are still the owner's
    bad.spoil(msg);
    write(w, &msg, o.map_topic);
    log.info("sent " + std::string(bad.what));
    pause();
  }
}

void injectTransforms(const Entity& participant, const gvdx::Ros2Options& o, Log& log) {
  const Entity w = makeWriter(participant, tf2_msgs_msg_dds__TFMessage__desc, o.tf_topic, qos::kTf);
  awaitReader(w, o.tf_topic);
  const std::pair<const char*, std::function<void(geometry_msgs_msg_dds__Transform_&)>> bad[] = {
      {"a NaN translation", [](auto& t) { t.translation.x = kNaN; }},
      {"a zero quaternion",
       [](auto& t) {
         t.rotation = {0.0, 0.0, 0.0, 0.0};
       }},
  };
  for (const auto& [what, spoil] : bad) {
    TfOut tf;
    tf.add(o.map_frame, o.base_frame, wallSeconds(), {});
    auto msg = tf.msg();
    spoil(msg.transforms._buffer[0].transform);
    write(w, &msg, o.tf_topic);
    log.info(std::string("sent a transform with ") + what);
    pause();
  }
}

}  // namespace

void addInjectCommand(CLI::App& wire, std::function<int()>& action) {
  auto* cmd =
      wire.add_subcommand("inject", "publish bad maps and transforms on the explorer's topics");
  auto cfg = std::make_shared<std::string>();
  cmd->add_option("--config", *cfg, "YAML configuration, as for explore");
  cmd->callback([&action, cfg] {
    action = [cfg] {
      const gvdx::Ros2Config c = gvdx::loadRos2Config(*cfg, {});
      const Entity participant = makeParticipant(resolveDomain(c.ros2.domain_id));
      Log log("gvdx-ros2 inject");
      injectMaps(participant, c.ros2, log);
      injectTransforms(participant, c.ros2, log);
      return 0;
    };
  });
}

}  // namespace gvdx_ros2
