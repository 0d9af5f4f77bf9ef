#!/usr/bin/env node
// Checks the Foxglove channels of an MCAP file against Foxglove's own published schema definitions
// (npm @foxglove/schemas: the field lists Foxglove generates its OMG IDL from), not against the schema text
// the file embeds: every message of a `foxglove::*` channel is decoded with a reader built from Foxglove's
// definitions and again with the file's own schema, and the two decodings must agree, so a member we named,
// typed or ordered differently from Foxglove fails here. With --original IN.mcap it also checks that every
// channel and message of IN is in the file unchanged (topic, encodings, schema, metadata; per channel the
// sequence, log time, publish time and bytes of every message, in order), and that every Foxglove message
// has the log time of a message of IN.
//
// Usage: node foxglove-mcap.mjs FILE [--original IN.mcap] [--json]
// Prints per Foxglove topic: schema, count, the first message (byte arrays as their length) and what the
// checks found (points and temperature range of point clouds, frame pairs of transforms, image formats).
// Exit status: 0 all checks passed, 1 otherwise, 2 usage.
import { createHash } from "node:crypto";
import { open } from "node:fs/promises";
import { createRequire } from "node:module";

import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";

import { fileReadable, omgidlMessageReader } from "./indexed-file.mjs";

const require = createRequire(import.meta.url);
const { foxgloveMessageSchemas, foxgloveEnumSchemas } = require("@foxglove/schemas/internal");
const { generateOmgIdl, omgIdlMessageSchemaName } = require("@foxglove/schemas/dist/internal/generateOmgIdl.js");

const args = process.argv.slice(2);
const asJson = args.includes("--json");
const originalAt = args.indexOf("--original");
const originalPath = originalAt >= 0 ? args[originalAt + 1] : undefined;
const files = args.filter((a, i) => a !== "--json" && i !== originalAt && i !== originalAt + 1);
if (files.length !== 1 || (originalAt >= 0 && !originalPath)) {
  console.error("usage: node foxglove-mcap.mjs FILE [--original IN.mcap] [--json]");
  process.exit(2);
}

// ---- Foxglove's definitions: the IDL of a schema and of everything it uses, dependencies first, one text.
const byIdlName = new Map();
for (const schema of [...Object.values(foxgloveMessageSchemas), ...Object.values(foxgloveEnumSchemas)]) {
  byIdlName.set(schema.type === "enum" ? schema.name : omgIdlMessageSchemaName(schema), schema);
}
function dependencies(schema, seen, order) {
  const name = schema.type === "enum" ? schema.name : omgIdlMessageSchemaName(schema);
  if (seen.has(name)) return;
  seen.add(name);
  if (schema.type === "message") {
    for (const field of schema.fields) {
      if (field.type.type === "nested") dependencies(field.type.schema, seen, order);
      if (field.type.type === "enum") dependencies(field.type.enum, seen, order);
    }
  }
  order.push(schema);
}
const foxgloveReaders = new Map();
function foxgloveReader(schemaName) {
  if (!foxgloveReaders.has(schemaName)) {
    const short = schemaName.replace(/^foxglove::/, "");
    const schema = byIdlName.get(short);
    if (!schemaName.startsWith("foxglove::") || !schema) throw new Error(`${schemaName} is no Foxglove schema`);
    const order = [];
    dependencies(schema, new Set(), order);
    const text = order.map((s) => generateOmgIdl(s).replace(/^#include .*$/gm, "")).join("\n");
    foxgloveReaders.set(schemaName, new MessageReader(schemaName, parseIDL(text)));
  }
  return foxgloveReaders.get(schemaName);
}

// ---- helpers
const decompressHandlers = await loadDecompressHandlers();
async function openMcap(path) {
  const handle = await open(path, "r");
  const reader = await McapIndexedReader.Initialize({ readable: fileReadable(handle), decompressHandlers });
  return { handle, reader };
}
// Byte arrays as {bytes: n}, bigints as strings: printable, comparable.
function summarise(value) {
  if (ArrayBuffer.isView(value)) return { bytes: value.byteLength };
  if (typeof value === "bigint") return value.toString();
  if (Array.isArray(value)) return value.map(summarise);
  if (value && typeof value === "object") return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, summarise(v)]));
  return value;
}
function sameValue(a, b) {
  if (ArrayBuffer.isView(a) && ArrayBuffer.isView(b)) {
    return Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(Buffer.from(b.buffer, b.byteOffset, b.byteLength));
  }
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((v, i) => sameValue(v, b[i]));
  if (a && b && typeof a === "object" && typeof b === "object") {
    const ka = Object.keys(a).sort(), kb = Object.keys(b).sort();
    return sameValue(ka, kb) && ka.every((k) => sameValue(a[k], b[k]));
  }
  return a === b;
}
const NUMERIC = { 1: [1, "getUint8"], 2: [1, "getInt8"], 3: [2, "getUint16"], 4: [2, "getInt16"], 5: [4, "getUint32"],
  6: [4, "getInt32"], 7: [4, "getFloat32"], 8: [8, "getFloat64"] };
const stampNs = (t) => BigInt(t.sec) * 1000000000n + BigInt(t.nsec);

// ---- the Foxglove channels of FILE
const errors = [];
const topics = {};
const logTimes = new Set();  // of the non-Foxglove messages
const fox = [];              // [topic, logTime] of the Foxglove messages
const { handle, reader } = await openMcap(files[0]);
try {
  const ownReaders = new Map();
  for (const [id, schema] of reader.schemasById) {
    if (!schema.name.startsWith("foxglove::")) continue;
    if (schema.encoding !== "omgidl") errors.push(`schema ${schema.name}: encoding ${schema.encoding}, not omgidl`);
    try {
      foxgloveReader(schema.name);
      ownReaders.set(id, omgidlMessageReader(schema));
    } catch (e) {
      errors.push(`schema ${schema.name}: ${e.message}`);
    }
  }
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema || !schema.name.startsWith("foxglove::")) {
      logTimes.add(message.logTime);
      continue;
    }
    fox.push([channel.topic, message.logTime]);
    const t = (topics[channel.topic] ??= { schema: schema.name, messageEncoding: channel.messageEncoding,
      metadata: Object.fromEntries(channel.metadata), count: 0, failed: 0, first: null });
    try {
      const theirs = foxgloveReader(schema.name).readMessage(message.data);
      const ours = ownReaders.get(channel.schemaId)?.readMessage(message.data);
      if (!sameValue(theirs, ours)) {
        throw new Error(`decodes differently with Foxglove's definition (${JSON.stringify(summarise(theirs)).slice(0, 300)}) ` +
          `than with the file's schema (${JSON.stringify(summarise(ours)).slice(0, 300)})`);
      }
      check(schema.name, theirs, t, message.logTime);
      t.count++;
      t.first ??= summarise(theirs);
    } catch (e) {
      t.failed++;
      if (errors.length < 30) errors.push(`${channel.topic} (log time ${message.logTime}): ${e.message}`);
    }
  }
  for (const [topic, t] of Object.entries(topics)) {
    if (t.messageEncoding !== "cdr") errors.push(`${topic}: message encoding ${t.messageEncoding}, not cdr`);
  }
} catch (e) {
  errors.push(`${files[0]}: ${e.message}`);
} finally {
  await handle.close();
}

// What each kind must look like beyond decoding (Foxglove's panels read these fields).
function check(schemaName, m, t, logTime) {
  const unit = (q, what) => {
    const n = Math.hypot(q.x, q.y, q.z, q.w);
    if (!(Math.abs(n - 1) < 1e-6)) throw new Error(`${what}: quaternion norm ${n}`);
  };
  switch (schemaName) {
    case "foxglove::FrameTransforms": {
      t.pairs ??= {};
      for (const x of m.transforms) {
        unit(x.rotation, `${x.parent_frame_id} -> ${x.child_frame_id}`);
        const key = `${x.parent_frame_id}->${x.child_frame_id}`;
        t.pairs[key] = (t.pairs[key] ?? 0) + 1;
        (t.lastTransform ??= {})[key] = { translation: x.translation, rotation: x.rotation, stamp_ns: stampNs(x.timestamp).toString() };
      }
      break;
    }
    case "foxglove::PoseInFrame":
      unit(m.pose.orientation, "pose");
      t.frames = [...new Set([...(t.frames ?? []), m.frame_id])];
      t.last = { position: m.pose.position, stamp_ns: stampNs(m.timestamp).toString() };
      break;
    case "foxglove::PosesInFrame":
      m.poses.forEach((p, i) => unit(p.orientation, `pose ${i}`));
      t.frames = [...new Set([...(t.frames ?? []), m.frame_id])];
      t.lastPoses = m.poses.length;
      break;
    case "foxglove::PointCloud": {
      const n = m.data.byteLength / m.point_stride;
      if (!Number.isInteger(n)) throw new Error(`${m.data.byteLength} bytes are not whole points of ${m.point_stride}`);
      const view = new DataView(m.data.buffer, m.data.byteOffset, m.data.byteLength);
      t.fields = m.fields.map((f) => `${f.name}:${f.type}@${f.offset}`);
      t.frames = [...new Set([...(t.frames ?? []), m.frame_id])];
      t.points = (t.points ?? 0) + n;
      t.lastPoints = n;
      for (const f of m.fields) {
        const [size, get] = NUMERIC[f.type] ?? [];
        if (!size || f.offset + size > m.point_stride) throw new Error(`field ${f.name}: type ${f.type} at ${f.offset}`);
        const range = ((t.ranges ??= {})[f.name] ??= { min: Infinity, max: -Infinity });
        for (let i = 0; i < n; i++) {
          const v = view[get](i * m.point_stride + f.offset, true);
          if (!Number.isFinite(v)) throw new Error(`field ${f.name} of point ${i}: ${v}`);
          range.min = Math.min(range.min, v);
          range.max = Math.max(range.max, v);
        }
      }
      break;
    }
    case "foxglove::CompressedImage": {
      const magic = Buffer.from(m.data.buffer, m.data.byteOffset, Math.min(8, m.data.byteLength)).toString("hex");
      const expected = { png: "89504e470d0a1a0a", jpeg: "ffd8ff" }[m.format];
      if (!expected || !magic.startsWith(expected)) throw new Error(`format ${m.format} but data starts ${magic}`);
      t.formats = { ...(t.formats ?? {}), [m.format]: (t.formats?.[m.format] ?? 0) + 1 };
      t.frames = [...new Set([...(t.frames ?? []), m.frame_id])];
      (t.sha256 ??= []).push(createHash("sha256").update(m.data).digest("hex"));
      break;
    }
  }
}

for (const [topic, logTime] of fox) {
  if (!logTimes.has(logTime)) {
    errors.push(`${topic}: a message at log time ${logTime}, which no original message has`);
    break;
  }
}

// ---- --original: every channel and message of IN, unchanged
async function channelDigests(path, skipFoxglove) {
  const { handle, reader } = await openMcap(path);
  try {
    const out = {};
    for await (const message of reader.readMessages()) {
      const channel = reader.channelsById.get(message.channelId);
      const schema = reader.schemasById.get(channel.schemaId);
      if (skipFoxglove && schema?.name.startsWith("foxglove::")) continue;
      const key = JSON.stringify([channel.topic, channel.messageEncoding, Object.fromEntries([...channel.metadata].sort()),
        schema ? [schema.name, schema.encoding, createHash("sha256").update(schema.data).digest("hex")] : null]);
      const entry = (out[key] ??= { count: 0, hash: createHash("sha256") });
      entry.count++;
      entry.hash.update(`${message.sequence} ${message.logTime} ${message.publishTime} ${message.data.byteLength}\n`);
      entry.hash.update(message.data);
    }
    return Object.fromEntries(Object.entries(out).map(([k, v]) => [k, { count: v.count, sha256: v.hash.digest("hex") }]));
  } finally {
    await handle.close();
  }
}
let original = null;
if (originalPath) {
  try {
    const before = await channelDigests(originalPath, false);
    const after = await channelDigests(files[0], true);
    original = { channels: Object.keys(before).length, messages: Object.values(before).reduce((s, v) => s + v.count, 0) };
    for (const key of new Set([...Object.keys(before), ...Object.keys(after)])) {
      const [topic] = JSON.parse(key);
      if (!before[key]) errors.push(`channel ${key.slice(0, 200)} is not in ${originalPath}`);
      else if (!after[key]) errors.push(`channel ${key.slice(0, 200)} of ${originalPath} is missing or changed`);
      else if (before[key].sha256 !== after[key].sha256 || before[key].count !== after[key].count) {
        errors.push(`${topic}: messages differ from ${originalPath} (${after[key].count} of ${before[key].count})`);
      }
    }
  } catch (e) {
    errors.push(`--original: ${e.message}`);
  }
}

const result = { file: files[0], topics, original, errors };
if (asJson) {
  console.log(JSON.stringify(result, (_k, v) => (typeof v === "bigint" ? v.toString() : v), 2));
} else {
  console.log(files[0]);
  for (const [topic, t] of Object.entries(topics)) console.log(`  ${topic} (${t.schema}): ${t.count} decoded, ${t.failed} failed`);
  if (original) console.log(`  original: ${original.channels} channels, ${original.messages} messages unchanged`);
  for (const e of errors) console.log(`  error: ${e}`);
}
process.exit(errors.length === 0 ? 0 : 1);
