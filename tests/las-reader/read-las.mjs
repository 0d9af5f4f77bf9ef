#!/usr/bin/env node
// Independent LAS 1.4 reader for the tests: parses a file with the `copc` library's LAS code (Las.Header,
// Las.Vlr, Las.ExtraBytes, Las.View) rather than our own, so a misreading of the specification shared by our
// writer and a reader of ours would still show.
//
// Usage: node read-las.mjs FILE.las
// Prints one JSON object: {header, vlrs: [{userId, recordId, contentLength, description}], extraBytes:
// [{name, type, length}], wkt, points: [{X, Y, Z, Intensity, ReturnNumber, NumberOfReturns, Classification,
// PointSourceId, GpsTime, [Red, Green, Blue], <extra-byte fields>}]}. Exit status 1 with the error on stderr
// when copc cannot read the file, 2 on wrong usage.
//
// Known limits of copc 0.0.8 (so the checks stay on what it reads correctly): it takes an extra-bytes
// description from byte 60 (the spec: 160) and reads scale/offset big-endian; our file uses neither option
// and the tests do not compare descriptions.
import { readFile } from "node:fs/promises";

import { Las } from "copc";

const args = process.argv.slice(2);
if (args.length !== 1) {
  console.error("usage: node read-las.mjs FILE.las");
  process.exit(2);
}

try {
  const file = new Uint8Array(await readFile(args[0]));
  const header = Las.Header.parse(file.subarray(0, Las.Constants.minHeaderLength));
  const getter = async (begin, end) => file.subarray(begin, end);
  const vlrs = await Las.Vlr.walk(getter, header);
  const ebVlr = Las.Vlr.find(vlrs, "LASF_Spec", 4);
  const extraBytes = ebVlr ? Las.ExtraBytes.parse(await Las.Vlr.fetch(getter, ebVlr)) : [];
  const wktVlr = Las.Vlr.find(vlrs, "LASF_Projection", 2112);
  const wkt = wktVlr ? new TextDecoder().decode(await Las.Vlr.fetch(getter, wktVlr)).replace(/\0+$/, "") : null;

  const pointBytes = header.pointCount * header.pointDataRecordLength;
  const data = file.subarray(header.pointDataOffset, header.pointDataOffset + pointBytes);
  if (data.byteLength !== pointBytes) throw new Error(`point data truncated: ${data.byteLength} of ${pointBytes} bytes`);
  const view = Las.View.create(data, header, extraBytes);
  const names = Object.keys(view.dimensions);
  const getters = Object.fromEntries(names.map((n) => [n, view.getter(n)]));
  const points = [];
  for (let i = 0; i < view.pointCount; ++i) {
    const p = {};
    for (const n of names) p[n] = getters[n](i);
    points.push(p);
  }
  console.log(
    JSON.stringify({
      header,
      vlrs: vlrs.map(({ userId, recordId, contentLength, description }) => ({ userId, recordId, contentLength, description })),
      extraBytes: extraBytes.map(({ name, type, length }) => ({ name, type, length })),
      wkt,
      fileBytes: file.byteLength,
      points,
    }),
  );
} catch (e) {
  console.error(`${args[0]}: ${e.message}`);
  process.exit(1);
}
