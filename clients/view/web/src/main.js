// Wires the page together: the socket's messages go to the scene, the panels and the preview; the operator's
// taps and buttons go to the tools and the gateway. Also publishes window.thermolioView, the read-only state
// the browser tests (tests/browser) wait on, so they never have to guess from pixels when the page is ready.
import * as api from './api.js';
import { Connection, socketUrl, PROTOCOL_VERSION } from './connection.js';
import { CloudDecoder } from './decoder.js';
import { downloadScreenshot, pointPlyLink } from './export.js';
import { drawLegend, Palette, percentileOfSorted } from './palette.js';
import { renderAnomalies, renderCommandReply, renderFleet, renderHealth, renderRigStatus } from './panels.js';
import { ThermalPreview } from './preview.js';
import { ThermalScene } from './scene.js';
import { Timeline } from './timeline.js';
import { MeasureTools } from './tools.js';

const $ = (id) => document.getElementById(id);
const AUTO_RANGE_INTERVAL_MS = 400;

const state = {
  connection: 'connecting',
  opens: 0,
  hello: null,
  session: null,
  rigs: [],
  currentRig: new URLSearchParams(location.search).get('rig'),
  perRig: new Map(),
  lastCommandReply: null,
  errors: [],
  framesRendered: 0,
  messages: {},
  userMovedCamera: false,
  anomalies: new Map(),
};

function rigState(deviceId) {
  let r = state.perRig.get(deviceId);
  if (!r) {
    r = {
      tilesReceived: 0, tilesDrawn: 0, tilesEmpty: 0, tilesFailed: 0, scans: 0, poses: 0, previews: 0,
      model: null, modelsCompleted: 0, generation: 0, lastPose: null, health: null,
    };
    state.perRig.set(deviceId, r);
  }
  return r;
}

function reportError(message) {
  state.errors.push(message);
  if (state.errors.length > 100) state.errors.shift();
  console.error(message);
}

const palette = new Palette();
const scene = new ThermalScene({ canvas: $('canvas'), labels: $('labels'), palette });
const tools = new MeasureTools({ scene, canvas: $('canvas'), resultElement: $('result') });
const decoder = new CloudDecoder();
const preview = new ThermalPreview({ canvas: $('preview'), info: $('preview-info'), palette });

// ---- which rig is shown ---------------------------------------------------------------------------

function isCurrent(deviceId) {
  if (!state.currentRig && deviceId) chooseRig(deviceId, false);
  return deviceId === state.currentRig;
}

// switchSocket: the fleet picker asks the gateway for that rig's stream only.
function chooseRig(deviceId, switchSocket) {
  if (deviceId === state.currentRig) return;
  state.currentRig = deviceId;
  tools.clear();
  scene.clear();
  scene.setBusy(false);
  state.userMovedCamera = false;
  for (const r of state.perRig.values()) Object.assign(r, { tilesReceived: 0, tilesDrawn: 0, tilesEmpty: 0, model: null });
  pointPlyLink($('download-ply'), deviceId);
  refreshPanels();
  if (switchSocket) connection.switchTo(socketUrl(location, deviceId));
}

// ---- model tiles ------------------------------------------------------------------------------------

// A `model` sequence is the rig's whole model (PROTOCOL.md): on its begin the page drops what it had of that
// rig — another session's tiles, or, after a seek back in a recording, tiles from later — and its anomalies.
function onModel(message) {
  const r = rigState(message.device_id);
  if (message.phase === 'begin') {
    // Times (performance.now(), ms) for the late-join figures: when the sequence began and ended, its last
    // tile came, the last was decoded into the scene, and the first frame drawn after that.
    r.model = { phase: 'receiving', begin: message.tiles, expected: null, keys: new Set(), outstanding: 0, completed: false,
      sessionId: message.session_id ?? null, times: { beginMs: performance.now(), lastTileMs: null, endMs: null, completeMs: null, drawnMs: null } };
    r.tilesDrawn = 0;
    r.tilesEmpty = 0;
    r.generation += 1;
    scene.retainTiles((tile) => tile.deviceId !== message.device_id);
    if (isCurrent(message.device_id)) scene.setBusy(true);
    for (const [key, a] of [...state.anomalies]) {
      if (a.device_id !== message.device_id) continue;
      state.anomalies.delete(key);
      scene.removeAnomaly(a.anomaly_id);
    }
    if (isCurrent(message.device_id)) refreshPanels();
  } else if (message.phase === 'end' && r.model) {
    r.model.phase = 'ended';
    r.model.expected = message.tiles;
    r.model.times.endMs = performance.now();
    maybeCompleteModel(message.device_id);
  }
}

function maybeCompleteModel(deviceId) {
  const r = rigState(deviceId);
  const m = r.model;
  if (!m || m.phase !== 'ended' || m.outstanding > 0 || m.completed) return;
  m.completed = true;
  m.times.completeMs = performance.now();
  if (isCurrent(deviceId)) scene.setBusy(false);
  r.modelsCompleted += 1;
  if (isCurrent(deviceId) && !state.userMovedCamera && m.expected > 0) scene.resetView();
}

async function onTile(header, payload) {
  const r = rigState(header.device_id);
  r.tilesReceived += 1;
  const generation = r.generation;
  const key = ThermalScene.tileKey(header);
  const m = r.model && r.model.phase === 'receiving' ? r.model : null;
  if (m) {
    m.keys.add(key);
    m.outstanding += 1;
    m.times.lastTileMs = performance.now();
  }
  try {
    if (!isCurrent(header.device_id)) return;
    const decoded = await decoder.decode(payload);
    if (decoded.count === 0) r.tilesEmpty += 1;
    // A begin since this tile arrived started another model: this tile belongs to the one dropped.
    if (generation !== r.generation) return;
    scene.setTile(header, decoded);
    r.tilesDrawn += 1;
    if (state.userMovedCamera === false && scene.tiles.size === 1) scene.resetView();
  } catch (e) {
    r.tilesFailed += 1;
    reportError(`tile ${header.device_id} [${header.key}] revision ${header.revision}: ${e.message}`);
  } finally {
    if (m) {
      m.outstanding -= 1;
      maybeCompleteModel(header.device_id);
    }
  }
}

// ---- scans: only the newest matters, one decode at a time ------------------------------------------

let scanBusy = false;
let scanWaiting = null;
async function onScan(header, payload) {
  rigState(header.device_id).scans += 1;
  if (!isCurrent(header.device_id)) return;
  if (scanBusy) {
    scanWaiting = { header, payload };
    return;
  }
  scanBusy = true;
  try {
    const decoded = await decoder.decode(payload);
    if (isCurrent(header.device_id)) scene.setScan(header, decoded);
  } catch (e) {
    reportError(`scan ${header.device_id} #${header.sequence}: ${e.message}`);
  } finally {
    scanBusy = false;
    const next = scanWaiting;
    scanWaiting = null;
    if (next) onScan(next.header, next.payload);
  }
}

// ---- everything else --------------------------------------------------------------------------------

function onRigs(rigs) {
  state.rigs = rigs;
  if (!state.currentRig && rigs.length > 0) {
    const alive = rigs.find((r) => r.alive) ?? rigs[0];
    if (rigs.length > 1) chooseRig(alive.device_id, true);
    else chooseRig(alive.device_id, false);
  }
  refreshPanels();
}

function currentRigObject() {
  const fromList = state.rigs.find((r) => r.device_id === state.currentRig);
  const health = state.currentRig ? state.perRig.get(state.currentRig)?.health : null;
  if (!fromList && !health) return null;
  // The newest health message wins over the once-a-second rig object for the fields it has.
  return { ...(fromList ?? { device_id: state.currentRig }), ...(health ?? {}) };
}

function refreshPanels() {
  const rig = currentRigObject();
  renderHealth($('health'), rig);
  renderRigStatus($('rig-status'), rig);
  renderFleet($('rig-picker'), state.rigs, state.currentRig);
  renderAnomalies($('anomalies'), [...state.anomalies.values()].filter((a) => a.device_id === state.currentRig),
    (a) => {
      scene.controls.target.set(...a.centroid_m);
      scene.changed();
    });
}

const timeline = new Timeline({
  element: $('timeline'), play: $('play'), scrub: $('scrub'), position: $('timeline-position'), rate: $('play-rate'),
  send: (m) => connection.send(m),
});

function showLink() {
  const link = $('link');
  const s = state.connection;
  link.textContent = s !== 'open' ? s : state.hello?.mode === 'recording' ? 'recording' : 'live';
  link.className = `link ${s}`;
}

function onMessage(message, payload) {
  state.messages[message.type] = (state.messages[message.type] ?? 0) + 1;
  switch (message.type) {
    case 'hello':
      state.hello = message;
      if (message.protocol !== PROTOCOL_VERSION) {
        reportError(`gateway speaks protocol ${message.protocol}, this page ${PROTOCOL_VERSION}: reload the page`);
      }
      if (message.rig && !state.currentRig) state.currentRig = message.rig;
      applyReadOnly(message.read_only);
      showLink();
      break;
    case 'rigs':
      onRigs(message.rigs ?? []);
      break;
    case 'model':
      onModel(message);
      break;
    case 'tile':
      onTile(message, payload);
      break;
    case 'scan':
      onScan(message, payload);
      break;
    case 'thermal_image':
      rigState(message.device_id).previews += 1;
      if (isCurrent(message.device_id)) preview.push(message, payload);
      break;
    case 'pose': {
      const r = rigState(message.device_id);
      r.poses += 1;
      r.lastPose = message;
      if (isCurrent(message.device_id)) scene.addPose(message);
      break;
    }
    case 'health':
      rigState(message.device_id).health = message;
      if (isCurrent(message.device_id)) refreshPanels();
      break;
    case 'calibration':
      rigState(message.device_id).calibration = message;
      if (isCurrent(message.device_id)) scene.setCalibration(message);
      break;
    case 'anomaly_removed':
      state.anomalies.delete(`${message.device_id}/${message.anomaly_id}`);
      if (isCurrent(message.device_id)) {
        scene.removeAnomaly(message.anomaly_id);
        refreshPanels();
      }
      break;
    case 'anomaly':
      state.anomalies.set(`${message.device_id}/${message.anomaly_id}`, message);
      if (isCurrent(message.device_id)) {
        scene.setAnomaly(message);
        refreshPanels();
      }
      break;
    case 'timeline':
      timeline.update(message);
      break;
    case 'pong':
      break;
    case 'error':
      reportError(`gateway refused what the page sent: ${message.message}`);
      break;
    default:
      // A newer gateway may say more; this page ignores what it does not know.
      break;
  }
}

const connection = new Connection({
  url: socketUrl(location, state.currentRig),
  onMessage,
  onState: (s) => {
    state.connection = s;
    if (s === 'open') state.opens += 1;
    showLink();
  },
  onError: (e) => reportError(e.message),
});

// ---- controls -----------------------------------------------------------------------------------------

function applyReadOnly(readOnly) {
  for (const b of document.querySelectorAll('#command-panel button')) b.disabled = Boolean(readOnly);
  if (readOnly) $('command-reply').textContent = 'read-only: this gateway was started without an operator token';
}

for (const button of document.querySelectorAll('#command-panel button[data-verb]')) {
  button.addEventListener('click', async () => {
    const verb = button.dataset.verb;
    const deviceId = state.currentRig;
    if (!deviceId) return;
    const args = verb === 'save' ? { name: $('save-name').value.trim() } : {};
    if (verb === 'save' && !args.name) {
      renderCommandReply($('command-reply'), { verb, ok: false, message: 'give the save a name' });
      return;
    }
    const token = $('token').value;
    sessionStorage.setItem('thermolio-token', token);
    $('command-reply').textContent = `${verb}: waiting for ${deviceId}…`;
    let reply;
    try {
      const answer = await api.sendCommand(deviceId, verb, args, token);
      reply = { verb, ok: answer.ok, message: answer.message, request_id: answer.request_id, payload: answer.payload, status: 200 };
    } catch (e) {
      reply = { verb, ok: false, message: e.message, request_id: e.body?.request_id ?? null, status: e.status ?? null };
    }
    state.lastCommandReply = reply;
    renderCommandReply($('command-reply'), reply);
  });
}
$('token').value = sessionStorage.getItem('thermolio-token') ?? '';

for (const button of document.querySelectorAll('#tools button[data-tool]')) {
  button.addEventListener('click', () => {
    tools.setMode(button.dataset.tool);
    for (const b of document.querySelectorAll('#tools button[data-tool]')) b.classList.toggle('on', b === button);
  });
}
tools.setMode('point');
for (const b of document.querySelectorAll('#tools button[data-tool]')) b.classList.toggle('on', b.dataset.tool === 'point');

$('follow').addEventListener('click', () => {
  scene.setFollowing(!scene.following);
  $('follow').classList.toggle('on', scene.following);
});
$('reset-view').addEventListener('click', () => {
  state.userMovedCamera = false;
  scene.resetView();
});
$('screenshot').addEventListener('click', () => downloadScreenshot(scene, state.currentRig).catch((e) => reportError(e.message)));
$('rig-picker').addEventListener('change', (e) => chooseRig(e.target.value, true));
$('toggle-side').addEventListener('click', () => {
  const narrow = window.matchMedia('(max-width: 800px)').matches;
  document.body.classList.toggle(narrow ? 'side-open' : 'side-closed');
  setTimeout(() => scene.resize(), 0);
});
$('canvas').addEventListener('pointerdown', () => (state.userMovedCamera = true));
$('canvas').addEventListener('wheel', () => (state.userMovedCamera = true), { passive: true });

// Palette controls
function syncPaletteInputs() {
  $('palette-name').value = palette.name;
  $('range-auto').checked = palette.auto;
  $('range-min').value = palette.min.toFixed(1);
  $('range-max').value = palette.max.toFixed(1);
  $('hide-outside').checked = palette.hideOutside;
  $('isotherm-mode').value = palette.isothermMode;
  $('isotherm-low').value = palette.isothermLow.toFixed(1);
  $('isotherm-high').value = palette.isothermHigh.toFixed(1);
  $('isotherm-high').hidden = palette.isothermMode !== 'between';
  $('isotherm-low').hidden = palette.isothermMode === 'off';
  drawLegend($('legend-bar'), palette, $('legend-min'), $('legend-max'));
}
palette.onChange(syncPaletteInputs);
$('palette-name').addEventListener('change', (e) => palette.set({ name: e.target.value }));
$('range-auto').addEventListener('change', (e) => palette.set({ auto: e.target.checked }));
for (const id of ['range-min', 'range-max']) {
  $(id).addEventListener('change', () => palette.set({ auto: false, min: Number($('range-min').value), max: Number($('range-max').value) }));
}
$('hide-outside').addEventListener('change', (e) => palette.set({ hideOutside: e.target.checked }));
$('isotherm-mode').addEventListener('change', (e) => palette.set({ isothermMode: e.target.value }));
for (const id of ['isotherm-low', 'isotherm-high']) {
  $(id).addEventListener('change', () => palette.set({ isothermLow: Number($('isotherm-low').value), isothermHigh: Number($('isotherm-high').value) }));
}
$('show-scan').addEventListener('change', (e) => scene.setLayerVisible('scan', e.target.checked));
$('show-trajectory').addEventListener('change', (e) => scene.setLayerVisible('trajectory', e.target.checked));
$('point-size').addEventListener('input', (e) => scene.setPointSizeFactor(Number(e.target.value)));
syncPaletteInputs();

// Auto range: 1st–99th percentile of the model points in view, recomputed after the view changed.
let viewChanged = true;
scene.onFrame = () => {
  state.framesRendered += 1;
  viewChanged = true;
  for (const r of state.perRig.values()) {
    const times = r.model?.completed ? r.model.times : null;
    if (times && times.drawnMs === null) times.drawnMs = performance.now();
  }
};
setInterval(() => {
  if (!palette.auto || !viewChanged || scene.tiles.size === 0) return;
  viewChanged = false;
  const values = scene.temperaturesInView().sort();
  if (values.length < 10) return;
  const min = percentileOfSorted(values, 1);
  const max = percentileOfSorted(values, 99);
  if (Math.abs(min - palette.min) > 0.05 || Math.abs(max - palette.max) > 0.05) palette.set({ min, max });
}, AUTO_RANGE_INTERVAL_MS);

// ---- start ---------------------------------------------------------------------------------------------

api.getSession()
  .then((session) => {
    state.session = session;
    applyReadOnly(session.read_only);
    // The session already says a recording's span: the timeline shows before its first message does.
    if (session.mode === 'recording' && session.recording && !timeline.state) {
      const { start_ns: start, end_ns: end } = session.recording;
      timeline.update({ start_ns: start, end_ns: end, position_ns: start, playing: false, rate: 1 });
    }
  })
  .catch((e) => reportError(`GET /api/session: ${e.message}`));
pointPlyLink($('download-ply'), state.currentRig);
refreshPanels();
connection.start();

// ---- for the tests: read-only state and two helpers ---------------------------------------------------

const copy = (v) => (v === null || v === undefined ? v : JSON.parse(JSON.stringify(v)));
function rigSummary(deviceId, r) {
  const m = r.model;
  return {
    device_id: deviceId,
    tilesReceived: r.tilesReceived,
    tilesDrawn: r.tilesDrawn,
    tilesEmpty: r.tilesEmpty,
    tilesFailed: r.tilesFailed,
    tilesInScene: [...scene.tiles.values()].filter((t) => t.deviceId === deviceId).length,
    voxelsInScene: [...scene.tiles.values()].filter((t) => t.deviceId === deviceId).reduce((n, t) => n + t.count, 0),
    model: m ? { phase: m.phase, begin: m.begin, expected: m.expected, received: m.keys.size, outstanding: m.outstanding,
      times: { ...m.times } } : null,
    modelComplete: Boolean(m && m.completed && m.keys.size >= (m.expected ?? Infinity)),
    modelsCompleted: r.modelsCompleted,
    scans: r.scans,
    poses: r.poses,
    previews: r.previews,
    lastPose: copy(r.lastPose),
  };
}

window.thermolioView = Object.freeze({
  get connection() { return state.connection; },
  get opens() { return state.opens; },
  get hello() { return copy(state.hello); },
  get session() { return copy(state.session); },
  get currentRig() { return state.currentRig; },
  get rigs() { return Object.fromEntries([...state.perRig].map(([id, r]) => [id, rigSummary(id, r)])); },
  get lastCommandReply() { return copy(state.lastCommandReply); },
  get anomalies() { return copy([...state.anomalies.values()]); },
  get palette() { return palette.snapshot(); },
  get tool() { return tools.mode; },
  get lastMeasurement() { return copy(tools.lastResult); },
  get errors() { return [...state.errors]; },
  get framesRendered() { return state.framesRendered; },
  get messages() { return { ...state.messages }; },
  get decodeQueue() { return decoder.queued; },
  pick: (clientX, clientY) => copy(tools.pick(clientX, clientY)),
  project: (x, y, z) => scene.project(x, y, z),
  get trajectory() { return scene.trajectorySummary(); },
});
