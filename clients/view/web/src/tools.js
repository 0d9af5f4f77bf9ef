// Measurement on the model, as a thermographer asks: what is the temperature here (and how sure: std and
// observations), how far and how much warmer from here to there (with the profile between), and what are
// the extremes in this region and where. Every reading comes from the voxels as decoded, not from pixels.
import * as THREE from 'three';

const PROFILE_SAMPLES = 64;
const TAP_MAX_MOVE_PX = 8;
const TAP_MAX_MS = 500;

function round(value, digits) {
  const f = 10 ** digits;
  return Math.round(value * f) / f;
}

// The reading of one voxel: what a tap shows.
export function voxelReading(tile, index, extra = {}) {
  const a = tile.attributes;
  const value = (name) => (a[name] ? a[name][index] : null);
  return {
    device_id: tile.deviceId,
    tile: tile.key.slice(tile.key.indexOf('/') + 1).split(',').map(Number),
    position_m: [tile.position[3 * index], tile.position[3 * index + 1], tile.position[3 * index + 2]],
    temperature_c: value('temperature_c'),
    temperature_std_c: value('temperature_std_c'),
    temperature_min_c: value('temperature_min_c'),
    temperature_max_c: value('temperature_max_c'),
    // A count, sent as a float quantised to better than ±0.5 (common/codec/EncodeOptions.hpp): rounding
    // gives it back exactly.
    observations: a.observations ? Math.round(a.observations[index]) : null,
    voxel_size_m: value('voxel_size_m') ?? tile.voxelSizeM,
    ...extra,
  };
}

function marker(position, colour) {
  const mesh = new THREE.Mesh(new THREE.SphereGeometry(1, 12, 8),
    new THREE.MeshBasicMaterial({ color: colour, depthTest: false }));
  mesh.position.set(...position);
  mesh.renderOrder = 2;
  return mesh;
}

export class MeasureTools {
  constructor({ scene, canvas, resultElement }) {
    this.scene = scene;
    this.canvas = canvas;
    this.resultElement = resultElement;
    this.mode = 'point';
    this.pending = [];  // first tap of a line or box
    this.lastResult = null;
    this.listenForTaps();
  }

  setMode(mode) {
    if (!['orbit', 'point', 'line', 'box'].includes(mode)) throw new Error(`unknown tool "${mode}"`);
    this.mode = mode;
    this.clear();
  }

  clear() {
    this.pending = [];
    this.lastResult = null;
    this.clearOverlays();
    this.resultElement.hidden = true;
    this.scene.changed();
  }

  // Markers, lines and boxes of the last measurement, with their GPU buffers.
  clearOverlays() {
    this.scene.overlays.traverse((o) => {
      o.geometry?.dispose();
      o.material?.dispose();
    });
    this.scene.overlays.clear();
    this.scene.changed();
  }

  listenForTaps() {
    const downs = new Map();
    this.canvas.addEventListener('pointerdown', (e) => downs.set(e.pointerId, { x: e.clientX, y: e.clientY, t: performance.now(), multi: downs.size > 0 }));
    this.canvas.addEventListener('pointerup', (e) => {
      const down = downs.get(e.pointerId);
      downs.delete(e.pointerId);
      if (!down || down.multi || downs.size > 0 || e.button > 0) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      if (moved <= TAP_MAX_MOVE_PX && performance.now() - down.t <= TAP_MAX_MS) this.tap(e.clientX, e.clientY);
    });
    this.canvas.addEventListener('pointercancel', (e) => downs.delete(e.pointerId));
  }

  // What a tap at (clientX, clientY) reads, without drawing anything.
  pick(clientX, clientY) {
    const hit = this.scene.voxelAt(clientX, clientY);
    return hit ? voxelReading(hit.tile, hit.index, { screen_distance_px: round(hit.screenDistancePx, 2), covering: hit.covering }) : null;
  }

  tap(clientX, clientY) {
    if (this.mode === 'orbit') return;
    const reading = this.pick(clientX, clientY);
    if (!reading) {
      this.show({ kind: 'none', message: 'no model point here' });
      return;
    }
    if (this.mode === 'point') {
      this.clearOverlays();
      this.addMarker(reading.position_m, 0xffffff);
      this.show({ kind: 'point', ...reading });
      return;
    }
    if (this.pending.length === 0) {
      this.clearOverlays();
      this.pending = [reading];
      this.addMarker(reading.position_m, 0xffffff);
      this.show({ kind: 'pending', message: `first ${this.mode === 'line' ? 'end' : 'corner'} at ${reading.temperature_c.toFixed(2)} °C — tap the second` });
      return;
    }
    const first = this.pending[0];
    this.pending = [];
    this.addMarker(reading.position_m, 0xffffff);
    this.show(this.mode === 'line' ? this.line(first, reading) : this.box(first, reading));
  }

  addMarker(position, colour) {
    const m = marker(position, colour);
    m.scale.setScalar((this.scene.voxelSizeM ?? 0.1) * 1.2);
    this.scene.overlays.add(m);
    this.scene.changed();
  }

  // Distance, ΔT (b − a) and the profile: the nearest voxel to each of PROFILE_SAMPLES points along a → b.
  line(a, b) {
    const pa = new THREE.Vector3(...a.position_m);
    const pb = new THREE.Vector3(...b.position_m);
    const distance = pa.distanceTo(pb);
    const radius = Math.max((this.scene.voxelSizeM ?? 0.1) * 2, distance / PROFILE_SAMPLES);
    const profile = [];
    for (let i = 0; i < PROFILE_SAMPLES; i++) {
      const f = i / (PROFILE_SAMPLES - 1);
      const hit = this.scene.nearestVoxel(pa.clone().lerp(pb, f), radius);
      profile.push({ distance_m: round(f * distance, 3), temperature_c: hit ? hit.tile.attributes.temperature_c[hit.index] : null });
    }
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([pa, pb]),
      new THREE.LineBasicMaterial({ color: 0xffffff, depthTest: false }));
    line.renderOrder = 2;
    this.scene.overlays.add(line);
    this.scene.changed();
    return { kind: 'line', a, b, distance_m: distance, delta_temperature_c: b.temperature_c - a.temperature_c, profile };
  }

  // The box spanned by the two taps, grown by two voxels each way so a box drawn on a flat wall holds it.
  box(a, b) {
    const pad = (this.scene.voxelSizeM ?? 0.1) * 2;
    const box = new THREE.Box3().setFromPoints([new THREE.Vector3(...a.position_m), new THREE.Vector3(...b.position_m)])
      .expandByScalar(pad);
    let count = 0;
    let sum = 0;
    let min = null;
    let max = null;
    this.scene.forEachVoxelIn(box, (tile, i) => {
      const t = tile.attributes.temperature_c[i];
      count += 1;
      sum += t;
      if (!min || t < min.t) min = { t, tile, i };
      if (!max || t > max.t) max = { t, tile, i };
    });
    this.scene.overlays.add(new THREE.Box3Helper(box, 0xffffff));
    const result = { kind: 'box', min_m: box.min.toArray(), max_m: box.max.toArray(), voxels: count };
    if (count > 0) {
      result.mean_c = sum / count;
      result.minimum = voxelReading(min.tile, min.i);
      result.maximum = voxelReading(max.tile, max.i);
      this.addMarker(result.minimum.position_m, 0x3399ff);
      this.addMarker(result.maximum.position_m, 0xff3333);
    }
    return result;
  }

  show(result) {
    this.lastResult = result;
    const el = this.resultElement;
    el.hidden = false;
    el.replaceChildren();
    const row = (table, name, value) => {
      const tr = table.insertRow();
      tr.insertCell().textContent = name;
      tr.insertCell().textContent = value;
    };
    const xyz = (p) => p.map((v) => v.toFixed(2)).join(', ') + ' m';
    const c = (v) => (v === null || v === undefined ? '–' : `${v.toFixed(2)} °C`);
    const table = document.createElement('table');
    if (result.kind === 'none' || result.kind === 'pending') {
      el.textContent = result.message;
      return;
    }
    if (result.kind === 'point') {
      row(table, 'temperature', c(result.temperature_c));
      row(table, 'std', c(result.temperature_std_c));
      row(table, 'min / max', `${c(result.temperature_min_c)} / ${c(result.temperature_max_c)}`);
      row(table, 'observations', result.observations === null ? '–' : String(Math.round(result.observations)));
      row(table, 'xyz', xyz(result.position_m));
      el.append(table);
      if (result.temperature_std_c === null) {
        // The daemon sends light tiles unless map.tile_statistics is on; the saved model has every statistic.
        el.append(Object.assign(document.createElement('div'), { className: 'muted', textContent: 'live tiles without statistics (map.tile_statistics off)' }));
      }
    } else if (result.kind === 'line') {
      row(table, 'distance', `${result.distance_m.toFixed(3)} m`);
      row(table, 'ΔT', `${result.delta_temperature_c >= 0 ? '+' : ''}${result.delta_temperature_c.toFixed(2)} °C`);
      row(table, 'ends', `${c(result.a.temperature_c)} → ${c(result.b.temperature_c)}`);
      el.append(table, this.profileChart(result.profile, result.distance_m));
    } else if (result.kind === 'box') {
      row(table, 'voxels', String(result.voxels));
      if (result.voxels > 0) {
        row(table, 'mean', c(result.mean_c));
        row(table, 'min', `${c(result.minimum.temperature_c)} at ${xyz(result.minimum.position_m)}`);
        row(table, 'max', `${c(result.maximum.temperature_c)} at ${xyz(result.maximum.position_m)}`);
      }
      el.append(table);
    }
  }

  profileChart(profile, distanceM) {
    const canvas = document.createElement('canvas');
    canvas.width = 320;
    canvas.height = 80;
    const context = canvas.getContext('2d');
    const values = profile.filter((s) => s.temperature_c !== null).map((s) => s.temperature_c);
    if (values.length < 2) return canvas;
    const lo = Math.min(...values);
    const hi = Math.max(...values);
    const span = Math.max(hi - lo, 0.1);
    context.strokeStyle = '#ffb000';
    context.lineWidth = 2;
    context.beginPath();
    let drawing = false;
    for (const s of profile) {
      if (s.temperature_c === null) {
        drawing = false;
        continue;
      }
      const x = (s.distance_m / Math.max(distanceM, 1e-6)) * (canvas.width - 1);
      const y = canvas.height - 14 - ((s.temperature_c - lo) / span) * (canvas.height - 24);
      if (drawing) context.lineTo(x, y);
      else context.moveTo(x, y);
      drawing = true;
    }
    context.stroke();
    context.fillStyle = '#9aa0a6';
    context.font = '11px sans-serif';
    context.fillText(`${hi.toFixed(1)} °C`, 2, 10);
    context.fillText(`${lo.toFixed(1)} °C  ·  0 … ${distanceM.toFixed(2)} m`, 2, canvas.height - 2);
    return canvas;
  }
}
