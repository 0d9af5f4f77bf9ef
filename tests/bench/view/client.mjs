// WebSocket clients of the thermolio-view benchmarks (run.sh), on the stock `ws` client: they read every
// frame as fast as it comes and decode only the JSON (the header of a binary frame, PROTOCOL.md), never the
// Draco payload. One JSON object on stdout at the end.
//
//   node client.mjs stream --url ws://H:P/ws --clients N --warmup-s W --seconds S [--gateway-pid PID]
//     N sockets; after W s (the late-join burst is over) counts S s of traffic per socket and message type,
//     the latency of every forwarded scan and pose (receipt - source_ns, split at gateway_ns) and, with
//     --gateway-pid (same host), the gateway's CPU over the same window from /proc/PID/stat (utime +
//     stime); GET /api/clients before and after gives the gateway's own bytes_sent for the window.
//   node client.mjs latejoin --url ws://H:P/ws --repeats R [--timeout-s T]
//     R connects one after the other: time from before the connect to the `model` end of each rig with all
//     its tiles, and what else came meanwhile.
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import WebSocket from 'ws';

function parseArgs(argv) {
  const [mode, ...rest] = argv;
  const o = { mode, url: 'ws://127.0.0.1:8080/ws', clients: 3, warmupS: 5, seconds: 20, gatewayPid: 0,
              repeats: 3, timeoutS: 120 };
  for (let i = 0; i < rest.length; i += 2) {
    const key = rest[i].replace(/^--/, '').replace(/-([a-z])/g, (_, c) => c.toUpperCase());
    if (!(key in o)) throw new Error(`client.mjs: unknown option ${rest[i]}`);
    o[key] = typeof o[key] === 'number' ? Number(rest[i + 1]) : rest[i + 1];
  }
  if (mode !== 'stream' && mode !== 'latejoin') throw new Error('client.mjs: mode is stream or latejoin');
  return o;
}

// Host clock in ns since the epoch, to the microsecond (the gateway stamps with CLOCK_REALTIME).
const nowNs = () => (performance.timeOrigin + performance.now()) * 1e6;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// A frame's type and header: text frames are the JSON itself; binary ones are u32 LE length + JSON header.
function decodeFrame(data, isBinary) {
  if (!isBinary) return { header: JSON.parse(data.toString('utf8')), payloadBytes: 0 };
  const length = data.readUInt32LE(0);
  const header = JSON.parse(data.subarray(4, 4 + length).toString('utf8'));
  return { header, payloadBytes: data.length - 4 - length };
}

function cpuTicks(pid) {
  // Fields after the command name (which may hold spaces): utime and stime are the 14th and 15th fields.
  const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
  const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
  return Number(fields[11]) + Number(fields[12]);
}
const CLOCK_TICKS_PER_S = 100;  // sysconf(_SC_CLK_TCK) on Linux

async function apiClients(wsUrl) {
  const url = wsUrl.replace(/^ws/, 'http').replace(/\/ws.*$/, '/api/clients');
  const r = await fetch(url);
  return r.json();
}

function percentile(sorted, p) {  // ranked as tests/bench/dds/LatencyStats.hpp (and ddsperf) rank
  if (!sorted.length) return null;
  const n = sorted.length;
  return sorted[n - Math.ceil((n * (100 - p)) / 100)];
}
function stats(values) {
  const s = Float64Array.from(values).sort();
  return { count: s.length, p50_ms: percentile(s, 50), p90_ms: percentile(s, 90), p99_ms: percentile(s, 99),
           max_ms: s.length ? s[s.length - 1] : null };
}

async function stream(o) {
  const sockets = [];
  const counting = { on: false };
  const latency = { scan: { dds_to_gateway: [], gateway_to_client: [], total: [] },
                    pose: { dds_to_gateway: [], gateway_to_client: [], total: [] } };
  const scanSizes = { frames: 0, points: 0, payload_bytes: 0 };
  const pings = [];
  const tileLog = [];
  const windowStart = { ms: 0 };
  for (let i = 0; i < o.clients; ++i) {
    const c = { byType: {}, bytes: 0, frames: 0, ws: new WebSocket(o.url, { perMessageDeflate: false }) };
    c.ws.on('message', (data, isBinary) => {
      const received = nowNs();
      const { header, payloadBytes } = decodeFrame(data, isBinary);
      if (header.type === 'pong') {
        pings.push({ rtt_ms: (received - header.t) / 1e6, offset_ms: (header.gateway_ns - (header.t + received) / 2) / 1e6 });
        return;
      }
      if (!counting.on) return;
      const t = c.byType[header.type] ??= { frames: 0, bytes: 0 };
      t.frames += 1;
      t.bytes += data.length;
      c.bytes += data.length;
      c.frames += 1;
      const l = latency[header.type];
      if (l && header.source_ns) {
        l.dds_to_gateway.push((header.gateway_ns - header.source_ns) / 1e6);
        l.gateway_to_client.push((received - header.gateway_ns) / 1e6);
        l.total.push((received - header.source_ns) / 1e6);
      }
      if (header.type === 'tile' && i === 0) {
        // When each tile came and how long it had been in the gateway: a tile over the page's budget that is
        // old waited (a backlog), a fresh one went at once.
        tileLog.push({ t_s: (performance.now() - windowStart.ms) / 1000, bytes: data.length,
                       age_ms: (received - header.gateway_ns) / 1e6 });
      }
      if (header.type === 'scan' && i === 0) {
        scanSizes.frames += 1;
        scanSizes.points += header.point_count;
        scanSizes.payload_bytes += payloadBytes;
      }
    });
    c.opened = new Promise((resolve, reject) => { c.ws.on('open', resolve); c.ws.on('error', reject); });
    sockets.push(c);
  }
  await Promise.all(sockets.map((c) => c.opened));
  await sleep(o.warmupS * 1000);

  const before = await apiClients(o.url);
  const cpu0 = o.gatewayPid ? cpuTicks(o.gatewayPid) : 0;
  const t0 = performance.now();
  windowStart.ms = t0;
  counting.on = true;
  const pinger = setInterval(() => {
    for (const c of sockets) c.ws.send(JSON.stringify({ type: 'ping', t: nowNs() }));
  }, 1000);
  await sleep(o.seconds * 1000);
  counting.on = false;
  clearInterval(pinger);
  const windowS = (performance.now() - t0) / 1000;
  const cpu1 = o.gatewayPid ? cpuTicks(o.gatewayPid) : 0;
  const after = await apiClients(o.url);
  for (const c of sockets) c.ws.terminate();

  const gatewayBytes = after.reduce((sum, p) => {
    const b = before.find((q) => q.id === p.id);
    return sum + p.bytes_sent - (b ? b.bytes_sent : 0);
  }, 0);
  // The gateway's own counters of each page over the window (GET /api/clients): how the queue treated it.
  const counted = ['tiles_sent', 'tiles_replaced', 'tiles_paced', 'droppable_dropped', 'control_coalesced'];
  const gatewayCounters = after.map((p) => {
    const b = before.find((q) => q.id === p.id);
    return Object.fromEntries(counted.map((k) => [k, p[k] - (b ? b[k] : 0)]));
  });
  const offsets = pings.map((p) => p.offset_ms).sort((a, b) => a - b);
  return {
    mode: 'stream', clients: o.clients, window_s: windowS,
    gateway_cpu_percent: o.gatewayPid ? (100 * (cpu1 - cpu0)) / CLOCK_TICKS_PER_S / windowS : null,
    gateway_bytes_sent: gatewayBytes,
    gateway_counters: gatewayCounters,
    tiles_of_client_0: tileLog,
    per_client: sockets.map((c) => ({ bytes: c.bytes, frames: c.frames, by_type: c.byType })),
    scan_sizes: scanSizes,
    latency: Object.fromEntries(Object.entries(latency).map(([type, l]) => [type, {
      dds_to_gateway: stats(l.dds_to_gateway), gateway_to_client: stats(l.gateway_to_client), total: stats(l.total) }])),
    clock: { pings: pings.length, offset_p50_ms: percentile(offsets, 50),
             rtt_p50_ms: percentile(pings.map((p) => p.rtt_ms).sort((a, b) => a - b), 50) },
  };
}

// One late join: connect, then wait for the `model` end of every rig announced by a `model` begin.
function lateJoinOnce(o) {
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    const r = { open_ms: null, model_begin_ms: null, model_end_ms: null, tiles_announced: 0, tiles: 0,
                tile_bytes: 0, voxels: 0, scans_meanwhile: 0, frames: 0, bytes: 0 };
    const scanAges = [];  // receipt - gateway_ns of the scans that came during the model: the link's queue
    const pending = new Set();
    const ws = new WebSocket(o.url, { perMessageDeflate: false });
    const timer = setTimeout(() => { ws.terminate(); r.timed_out = true; resolve(r); }, o.timeoutS * 1000);
    ws.on('open', () => { r.open_ms = performance.now() - t0; });
    ws.on('error', (e) => { clearTimeout(timer); reject(e); });
    ws.on('message', (data, isBinary) => {
      const { header } = decodeFrame(data, isBinary);
      r.frames += 1;
      r.bytes += data.length;
      if (header.type === 'model' && header.phase === 'begin') {
        r.model_begin_ms ??= performance.now() - t0;
        r.tiles_announced += header.tiles;
        pending.add(header.device_id);
      } else if (header.type === 'tile' && pending.size) {
        r.tiles += 1;
        r.tile_bytes += data.length;
        r.voxels += header.voxel_count;
      } else if (header.type === 'scan' && pending.size) {
        r.scans_meanwhile += 1;
        scanAges.push((nowNs() - header.gateway_ns) / 1e6);
      } else if (header.type === 'model' && header.phase === 'end') {
        pending.delete(header.device_id);
        if (!pending.size) {
          r.model_end_ms = performance.now() - t0;
          r.scan_age_meanwhile = stats(scanAges);
          clearTimeout(timer);
          ws.terminate();
          resolve(r);
        }
      }
    });
  });
}

async function lateJoin(o) {
  const joins = [];
  for (let i = 0; i < o.repeats; ++i) {
    joins.push(await lateJoinOnce(o));
    await sleep(500);
  }
  return { mode: 'latejoin', joins };
}

const options = parseArgs(process.argv.slice(2));
const result = options.mode === 'stream' ? await stream(options) : await lateJoin(options);
process.stdout.write(`${JSON.stringify(result)}\n`);
process.exit(0);
