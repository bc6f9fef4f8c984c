// Writes navtune's ROS 2 recording fixtures and the expected values of the ROS 1 bags with
// tooling independent of navtune's own readers (Foxglove's ROS 1 bag reader and ROS 1/ROS 2
// serialisers, the MCAP project's TypeScript writer, better-sqlite3).
//
//   cd tests/data/recordings && npm ci && node make_ros2_fixtures.mjs
//
// Inputs (beside this script): test2.bag, test1.bag, x15_2017-11-18-22-17-01.bag,
// y10_2017-11-18-22-52-01.bag. Outputs (beside this script):
//   ros2_test2/metadata.yaml + ros2_test2/ros2_test2_0.db3   rosbag2 (sqlite3 storage)
//   ros2_test2_zstd.mcap   chunked, zstd, with message indexes and the summary section
//   ros2_test2_lz4.mcap    chunked, lz4 (frame format), with message indexes and the summary
//   ros2_test2_none.mcap   no chunks, no message index, no summary section
//   expected_values.tsv    topic lists and field values of the ROS 1 bags as decoded here, and
//                          the mapping of every ROS 2 topic to its ROS 1 source topic
//
// The ROS 2 recordings hold the first 10 s of test2.bag (its two topics, and three topics
// derived from its odometry: the twist and pose parts with covariance, and a TFMessage with two
// transforms), the first 10 s of test1.bag's /fix, the first 5 s of the SONIA x15 bag's DVL
// twist and pressure, and three std_msgs/String messages (a type navtune does not decode).
// Receive times of the messages from test1 and x15 are shifted onto test2's clock (the offset
// is written to expected_values.tsv); header stamps are kept as recorded.
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { Bag } from "@foxglove/rosbag";
import rosbagNode from "@foxglove/rosbag/dist/cjs/node/index.js";
import Bzip2 from "@foxglove/wasm-bz2";
import { parse as parseMsg } from "@foxglove/rosmsg";
import { MessageWriter, MessageReader } from "@foxglove/rosmsg2-serialization";
import { McapWriter } from "@mcap/core";
import zstd from "@foxglove/wasm-zstd";
import lz4js from "lz4js";
import Database from "better-sqlite3";

const { FileReader } = rosbagNode;
const here = path.dirname(fileURLToPath(import.meta.url));
const at = (name) => path.join(here, name);

// ---------------------------------------------------------------------------------------------
// ROS 2 message definitions (ros2msg, dependencies appended the way rosbag2 and the MCAP
// writers of ROS 2 concatenate them).
const SEP = "================================================================================\n";
const DEFS = {
  "builtin_interfaces/Time": "int32 sec\nuint32 nanosec\n",
  "std_msgs/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
  "std_msgs/String": "string data\n",
  "geometry_msgs/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
  "geometry_msgs/Point": "float64 x\nfloat64 y\nfloat64 z\n",
  "geometry_msgs/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
  "geometry_msgs/Pose": "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n",
  "geometry_msgs/Twist": "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n",
  "geometry_msgs/PoseWithCovariance": "geometry_msgs/Pose pose\nfloat64[36] covariance\n",
  "geometry_msgs/TwistWithCovariance": "geometry_msgs/Twist twist\nfloat64[36] covariance\n",
  "geometry_msgs/Transform": "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
  "geometry_msgs/TransformStamped":
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n",
  "geometry_msgs/TwistStamped": "std_msgs/Header header\ngeometry_msgs/Twist twist\n",
  "geometry_msgs/TwistWithCovarianceStamped":
    "std_msgs/Header header\ngeometry_msgs/TwistWithCovariance twist\n",
  "geometry_msgs/PoseWithCovarianceStamped":
    "std_msgs/Header header\ngeometry_msgs/PoseWithCovariance pose\n",
  "sensor_msgs/Imu":
    "std_msgs/Header header\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance\n" +
    "geometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n" +
    "geometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n",
  "sensor_msgs/FluidPressure": "std_msgs/Header header\nfloat64 fluid_pressure\nfloat64 variance\n",
  "sensor_msgs/NavSatStatus":
    "int8 STATUS_NO_FIX=-1\nint8 STATUS_FIX=0\nint8 STATUS_SBAS_FIX=1\nint8 STATUS_GBAS_FIX=2\n" +
    "int8 status\nuint16 SERVICE_GPS=1\nuint16 SERVICE_GLONASS=2\nuint16 SERVICE_COMPASS=4\n" +
    "uint16 SERVICE_GALILEO=8\nuint16 service\n",
  "sensor_msgs/NavSatFix":
    "std_msgs/Header header\nsensor_msgs/NavSatStatus status\nfloat64 latitude\nfloat64 longitude\n" +
    "float64 altitude\nfloat64[9] position_covariance\nuint8 COVARIANCE_TYPE_UNKNOWN=0\n" +
    "uint8 COVARIANCE_TYPE_APPROXIMATED=1\nuint8 COVARIANCE_TYPE_DIAGONAL_KNOWN=2\n" +
    "uint8 COVARIANCE_TYPE_KNOWN=3\nuint8 position_covariance_type\n",
  "nav_msgs/Odometry":
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n" +
    "geometry_msgs/TwistWithCovariance twist\n",
  "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
};

function dependencies(type, seen = new Set()) {
  for (const line of DEFS[type].split("\n")) {
    const field = line.split(" ")[0].replace(/\[.*\]$/, "");
    if (field.includes("/") && !seen.has(field)) {
      seen.add(field);
      dependencies(field, seen);
    }
  }
  return seen;
}

function ros2Schema(type) {
  let text = DEFS[type];
  for (const dep of dependencies(type)) text += SEP + `MSG: ${dep}\n` + DEFS[dep];
  return text;
}

const ros2Name = (type) => type.replace("/", "/msg/");

// ---------------------------------------------------------------------------------------------
// Reading the ROS 1 bags.
const bzip2 = await Bzip2.init();
await zstd.isLoaded;

async function readBag(file) {
  const bag = new Bag(new FileReader(at(file)), {
    decompress: { bz2: (buf, size) => bzip2.decompress(buf, size, { small: false }) },
  });
  await bag.open();
  const messages = [];
  for await (const ev of bag.messageIterator()) {
    const conn = bag.connections.get(ev.connectionId);
    messages.push({ topic: ev.topic, type: conn.type, time: ev.timestamp, message: ev.message });
  }
  // The iterator's order of messages received at the same instant is not the file's; within a
  // topic the recorder's order is the publisher's, the header's seq (test2.bag has such ties).
  const seq = (m) => m.message?.header?.seq ?? 0;
  messages.sort((a, b) => Number(ns(a.time) - ns(b.time)) || (a.topic === b.topic ? seq(a) - seq(b) : 0));
  return { bag, messages };
}

const ns = (t) => BigInt(t.sec) * 1000000000n + BigInt(t.nsec);
const arr = (a) => Array.from({ length: a.length }, (_, i) => a[i]);

// ---------------------------------------------------------------------------------------------
// Expected values: the topics of each bag and the fields of a few messages per topic, as this
// independent decoder sees them. Numbers in JavaScript's shortest round-trip form.
const expected = [];
const fmt = (v) => (typeof v === "bigint" ? v.toString() : typeof v === "number" ? String(v) : v);

function header(prefix, h, out) {
  out.push([`${prefix}stamp_ns`, ns(h.stamp)]);
  // ROS 1's Time::toSec(): sec + 1e-9 * nsec in double precision.
  out.push([`${prefix}stamp_sec`, h.stamp.sec + 1e-9 * h.stamp.nsec]);
  out.push([`${prefix}frame_id`, h.frame_id]);
}
const vec = (prefix, v, out) => ["x", "y", "z"].forEach((k) => out.push([prefix + k, v[k]]));
const quat = (prefix, q, out) => ["x", "y", "z", "w"].forEach((k) => out.push([prefix + k, q[k]]));
const cov = (prefix, c, out) => arr(c).forEach((v, i) => out.push([`${prefix}${i}`, v]));

function flatten(type, m) {
  const out = [];
  const pose = (p, c) => {
    vec(`${p}.position.`, c.pose.position, out);
    quat(`${p}.orientation.`, c.pose.orientation, out);
    cov(`${p}.covariance.`, c.covariance, out);
  };
  const twist = (p, t) => {
    vec(`${p}.linear.`, t.linear, out);
    vec(`${p}.angular.`, t.angular, out);
  };
  switch (type) {
    case "sensor_msgs/Imu":
      header("header.", m.header, out);
      quat("orientation.", m.orientation, out);
      cov("orientation_covariance.", m.orientation_covariance, out);
      vec("angular_velocity.", m.angular_velocity, out);
      cov("angular_velocity_covariance.", m.angular_velocity_covariance, out);
      vec("linear_acceleration.", m.linear_acceleration, out);
      cov("linear_acceleration_covariance.", m.linear_acceleration_covariance, out);
      break;
    case "nav_msgs/Odometry":
      header("header.", m.header, out);
      out.push(["child_frame_id", m.child_frame_id]);
      pose("pose", m.pose);
      twist("twist", m.twist.twist);
      cov("twist.covariance.", m.twist.covariance, out);
      break;
    case "geometry_msgs/TwistWithCovarianceStamped":
      header("header.", m.header, out);
      twist("twist", m.twist.twist);
      cov("twist.covariance.", m.twist.covariance, out);
      break;
    case "geometry_msgs/TwistStamped":
      header("header.", m.header, out);
      twist("twist", m.twist);
      break;
    case "sensor_msgs/FluidPressure":
      header("header.", m.header, out);
      out.push(["fluid_pressure", m.fluid_pressure]);
      out.push(["variance", m.variance]);
      break;
    case "sensor_msgs/NavSatFix":
      header("header.", m.header, out);
      out.push(["status.status", m.status.status]);
      out.push(["status.service", m.status.service]);
      out.push(["latitude", m.latitude]);
      out.push(["longitude", m.longitude]);
      out.push(["altitude", m.altitude]);
      cov("position_covariance.", m.position_covariance, out);
      out.push(["position_covariance_type", m.position_covariance_type]);
      break;
    default:
      return null;
  }
  return out;
}

function addExpected(file, bagMessages) {
  const byTopic = new Map();
  for (const m of bagMessages) {
    if (!byTopic.has(m.topic)) byTopic.set(m.topic, { type: m.type, list: [] });
    byTopic.get(m.topic).list.push(m);
  }
  for (const [topic, { type, list }] of [...byTopic.entries()].sort()) {
    expected.push(["topic", file, topic, type, list.length]);
    const n = list.length;
    for (const i of [...new Set([0, 1, Math.floor(n / 2), n - 1])]) {
      const fields = flatten(type, list[i].message);
      if (!fields) continue;
      expected.push(["field", file, topic, i, "receive_time_ns", ns(list[i].time)]);
      for (const [k, v] of fields) expected.push(["field", file, topic, i, k, v]);
    }
  }
}

const test2 = await readBag("test2.bag");
const test1 = await readBag("test1.bag");
const x15 = await readBag("x15_2017-11-18-22-17-01.bag");
const y10 = await readBag("y10_2017-11-18-22-52-01.bag");
addExpected("test2.bag", test2.messages);
addExpected("test1.bag", test1.messages);
addExpected("x15_2017-11-18-22-17-01.bag", x15.messages);
addExpected("y10_2017-11-18-22-52-01.bag", y10.messages);

// ---------------------------------------------------------------------------------------------
// ROS 1 messages to ROS 2 ones.
const time2 = (t) => ({ sec: t.sec, nanosec: t.nsec });
const header2 = (h) => ({ stamp: time2(h.stamp), frame_id: h.frame_id });
const f64 = (a) => Float64Array.from(arr(a));
const poseCov2 = (p) => ({ pose: p.pose, covariance: f64(p.covariance) });
const twistCov2 = (t) => ({ twist: t.twist, covariance: f64(t.covariance) });

const convert = {
  "sensor_msgs/Imu": (m) => ({
    header: header2(m.header),
    orientation: m.orientation,
    orientation_covariance: f64(m.orientation_covariance),
    angular_velocity: m.angular_velocity,
    angular_velocity_covariance: f64(m.angular_velocity_covariance),
    linear_acceleration: m.linear_acceleration,
    linear_acceleration_covariance: f64(m.linear_acceleration_covariance),
  }),
  "nav_msgs/Odometry": (m) => ({
    header: header2(m.header),
    child_frame_id: m.child_frame_id,
    pose: poseCov2(m.pose),
    twist: twistCov2(m.twist),
  }),
  "sensor_msgs/NavSatFix": (m) => ({
    header: header2(m.header),
    status: m.status,
    latitude: m.latitude,
    longitude: m.longitude,
    altitude: m.altitude,
    position_covariance: f64(m.position_covariance),
    position_covariance_type: m.position_covariance_type,
  }),
  "geometry_msgs/TwistStamped": (m) => ({ header: header2(m.header), twist: m.twist }),
  "sensor_msgs/FluidPressure": (m) => ({
    header: header2(m.header),
    fluid_pressure: m.fluid_pressure,
    variance: m.variance,
  }),
};

// Output topics: [ros2 topic, type, source file, source topic, source messages, derive, offset].
const out = [];
const writers = new Map();
function writerFor(type) {
  if (!writers.has(type)) {
    const defs = parseMsg(ros2Schema(type), { ros2: true });
    writers.set(type, { writer: new MessageWriter(defs), reader: new MessageReader(defs) });
  }
  return writers.get(type);
}

function addTopic(topic, type, source, sourceTopic, list, derive, offsetNs) {
  out.push({ topic, type, source, sourceTopic, list, derive, offsetNs });
}

const t0 = ns(test2.messages[0].time);
const within = (messages, topic, seconds) => {
  const start = ns(messages[0].time);
  return messages.filter((m) => m.topic === topic && ns(m.time) < start + BigInt(seconds * 1e9));
};

const imu2 = within(test2.messages, "/imu/data", 10);
const odom2 = within(test2.messages, "/jackal_velocity_controller/odom", 10);
addTopic("/imu/data", "sensor_msgs/Imu", "test2.bag", "/imu/data", imu2, convert["sensor_msgs/Imu"], 0n);
addTopic("/jackal_velocity_controller/odom", "nav_msgs/Odometry", "test2.bag", "/jackal_velocity_controller/odom",
  odom2, convert["nav_msgs/Odometry"], 0n);
const odomEvery5 = odom2.filter((_, i) => i % 5 === 0);
addTopic("/odom/twist", "geometry_msgs/TwistWithCovarianceStamped", "test2.bag", "/jackal_velocity_controller/odom",
  odomEvery5, (m) => ({ header: header2(m.header), twist: twistCov2(m.twist) }), 0n);
addTopic("/odom/pose", "geometry_msgs/PoseWithCovarianceStamped", "test2.bag", "/jackal_velocity_controller/odom",
  odomEvery5, (m) => ({ header: header2(m.header), pose: poseCov2(m.pose) }), 0n);
// robot_localization's test1 launch file's static transform base_link -> imu_link, as a second
// transform of each message (quaternion of roll +pi/2, pitch 0, yaw -pi/2).
const imuLink = { translation: { x: 0, y: -0.3, z: 0.52 }, rotation: { x: 0.5, y: -0.5, z: -0.5, w: 0.5 } };
addTopic("/tf", "tf2_msgs/TFMessage", "test2.bag", "/jackal_velocity_controller/odom", odomEvery5,
  (m) => ({
    transforms: [
      {
        header: header2(m.header),
        child_frame_id: m.child_frame_id,
        transform: { translation: m.pose.pose.position, rotation: m.pose.pose.orientation },
      },
      { header: header2(m.header), child_frame_id: "imu_link", transform: imuLink },
    ],
  }), 0n);
const fix1 = within(test1.messages, "/fix", 10);
addTopic("/fix", "sensor_msgs/NavSatFix", "test1.bag", "/fix", fix1, convert["sensor_msgs/NavSatFix"],
  t0 - ns(test1.messages[0].time));
const dvlTwist = within(x15.messages, "/provider_dvl/dvl_twist", 5);
const dvlPressure = within(x15.messages, "/provider_dvl/dvl_pressure", 5);
const x15Offset = t0 - ns(x15.messages[0].time);
addTopic("/provider_dvl/dvl_twist", "geometry_msgs/TwistStamped", "x15_2017-11-18-22-17-01.bag",
  "/provider_dvl/dvl_twist", dvlTwist, convert["geometry_msgs/TwistStamped"], x15Offset);
addTopic("/provider_dvl/dvl_pressure", "sensor_msgs/FluidPressure", "x15_2017-11-18-22-17-01.bag",
  "/provider_dvl/dvl_pressure", dvlPressure, convert["sensor_msgs/FluidPressure"], x15Offset);
const notes = [0, 1, 2].map((i) => ({ time: { sec: 48 + 3 * i, nsec: 0 }, message: { data: `note ${i}` } }));
addTopic("/notes", "std_msgs/String", "", "", notes, (m) => m, 0n);

// Key-order independent JSON with typed arrays as plain arrays.
function canonical(value) {
  if (ArrayBuffer.isView(value) || Array.isArray(value)) return `[${Array.from(value).map(canonical).join(",")}]`;
  if (value && typeof value === "object") {
    return `{${Object.keys(value).sort().map((k) => `${k}:${canonical(value[k])}`).join(",")}}`;
  }
  return String(value);
}

// Serialise, check each message reads back equal, and merge all topics in receive-time order
// (ties: the order of the topics above, then the source order).
const all = [];
out.forEach((t, topicId) => {
  const { writer, reader } = writerFor(t.type);
  t.list.forEach((m, i) => {
    const msg = t.derive(m.message);
    const data = writer.writeMessage(msg);
    const back = reader.readMessage(data);
    if (canonical(back) !== canonical(msg)) throw new Error(`${t.topic} ${i}: CDR round trip differs`);
    all.push({ topicId, index: i, time: ns(m.time) + t.offsetNs, data });
  });
  const stride = t.list === odomEvery5 ? 5 : 1;
  expected.push(["ros2_topic", t.topic, ros2Name(t.type), t.list.length, t.source || "-", t.sourceTopic || "-",
    t.derive === convert[t.type] ? "same" : "derived", t.offsetNs, stride]);
});
all.sort((a, b) => (a.time < b.time ? -1 : a.time > b.time ? 1 : a.topicId - b.topicId || a.index - b.index));

// ---------------------------------------------------------------------------------------------
// MCAP.
class MemoryWritable {
  chunks = [];
  size = 0n;
  position() {
    return this.size;
  }
  async write(buffer) {
    this.chunks.push(Buffer.from(buffer));
    this.size += BigInt(buffer.byteLength);
  }
  bytes() {
    return Buffer.concat(this.chunks);
  }
}

async function writeMcap(file, options) {
  const writable = new MemoryWritable();
  const writer = new McapWriter({ writable, ...options });
  await writer.start({ profile: "ros2", library: "navtune make_ros2_fixtures.mjs (@mcap/core)" });
  const channels = [];
  for (const t of out) {
    const schemaId = await writer.registerSchema({
      name: ros2Name(t.type),
      encoding: "ros2msg",
      data: new TextEncoder().encode(ros2Schema(t.type)),
    });
    channels.push(
      await writer.registerChannel({ topic: t.topic, schemaId, messageEncoding: "cdr", metadata: new Map() }),
    );
  }
  const sequence = new Map();
  for (const m of all) {
    const s = sequence.get(m.topicId) ?? 0;
    sequence.set(m.topicId, s + 1);
    await writer.addMessage({ channelId: channels[m.topicId], sequence: s, logTime: m.time, publishTime: m.time,
      data: m.data });
  }
  await writer.end();
  fs.writeFileSync(at(file), writable.bytes());
}

await writeMcap("ros2_test2_zstd.mcap", {
  chunkSize: 64 * 1024,
  compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 19) }),
});
await writeMcap("ros2_test2_lz4.mcap", {
  chunkSize: 64 * 1024,
  compressChunk: (data) => ({ compression: "lz4", compressedData: Uint8Array.from(lz4js.compress(data)) }),
});
await writeMcap("ros2_test2_none.mcap", {
  useChunks: false,
  useStatistics: false,
  useSummaryOffsets: false,
  useMessageIndex: false,
  useChunkIndex: false,
  useAttachmentIndex: false,
  useMetadataIndex: false,
  repeatSchemas: false,
  repeatChannels: false,
});

// ---------------------------------------------------------------------------------------------
// rosbag2 with sqlite3 storage (Humble's layout: schema version 3).
const dir = at("ros2_test2");
fs.rmSync(dir, { recursive: true, force: true });
fs.mkdirSync(dir);
const dbName = "ros2_test2_0.db3";
const db = new Database(path.join(dir, dbName));
db.pragma("journal_mode = DELETE");
db.exec(`
  CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);
  INSERT INTO schema VALUES (3, 'humble');
  CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
                      serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);
  CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL,
                        data BLOB NOT NULL);
  CREATE INDEX timestamp_idx ON messages (timestamp ASC);
`);
const insertTopic = db.prepare("INSERT INTO topics VALUES (?, ?, ?, 'cdr', '')");
out.forEach((t, i) => insertTopic.run(i + 1, t.topic, ros2Name(t.type)));
const insertMessage = db.prepare("INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)");
db.transaction(() => {
  for (const m of all) insertMessage.run(m.topicId + 1, m.time, Buffer.from(m.data));
})();
db.close();

const start = all[0].time;
const duration = all[all.length - 1].time - start;
let yaml = "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n";
yaml += `  duration:\n    nanoseconds: ${duration}\n  starting_time:\n    nanoseconds_since_epoch: ${start}\n`;
yaml += `  message_count: ${all.length}\n  topics_with_message_count:\n`;
for (const t of out) {
  yaml += `    - topic_metadata:\n        name: ${t.topic}\n        type: ${ros2Name(t.type)}\n`;
  yaml += `        serialization_format: cdr\n        offered_qos_profiles: ""\n`;
  yaml += `      message_count: ${t.list.length}\n`;
}
yaml += `  compression_format: ""\n  compression_mode: ""\n  relative_file_paths:\n    - ${dbName}\n`;
yaml += `  files:\n    - path: ${dbName}\n      starting_time:\n        nanoseconds_since_epoch: ${start}\n`;
yaml += `      duration:\n        nanoseconds: ${duration}\n      message_count: ${all.length}\n`;
fs.writeFileSync(path.join(dir, "metadata.yaml"), yaml);

// ---------------------------------------------------------------------------------------------
const lines = [
  "# Written by make_ros2_fixtures.mjs; do not edit. Tab-separated records:",
  "# topic <bag> <topic> <type> <count>",
  "# field <bag> <topic> <index in topic> <field> <value>",
  "# ros2_topic <topic> <type> <count> <source bag> <source topic> <same|derived> <receive-time offset ns> <stride>",
  "#   (message i of the topic comes from message i * stride of the source topic)",
  ...expected.map((r) => r.map(fmt).join("\t")),
];
fs.writeFileSync(at("expected_values.tsv"), lines.join("\n") + "\n");
console.log(`wrote ${all.length} ROS 2 messages on ${out.length} topics; ${expected.length} expected records`);
