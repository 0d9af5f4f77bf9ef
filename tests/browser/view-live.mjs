#!/usr/bin/env node
// The web app against a live simulated rig, in Debian's chromium (issue 12 §4): thermolio-sim --live, the
// daemon on it and thermolio-view on loopback; a page loads the model and draws it in the iron palette
// where the scene is hot and where it is cold; a tap on a voxel reads its temperature (and std and
// observations) within 0.3 °C of that voxel in the gateway's model.ply (the daemon's own PLY, read here by an
// independent parser), and the line and box tools measure what model.ply has there; the camera's preview appears beside the view; a command from the page round-trips
// and its reply appears; a late-joining page
// gets every tile; a page whose socket drops (the gateway restarted) reconnects and has the model again.
//
// Environment (set by ctest): THERMOLIO_BIN (programs), THERMOLIO_SOURCE_DIR, THERMOLIO_BUILD_DIR (its
// share/thermolio/web is the app served; THERMOLIO_WEB_ROOT overrides).
import { join } from 'node:path';
import { assertNoProblems, drawnAfter, pixelAt, screenPixels, launchBrowser, openPage, waitForView } from './browser.mjs';
import { readPly, VoxelIndex } from './ply.mjs';
import { LoopbackRig } from './rig.mjs';

const env = (name) => {
  if (!process.env[name]) {
    console.error(`view-live: ${name} is not set (run through ctest, or set it by hand)`);
    process.exit(2);
  }
  return process.env[name];
};
const bin = env('THERMOLIO_BIN');
const source = env('THERMOLIO_SOURCE_DIR');
const webRoot = process.env.THERMOLIO_WEB_ROOT ?? join(env('THERMOLIO_BUILD_DIR'), 'share/thermolio/web');
const DEVICE = 'sim-rig';
const TOKEN = `browser-test-${process.pid}-${Date.now()}`;
const TEMPERATURE_TOLERANCE_C = 0.3;
const MIN_TILES = 20;

// The iron anchors of common/mapio/Colormap.cpp (what the PNG render and the LAS export use), written out
// again here so the page's palette is checked against the project's definition, not against itself.
const IRON = [
  [0.0, 0, 0, 0], [0.1, 30, 0, 90], [0.25, 120, 0, 150], [0.4, 190, 30, 120],
  [0.55, 230, 80, 40], [0.7, 250, 140, 0], [0.85, 255, 210, 40], [1.0, 255, 255, 255],
];
function iron(t) {
  const x = Math.min(1, Math.max(0, t));
  let i = 1;
  while (i + 1 < IRON.length && x > IRON[i][0]) i++;
  const [a, b] = [IRON[i - 1], IRON[i]];
  const f = (x - a[0]) / (b[0] - a[0]);
  return [1, 2, 3].map((k) => a[k] + f * (b[k] - a[k]));
}

const rig = new LoopbackRig({ name: 'view-live', bin, source, webRoot });
const log = (m) => rig.log(m);
const check = (ok, message) => {
  if (!ok) throw new Error(message);
};
let browser = null;
const pages = [];

async function gatewayRig() {
  const rigs = await (await rig.api('api/rigs')).json();
  return rigs.find((r) => r.device_id === DEVICE) ?? null;
}

async function main() {
  await rig.claimDomain();
  // Live tiles with every statistic, so a tap can show std and observations.
  await rig.startRig(['map.tile_statistics=true']);
  const url = await rig.startGateway({ token: TOKEN });
  const port = new URL(url).port;

  await rig.waitFor(`the gateway to hold a model of ${MIN_TILES}+ tiles`, async () => {
    rig.alive('sim');
    rig.alive('daemon');
    const r = await gatewayRig();
    return r && r.model && r.model.tiles >= MIN_TILES;
  }, 150000);

  browser = await launchBrowser();
  const page = await openPage(browser, url, { touch: true });
  pages.push(page);
  await waitForView(page, 'the first model sequence drawn', (v, id) => v.rigs[id]?.modelComplete, { arg: DEVICE, timeoutMs: 120000 });
  log(`page 1: model drawn (${JSON.stringify((await page.evaluate((id) => window.thermolioView.rigs[id], DEVICE)).model)})`);

  // The thermal camera's preview beside the view.
  await waitForView(page, 'a thermal preview drawn', (v, id) => v.rigs[id]?.previews > 0, { arg: DEVICE, timeoutMs: 30000 });
  const previewText = await rig.waitFor('the preview caption', async () => {
    const t = await page.textContent('#preview-info');
    return /°C in the image/.test(t) ? t : null;
  }, 10000);
  log(`preview: ${previewText}`);

  // The rig keeps walking until its live anomaly detection has published something: stopped earlier, the
  // frozen model may hold no defect yet (a CI run stopped at 29 tiles, with the west face only, and the page
  // rightly showed none). The checks on the anomalies come after the stop, on the frozen model.
  await waitForView(page, 'the daemon\'s first anomaly while the rig walks',
    (v, id) => v.anomalies.some((x) => x.device_id === id), { arg: DEVICE, timeoutMs: 120000 });

  // A command round trip from the page: stop the rig (which also freezes the model for the comparisons).
  await page.fill('#token', TOKEN);
  await page.click('#command-panel button[data-verb=stop]');
  const reply = await waitForView(page, 'the reply to stop', (v) => v.lastCommandReply, { timeoutMs: 30000 });
  check(reply.ok === true, `stop: expected ok, got ${JSON.stringify(reply)}`);
  const shown = await page.textContent('#command-reply');
  check(shown.includes(reply.message) && reply.message.length > 0, `stop: reply "${reply.message}" not shown (panel says "${shown}")`);
  log(`command stop → "${reply.message}", shown as "${shown}"`);

  // The model settles once the daemon has sent its last tiles.
  let last = null;
  let since = Date.now();
  const settled = await rig.waitFor('the gateway model to stop changing for 4 s', async () => {
    const r = await gatewayRig();
    const now = `${r.model.tiles}/${r.model.voxels}`;
    if (now !== last) {
      last = now;
      since = Date.now();
    }
    return Date.now() - since > 4000 ? r.model : null;
  }, 120000);
  log(`model settled: ${settled.tiles} tiles, ${settled.voxels} voxels`);
  await waitForView(page, 'page 1 to draw every voxel the gateway has',
    (v, [id, n]) => v.rigs[id]?.voxelsInScene === n && v.decodeQueue === 0, { arg: [DEVICE, settled.voxels], timeoutMs: 120000 });

  const ply = readPly(Buffer.from(await (await rig.api(`api/rigs/${DEVICE}/model.ply`)).arrayBuffer()));
  check(ply.count === settled.voxels, `model.ply has ${ply.count} voxels, /api/rigs says ${settled.voxels}`);
  for (const c of ['x', 'y', 'z', 'temperature', 'temperature_std', 'observations']) check(ply.columns[c], `model.ply has no "${c}"`);
  const voxelSizeM = ply.columns.voxel_size ? ply.columns.voxel_size[0] : 0.1;
  const index = new VoxelIndex(ply, voxelSizeM);

  // The daemon's live anomalies (thermolio/anomaly) reach the page as markers on the model: each one's
  // centroid lies on the model's surface (a voxel of model.ply within 6 cm), each has a label and a line in
  // the panel, and their kinds and dT are the daemon's words and numbers.
  await waitForView(page, 'the daemon\'s anomalies on the page',
    (v, id) => v.anomalies.some((x) => x.device_id === id), { arg: DEVICE, timeoutMs: 60000 });
  // One look at the state, the labels and the panel together (the daemon re-measures every few seconds).
  const markers = await page.evaluate((id) => ({
    anomalies: window.thermolioView.anomalies.filter((x) => x.device_id === id),
    labels: [...document.querySelectorAll('#labels .label')].map((e) => e.textContent),
    listed: document.querySelectorAll('#anomalies li:not(.muted)').length,
  }), DEVICE);
  const { anomalies } = markers;
  log(`${anomalies.length} anomalies on the page: ${anomalies.map((a) => `${a.kind} ${a.delta_temperature_c.toFixed(2)}`).join(', ')}`);
  for (const a of anomalies) {
    check(['moisture', 'crack', 'delamination', 'thermal_bridge', 'unknown'].includes(a.kind), `anomaly kind ${a.kind}`);
    check(Math.abs(a.delta_temperature_c) >= 0.25 && a.area_m2 > 0, `anomaly ${a.anomaly_id}: dT ${a.delta_temperature_c}, area ${a.area_m2}`);
    const near = index.nearest(a.centroid_m);
    check(near && near.distanceM < 0.06, `anomaly ${a.anomaly_id} at ${a.centroid_m} is ${near ? near.distanceM.toFixed(3) : 'far'} m from the model`);
  }
  check(markers.labels.length >= anomalies.length, `${markers.labels.length} marker labels for ${anomalies.length} anomalies`);
  check(markers.listed === anomalies.length, `${markers.listed} anomalies listed in the panel for ${anomalies.length}`);
  for (const a of anomalies) {
    const sign = a.delta_temperature_c >= 0 ? '+' : '';
    const text = `${a.kind} ${sign}${a.delta_temperature_c.toFixed(1)} °C`;
    check(markers.labels.includes(text), `no marker label "${text}" (labels: ${markers.labels.join('; ')})`);
  }

  // Fit the model, and let the auto range settle on it.
  await drawnAfter(page, () => page.click('#reset-view'));
  let lastRange = null;
  let rangeSince = Date.now();
  const palette = await rig.waitFor('the auto range to settle for 1.5 s', async () => {
    const p = await page.evaluate(() => window.thermolioView.palette);
    const range = `${p.min.toFixed(2)}/${p.max.toFixed(2)}`;
    if (range !== lastRange) {
      lastRange = range;
      rangeSince = Date.now();
    }
    return Date.now() - rangeSince > 1500 ? p : null;
  }, 30000);
  check(palette.name === 'iron' && palette.auto, `expected the default iron palette, auto range: ${JSON.stringify(palette)}`);
  log(`palette ${palette.name} ${palette.min.toFixed(2)} … ${palette.max.toFixed(2)} °C`);

  // Colours: at a grid of canvas pixels, what is drawn there is the iron colour of the voxel a tap there reads
  // (the latest scan, drawn over the model in its own colours, hidden for this).
  await drawnAfter(page, () => page.uncheck('#show-scan'));
  await page.addStyleTag({ content: '#legend, #tools, #result, #labels { visibility: hidden !important; }' });
  const pixels = await screenPixels(page);
  const box = pixels.box;
  const samples = await page.evaluate(({ box, n }) => {
    const out = [];
    for (let i = 1; i < n; i++) {
      for (let j = 1; j < n; j++) {
        // Pixel centres: the pixel read back below is exactly the one the pick was asked about.
        const x = Math.floor(box.x + (box.width * i) / n) + 0.5;
        const y = Math.floor(box.y + (box.height * j) / n) + 0.5;
        const hit = window.thermolioView.pick(x, y);
        if (hit && hit.covering) out.push({ x, y, t: hit.temperature_c });
      }
    }
    return out;
  }, { box, n: 60 });
  const classes = { cold: { matched: 0, total: 0 }, warm: { matched: 0, total: 0 }, hot: { matched: 0, total: 0 } };
  const misses = [];
  for (const s of samples) {
    const f = (s.t - palette.min) / (palette.max - palette.min);
    const expected = iron(f);
    const actual = pixelAt(pixels, s.x, s.y);
    // Neighbouring voxels overlap by half a voxel: the pixel may be a neighbour's, of a nearby temperature.
    const ok = expected.every((e, c) => Math.abs(e - actual[c]) <= 40);
    const cls = f < 0.3 ? classes.cold : f > 0.7 ? classes.hot : classes.warm;
    cls.total += 1;
    if (ok) cls.matched += 1;
    else if (misses.length < 8) misses.push(`${s.t.toFixed(2)} °C at ${s.x},${s.y}: drawn ${actual}, iron ${expected.map(Math.round)}`);
  }
  if (misses.length) log(`colour misses: ${misses.join('; ')}`);
  log(`colours: ${JSON.stringify(classes)} of ${samples.length} samples on model points`);
  for (const name of ['cold', 'hot']) {
    const c = classes[name];
    check(c.total >= 5, `only ${c.total} ${name} samples in view (palette ${palette.min.toFixed(1)}…${palette.max.toFixed(1)} °C)`);
    check(c.matched >= 0.8 * c.total, `${name} points: ${c.matched} of ${c.total} pixels in the iron colour of their voxel`);
  }
  await page.addStyleTag({ content: '#legend, #tools, #result, #labels { visibility: visible !important; }' });

  // Taps on known voxels of model.ply, hot ones and cold ones, among those in front (what a pick at their
  // screen position finds is the voxel itself). Each tap must read the voxel under the finger as model.ply has it.
  const order = [...Array(ply.count).keys()].sort((a, b) => ply.columns.temperature[a] - ply.columns.temperature[b]);
  const tail = Math.min(5000, Math.floor(ply.count / 4));
  const pools = { cold: order.slice(0, tail), hot: order.slice(-tail).reverse() };
  const inside = (s) => s.visible && s.x > box.x + 20 && s.x < box.x + box.width - 20 && s.y > box.y + 80 && s.y < box.y + box.height - 80;
  const tappedPerPool = { cold: 0, hot: 0 };
  const tapped = [];  // {s: screen point, j: model.ply index} of every voxel a tap read
  for (const [pool, indices] of Object.entries(pools)) {
    for (let n = 0; n < indices.length && tappedPerPool[pool] < 3; n += 7) {
      const i = indices[n];
      const p = [ply.columns.x[i], ply.columns.y[i], ply.columns.z[i]];
      const probe = await page.evaluate((p) => {
        const s = window.thermolioView.project(...p);
        return { s, hit: s.visible ? window.thermolioView.pick(s.x, s.y) : null };
      }, p);
      if (!inside(probe.s) || !probe.hit?.covering) continue;
      if (Math.hypot(...probe.hit.position_m.map((v, k) => v - p[k])) > voxelSizeM / 2) continue;  // hidden behind another
      const { s } = probe;
      const before = await page.evaluate(() => window.thermolioView.framesRendered);
      await page.touchscreen.tap(s.x, s.y);
      await waitForView(page, 'the tap to be measured', (v, b) => v.lastMeasurement && v.framesRendered > b, { arg: before, timeoutMs: 20000 });
      const m = await page.evaluate(() => window.thermolioView.lastMeasurement);
      check(m.kind === 'point', `tap at ${s.x.toFixed(0)},${s.y.toFixed(0)} on voxel ${p.map((v) => v.toFixed(3))}: got ${JSON.stringify(m).slice(0, 200)}`);
      const under = index.nearest(m.position_m);
      check(under && under.distanceM < voxelSizeM / 2, `the tapped point ${m.position_m} is no voxel of model.ply (nearest ${under?.distanceM} m)`);
      const j = under.index;
      const dT = Math.abs(m.temperature_c - ply.columns.temperature[j]);
      check(dT <= TEMPERATURE_TOLERANCE_C, `tap: ${m.temperature_c.toFixed(3)} °C, model.ply's voxel ${ply.columns.temperature[j].toFixed(3)} °C`);
      check(m.observations === ply.columns.observations[j], `tap: ${m.observations} observations, model.ply ${ply.columns.observations[j]}`);
      check(Math.abs(m.temperature_std_c - ply.columns.temperature_std[j]) <= 0.05, `tap: std ${m.temperature_std_c}, model.ply ${ply.columns.temperature_std[j]}`);
      const shownText = await page.textContent('#result');
      check(shownText.includes(m.temperature_c.toFixed(2)), `the result card does not show ${m.temperature_c.toFixed(2)} °C: "${shownText}"`);
      log(`tap on a ${pool} voxel (${ply.columns.temperature[i].toFixed(2)} °C) → ${m.temperature_c.toFixed(2)} °C ` +
        `±${m.temperature_std_c.toFixed(2)}, ${m.observations} obs; model.ply ${ply.columns.temperature[j].toFixed(2)} °C, ` +
        `${ply.columns.observations[j]} obs, ${(under.distanceM * 1000).toFixed(1)} mm away`);
      tappedPerPool[pool] += 1;
      tapped.push({ s, j });
    }
  }
  check(tappedPerPool.cold >= 1 && tappedPerPool.hot >= 1, `taps on visible voxels: ${JSON.stringify(tappedPerPool)}; need a hot and a cold one`);

  // The line and box tools on two of those voxels (the coldest and the hottest tapped), against model.ply.
  const [first, second] = [tapped[0], tapped[tapped.length - 1]];
  const plyPoint = (j) => [ply.columns.x[j], ply.columns.y[j], ply.columns.z[j]];
  const twoTaps = async (tool) => {
    await page.click(`#tools button[data-tool="${tool}"]`);
    for (const { s } of [first, second]) {
      const before = await page.evaluate(() => window.thermolioView.framesRendered);
      await page.touchscreen.tap(s.x, s.y);
      await waitForView(page, `the ${tool} tap to be measured`, (v, b) => v.lastMeasurement && v.framesRendered > b, { arg: before, timeoutMs: 20000 });
    }
    return page.evaluate(() => window.thermolioView.lastMeasurement);
  };
  const line = await twoTaps('line');
  check(line.kind === 'line', `line tool: got ${JSON.stringify(line).slice(0, 200)}`);
  const trueDistanceM = Math.hypot(...plyPoint(first.j).map((v, k) => v - plyPoint(second.j)[k]));
  check(Math.abs(line.distance_m - trueDistanceM) <= 0.001, `line: ${line.distance_m.toFixed(4)} m, model.ply's voxels ${trueDistanceM.toFixed(4)} m apart`);
  const trueDeltaC = ply.columns.temperature[second.j] - ply.columns.temperature[first.j];
  check(Math.abs(line.delta_temperature_c - trueDeltaC) <= 0.01, `line: ΔT ${line.delta_temperature_c.toFixed(3)} °C, model.ply ${trueDeltaC.toFixed(3)} °C`);
  const ends = [line.profile[0].temperature_c, line.profile[line.profile.length - 1].temperature_c];
  check(Math.abs(ends[0] - ply.columns.temperature[first.j]) <= 0.01 && Math.abs(ends[1] - ply.columns.temperature[second.j]) <= 0.01,
    `line: profile ends ${ends} °C, model.ply's voxels ${ply.columns.temperature[first.j]}, ${ply.columns.temperature[second.j]}`);
  log(`line: ${line.distance_m.toFixed(3)} m (model.ply ${trueDistanceM.toFixed(3)}), ΔT ${line.delta_temperature_c.toFixed(2)} °C, ` +
    `${line.profile.length}-sample profile`);

  const boxResult = await twoTaps('box');
  check(boxResult.kind === 'box', `box tool: got ${JSON.stringify(boxResult).slice(0, 200)}`);
  // The same box over model.ply: voxel count, mean, and where the minimum and the maximum are.
  const [lo, hi] = [boxResult.min_m, boxResult.max_m];
  let count = 0, sum = 0, jMin = -1, jMax = -1;
  for (let j = 0; j < ply.count; j++) {
    const p = plyPoint(j);
    if (p.some((v, k) => v < lo[k] || v > hi[k])) continue;
    const t = ply.columns.temperature[j];
    count += 1;
    sum += t;
    if (jMin < 0 || t < ply.columns.temperature[jMin]) jMin = j;
    if (jMax < 0 || t > ply.columns.temperature[jMax]) jMax = j;
  }
  check(count > 0 && Math.abs(boxResult.voxels - count) <= Math.max(2, 0.001 * count), `box: ${boxResult.voxels} voxels, model.ply ${count} in the same box`);
  check(Math.abs(boxResult.mean_c - sum / count) <= 0.01, `box: mean ${boxResult.mean_c.toFixed(3)} °C, model.ply ${(sum / count).toFixed(3)} °C`);
  for (const [name, reading, j] of [['minimum', boxResult.minimum, jMin], ['maximum', boxResult.maximum, jMax]]) {
    check(Math.abs(reading.temperature_c - ply.columns.temperature[j]) <= 0.01, `box: ${name} ${reading.temperature_c} °C, model.ply ${ply.columns.temperature[j]} °C`);
  }
  log(`box: ${boxResult.voxels} voxels (model.ply ${count}), mean ${boxResult.mean_c.toFixed(2)} °C, ` +
    `min ${boxResult.minimum.temperature_c.toFixed(2)}, max ${boxResult.maximum.temperature_c.toFixed(2)} °C`);
  await page.click('#tools button[data-tool="point"]');

  // A late-joining page gets every tile.
  const late = await openPage(browser, url);
  pages.push(late);
  await waitForView(late, 'the late page to draw every voxel',
    (v, [id, n]) => v.rigs[id]?.modelComplete && v.rigs[id].voxelsInScene === n, { arg: [DEVICE, settled.voxels], timeoutMs: 120000 });
  const lateState = await late.evaluate((id) => window.thermolioView.rigs[id], DEVICE);
  check(lateState.model.expected === settled.tiles, `late page: model of ${lateState.model.expected} tiles, gateway ${settled.tiles}`);
  log(`late page: ${lateState.tilesReceived} tiles received, ${lateState.voxelsInScene} voxels drawn`);
  await late.close();

  // The trajectory is coloured by the LIO status of each pose (orange where degenerate): the colours the
  // line's buffer holds are those of the statuses the page received.
  const traj = await page.evaluate(() => window.thermolioView.trajectory);
  check(traj.poses > 0, 'no trajectory drawn');
  const { tracking, degenerate, other } = traj.byStatus;
  check(tracking + degenerate + other === traj.poses, `statuses ${JSON.stringify(traj.byStatus)} for ${traj.poses} poses`);
  for (const k of ['tracking', 'degenerate', 'other']) {
    check((traj.drawnColours[k] ?? 0) === traj.byStatus[k],
      `${k}: ${traj.drawnColours[k] ?? 0} vertices in its colour, ${traj.byStatus[k]} poses (${JSON.stringify(traj.drawnColours)})`);
  }
  check(!traj.drawnColours.unknown, `vertices in no status colour: ${traj.drawnColours.unknown}`);
  log(`trajectory: ${traj.poses} poses drawn, ${tracking} tracking, ${degenerate} degenerate (orange), ${other} other`);

  // The socket drops (gateway restarted on the same port): the page reconnects and has the model again.
  await rig.stop('view');
  await waitForView(page, 'page 1 to see its socket closed', (v) => v.connection !== 'open', { timeoutMs: 20000 });
  await rig.startGateway({ name: 'view-restarted', port, token: TOKEN });
  await waitForView(page, 'page 1 to reconnect and have the model again',
    (v, id) => v.opens >= 2 && v.connection === 'open' && v.rigs[id]?.modelsCompleted >= 2 && v.rigs[id]?.modelComplete,
    { arg: DEVICE, timeoutMs: 90000 });
  const again = await page.evaluate((id) => window.thermolioView.rigs[id], DEVICE);
  check(again.voxelsInScene === settled.voxels, `after reconnecting: ${again.voxelsInScene} voxels drawn, expected ${settled.voxels}`);
  log(`reconnected (${await page.evaluate(() => window.thermolioView.opens)} opens), ${again.voxelsInScene} voxels drawn`);

  // Chromium reports the refused reconnection attempts while the gateway was down; nothing else may appear.
  assertNoProblems(page, [/WebSocket connection to .* failed/]);
  const errors = await page.evaluate(() => window.thermolioView.errors);
  check(errors.length === 0, `the page's own error list: ${errors.join('; ')}`);
}

try {
  await main();
  log('PASS');
} catch (e) {
  rig.failed = true;
  console.error(`FAIL [view-live]: ${e.message}`);
  for (const name of rig.processes.keys()) {
    if (name === 'domain-lock') continue;
    console.error(`--- ${name} log (tail)\n${rig.logOf(name).slice(-2000)}`);
  }
  for (const [i, page] of pages.entries()) {
    if (page.isClosed()) continue;
    await page.screenshot({ path: join(rig.work, `page-${i + 1}.png`) }).catch(() => {});
    if (page.problems.length) console.error(`--- page ${i + 1} problems\n  ${page.problems.join('\n  ')}`);
  }
  process.exitCode = 1;
} finally {
  await browser?.close();
  await rig.stopAll();
}
