#!/usr/bin/env node
// Selected fields of every message of one topic, decoded the way Foxglove decodes them (the channel's
// `omgidl` schema parsed by @foxglove/omgidl-parser, the `cdr` bytes read by @foxglove/omgidl-serialization),
// so tests can compare what was recorded with an independent truth without trusting our C++ decoder.
//
// Usage: node fields-mcap.mjs FILE --topic TOPIC --fields a,b.c[,...] --out OUT.jsonl
// Writes one JSON array per message (the fields in the order given; dotted names reach into nested
// structs; sequences give their length; int64 as decimal strings, exact) to OUT (a file: node truncates
// piped stdout at process exit beyond 64 KiB). Prints the number of messages to stdout.
// Exit status: 0 every message of the topic decoded, 1 otherwise (errors on stderr), 2 usage.
import { open } from "node:fs/promises";
import { createWriteStream } from "node:fs";

import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";

import { fileReadable, omgidlMessageReader } from "./indexed-file.mjs";

function usage(why) {
  console.error(`fields-mcap: ${why}\nusage: node fields-mcap.mjs FILE --topic TOPIC --fields a,b --out OUT.jsonl`);
  process.exit(2);
}

const args = process.argv.slice(2);
const opts = { file: null, topic: null, fields: null, out: null };
for (let i = 0; i < args.length; i++) {
  const a = args[i];
  if (a === "--topic" || a === "--fields" || a === "--out") {
    if (i + 1 >= args.length) usage(`${a} needs a value`);
    opts[a.slice(2)] = args[++i];
  } else if (opts.file === null) {
    opts.file = a;
  } else {
    usage(`unexpected argument ${a}`);
  }
}
if (!opts.file || !opts.topic || !opts.fields || !opts.out) usage("FILE, --topic, --fields and --out are required");
const fields = opts.fields.split(",").map((f) => f.split("."));

const pick = (message, path) => {
  let v = message;
  for (const key of path) {
    if (v === null || typeof v !== "object" || !(key in v)) return null;
    v = v[key];
  }
  if (typeof v === "bigint") return v.toString();
  if (ArrayBuffer.isView(v) || Array.isArray(v)) return v.length;
  return v;
};

const handle = await open(opts.file, "r");
const out = createWriteStream(opts.out);
let count = 0;
let failed = 0;
try {
  const reader = await McapIndexedReader.Initialize({
    readable: fileReadable(handle),
    decompressHandlers: await loadDecompressHandlers(),
  });
  const channelIds = [...reader.channelsById.values()].filter((c) => c.topic === opts.topic).map((c) => c.id);
  const readers = new Map();  // channel id -> MessageReader
  for (const id of channelIds) {
    const channel = reader.channelsById.get(id);
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema || schema.encoding !== "omgidl") throw new Error(`${opts.topic}: no omgidl schema`);
    readers.set(id, omgidlMessageReader(schema));
  }
  if (channelIds.length > 0) {
    for await (const message of reader.readMessages({ topics: [opts.topic] })) {
      try {
        const decoded = readers.get(message.channelId).readMessage(message.data);
        if (!out.write(JSON.stringify(fields.map((f) => pick(decoded, f))) + "\n")) {
          await new Promise((resolve) => out.once("drain", resolve));
        }
        count++;
      } catch (e) {
        if (failed++ < 10) console.error(`${opts.topic}: ${e.message}`);
      }
    }
  }
} finally {
  await handle.close();
  await new Promise((resolve) => out.end(resolve));
}
console.log(count);
process.exitCode = failed > 0 ? 1 : 0;
