#!/usr/bin/env node
// An independent MAVLink peer for the tests: listens on UDP for a flight controller's stream (ours, the
// simulator's), splits and checks every datagram with node-mavlink (CRC with the XML's CRC_EXTRA, lengths,
// v2 truncation), decodes the IMU and time messages with node-mavlink's generated classes, asks TIMESYNC
// every 200 ms and prints one JSON object:
//   {"valid": N, "invalid": N, "unknown": N, "messages": {"HIGHRES_IMU": n, ...}, "imu_rate_hz": r,
//    "acc_norm_m_s2": {"min": a, "max": b}, "imu_time_monotonic": true, "timesync_answers": n,
//    "timesync_round_trip_ms": r, "system_id": s, "autopilot": a}
//   node tests/mavlink-peer/listen.mjs --port 14540 --seconds 3
import dgram from 'node:dgram';
import { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } from 'node-mavlink';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const port = Number(arg('--port', 14540));
const seconds = Number(arg('--seconds', 3));
const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };

const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => {} });
const parser = splitter.pipe(new MavLinkPacketParser());
const counts = {};
let first = null, last = null, imuCount = 0, accMin = Infinity, accMax = -Infinity, monotonic = true, lastImuUs = -1n;
let fc = null, systemId = null, autopilot = null;
let answers = 0, bestRoundTripNs = null;
const pendingTs1 = new Set();

parser.on('data', (packet) => {
  const clazz = REGISTRY[packet.header.msgid];
  if (!clazz) return;
  const m = packet.protocol.data(packet.payload, clazz);
  counts[clazz.MSG_NAME] = (counts[clazz.MSG_NAME] ?? 0) + 1;
  if (clazz === minimal.Heartbeat) {
    systemId = packet.header.sysid;
    autopilot = m.autopilot;
  } else if (clazz === common.HighresImu || clazz === common.ScaledImu) {
    const tUs = clazz === common.HighresImu ? m.timeUsec : BigInt(m.timeBootMs) * 1000n;
    if (lastImuUs >= 0n && tUs <= lastImuUs) monotonic = false;
    lastImuUs = tUs;
    const k = clazz === common.HighresImu ? 1 : 9.80665e-3;
    const norm = Math.hypot(m.xacc * k, m.yacc * k, m.zacc * k);
    accMin = Math.min(accMin, norm);
    accMax = Math.max(accMax, norm);
    const now = process.hrtime.bigint();
    first ??= now;
    last = now;
    ++imuCount;
  } else if (clazz === common.TimeSync && m.tc1 !== 0n && pendingTs1.has(m.ts1)) {
    pendingTs1.delete(m.ts1);
    ++answers;
    const rt = process.hrtime.bigint() - m.ts1;
    bestRoundTripNs = bestRoundTripNs === null || rt < bestRoundTripNs ? rt : bestRoundTripNs;
  }
});

const socket = dgram.createSocket('udp4');
socket.on('message', (msg, rinfo) => {
  fc = rinfo;
  splitter.write(msg);
});
const protocol = new MavLinkProtocolV2(1, 191);
let seq = 0;
const ask = setInterval(() => {
  if (!fc) return;
  const request = new common.TimeSync();
  request.tc1 = 0n;
  request.ts1 = process.hrtime.bigint();
  request.targetSystem = 1;
  request.targetComponent = 1;
  pendingTs1.add(request.ts1);
  socket.send(protocol.serialize(request, seq++ & 255), fc.port, fc.address);
}, 200);
socket.bind(port, '127.0.0.1');
setTimeout(() => {
  clearInterval(ask);
  socket.close();
  const spanS = first !== null && last !== first ? Number(last - first) / 1e9 : 0;
  process.stdout.write(JSON.stringify({
    valid: splitter.validPackages,
    invalid: splitter.invalidPackages,
    unknown: splitter.unknownPackagesCount,
    messages: counts,
    imu_rate_hz: spanS > 0 ? (imuCount - 1) / spanS : 0,
    acc_norm_m_s2: { min: accMin, max: accMax },
    imu_time_monotonic: monotonic,
    timesync_answers: answers,
    timesync_round_trip_ms: bestRoundTripNs === null ? null : Number(bestRoundTripNs) / 1e6,
    system_id: systemId,
    autopilot,
  }) + '\n');
}, seconds * 1000);
