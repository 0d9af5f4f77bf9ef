#!/usr/bin/env node
// Decodes every message of MCAP files the way Foxglove does: the channel's `omgidl` schema (our IDL text)
// parsed by @foxglove/omgidl-parser, the `cdr` bytes read by @foxglove/omgidl-serialization. This checks,
// independently of our C++ code, that the schemas we record really describe the bytes.
//
// Usage: node decode-mcap.mjs FILE... [--json]
// Prints, per file and topic, how many messages decoded, the first decoded message, and any failures;
// also checks that each message's device_id equals its channel's device_id metadata.
// Exit status: 0 every message decoded, 1 otherwise, 2 usage.
import { open } from "node:fs/promises";

import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";

import { fileReadable, omgidlMessageReader } from "./indexed-file.mjs";

const args = process.argv.slice(2);
const asJson = args.includes("--json");
const files = args.filter((a) => a !== "--json");
if (files.length === 0) {
  console.error("usage: node decode-mcap.mjs FILE... [--json]");
  process.exit(2);
}

const decompressHandlers = await loadDecompressHandlers();
const bigintSafe = (_key, value) => (typeof value === "bigint" ? value.toString() : value);
let ok = true;
const results = [];

for (const file of files) {
  const handle = await open(file, "r");
  const result = { file, topics: {}, errors: [] };
  try {
    const reader = await McapIndexedReader.Initialize({ readable: fileReadable(handle), decompressHandlers });
    const readers = new Map();  // schema id -> MessageReader
    for (const [id, schema] of reader.schemasById) {
      if (schema.encoding !== "omgidl") {
        result.errors.push(`schema ${schema.name}: encoding ${schema.encoding}, not omgidl`);
        continue;
      }
      try {
        readers.set(id, omgidlMessageReader(schema));
      } catch (e) {
        result.errors.push(`schema ${schema.name}: ${e.message}`);
      }
    }
    for await (const message of reader.readMessages()) {
      const channel = reader.channelsById.get(message.channelId);
      const entry = (result.topics[channel.topic] ??= { decoded: 0, failed: 0, first: null });
      const messageReader = readers.get(channel.schemaId);
      try {
        if (!messageReader) throw new Error("no usable schema");
        const decoded = messageReader.readMessage(message.data);
        const expectedDevice = channel.metadata.get("device_id");
        if (expectedDevice !== undefined && decoded.device_id !== expectedDevice) {
          throw new Error(`device_id ${decoded.device_id} != channel metadata ${expectedDevice}`);
        }
        entry.decoded++;
        entry.first ??= decoded;
      } catch (e) {
        entry.failed++;
        if (result.errors.length < 20) result.errors.push(`${channel.topic}: ${e.message}`);
      }
    }
  } catch (e) {
    result.errors.push(e.message);
  } finally {
    await handle.close();
  }
  if (result.errors.length > 0) ok = false;
  results.push(result);
}

if (asJson) {
  console.log(JSON.stringify(results, bigintSafe, 2));
} else {
  for (const r of results) {
    console.log(r.file);
    for (const [topic, t] of Object.entries(r.topics)) {
      console.log(`  ${topic}: ${t.decoded} decoded, ${t.failed} failed`);
    }
    for (const e of r.errors) console.log(`  error: ${e}`);
  }
}
process.exit(ok ? 0 : 1);
