#!/usr/bin/env node
// Late join drawn in headless Chromium (issue 12 §5): how long a page that opens the viewer takes to receive
// AND draw a whole model, with the web app as users get it. Two sources of the model:
//   RECORDING.mcap   a recording's final one (the demo's out/thermolio-*.mcap): thermolio-view --recording
//                    serves it and a stock `ws` socket seeks to the end;
//   --url URL        a gateway already running (run.sh part 3: bench_view_publisher's 1.5 M-voxel model), the
//                    rig with the largest model.
// Chromium then opens the page R times; each time is from page.goto to every announced tile decoded and in the
// scene (window.thermolioView: modelComplete, decodeQueue 0, voxelsInScene = the gateway's count) and the first
// frame drawn after that, on the page's own clock (from its navigation), which also splits it: the model's
// begin, its last tile's arrival, its end.
//   node tests/bench/view/latejoin-chromium.mjs (RECORDING.mcap | --url URL) [--repeats 3] [--json]
//        [--bin build/bin] [--web build/share/thermolio/web]
import { spawn } from 'node:child_process';
import { join, resolve } from 'node:path';
import WebSocket from 'ws';
import { launchBrowser, openPage, waitForView } from '../../browser/browser.mjs';

const args = process.argv.slice(2);
const option = (name, fallback) => (args.includes(name) ? args[args.indexOf(name) + 1] : fallback);
const givenUrl = option('--url', null);
const recording = givenUrl ? null : args[0];
if (!recording && !givenUrl) {
  console.error('usage: latejoin-chromium.mjs (RECORDING.mcap | --url URL) [--repeats R] [--json] [--bin DIR] [--web DIR]');
  process.exit(2);
}
const top = resolve(new URL('../../..', import.meta.url).pathname);
const bin = option('--bin', join(top, 'build/bin'));
const web = option('--web', join(top, 'build/share/thermolio/web'));
const repeats = Number(option('--repeats', 3));
const asJson = args.includes('--json');
const log = (line) => (asJson ? console.error(line) : console.log(line));

// A recording's final model: the gateway's URL once it holds it.
async function serveRecording() {
  const view = spawn(join(bin, 'thermolio-view'), ['--recording', recording, '--paused', '--bind', '127.0.0.1',
    '--port', '0', '--web-root', web], { stdio: ['ignore', 'pipe', 'inherit'] });
  const url = await new Promise((res, rej) => {
    let text = '';
    view.stdout.on('data', (d) => {
      text += d;
      const m = text.match(/open (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) res(m[1]);
    });
    view.once('exit', (code) => rej(new Error(`thermolio-view exited (${code})`)));
  });
  // Seek to the end of the file: the gateway rebuilds the final model.
  const ws = new WebSocket(`${url.replace('http', 'ws')}ws`);
  await new Promise((res, rej) => {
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
  return { url, view };
}

let view = null;
let browser = null;
try {
  let url = givenUrl;
  if (!url) ({ url, view } = await serveRecording());
  if (!url.endsWith('/')) url += '/';
  const rigs = await (await fetch(`${url}api/rigs`)).json();
  const rig = rigs.filter((r) => r.model).sort((a, b) => b.model.voxels - a.model.voxels)[0];
  if (!rig) throw new Error(`${url}api/rigs: no rig has a model`);
  log(`model: ${rig.device_id}, ${rig.model.tiles} tiles, ${rig.model.voxels} voxels`);
  browser = await launchBrowser();
  const joins = [];
  for (let i = 0; i < repeats; i++) {
    const t0 = performance.now();
    const page = await openPage(browser, `${url}?rig=${encodeURIComponent(rig.device_id)}`);
    const loaded = performance.now();
    const complete = await waitForView(page, 'the whole model drawn', (v, [id, n]) => v.rigs[id]?.modelComplete &&
      v.decodeQueue === 0 && v.rigs[id].voxelsInScene === n && v.rigs[id].model.times.drawnMs !== null &&
      v.rigs[id].model, { arg: [rig.device_id, rig.model.voxels], timeoutMs: 300000 });
    // The page's clock (performance.now()) starts at its navigation, a moment after t0.
    const times = complete.times;
    const s = (ms) => Number((ms / 1000).toFixed(3));
    const join = {
      page_loaded_s: s(loaded - t0), page_model_begin_s: s(times.beginMs), page_last_tile_s: s(times.lastTileMs),
      page_model_end_s: s(times.endMs), page_decoded_s: s(times.completeMs), page_drawn_s: s(times.drawnMs),
    };
    joins.push(join);
    log(`join ${i}: from navigation: model begins ${join.page_model_begin_s} s, last tile in ${join.page_last_tile_s} s, ` +
      `all decoded ${join.page_decoded_s} s, drawn ${join.page_drawn_s} s (target <= 3 s on loopback); ` +
      `page.goto returned after ${join.page_loaded_s} s`);
    await page.context().close();
  }
  if (asJson) console.log(JSON.stringify({ device_id: rig.device_id, tiles: rig.model.tiles, voxels: rig.model.voxels, joins }));
} finally {
  await browser?.close();
  view?.kill('SIGINT');
}
