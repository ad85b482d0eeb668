#pragma once
// A thin C++ layer over Cyclone DDS's C API: participants, readers and writers that delete
// themselves, created with the QoS ROS 2 uses on each topic, and samples taken on loan.

#include <dds/dds.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>

namespace gvdx_ros2 {

/// A DDS call failed (message names the call and Cyclone's reason).
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The QoS of one topic, as ROS 2 sets it (rmw_cyclonedds maps each ROS 2 policy one to one).
struct Qos {
  bool reliable = true;
  bool transient_local = false;
  int depth = 1;  ///< keep last depth
};

/// The QoS gvdx uses per topic (docs/ros2.md): what slam_toolbox, map_server, tf2_ros and Nav2
/// publish or subscribe with, so every pair matches.
namespace qos {
inline constexpr Qos kMap{true, true, 1};       // slam_toolbox, map_server: latched map
inline constexpr Qos kTf{true, false, 100};     // tf2_ros dynamic transforms
inline constexpr Qos kTfStatic{true, true, 1};  // tf2_ros static transforms (all in one message)
// tf2_ros's static listener: deep enough for every publisher's latched message.
inline constexpr Qos kTfStaticReader{true, true, 100};
inline constexpr Qos kGoal{true, false, 1};      // bt_navigator's /goal_pose: system default
inline constexpr Qos kNavStatus{true, true, 1};  // rclcpp_action's status topic
inline constexpr Qos kMarkers{true, true, 1};    // a late RViz 2 still gets the last markers
inline constexpr Qos kPlan{true, false, 1};
inline constexpr Qos kClock{false, false, 1};  // rclcpp's ClockQoS: best effort, keep last 1
}  // namespace qos

/// An entity handle deleted (with its children) when it goes.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t id) : id_(id) {}
  Entity(Entity&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Entity& operator=(Entity&& o) noexcept {
    std::swap(id_, o.id_);
    return *this;
  }
  ~Entity() {
    if (id_ > 0) dds_delete(id_);
  }
  dds_entity_t id() const { return id_; }

 private:
  dds_entity_t id_ = 0;
};

/// Throws DdsError when rc is a DDS error code.
dds_entity_t check(dds_entity_t rc, const std::string& what);

/// The domain of ros2.domain_id (-1: $ROS_DOMAIN_ID, or 0 when unset); gvdx::InputError for a
/// bad $ROS_DOMAIN_ID.
int resolveDomain(int domain_id);

/// A participant on domain, configured by $CYCLONEDDS_URI (the robot's DDS configuration).
Entity makeParticipant(int domain);

/// A DDS QoS object for spec (XCDR1 data representation: what ROS 2 sends).
dds_qos_t* makeQos(const Qos& spec);

/// A reader or writer of type desc on ROS 2 topic ros_topic (DDS topic rt/...); InputError for
/// a bad topic name.
Entity makeReader(const Entity& participant, const dds_topic_descriptor_t& desc,
                  const std::string& ros_topic, const Qos& spec);
Entity makeWriter(const Entity& participant, const dds_topic_descriptor_t& desc,
                  const std::string& ros_topic, const Qos& spec);

/// Takes every valid sample waiting at reader, calling f(const T&) on each.
template <class T, class F>
int takeAll(const Entity& reader, F&& f) {
  constexpr int kBatch = 16;
  int total = 0;
  while (true) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader.id(), samples, infos, kBatch, kBatch);
    if (n <= 0) return total;
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) f(*static_cast<const T*>(samples[i])), ++total;
    }
    dds_return_loan(reader.id(), samples, n);
  }
}

/// Writes one sample; DdsError when Cyclone refuses.
void write(const Entity& writer, const void* sample, const std::string& what);

/// A reader's or writer's DDS topic and type names and QoS, as Cyclone reports them.
nlohmann::json describeEndpoint(const Entity& endpoint);

/// How many remote (or local) endpoints match this reader or writer.
int matchedCount(const Entity& endpoint);

}  // namespace gvdx_ros2
