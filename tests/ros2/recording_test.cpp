#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "gvdx/common/error.h"
#include "gvdx/ros2/cdr.h"
#include "gvdx/ros2/mcap_writer.h"
#include "gvdx/ros2/messages.h"

namespace gvdx {
namespace {

TEST(CdrWriter, AlignsPrimitivesFromTheEndOfTheHeader) {
  CdrWriter w;
  w.u8(7);
  w.f64(1.0);  // 7 bytes of padding after the u8: offset 8 of the payload
  w.string("ab");
  const std::vector<std::uint8_t> want = {0, 1, 0, 0, 7,    0,    0, 0, 0, 0, 0,   0,   0, 0,
                                          0, 0, 0, 0, 0xf0, 0x3f, 3, 0, 0, 0, 'a', 'b', 0};
  EXPECT_EQ(w.data(), want);
}

TEST(MessageDefinition, ListsEveryUsedTypeOnceAfterTheRoot) {
  const std::string d = messageDefinition("geometry_msgs/msg/PoseStamped");
  EXPECT_EQ(d.rfind("std_msgs/msg/Header header\ngeometry_msgs/msg/Pose pose\n", 0), 0u);
  for (const char* t :
       {"std_msgs/msg/Header", "builtin_interfaces/msg/Time", "geometry_msgs/msg/Pose",
        "geometry_msgs/msg/Point", "geometry_msgs/msg/Quaternion"}) {
    const std::string line = std::string("\nMSG: ") + t + "\n";
    EXPECT_NE(d.find(line), std::string::npos) << t;
    EXPECT_EQ(d.find(line), d.rfind(line)) << t;
  }
  EXPECT_THROW(messageDefinition("std_msgs/msg/String"), InputError);
}

TEST(Markers, TheGoalMarkerIsRemovedWithoutAGoal) {
  const auto none = explorationMarkers({}, std::nullopt, {});
  ASSERT_EQ(none.size(), 6u);
  EXPECT_EQ(none[4].ns, "goal");
  EXPECT_TRUE(none[4].remove);
  EXPECT_FALSE(explorationMarkers({}, Pose2{1, 2, 0}, {})[4].remove);
}

std::vector<std::uint8_t> readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(McapWriter, WritesMagicRecordsInOrderAndTheFooter) {
  const std::string path = testing::TempDir() + "mcap_writer_test.mcap";
  {
    McapWriter w(path);
    const auto ch = w.addChannel("/goal_pose", "geometry_msgs/msg/PoseStamped", {});
    w.write(ch, 5, poseStampedCdr("map", 0.0, {}));
    w.close();
  }
  const auto b = readAll(path);
  std::remove(path.c_str());
  const std::vector<std::uint8_t> magic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  ASSERT_GT(b.size(), 16u);
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), b.begin()));
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), b.end() - 8));
  // Walk the records: opcode, u64 length, content.
  std::vector<int> opcodes;
  for (std::size_t at = 8; at + 9 <= b.size() - 8;) {
    std::uint64_t len = 0;
    for (int i = 0; i < 8; ++i) len |= std::uint64_t(b[at + 1 + i]) << (8 * i);
    opcodes.push_back(b[at]);
    at += 9 + len;
  }
  // Header, schema, channel, message, data end, footer.
  EXPECT_EQ(opcodes, (std::vector<int>{0x01, 0x03, 0x04, 0x05, 0x0F, 0x02}));
}

TEST(McapWriter, AnUnwritablePathIsAnInputError) {
  EXPECT_THROW(McapWriter("/nonexistent-dir/x.mcap"), InputError);
}

TEST(OfferedQos, IsRosbag2sYamlForm) {
  const std::string y = offeredQosYaml({true, true, 1});
  EXPECT_EQ(y.rfind("- history: 1\n  depth: 1\n  reliability: 1\n  durability: 1\n", 0), 0u) << y;
  EXPECT_NE(offeredQosYaml({false, false, 5}).find("reliability: 2\n  durability: 2"),
            std::string::npos);
}

}  // namespace
}  // namespace gvdx
