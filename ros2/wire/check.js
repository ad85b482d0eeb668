// Wire checks of gvdx-ros2 against independent ROS 2 implementations (docs/ros2.md):
// @foxglove/rosmsg2-serialization's CDR encoder and decoder with the Humble and Jazzy message
// definitions of @foxglove/rosmsg-msgs-common. For every message type gvdx sends or reads:
//   - gvdx's bytes (what Cyclone puts on the wire) equal the npm encoder's for the same values,
//     once Cyclone's trailing alignment padding (counted in the encapsulation options) is removed;
//   - the npm decoder reads gvdx's bytes back to the values, and gvdx decodes the npm bytes to them;
//   - truncated bytes and an absurd sequence length are rejected by gvdx (Cyclone), not decoded;
//   - the DDS type name is the ROS 2 mangling of the ROS type.
// Then the QoS of every explorer endpoint, as Cyclone reports it, against what ROS 2 peers use.
// Usage: node check.js GVDX_ROS2_BINARY WORK_DIR   (exit 1 naming every failure)
"use strict";
const { execFileSync } = require("child_process");
const fs = require("fs");
const path = require("path");
const assert = require("assert");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");
const { definitions, plain } = require("./defs");

const [bin, work] = process.argv.slice(2);
const failures = [];
let checks = 0;
function check(what, fn) {
  checks++;
  try {
    fn();
  } catch (e) {
    failures.push(`${what}: ${e.message.split("\n").slice(0, 6).join(" ")}`);
  }
}

// Cyclone pads a payload to a multiple of 4 and says how many bytes in the options' low bits.
function withoutPadding(bytes) {
  const pad = bytes[3] & 3;
  const out = Buffer.from(bytes.subarray(0, bytes.length - pad));
  out[2] = 0;
  out[3] = 0;
  return out;
}

function mangled(rosType) {
  const [pkg, , name] = rosType.split("/");
  return `${pkg}::msg::dds_::${name}_`;
}

fs.mkdirSync(work, { recursive: true });
execFileSync(bin, ["wire", "encode", work], { stdio: ["ignore", "inherit", "inherit"] });
const index = JSON.parse(fs.readFileSync(path.join(work, "index.json"), "utf8"));
const decodeArgs = [];
for (const entry of index) {
  const gvdx = fs.readFileSync(path.join(work, entry.file));
  check(`${entry.ros_type} type name`, () => {
    assert.strictEqual(entry.dds_type, mangled(entry.ros_type));
    assert.strictEqual(entry.mangled, mangled(entry.ros_type));
  });
  for (const distro of ["ros2humble", "ros2jazzy"]) {
    const defs = definitions(distro, entry.ros_type);
    const npm = Buffer.from(new MessageWriter(defs).writeMessage(entry.values));
    check(`${entry.ros_type} (${distro}) bytes`, () => assert.deepStrictEqual(withoutPadding(gvdx), npm));
    check(`${entry.ros_type} (${distro}) npm decodes gvdx`, () =>
      assert.deepStrictEqual(plain(new MessageReader(defs).readMessage(gvdx)), entry.values));
    const stem = path.join(work, `${entry.file}.${distro}`);
    fs.writeFileSync(`${stem}.npm`, npm);
    fs.writeFileSync(`${stem}.cut1`, npm.subarray(0, npm.length - 1));
    fs.writeFileSync(`${stem}.half`, npm.subarray(0, Math.floor(npm.length / 2)));
    decodeArgs.push(entry.ros_type, `${stem}.npm`, entry.ros_type, `${stem}.cut1`, entry.ros_type, `${stem}.half`);
  }
}
// An OccupancyGrid whose data claims 4 G cells (the last 6 bytes are its 6 cells).
const grid = index.find((e) => e.ros_type === "nav_msgs/msg/OccupancyGrid");
const absurd = Buffer.from(fs.readFileSync(path.join(work, `${grid.file}.ros2humble.npm`)));
absurd.writeUInt32LE(0xfffffff0, absurd.length - 6 - 4);
fs.writeFileSync(path.join(work, "absurd_grid.cdr"), absurd);
decodeArgs.push(grid.ros_type, path.join(work, "absurd_grid.cdr"));

const decoded = execFileSync(bin, ["wire", "decode", ...decodeArgs], { encoding: "utf8" })
  .trim().split("\n").map((l) => JSON.parse(l));
for (const d of decoded) {
  const values = index.find((e) => e.ros_type === d.type).values;
  if (d.file.endsWith(".npm")) {
    check(`${d.type} gvdx decodes npm (${path.basename(d.file)})`, () => assert.deepStrictEqual(d.value, values));
  } else {
    check(`${d.type} gvdx rejects ${path.basename(d.file)}`, () => assert.strictEqual(d.value, null));
  }
}

// The explorer's endpoints: what slam_toolbox, tf2_ros, Nav2 and RViz 2 use on each topic.
const expected = {
  map: ["rt/map", "nav_msgs/msg/OccupancyGrid", "reliable", "transient_local"],
  tf: ["rt/tf", "tf2_msgs/msg/TFMessage", "reliable", "volatile"],
  tf_static: ["rt/tf_static", "tf2_msgs/msg/TFMessage", "reliable", "transient_local"],
  nav_status: ["rt/navigate_to_pose/_action/status", "action_msgs/msg/GoalStatusArray", "reliable", "transient_local"],
  clock: ["rt/clock", "rosgraph_msgs/msg/Clock", "best_effort", "volatile"],
  goal: ["rt/goal_pose", "geometry_msgs/msg/PoseStamped", "reliable", "volatile"],
  markers: ["rt/gvdx/markers", "visualization_msgs/msg/MarkerArray", "reliable", "transient_local"],
  plan: ["rt/gvdx/plan", "nav_msgs/msg/Path", "reliable", "volatile"],
};
const qos = JSON.parse(execFileSync(bin, ["wire", "qos"], { encoding: "utf8" }));
for (const [role, [topic, type, reliability, durability]] of Object.entries(expected)) {
  check(`QoS of ${role}`, () => {
    const q = qos[role];
    assert.ok(q, "no such endpoint");
    assert.deepStrictEqual([q.topic, q.type, q.reliability, q.durability, q.history, q.data_representation],
                           [topic, mangled(type), reliability, durability, "keep_last", ["XCDR1"]]);
  });
}
check("QoS depth of tf (tf2_ros: 100)", () => assert.strictEqual(qos.tf.depth, 100));
check("QoS depth of map (slam_toolbox: 1)", () => assert.strictEqual(qos.map.depth, 1));

for (const f of failures) console.error(`FAIL ${f}`);
console.log(`wire checks: ${checks - failures.length} of ${checks} passed (${index.length} message types, Humble and Jazzy)`);
process.exit(failures.length ? 1 : 0);
