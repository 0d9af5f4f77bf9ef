#!/usr/bin/env node
// Independent MCAP checker: reads files with the reference TypeScript library (@mcap/core, decompression
// from @mcap/support) rather than our own reader, so a bug shared by our writer and reader still shows.
//
// Usage: node check-mcap.mjs FILE... [--json]
// A file with a valid footer and summary is read with McapIndexedReader; otherwise (crashed or truncated
// files) with McapStreamReader, stopping at the first error or at the end of the bytes.
// Prints per topic message counts, schema names/encodings, message encodings, time range, footer/summary
// validity and any error text. Exit status: 0 all files complete and error-free, 1 otherwise, 2 usage.
import { open } from "node:fs/promises";

import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";

import { fileReadable } from "./indexed-file.mjs";

const args = process.argv.slice(2);
const asJson = args.includes("--json");
const files = args.filter((a) => a !== "--json");
if (files.length === 0) {
  console.error("usage: node check-mcap.mjs FILE... [--json]");
  process.exit(2);
}

const decompressHandlers = await loadDecompressHandlers();
const STREAM_READ_BYTES = 4 * 1024 * 1024;

function topicEntry(result, channel, schemas) {
  const schema = schemas.get(channel.schemaId);
  result.topics[channel.topic] ??= {
    messageCount: 0,
    statisticsCount: null,
    messageEncoding: channel.messageEncoding,
    schemaName: schema?.name ?? null,
    schemaEncoding: schema?.encoding ?? null,
    channelIds: [],
  };
  const entry = result.topics[channel.topic];
  if (!entry.channelIds.includes(channel.id)) entry.channelIds.push(channel.id);
  return entry;
}

function countMessage(result, message) {
  result.messageCount += 1;
  if (result.startTime === null || message.logTime < result.startTime) result.startTime = message.logTime;
  if (result.endTime === null || message.logTime > result.endTime) result.endTime = message.logTime;
}

async function readIndexed(handle, size, result) {
  const reader = await McapIndexedReader.Initialize({ readable: fileReadable(handle, size), decompressHandlers });
  result.reader = "indexed";
  result.footerValid = true;
  result.summaryValid = true;
  result.library = reader.header.library;
  result.profile = reader.header.profile;
  result.chunkCount = reader.chunkIndexes.length;
  for (const schema of reader.schemasById.values()) {
    result.schemas.push({ id: schema.id, name: schema.name, encoding: schema.encoding });
  }
  for (const channel of reader.channelsById.values()) {
    const entry = topicEntry(result, channel, reader.schemasById);
    const stat = reader.statistics?.channelMessageCounts.get(channel.id);
    if (stat !== undefined) entry.statisticsCount = (entry.statisticsCount ?? 0) + Number(stat);
  }
  if (reader.statistics) result.statisticsMessageCount = Number(reader.statistics.messageCount);
  try {
    for await (const message of reader.readMessages({ validateCrcs: true })) {
      const channel = reader.channelsById.get(message.channelId);
      if (!channel) throw new Error(`message on unknown channel ${message.channelId}`);
      topicEntry(result, channel, reader.schemasById).messageCount += 1;
      countMessage(result, message);
    }
  } catch (error) {
    result.error = `reading messages: ${error.message}`;
  }
}

async function readStream(handle, size, result) {
  result.reader = "stream";
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  const schemas = new Map();
  const channels = new Map();
  const buffer = new Uint8Array(STREAM_READ_BYTES);
  let position = 0;
  try {
    while (position < size && !reader.done()) {
      const { bytesRead } = await handle.read(buffer, 0, buffer.length, position);
      if (bytesRead === 0) break;
      position += bytesRead;
      reader.append(buffer.slice(0, bytesRead));
      for (let record; (record = reader.nextRecord()); ) {
        switch (record.type) {
          case "Header":
            result.library = record.library;
            result.profile = record.profile;
            break;
          case "Schema":
            if (!schemas.has(record.id)) {
              result.schemas.push({ id: record.id, name: record.name, encoding: record.encoding });
            }
            schemas.set(record.id, record);
            break;
          case "Channel":
            channels.set(record.id, record);
            topicEntry(result, record, schemas);
            break;
          case "Message": {
            const channel = channels.get(record.channelId);
            if (!channel) throw new Error(`message on unknown channel ${record.channelId}`);
            topicEntry(result, channel, schemas).messageCount += 1;
            countMessage(result, record);
            break;
          }
          case "DataEnd":
            result.dataEndFound = true;
            break;
          case "Footer":
            result.footerValid = true;
            break;
          default:
            break;
        }
      }
    }
  } catch (error) {
    result.error = error.message;
  }
  result.truncated = !reader.done();
  result.bytesUnparsed = reader.bytesRemaining();
}

async function check(file) {
  const result = {
    file,
    size: null,
    reader: null,
    footerValid: false,
    summaryValid: false,
    indexedError: null,
    error: null,
    truncated: false,
    library: null,
    profile: null,
    schemas: [],
    topics: {},
    messageCount: 0,
    startTime: null,
    endTime: null,
  };
  let handle;
  try {
    handle = await open(file, "r");
    const { size } = await handle.stat();
    result.size = size;
    try {
      await readIndexed(handle, size, result);
      if (result.chunkCount === 0 && (result.statisticsMessageCount ?? 0) > 0) {
        // Messages outside chunks cannot be reached through the index; count them by streaming.
        result.note = "messages are not in chunks: counted with McapStreamReader";
        result.schemas = [];
        result.messageCount = 0;
        for (const t of Object.values(result.topics)) t.messageCount = 0;
        await readStream(handle, size, result);
        result.reader = "indexed+stream";
      }
    } catch (error) {
      result.indexedError = error.message;
      result.schemas = [];
      result.topics = {};
      result.messageCount = 0;
      await readStream(handle, size, result);
    }
  } catch (error) {
    result.error = error.message;
  } finally {
    await handle?.close();
  }
  result.startTime = result.startTime?.toString() ?? null;
  result.endTime = result.endTime?.toString() ?? null;
  result.complete = result.footerValid && result.summaryValid && !result.error && !result.truncated;
  return result;
}

const results = [];
for (const file of files) results.push(await check(file));

if (asJson) {
  console.log(JSON.stringify({ reader: "@mcap/core", files: results }, null, 2));
} else {
  for (const r of results) {
    console.log(`${r.file}: ${r.complete ? "complete" : "INCOMPLETE"} (read by ${r.reader ?? "nothing"})`);
    console.log(`  footer ${r.footerValid ? "valid" : "missing/invalid"}, summary ${r.summaryValid ? "valid" : "missing/invalid"}`);
    if (r.indexedError) console.log(`  indexed reader: ${r.indexedError}`);
    if (r.note) console.log(`  note: ${r.note}`);
    if (r.error) console.log(`  error: ${r.error}`);
    if (r.truncated) console.log(`  truncated: ${r.bytesUnparsed} bytes after the last whole record`);
    console.log(`  ${r.messageCount} messages, log time ${r.startTime} .. ${r.endTime}`);
    for (const [topic, t] of Object.entries(r.topics)) {
      console.log(`  ${topic}: ${t.messageCount} messages, ${t.messageEncoding}, schema ${t.schemaName} (${t.schemaEncoding})`);
    }
  }
}
process.exit(results.every((r) => r.complete) ? 0 : 1);
