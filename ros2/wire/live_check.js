// The live check of docs/ros2.md: @foxglove/ros2, an RTPS stack of its own (TypeScript, no
// DDS library), joins late, discovers `gvdx-ros2 wire publish` by multicast on the namespace's
// loopback, receives its transient-local /map and /gvdx/markers samples and decodes them to
// exactly the canonical values (WORK/index.json of `gvdx-ros2 wire encode`).
// Usage: node live_check.js INDEX_JSON DOMAIN_ID   (exit 1 naming every failure)
"use strict";
const fs = require("fs");
const assert = require("assert");
const { RosNode } = require("@foxglove/ros2");
const { getNetworkInterfaces, UdpSocketNode } = require("@foxglove/ros2/nodejs");
const { definitions, plain } = require("./defs");

const [indexPath, domain] = process.argv.slice(2);
const index = JSON.parse(fs.readFileSync(indexPath, "utf8"));
// @foxglove/ros2 decodes with an older @foxglove/rosmsg2-serialization (1.x), which names a
// time's second field nsec where the .msg and 3.x say nanosec: the same value, renamed.
function renameNsec(v) {
  if (Array.isArray(v)) return v.map(renameNsec);
  if (!v || typeof v !== "object") return v;
  const keys = Object.keys(v).sort().join(",");
  if (keys === "nsec,sec") return { sec: v.sec, nanosec: v.nsec };
  return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, renameNsec(x)]));
}
const topics = { "/map": "nav_msgs/msg/OccupancyGrid", "/gvdx/markers": "visualization_msgs/msg/MarkerArray" };

async function main() {
  const ros = new RosNode({ name: "gvdx_live_check", domainId: Number(domain), udpSocketCreate: UdpSocketNode.Create, getNetworkInterfaces });
  await ros.start();
  const received = new Map();
  for (const [topic, type] of Object.entries(topics)) {
    ros.subscribe({ topic, dataType: type, msgDefinition: definitions("ros2humble", type) })
      .on("message", (_t, msg) => received.set(topic, renameNsec(plain(msg))));
  }
  for (let waited = 0; received.size < 2 && waited < 15000; waited += 100) await new Promise((r) => setTimeout(r, 100));
  await ros.shutdown();
  const failures = [];
  for (const [topic, type] of Object.entries(topics)) {
    try {
      assert.ok(received.has(topic), "nothing received");
      assert.deepStrictEqual(received.get(topic), index.find((e) => e.ros_type === type).values);
    } catch (e) {
      failures.push(`${topic}: ${e.message.split("\n").slice(0, 12).join(" ")}`);
    }
  }
  for (const f of failures) console.error(`FAIL live ${f}`);
  console.log(`live check: @foxglove/ros2 received and decoded ${received.size} of 2 topics` +
              (failures.length ? `; ${failures.length} failures` : " exactly"));
  process.exit(failures.length ? 1 : 0);
}
main();
