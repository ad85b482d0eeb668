#include "dds.h"

#include <cstdlib>
#include <memory>

#include "gvdx/common/error.h"
#include "gvdx/ros2/names.h"

namespace gvdx_ros2 {
namespace {

using QosPtr = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;

// Topics are left to the participant: Cyclone deletes them with it, after their readers.
dds_entity_t makeTopic(const Entity& participant, const dds_topic_descriptor_t& desc,
                       const std::string& dds_topic) {
  return check(dds_create_topic(participant.id(), &desc, dds_topic.c_str(), nullptr, nullptr),
               "create topic " + dds_topic);
}

}  // namespace

dds_entity_t check(dds_entity_t rc, const std::string& what) {
  if (rc < 0) throw DdsError("DDS: " + what + ": " + dds_strretcode(rc));
  return rc;
}

int resolveDomain(int domain_id) {
  if (domain_id >= 0) return domain_id;
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (*end != '\0' || v < 0 || v > 232) {
    throw gvdx::InputError(std::string("ROS_DOMAIN_ID '") + env + "': not a domain id 0..232");
  }
  return int(v);
}

Entity makeParticipant(int domain) {
  return Entity(check(dds_create_participant(dds_domainid_t(domain), nullptr, nullptr),
                      "create participant on domain " + std::to_string(domain)));
}

dds_qos_t* makeQos(const Qos& spec) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, spec.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_SECS(1));
  dds_qset_durability(
      q, spec.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, spec.depth);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  return q;
}

namespace {

Entity makeEndpoint(const Entity& participant, const dds_topic_descriptor_t& desc,
                    const std::string& ros_topic, const Qos& spec, bool is_writer) {
  const std::string dds_topic = gvdx::ddsTopicName(ros_topic);
  const dds_entity_t topic = makeTopic(participant, desc, dds_topic);
  const QosPtr q(makeQos(spec), &dds_delete_qos);
  const dds_entity_t e = is_writer ? dds_create_writer(participant.id(), topic, q.get(), nullptr)
                                   : dds_create_reader(participant.id(), topic, q.get(), nullptr);
  return Entity(
      check(e, std::string(is_writer ? "create writer on " : "create reader on ") + dds_topic));
}

}  // namespace

Entity makeReader(const Entity& participant, const dds_topic_descriptor_t& desc,
                  const std::string& ros_topic, const Qos& spec) {
  return makeEndpoint(participant, desc, ros_topic, spec, false);
}

Entity makeWriter(const Entity& participant, const dds_topic_descriptor_t& desc,
                  const std::string& ros_topic, const Qos& spec) {
  return makeEndpoint(participant, desc, ros_topic, spec, true);
}

void write(const Entity& writer, const void* sample, const std::string& what) {
  check(dds_write(writer.id(), sample), "write " + what);
}

nlohmann::json describeEndpoint(const Entity& endpoint) {
  const dds_entity_t topic = dds_get_topic(endpoint.id());
  char name[256] = "", type[256] = "";
  check(dds_get_name(topic, name, sizeof name), "topic name");
  check(dds_get_type_name(topic, type, sizeof type), "type name");
  const QosPtr q(dds_create_qos(), &dds_delete_qos);
  check(dds_get_qos(endpoint.id(), q.get()), "get QoS");
  dds_reliability_kind_t reliability{};
  dds_duration_t blocking = 0;
  dds_durability_kind_t durability{};
  dds_history_kind_t history{};
  int32_t depth = 0;
  uint32_t n = 0;
  dds_data_representation_id_t* representations = nullptr;
  dds_qget_reliability(q.get(), &reliability, &blocking);
  dds_qget_durability(q.get(), &durability);
  dds_qget_history(q.get(), &history, &depth);
  dds_qget_data_representation(q.get(), &n, &representations);
  nlohmann::json reps = nlohmann::json::array();
  for (uint32_t i = 0; i < n; ++i)
    reps.push_back(representations[i] == DDS_DATA_REPRESENTATION_XCDR1 ? "XCDR1" : "XCDR2");
  dds_free(representations);
  return {
      {"topic", name},
      {"type", type},
      {"reliability", reliability == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort"},
      {"durability", durability == DDS_DURABILITY_TRANSIENT_LOCAL ? "transient_local" : "volatile"},
      {"history", history == DDS_HISTORY_KEEP_LAST ? "keep_last" : "keep_all"},
      {"depth", depth},
      {"data_representation", reps}};
}

int matchedCount(const Entity& endpoint) {
  dds_publication_matched_status_t pub{};
  if (dds_get_publication_matched_status(endpoint.id(), &pub) == DDS_RETCODE_OK) {
    return int(pub.current_count);
  }
  dds_subscription_matched_status_t sub{};
  if (dds_get_subscription_matched_status(endpoint.id(), &sub) == DDS_RETCODE_OK) {
    return int(sub.current_count);
  }
  return 0;
}

}  // namespace gvdx_ros2
