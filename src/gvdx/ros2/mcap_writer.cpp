#include "gvdx/ros2/mcap_writer.h"

#include "gvdx/common/error.h"
#include "gvdx/ros2/messages.h"

namespace gvdx {
namespace {

// Record opcodes of the MCAP specification.
enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kDataEnd = 0x0F
};
constexpr char kMagic[] = "\x89MCAP0\r\n";

// Little-endian fields of a record's content.
class Fields {
 public:
  template <class T>
  Fields& num(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i)
      bytes_.push_back(std::uint8_t(std::uint64_t(v) >> (8 * i)));
    return *this;
  }
  Fields& str(const std::string& s) {
    num(std::uint32_t(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  Fields& raw(const std::vector<std::uint8_t>& b) {
    bytes_.insert(bytes_.end(), b.begin(), b.end());
    return *this;
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// ROS 2's "infinite" duration (RMW_DURATION_INFINITE), for deadline, lifespan and lease.
constexpr const char* kInfinite = "\n    sec: 9223372036854775807\n    nsec: 999999999";

}  // namespace

std::string offeredQosYaml(const RecordedQos& q) {
  // rmw enums: history keep_last 1; reliability reliable 1, best_effort 2; durability
  // transient_local 1, volatile 2; liveliness automatic 1.
  return std::string("- history: 1\n  depth: ") + std::to_string(q.depth) +
         "\n  reliability: " + (q.reliable ? "1" : "2") +
         "\n  durability: " + (q.transient_local ? "1" : "2") + "\n  deadline:" + kInfinite +
         "\n  lifespan:" + kInfinite +
         "\n  liveliness: 1\n  liveliness_lease_duration:" + kInfinite +
         "\n  avoid_ros_namespace_conventions: false\n";
}

McapWriter::McapWriter(const std::string& path) : path_(path), out_(path, std::ios::binary) {
  if (!out_) throw InputError(path + ": cannot write the recording");
  out_.write(kMagic, 8);
  record(kHeader, Fields().str("ros2").str("gvdx").bytes());
}

McapWriter::~McapWriter() {
  if (closed_) return;
  try {
    close();
  } catch (const InputError&) {
    // close() is the place to learn about a failed write; a destructor cannot report it.
  }
}

void McapWriter::record(std::uint8_t opcode, const std::vector<std::uint8_t>& content) {
  const std::vector<std::uint8_t> head =
      Fields().num(opcode).num(std::uint64_t(content.size())).bytes();
  out_.write(reinterpret_cast<const char*>(head.data()), std::streamsize(head.size()));
  out_.write(reinterpret_cast<const char*>(content.data()), std::streamsize(content.size()));
}

std::uint16_t McapWriter::addChannel(const std::string& topic, const std::string& ros_type,
                                     const RecordedQos& qos) {
  if (!schemas_.count(ros_type)) {
    const std::string text = messageDefinition(ros_type);
    const std::uint16_t id = std::uint16_t(schemas_.size() + 1);  // 0: no schema
    record(kSchema, Fields()
                        .num(id)
                        .str(ros_type)
                        .str("ros2msg")
                        .num(std::uint32_t(text.size()))
                        .raw({text.begin(), text.end()})
                        .bytes());
    schemas_[ros_type] = id;
  }
  const Fields metadata = Fields().str("offered_qos_profiles").str(offeredQosYaml(qos));
  const std::uint16_t id = next_channel_++;
  record(kChannel, Fields()
                       .num(id)
                       .num(schemas_[ros_type])
                       .str(topic)
                       .str("cdr")
                       .num(std::uint32_t(metadata.bytes().size()))
                       .raw(metadata.bytes())
                       .bytes());
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time_ns,
                       const std::vector<std::uint8_t>& cdr) {
  record(kMessage, Fields()
                       .num(channel)
                       .num(sequence_[channel]++)
                       .num(log_time_ns)
                       .num(log_time_ns)
                       .raw(cdr)
                       .bytes());
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  record(kDataEnd, Fields().num(std::uint32_t(0)).bytes());  // crc 0: not computed
  // No summary section: summary start, summary offset start and summary crc are all 0.
  record(kFooter,
         Fields().num(std::uint64_t(0)).num(std::uint64_t(0)).num(std::uint32_t(0)).bytes());
  out_.write(kMagic, 8);
  out_.close();
  if (!out_) throw InputError(path_ + ": writing the recording failed");
}

}  // namespace gvdx
