// Compares what check-mcap.mjs (@mcap/core) read with what mcap_write_fixture says it wrote.
// Usage: node compare_independent_reader.mjs expected.json actual.json
import { readFileSync } from "node:fs";
import { basename } from "node:path";

const expected = JSON.parse(readFileSync(process.argv[2], "utf8"));
const actual = JSON.parse(readFileSync(process.argv[3], "utf8"));
const failures = [];
let passed = 0;

for (const [name, want] of Object.entries(expected)) {
  const got = actual.files.find((f) => basename(f.file) === name);
  const fail = (why) => failures.push(`${name}: ${why}`);
  if (!got) {
    fail("not in check-mcap output");
    continue;
  }
  const before = failures.length;
  if (want.complete) {
    if (!got.footerValid || !got.summaryValid) fail(`expected a valid footer and summary, got ${JSON.stringify(got)}`);
    if (got.reader !== "indexed") fail(`expected McapIndexedReader to read it, got ${got.reader}: ${got.indexedError}`);
    if (got.error) fail(`unexpected error: ${got.error}`);
  } else {
    if (got.footerValid) fail("expected no footer (crashed file)");
    if (got.reader !== "stream") fail(`expected McapStreamReader, got ${got.reader}`);
    if (got.error) fail(`unexpected error: ${got.error}`);
  }
  const topics = Object.fromEntries(Object.entries(got.topics).map(([t, v]) => [t, v.messageCount]));
  for (const [topic, count] of Object.entries(want.topics)) {
    if (topics[topic] !== count) fail(`${topic}: expected ${count} messages, @mcap/core read ${topics[topic]}`);
  }
  for (const topic of Object.keys(topics)) {
    if (!(topic in want.topics) && topics[topic] !== 0) fail(`unexpected messages on ${topic}`);
  }
  if (want.complete) {
    for (const [topic, v] of Object.entries(got.topics)) {
      if (v.statisticsCount !== v.messageCount) {
        fail(`${topic}: Statistics says ${v.statisticsCount}, messages read ${v.messageCount}`);
      }
    }
  }
  const thermal = got.topics["/thermal/frame"];
  if (!thermal || thermal.schemaName !== "thermolio.ThermalFrame" || thermal.schemaEncoding !== "jsonschema" ||
      thermal.messageEncoding !== "json") {
    fail(`/thermal/frame schema/encoding wrong: ${JSON.stringify(thermal)}`);
  }
  if (failures.length === before) passed += 1;
}

for (const f of failures) console.error(`FAIL ${f}`);
console.log(`${passed} passed, ${Object.keys(expected).length - passed} failed`);
process.exit(failures.length === 0 ? 0 : 1);
