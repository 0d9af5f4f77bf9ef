#!/usr/bin/env node
// Content digest of MCAP files, read with the reference library (@mcap/core): per topic, the number of
// messages and a SHA-256 over their data bytes in log-time order (ties in file order). Two recordings of
// the same samples have the same digests whatever their chunking, compression or log times, which is how
// the tests check "replaying a file gives the same output" and "the simulator is deterministic".
//
// Usage: node hash-mcap.mjs FILE [--topics a,b]
// Prints JSON {topic: {count, sha256}}. Exit status: 0, 1 on a read error, 2 usage.
import { createHash } from "node:crypto";
import { open } from "node:fs/promises";

import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";

import { fileReadable } from "./indexed-file.mjs";

const args = process.argv.slice(2);
const topicsAt = args.indexOf("--topics");
const topicList = topicsAt >= 0 ? args[topicsAt + 1] : undefined;
const wanted = topicList ? new Set(topicList.split(",")) : null;
const files = topicsAt >= 0 ? args.filter((a, i) => i !== topicsAt && i !== topicsAt + 1) : args;
if (files.length !== 1 || (topicsAt >= 0 && !topicList)) {
  console.error("usage: node hash-mcap.mjs FILE [--topics a,b]");
  process.exit(2);
}
const handle = await open(files[0], "r");
try {
  const reader = await McapIndexedReader.Initialize({
    readable: fileReadable(handle),
    decompressHandlers: await loadDecompressHandlers(),
  });
  const out = {};
  const hashes = new Map();
  for await (const message of reader.readMessages()) {
    const topic = reader.channelsById.get(message.channelId).topic;
    if (wanted && !wanted.has(topic)) continue;
    if (!hashes.has(topic)) hashes.set(topic, { count: 0, hash: createHash("sha256") });
    const entry = hashes.get(topic);
    entry.count += 1;
    entry.hash.update(message.data);
  }
  for (const [topic, { count, hash }] of [...hashes].sort()) out[topic] = { count, sha256: hash.digest("hex") };
  console.log(JSON.stringify(out));
} catch (error) {
  console.error(`${files[0]}: ${error.message}`);
  process.exit(1);
} finally {
  await handle.close();
}
