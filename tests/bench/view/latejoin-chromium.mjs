#!/usr/bin/env node
// Late join drawn in headless Chromium (issue 12 §5): how long a page that opens the viewer takes to receive
// AND draw a whole model, with the web app as users get it. The model is a recording's final one (the demo's
// out/thermolio-*.mcap holds ~1.5 M voxels): thermolio-view --recording serves it, a stock `ws` socket seeks to
// the end, then Chromium opens the page R times; each time is from page.goto to every announced tile decoded
// and in the scene (window.thermolioView: modelComplete, decodeQueue 0, voxelsInScene = the gateway's count).
//   node tests/bench/view/latejoin-chromium.mjs RECORDING.mcap [--repeats 3] [--bin build/bin] [--web build/share/thermolio/web]
import { spawn } from 'node:child_process';
import { join, resolve } from 'node:path';
import WebSocket from 'ws';
import { launchBrowser, openPage, waitForView } from '../../browser/browser.mjs';

const args = process.argv.slice(2);
const recording = args[0];
const option = (name, fallback) => (args.includes(name) ? args[args.indexOf(name) + 1] : fallback);
if (!recording) {
  console.error('usage: latejoin-chromium.mjs RECORDING.mcap [--repeats R] [--bin DIR] [--web DIR]');
  process.exit(2);
}
const top = resolve(new URL('../../..', import.meta.url).pathname);
const bin = option('--bin', join(top, 'build/bin'));
const web = option('--web', join(top, 'build/share/thermolio/web'));
const repeats = Number(option('--repeats', 3));

const view = spawn(join(bin, 'thermolio-view'), ['--recording', recording, '--paused', '--bind', '127.0.0.1', '--port', '0',
  '--web-root', web], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((res, rej) => {
  let text = '';
  view.stdout.on('data', (d) => {
    text += d;
    const m = text.match(/open (http:\/\/127\.0\.0\.1:\d+\/)/);
    if (m) res(m[1]);
  });
  view.once('exit', (code) => rej(new Error(`thermolio-view exited (${code})`)));
});
let browser = null;
try {
  // Seek to the end of the file: the gateway rebuilds the final model.
  const ws = new WebSocket(`${url.replace('http', 'ws')}ws`);
  const model = await new Promise((res, rej) => {
    let seeked = false;
    ws.on('message', (data, binary) => {
      if (binary) return;
      const m = JSON.parse(data.toString());
      if (m.type === 'hello') {
        ws.send(JSON.stringify({ type: 'seek', position_ns: m.timeline.end_ns }));
        seeked = true;
      }
      if (seeked && m.type === 'model' && m.phase === 'end' && m.tiles > 0) res(m);
    });
    ws.once('error', rej);
    setTimeout(() => rej(new Error('no model after the seek in 120 s')), 120000);
  });
  ws.close();
  const rigs = await (await fetch(`${url}api/rigs`)).json();
  const rig = rigs.find((r) => r.device_id === model.device_id);
  console.log(`model: ${rig.device_id}, ${rig.model.tiles} tiles, ${rig.model.voxels} voxels`);
  browser = await launchBrowser();
  for (let i = 0; i < repeats; i++) {
    const t0 = performance.now();
    const page = await openPage(browser, url);
    const loaded = performance.now();
    await waitForView(page, 'the whole model drawn', (v, [id, n]) => v.rigs[id]?.modelComplete && v.decodeQueue === 0 &&
      v.rigs[id].voxelsInScene === n, { arg: [rig.device_id, rig.model.voxels], timeoutMs: 300000 });
    const received = performance.now();
    await waitForView(page, 'a frame drawn', (v) => v.framesRendered > 0, { timeoutMs: 60000 });
    const drawn = performance.now();
    console.log(`join ${i}: page loaded ${((loaded - t0) / 1000).toFixed(2)} s, every tile decoded ` +
      `${((received - t0) / 1000).toFixed(2)} s, drawn ${((drawn - t0) / 1000).toFixed(2)} s (target <= 3 s on loopback)`);
    await page.context().close();
  }
} finally {
  await browser?.close();
  view.kill('SIGINT');
}
