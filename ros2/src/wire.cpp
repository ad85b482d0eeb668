// The samples are built by the same builders the explorer and the simulator send with
// (messages.h); their bytes are what Cyclone puts on the wire: each sample is written to a
// local reader and taken back serialised (dds_takecdr).
#include "wire.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <memory>
#include <thread>

#include "dds.h"
#include "explorer.h"
#include "gvdx/common/error.h"
#include "gvdx/io/text_file.h"
#include "gvdx/ros2/names.h"
#include "inject.h"
#include "log.h"
#include "wire_json.h"

namespace gvdx_ros2 {
namespace {

using nlohmann::json;
using Bytes = std::vector<unsigned char>;
using SampleSink = std::function<void(const void*)>;

struct WireType {
  const char* ros_type;
  const dds_topic_descriptor_t* desc;
  std::function<void(const SampleSink&)> sample;  // calls the sink with a canonical sample
  std::function<json(const void*)> to_json;
};

template <class T>
std::function<json(const void*)> jsonOf() {
  return [](const void* p) { return wire::toJson(*static_cast<const T*>(p)); };
}

// Values exact in float32 and float64, so both sides compare them exactly.
std::vector<WireType> wireTypes() {
  using gvdx_ros::Pose;
  return {
      {"geometry_msgs/msg/PoseStamped", &geometry_msgs_msg_dds__PoseStamped__desc,
       [](const SampleSink& f) {
         f(&PoseStampedOut("map", 12.5, {1.5, -2.25, 0.5}).msg());
       },
       jsonOf<geometry_msgs_msg_dds__PoseStamped_>()},
      {"nav_msgs/msg/Path", &nav_msgs_msg_dds__Path__desc,
       [](const SampleSink& f) {
         f(&PathOut("map", 3.25, {{0.0, 0.0, 0.0}, {1.0, 2.0, 0.0}}).msg());
       },
       jsonOf<nav_msgs_msg_dds__Path_>()},
      {"nav_msgs/msg/OccupancyGrid", &nav_msgs_msg_dds__OccupancyGrid__desc,
       [](const SampleSink& f) {
         f(&OccupancyGridOut("map", 7.0, {3, 2, 0.25, -1.5, 2.0, {-1, 0, 100, 0, -1, 100}}).msg());
       },
       jsonOf<nav_msgs_msg_dds__OccupancyGrid_>()},
      {"tf2_msgs/msg/TFMessage", &tf2_msgs_msg_dds__TFMessage__desc,
       [](const SampleSink& f) {
         TfOut tf;
         tf.add("map", "odom", 1.5, {});
         tf.add("odom", "base_link", 1.75, {0.5, 0.25, 1.0});
         f(&tf.msg());
       },
       jsonOf<tf2_msgs_msg_dds__TFMessage_>()},
      {"action_msgs/msg/GoalStatusArray", &action_msgs_msg_dds__GoalStatusArray__desc,
       [](const SampleSink& f) {
         gvdx::GoalStatusEntry a, b;
         for (std::uint8_t k = 0; k < 16; ++k) a.id[k] = k, b.id[k] = std::uint8_t(255 - k);
         a.stamp_s = 2.5, a.status = 4, b.stamp_s = 4.0, b.status = 2;
         f(&GoalStatusArrayOut({a, b}).msg());
       },
       jsonOf<action_msgs_msg_dds__GoalStatusArray_>()},
      {"visualization_msgs/msg/MarkerArray", &visualization_msgs_msg_dds__MarkerArray__desc,
       [](const SampleSink& f) {
         MarkerArrayOut m("map", 9.5);
         m.add({"frontiers", 7, 1.0f, 0.5f, 0.0f, 0.25, {{1.0, 2.0}, {3.0, -4.0}}, {}, false});
         m.add({"goal", 2, 1.0f, 0.125f, 0.25f, 0.5, {}, {1.0, 1.0, 0.0}, true});
         f(&m.msg());
       },
       jsonOf<visualization_msgs_msg_dds__MarkerArray_>()},
      {"rosgraph_msgs/msg/Clock", &rosgraph_msgs_msg_dds__Clock__desc,
       [](const SampleSink& f) {
         const rosgraph_msgs_msg_dds__Clock_ c{timeOf(100.75)};
         f(&c);
       },
       jsonOf<rosgraph_msgs_msg_dds__Clock_>()},
  };
}

std::string fileStem(const std::string& ros_type) {
  std::string s = ros_type;
  for (auto& c : s) c = c == '/' ? '_' : c;
  return s;
}

using SerdataPtr = std::unique_ptr<ddsi_serdata, decltype(&ddsi_serdata_unref)>;

// A writer and a reader of one type in one participant: samples in, serialised samples out.
class Loopback {
 public:
  Loopback(const Entity& participant, const WireType& t, int index)
      : writer_(makeWriter(participant, *t.desc, "/gvdx_wire/t" + std::to_string(index),
                           {true, false, 1})),
        reader_(makeReader(participant, *t.desc, "/gvdx_wire/t" + std::to_string(index),
                           {true, false, 1})),
        type_(t) {}

  // The serialised sample, with its 4-byte encapsulation header (local delivery is synchronous).
  SerdataPtr serialise(const void* sample) const {
    write(writer_, sample, type_.ros_type);
    ddsi_serdata* d = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(reader_.id(), &d, 1, &info, DDS_ANY_STATE) != 1) {
      throw DdsError(std::string("no loopback sample of ") + type_.ros_type);
    }
    return SerdataPtr(d, &ddsi_serdata_unref);
  }
  static Bytes bytesOf(const ddsi_serdata& d) {
    Bytes b(ddsi_serdata_size(&d));
    ddsi_serdata_to_ser(&d, 0, b.size(), b.data());
    return b;
  }
  // Decodes bytes as this type (Cyclone validates them first): the JSON, or null when rejected.
  json decode(const ddsi_serdata& like, const Bytes& bytes) const {
    ddsrt_iovec_t iov{const_cast<unsigned char*>(bytes.data()), ddsrt_iov_len_t(bytes.size())};
    SerdataPtr d(ddsi_serdata_from_ser_iov(like.type, SDK_DATA, 1, &iov, bytes.size()),
                 &ddsi_serdata_unref);
    if (!d) return nullptr;
    void* sample = dds_alloc(type_.desc->m_size);
    const bool ok = ddsi_serdata_to_sample(d.get(), sample, nullptr, nullptr);
    json out = ok ? type_.to_json(sample) : json(nullptr);
    dds_sample_free(sample, type_.desc, DDS_FREE_ALL);
    return out;
  }

 private:
  Entity writer_, reader_;
  const WireType& type_;
};

Bytes readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw gvdx::InputError(path + ": cannot read");
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void writeBytes(const std::string& path, const Bytes& b) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
  if (!out) throw gvdx::InputError(path + ": cannot write");
}

// encode: DIR/<type>.cdr per type and DIR/index.json with names and values.
int encode(const std::string& dir) {
  const Entity participant = makeParticipant(resolveDomain(-1));
  const auto types = wireTypes();
  json index = json::array();
  for (std::size_t i = 0; i < types.size(); ++i) {
    const Loopback loop(participant, types[i], int(i));
    types[i].sample([&](const void* sample) {
      const SerdataPtr d = loop.serialise(sample);
      writeBytes(dir + "/" + fileStem(types[i].ros_type) + ".cdr", Loopback::bytesOf(*d));
      index.push_back({{"ros_type", types[i].ros_type},
                       {"dds_type", types[i].desc->m_typename},
                       {"mangled", gvdx::ddsTypeName(types[i].ros_type)},
                       {"file", fileStem(types[i].ros_type) + ".cdr"},
                       {"values", types[i].to_json(sample)}});
    });
  }
  gvdx::writeTextFile(dir + "/index.json", index.dump(1) + "\n");
  return 0;
}

// decode: each FILE as TYPE, printed as JSON lines {"file", "type", "value"} (value null:
// Cyclone rejected the bytes).
int decode(const std::vector<std::string>& pairs) {
  const Entity participant = makeParticipant(resolveDomain(-1));
  const auto types = wireTypes();
  for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
    const auto t = std::find_if(types.begin(), types.end(),
                                [&](const auto& w) { return w.ros_type == pairs[k]; });
    if (t == types.end()) throw gvdx::InputError("wire decode: unknown type '" + pairs[k] + "'");
    const Loopback loop(participant, *t, int(t - types.begin()));
    t->sample([&](const void* sample) {
      const SerdataPtr like = loop.serialise(sample);  // the type Cyclone decodes with
      const json value = loop.decode(*like, readBytes(pairs[k + 1]));
      std::printf(
          "%s\n",
          json{{"type", pairs[k]}, {"file", pairs[k + 1]}, {"value", value}}.dump().c_str());
    });
  }
  return 0;
}

// publish: the canonical OccupancyGrid on the map topic and MarkerArray on the markers topic,
// with the explorer's QoS (transient local), once; then waits, so that late joiners get them.
int publish(double seconds) {
  const gvdx::Ros2Options o;
  const Entity participant = makeParticipant(resolveDomain(-1));
  const Entity map =
      makeWriter(participant, nav_msgs_msg_dds__OccupancyGrid__desc, o.map_topic, qos::kMap);
  const Entity markers = makeWriter(participant, visualization_msgs_msg_dds__MarkerArray__desc,
                                    o.markers_topic, qos::kMarkers);
  for (const auto& t : wireTypes()) {
    const std::string type = t.ros_type;
    if (type == "nav_msgs/msg/OccupancyGrid") t.sample([&](const void* s) { write(map, s, type); });
    if (type == "visualization_msgs/msg/MarkerArray") {
      t.sample([&](const void* s) { write(markers, s, type); });
    }
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!stopRequested() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

}  // namespace

void addWireCommand(CLI::App& app, std::function<int()>& action) {
  auto* cmd = app.add_subcommand("wire", "serialised messages and QoS, for the wire checks");
  cmd->require_subcommand(1);
  auto dir = std::make_shared<std::string>();
  auto* enc = cmd->add_subcommand("encode", "write every message type's canonical sample as CDR");
  enc->add_option("dir", *dir, "output directory")->required()->check(CLI::ExistingDirectory);
  enc->callback([&action, dir] { action = [dir] { return encode(*dir); }; });
  auto pairs = std::make_shared<std::vector<std::string>>();
  auto* dec =
      cmd->add_subcommand("decode", "decode CDR files (TYPE FILE ...) and print them as JSON");
  dec->add_option("pairs", *pairs, "ROS type and file, repeated")->required()->expected(2, -1);
  dec->callback([&action, pairs] {
    action = [pairs] {
      if (pairs->size() % 2 != 0) throw gvdx::InputError("wire decode: TYPE FILE pairs expected");
      return decode(*pairs);
    };
  });
  addInjectCommand(*cmd, action);
  auto seconds = std::make_shared<double>(20.0);
  auto* pub = cmd->add_subcommand("publish", "publish the canonical map and markers, then wait");
  pub->add_option("--seconds", *seconds, "how long to stay (late joiners get the samples)")
      ->check(CLI::Range(0.0, 3600.0));
  pub->callback([&action, seconds] { action = [seconds] { return publish(*seconds); }; });
  auto* qos =
      cmd->add_subcommand("qos", "print the explorer's endpoints (topic, type, QoS) as JSON");
  auto cfg = std::make_shared<std::string>();
  qos->add_option("--config", *cfg, "YAML configuration, as for explore");
  qos->callback([&action, cfg] {
    action = [cfg] {
      ExploreRequest r;
      r.config = gvdx::loadRos2Config(*cfg, {"ros2.use_sim_time=true"});
      std::printf("%s\n", explorerEndpoints(r).dump(1).c_str());
      return 0;
    };
  });
}

}  // namespace gvdx_ros2
