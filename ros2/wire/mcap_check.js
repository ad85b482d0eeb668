// Checks a recording of `gvdx explore --record` (docs/ros2.md) with independent readers:
// @mcap/core reads every record; each schema is parsed by @foxglove/rosmsg and its definitions
// compared, type by type, with @foxglove/rosmsg-msgs-common's Humble and Jazzy ones; every
// message is decoded from its channel's embedded schema by @foxglove/rosmsg2-serialization and
// re-encoded to the same bytes. Then what a run must hold: the ground truth once, growing maps,
// a transform per step, scans, goals and markers, in time order.
// Usage: node mcap_check.js RUN.mcap   (a run of the gvd method, which draws a GVD; exit 1
// naming every failure)
"use strict";
const fs = require("fs");
const assert = require("assert");
const { McapStreamReader } = require("@mcap/core");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");
const { common } = require("./defs");

const failures = [];
function check(what, fn) {
  try {
    fn();
  } catch (e) {
    failures.push(`${what}: ${e.message.split("\n").slice(0, 6).join(" ")}`);
  }
}
const short = (t) => t.replace("/msg/", "/");
const fieldsOf = (d) => d.definitions.filter((f) => !f.isConstant)
  .map((f) => `${f.type.replace("/msg/", "/")}${f.isArray ? "[]" : ""} ${f.name}`);

const reader = new McapStreamReader({ validateCrcs: true });
reader.append(fs.readFileSync(process.argv[2]));
const schemas = new Map(), channels = new Map(), counts = new Map(), decoded = new Map();
let header, footer, lastTime = -1n, record;
while ((record = reader.nextRecord())) {
  if (record.type === "Header") header = record;
  if (record.type === "Footer") footer = record;
  if (record.type === "Schema") {
    const defs = parse(new TextDecoder().decode(record.data), { ros2: true });
    schemas.set(record.id, { name: record.name, encoding: record.encoding, defs });
    for (const d of defs) {
      const name = short(d.name ?? record.name);
      for (const distro of ["ros2humble", "ros2jazzy"]) {
        check(`schema ${record.name}: ${name} as ${distro}`, () =>
          assert.deepStrictEqual(fieldsOf(d), fieldsOf(common[distro][name])));
      }
    }
  }
  if (record.type === "Channel") {
    const s = schemas.get(record.schemaId);
    channels.set(record.id, { ...record, schema: s, reader: new MessageReader(s.defs), writer: new MessageWriter(s.defs) });
  }
  if (record.type === "Message") {
    const c = channels.get(record.channelId);
    check(`log time order on ${c.topic}`, () => assert.ok(record.logTime >= lastTime));
    lastTime = record.logTime;
    counts.set(c.topic, (counts.get(c.topic) ?? 0) + 1);
    check(`decode ${c.topic}`, () => {
      const msg = c.reader.readMessage(record.data);
      assert.deepStrictEqual(Buffer.from(c.writer.writeMessage(msg)), Buffer.from(record.data));
      decoded.set(c.topic, [...(decoded.get(c.topic) ?? []), msg]);
    });
  }
}
check("header and footer", () => {
  assert.strictEqual(header.profile, "ros2");
  assert.ok(footer, "no footer");
  assert.ok(reader.done(), "data after the footer");
});
for (const c of channels.values()) {
  check(`channel ${c.topic}`, () => {
    assert.strictEqual(c.messageEncoding, "cdr");
    assert.strictEqual(c.schema.encoding, "ros2msg");
    assert.match(c.metadata.get("offered_qos_profiles"), /^- history: 1\n  depth: \d+\n  reliability: [12]\n  durability: [12]\n/);
  });
}
const n = (topic) => counts.get(topic) ?? 0;
check("one ground-truth map", () => assert.strictEqual(n("/ground_truth_map"), 1));
check("maps, transforms, scans, goals, markers", () => {
  for (const t of ["/map", "/tf", "/scan", "/goal_pose", "/gvdx/markers"]) assert.ok(n(t) > 0, `none on ${t}`);
  assert.ok(n("/tf") > n("/scan") && n("/scan") > n("/map"), "a transform per step, scans, maps every second");
});
check("the maps grow known cells in the ground truth's geometry", () => {
  const truth = decoded.get("/ground_truth_map")[0];
  const maps = decoded.get("/map");
  const known = (m) => m.data.filter((v) => v !== -1).length;
  for (const m of maps) assert.deepStrictEqual([m.info.width, m.info.height], [truth.info.width, truth.info.height]);
  assert.ok(known(maps[maps.length - 1]) > known(maps[0]));
});
check("transforms map -> base_link, scans in base_link", () => {
  const tf = decoded.get("/tf")[0].transforms[0];
  assert.deepStrictEqual([tf.header.frame_id, tf.child_frame_id], ["map", "base_link"]);
  const scan = decoded.get("/scan")[0];
  assert.strictEqual(scan.header.frame_id, "base_link");
  assert.ok(scan.ranges.length > 10 && scan.angle_max > scan.angle_min);
});
check("markers: GVD, frontiers, tour, goal, robot", () => {
  const ns = decoded.get("/gvdx/markers").at(-1).markers.map((m) => m.ns);
  assert.deepStrictEqual(ns, ["gvd", "frontiers_local", "frontiers_global", "tour", "goal", "robot"]);
  assert.ok(decoded.get("/gvdx/markers").some((a) => a.markers[0].points.length > 0), "the GVD is never drawn");
});

for (const f of failures) console.error(`FAIL ${f}`);
const total = [...counts.values()].reduce((a, b) => a + b, 0);
console.log(`mcap check: ${total} messages on ${channels.size} channels, ${schemas.size} schemas; ${failures.length} failures`);
process.exit(failures.length ? 1 : 0);
