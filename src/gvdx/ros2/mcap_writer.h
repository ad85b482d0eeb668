#pragma once
// A small MCAP writer (https://mcap.dev, format version 0): the header, schemas, channels and
// messages in log order, then the data end and footer records. No chunks, no compression and
// no summary section: readers scan the file (Debian packages no MCAP library). Profile ros2:
// ros2msg schemas, cdr messages, the offered QoS of each channel in rosbag2's form.

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace gvdx {

/// A channel's offered QoS, written as rosbag2 writes offered_qos_profiles.
struct RecordedQos {
  bool reliable = true;
  bool transient_local = false;
  int depth = 1;
};
/// rosbag2's YAML for one offered profile (the integer form of ROS 2 Humble's rosbag2).
std::string offeredQosYaml(const RecordedQos& qos);

class McapWriter {
 public:
  /// Opens path and writes the magic and the header (profile ros2); InputError when it cannot.
  explicit McapWriter(const std::string& path);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A channel on topic of ros_type, with its schema (written once per type); returns its id.
  std::uint16_t addChannel(const std::string& topic, const std::string& ros_type,
                           const RecordedQos& qos);
  /// One message at log_time_ns (publish time the same).
  void write(std::uint16_t channel, std::uint64_t log_time_ns,
             const std::vector<std::uint8_t>& cdr);
  /// Writes the data end and footer and closes the file (the destructor does it too);
  /// InputError when the file could not be written.
  void close();

 private:
  void record(std::uint8_t opcode, const std::vector<std::uint8_t>& content);

  std::string path_;
  std::ofstream out_;
  std::map<std::string, std::uint16_t> schemas_;  // by type
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint16_t next_channel_ = 0;
  bool closed_ = false;
};

}  // namespace gvdx
