#!/usr/bin/env node
// Latency from the daemon's publish to the browser's receipt (issue 12 §5), in headless Chromium: a page of the
// gateway's origin opens the viewer's WebSocket (PROTOCOL.md) and, for every scan and pose, takes its receipt
// time on the page's clock (performance.timeOrigin + performance.now(), ms since 1970) against the header's
// source_ns (the DDS source timestamp: bench_view_publisher stamps it at the write) and gateway_ns (when the
// gateway took the sample). Pings once a second measure the page clock's offset from the gateway's (same host:
// it should be well under a millisecond; Chromium rounds performance.now() to 0.1 ms).
//   node tests/bench/view/latency-chromium.mjs --url http://127.0.0.1:PORT/ [--seconds 10] [--json]
// run.sh part 1 runs it while the stand-in rig streams.
import { launchBrowser } from '../../browser/browser.mjs';

const args = process.argv.slice(2);
const option = (name, fallback) => (args.includes(name) ? args[args.indexOf(name) + 1] : fallback);
const url = option('--url', null);
const seconds = Number(option('--seconds', 10));
if (!url) {
  console.error('usage: latency-chromium.mjs --url http://HOST:PORT/ [--seconds S] [--json]');
  process.exit(2);
}

function percentile(sorted, p) {  // nearest rank, as client.mjs
  if (!sorted.length) return null;
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil((p / 100) * sorted.length) - 1))];
}
const stats = (values) => {
  const s = Float64Array.from(values).sort();
  return { count: s.length, p50_ms: percentile(s, 50), p99_ms: percentile(s, 99), max_ms: s.length ? s[s.length - 1] : null };
};

const browser = await launchBrowser();
try {
  const page = await (await browser.newContext()).newPage();
  await page.goto(url);
  const raw = await page.evaluate(({ wsUrl, seconds }) => new Promise((resolve, reject) => {
    const nowMs = () => performance.timeOrigin + performance.now();
    const out = { scan: [], pose: [], pings: [] };
    const socket = new WebSocket(wsUrl);
    socket.binaryType = 'arraybuffer';
    let counting = false;
    socket.onerror = () => reject(new Error(`WebSocket ${wsUrl} failed`));
    socket.onmessage = (event) => {
      const received = nowMs();
      let header;
      if (typeof event.data === 'string') {
        header = JSON.parse(event.data);
      } else {
        const length = new DataView(event.data).getUint32(0, true);
        header = JSON.parse(new TextDecoder().decode(new Uint8Array(event.data, 4, length)));
      }
      if (header.type === 'pong') {
        out.pings.push({ sent: header.t, gateway_ns: header.gateway_ns, received });
        return;
      }
      if (!counting || !out[header.type] || !header.source_ns) return;
      out[header.type].push({ received, source_ns: header.source_ns, gateway_ns: header.gateway_ns });
    };
    socket.onopen = () => {
      // A second to settle (the late-join burst), then the window.
      setTimeout(() => { counting = true; }, 1000);
      const pinger = setInterval(() => socket.send(JSON.stringify({ type: 'ping', t: nowMs() })), 1000);
      setTimeout(() => {
        clearInterval(pinger);
        socket.close();
        resolve(out);
      }, (seconds + 1) * 1000);
    };
  }), { wsUrl: `${url.replace(/^http/, 'ws').replace(/\/?$/, '/')}ws`, seconds });

  // Page clock - gateway clock, from each ping's midpoint (ms).
  const offsets = raw.pings.map((p) => (p.sent + p.received) / 2 - p.gateway_ns / 1e6).sort((a, b) => a - b);
  const result = { seconds, clock_offset_p50_ms: percentile(offsets, 50), pings: offsets.length };
  for (const type of ['scan', 'pose']) {
    const m = raw[type];
    result[type] = {
      publish_to_browser: stats(m.map((x) => x.received - x.source_ns / 1e6)),
      gateway_to_browser: stats(m.map((x) => x.received - x.gateway_ns / 1e6)),
    };
  }
  if (args.includes('--json')) {
    console.log(JSON.stringify(result));
  } else {
    for (const type of ['scan', 'pose']) {
      const r = result[type];
      console.log(`${type}: publish -> browser p50 ${r.publish_to_browser.p50_ms?.toFixed(2)} p99 ` +
        `${r.publish_to_browser.p99_ms?.toFixed(2)} ms (${r.publish_to_browser.count}); gateway -> browser p50 ` +
        `${r.gateway_to_browser.p50_ms?.toFixed(2)} p99 ${r.gateway_to_browser.p99_ms?.toFixed(2)} ms`);
    }
    console.log(`page clock - gateway clock p50 ${result.clock_offset_p50_ms?.toFixed(3)} ms over ${result.pings} pings`);
  }
} finally {
  await browser.close();
}
