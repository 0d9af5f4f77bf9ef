// The 3D view: one three.js Points object per map tile (a newer revision replaces the tile's object), the
// latest scan drawn over the model, the trajectory, and the rig with its thermal camera's frustum. The
// world is the session's gravity-aligned LIO frame, z up. It renders only when something changed: on a
// tablet (and under SwiftShader in the tests) an idle view should cost nothing.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const FRUSTUM_DEPTH_M = 1.5;
const TAP_TOLERANCE_PX = 20;
const BUSY_FRAME_INTERVAL_MS = 500;
// The trajectory's colour per LIO status: where the geometry did not constrain the pose (degenerate: the
// pose there is the IMU's prediction along the weak directions) the line turns orange, so the inspector sees
// where the model is less certain; anything not tracked is grey.
export const TRAJECTORY_COLOURS = Object.freeze({ tracking: 0x4fc3f7, degenerate: 0xff7043, other: 0x9e9e9e });

export function quaternionFromWxyz([w, x, y, z]) {
  return new THREE.Quaternion(x, y, z, w);
}

function transformMatrix({ rotation, translation_m: t }) {
  return new THREE.Matrix4().compose(new THREE.Vector3(t[0], t[1], t[2]), quaternionFromWxyz(rotation),
    new THREE.Vector3(1, 1, 1));
}

function boxOfPositions(positions) {
  // Plain numbers, no Vector3 a point: a late join brings a million of them to the main thread.
  let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let i = 0; i < positions.length; i += 3) {
    const x = positions[i], y = positions[i + 1], z = positions[i + 2];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  return new THREE.Box3(new THREE.Vector3(minX, minY, minZ), new THREE.Vector3(maxX, maxY, maxZ));
}

export class ThermalScene {
  constructor({ canvas, labels, palette }) {
    this.canvas = canvas;
    this.labels = labels;
    this.palette = palette;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: false });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setClearColor(0x15171a);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(60, 1, 0.05, 5000);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-15, -15, 12);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.screenSpacePanning = true;
    this.controls.touches = { ONE: THREE.TOUCH.ROTATE, TWO: THREE.TOUCH.DOLLY_PAN };
    this.controls.addEventListener('change', () => this.changed());
    this.modelMaterial = palette.material();
    // The scan is the newest data: drawn a touch in front of the model where both are, and smaller.
    this.scanMaterials = {
      painted: palette.material({ depthBias: 0.0005, sizeScale: 0.6 }),
      unpainted: palette.material({ hasTemperature: false, depthBias: 0.0005, sizeScale: 0.6 }),
    };
    this.tiles = new Map();
    this.scan = null;
    this.scanVisible = true;
    this.voxelSizeM = null;
    this.pointSizeFactor = 1;
    this.following = false;
    this.rigPosition = null;
    this.overlays = new THREE.Group();
    this.scene.add(this.overlays);
    this.makeTrajectory();
    this.makeRig();
    this.anomalies = new Map();
    this.dirty = true;
    this.onFrame = null;
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(canvas.parentElement);
    this.resize();
    palette.onChange(() => this.changed());
    // While a whole model streams in (a late join), frames are drawn at most every BUSY_FRAME_INTERVAL_MS: the
    // main thread also receives the tiles, and a frame of a million points costs a software renderer (and a
    // weak tablet) more than the tiles do.
    this.busy = false;
    this.lastRenderMs = -Infinity;
    const loop = (nowMs) => {
      if (this.dirty && (!this.busy || nowMs - this.lastRenderMs >= BUSY_FRAME_INTERVAL_MS)) this.render();
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  changed() {
    this.dirty = true;
  }

  resize() {
    const { clientWidth: width, clientHeight: height } = this.canvas.parentElement;
    if (width === 0 || height === 0) return;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.updatePointScale();
    this.changed();
  }

  updatePointScale() {
    const drawingHeight = this.renderer.domElement.height;
    const fovRad = THREE.MathUtils.degToRad(this.camera.fov);
    this.palette.uniforms.pixelsPerMetre.value = drawingHeight / (2 * Math.tan(fovRad / 2));
    // A voxel drawn a little larger than itself closes the gaps between neighbours.
    this.palette.uniforms.pointSizeM.value = (this.voxelSizeM ?? 0.1) * 1.5 * this.pointSizeFactor;
  }

  setPointSizeFactor(factor) {
    this.pointSizeFactor = factor;
    this.updatePointScale();
    this.changed();
  }

  // busy: a model sequence is streaming in (see the constructor).
  setBusy(busy) {
    this.busy = busy;
    this.changed();
  }

  render() {
    this.dirty = false;
    this.lastRenderMs = performance.now();
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
    this.placeLabels();
    if (this.onFrame) this.onFrame();
  }

  // ---- model tiles ------------------------------------------------------------------------------

  static tileKey(header) {
    return `${header.device_id}/${header.key.join(',')}`;
  }

  // Replaces the tile's points unless what is drawn is this session's same or a newer revision (a model
  // sequence starts from an empty rig, so a seek back in time is never refused here). Returns whether drawn.
  setTile(header, decoded) {
    const key = ThermalScene.tileKey(header);
    const old = this.tiles.get(key);
    if (old && old.sessionId === header.session_id && old.revision >= header.revision) return false;
    if (old) this.removeTile(key);
    if (decoded.count === 0 || !decoded.attributes.temperature_c) return false;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(decoded.position, 3));
    geometry.setAttribute('temperature', new THREE.BufferAttribute(decoded.attributes.temperature_c, 1));
    const box = boxOfPositions(decoded.position);
    geometry.boundingBox = box.clone();
    geometry.boundingSphere = box.getBoundingSphere(new THREE.Sphere());
    const points = new THREE.Points(geometry, this.modelMaterial);
    this.scene.add(points);
    this.tiles.set(key, {
      key, deviceId: header.device_id, sessionId: header.session_id, revision: header.revision,
      voxelSizeM: header.voxel_size_m, count: decoded.count, position: decoded.position,
      attributes: decoded.attributes, box, points,
    });
    if (this.voxelSizeM === null && header.voxel_size_m > 0) {
      this.voxelSizeM = header.voxel_size_m;
      this.updatePointScale();
    }
    this.changed();
    return true;
  }

  removeTile(key) {
    const tile = this.tiles.get(key);
    if (!tile) return;
    this.scene.remove(tile.points);
    tile.points.geometry.dispose();
    this.tiles.delete(key);
    this.changed();
  }

  // Keeps only the tiles `keep(tile)` says yes to.
  retainTiles(keep) {
    for (const [key, tile] of [...this.tiles]) if (!keep(tile)) this.removeTile(key);
  }

  clear() {
    this.retainTiles(() => false);
    this.setScan(null);
    this.trajectoryCount = 0;
    this.trajectoryStatusCounts = { tracking: 0, degenerate: 0, other: 0 };
    this.trajectory.geometry.setDrawRange(0, 0);
    this.rig.visible = false;
    this.rigPosition = null;
    for (const id of [...this.anomalies.keys()]) this.removeAnomaly(id);
    this.overlays.clear();
    this.changed();
  }

  modelBox() {
    const box = new THREE.Box3();
    for (const tile of this.tiles.values()) box.union(tile.box);
    return box;
  }

  // ---- the current scan -------------------------------------------------------------------------

  setScan(header, decoded) {
    if (this.scan) {
      this.scene.remove(this.scan);
      this.scan.geometry.dispose();
      this.scan = null;
    }
    if (!header || decoded.count === 0) {
      this.changed();
      return;
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(decoded.position, 3));
    const temperature = decoded.attributes.temperature_c ?? new Float32Array(decoded.count);
    geometry.setAttribute('temperature', new THREE.BufferAttribute(temperature, 1));
    const painted = header.has_temperature && decoded.attributes.temperature_c;
    this.scan = new THREE.Points(geometry, painted ? this.scanMaterials.painted : this.scanMaterials.unpainted);
    this.scan.frustumCulled = false;
    this.scan.renderOrder = 1;
    this.scan.visible = this.scanVisible;
    this.scene.add(this.scan);
    this.changed();
  }

  setLayerVisible(layer, visible) {
    if (layer === 'scan') {
      this.scanVisible = visible;
      if (this.scan) this.scan.visible = visible;
    } else if (layer === 'trajectory') {
      this.trajectory.visible = visible;
    } else {
      throw new Error(`unknown layer "${layer}"`);
    }
    this.changed();
  }

  // ---- trajectory and rig -----------------------------------------------------------------------

  makeTrajectory() {
    this.trajectoryCapacity = 4096;
    this.trajectoryCount = 0;
    this.trajectoryStatusCounts = { tracking: 0, degenerate: 0, other: 0 };
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(this.trajectoryCapacity * 3), 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(this.trajectoryCapacity * 3), 3));
    geometry.setDrawRange(0, 0);
    this.trajectory = new THREE.Line(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.trajectory.frustumCulled = false;
    this.scene.add(this.trajectory);
  }

  makeRig() {
    this.rig = new THREE.Group();
    this.rig.add(new THREE.AxesHelper(0.4));
    this.frustum = new THREE.LineSegments(new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ color: 0xffb000 }));
    this.rig.add(this.frustum);
    this.rig.visible = false;
    this.scene.add(this.rig);
  }

  addPose(pose) {
    const [x, y, z] = pose.position_m;
    if (this.trajectoryCount === this.trajectoryCapacity) {
      // Double the buffers: poses come at hundreds of hertz for hours.
      this.trajectoryCapacity *= 2;
      for (const name of ['position', 'color']) {
        const grown = new Float32Array(this.trajectoryCapacity * 3);
        grown.set(this.trajectory.geometry.getAttribute(name).array);
        this.trajectory.geometry.setAttribute(name, new THREE.BufferAttribute(grown, 3));
      }
    }
    const attribute = this.trajectory.geometry.getAttribute('position');
    attribute.array.set([x, y, z], this.trajectoryCount * 3);
    const status = pose.status === 'tracking' || pose.status === 'degenerate' ? pose.status : 'other';
    const colour = new THREE.Color(TRAJECTORY_COLOURS[status]);
    const colours = this.trajectory.geometry.getAttribute('color');
    colours.array.set([colour.r, colour.g, colour.b], this.trajectoryCount * 3);
    colours.needsUpdate = true;
    this.trajectoryStatusCounts[status] += 1;
    this.trajectoryCount += 1;
    attribute.needsUpdate = true;
    this.trajectory.geometry.setDrawRange(0, this.trajectoryCount);
    const previous = this.rigPosition;
    this.rigPosition = new THREE.Vector3(x, y, z);
    this.rig.position.copy(this.rigPosition);
    this.rig.quaternion.copy(quaternionFromWxyz(pose.orientation));
    this.rig.visible = true;
    if (this.following) {
      const delta = previous ? this.rigPosition.clone().sub(previous) : new THREE.Vector3();
      this.camera.position.add(delta);
      this.controls.target.copy(this.rigPosition);
    }
    this.changed();
  }

  // How the drawn trajectory is coloured: the poses per status and the colours the buffer really holds (read
  // back from it, for the browser test).
  trajectorySummary() {
    const colours = this.trajectory.geometry.getAttribute('color').array;
    const drawn = { tracking: 0, degenerate: 0, other: 0 };
    for (let i = 0; i < this.trajectoryCount; ++i) {
      const c = new THREE.Color(colours[3 * i], colours[3 * i + 1], colours[3 * i + 2]).getHex();
      const name = Object.keys(TRAJECTORY_COLOURS).find((k) => TRAJECTORY_COLOURS[k] === c) ?? 'unknown';
      drawn[name] = (drawn[name] ?? 0) + 1;
    }
    return { poses: this.trajectoryCount, byStatus: { ...this.trajectoryStatusCounts }, drawnColours: drawn };
  }

  // The camera's frustum in the body frame: T_body_cam = lidar_to_imu ∘ lidar_to_camera⁻¹ (PROTOCOL.md).
  setCalibration(calibration) {
    const { camera } = calibration;
    const bodyFromCamera = transformMatrix(calibration.lidar_to_imu)
      .multiply(transformMatrix(calibration.lidar_to_camera).invert());
    const corner = (u, v) => new THREE.Vector3((u - camera.cx_px) / camera.fx_px * FRUSTUM_DEPTH_M,
      (v - camera.cy_px) / camera.fy_px * FRUSTUM_DEPTH_M, FRUSTUM_DEPTH_M).applyMatrix4(bodyFromCamera);
    const origin = new THREE.Vector3().applyMatrix4(bodyFromCamera);
    const c = [corner(0, 0), corner(camera.width_px, 0), corner(camera.width_px, camera.height_px),
      corner(0, camera.height_px)];
    const segments = [origin, c[0], origin, c[1], origin, c[2], origin, c[3], c[0], c[1], c[1], c[2], c[2], c[3],
      c[3], c[0]];
    this.frustum.geometry.dispose();
    this.frustum.geometry = new THREE.BufferGeometry().setFromPoints(segments);
    this.changed();
  }

  // ---- anomalies --------------------------------------------------------------------------------

  setAnomaly(anomaly) {
    this.removeAnomaly(anomaly.anomaly_id);
    const [cx, cy, cz] = anomaly.centroid_m;
    const size = (anomaly.extent_m ?? [0.3, 0.3, 0.3]).map((e) => Math.max(e, 0.1));
    const box = new THREE.Box3(new THREE.Vector3(cx - size[0] / 2, cy - size[1] / 2, cz - size[2] / 2),
      new THREE.Vector3(cx + size[0] / 2, cy + size[1] / 2, cz + size[2] / 2));
    const helper = new THREE.Box3Helper(box, anomaly.delta_temperature_c >= 0 ? 0xff5050 : 0x50a0ff);
    this.scene.add(helper);
    const label = document.createElement('div');
    label.className = 'label';
    const sign = anomaly.delta_temperature_c >= 0 ? '+' : '';
    label.textContent = `${anomaly.kind} ${sign}${anomaly.delta_temperature_c.toFixed(1)} °C`;
    this.labels.append(label);
    this.anomalies.set(anomaly.anomaly_id, { anomaly, helper, label, anchor: new THREE.Vector3(cx, cy, cz) });
    this.changed();
  }

  removeAnomaly(id) {
    const entry = this.anomalies.get(id);
    if (!entry) return;
    this.scene.remove(entry.helper);
    entry.label.remove();
    this.anomalies.delete(id);
  }

  placeLabels() {
    for (const { label, anchor } of this.anomalies.values()) {
      const p = this.projectToCanvas(anchor);
      label.hidden = !p.visible;
      if (p.visible) {
        label.style.left = `${p.x}px`;
        label.style.top = `${p.y}px`;
      }
    }
  }

  // ---- camera -----------------------------------------------------------------------------------

  setFollowing(following) {
    this.following = following;
    if (following && this.rigPosition) {
      const offset = this.camera.position.clone().sub(this.controls.target);
      this.controls.target.copy(this.rigPosition);
      this.camera.position.copy(this.rigPosition).add(offset);
    }
    this.changed();
  }

  // Fits the whole model (or the rig when there is no model yet), looking from the south-west and above.
  resetView() {
    const box = this.modelBox();
    if (box.isEmpty() && this.rigPosition) box.setFromCenterAndSize(this.rigPosition, new THREE.Vector3(10, 10, 4));
    if (box.isEmpty()) box.setFromCenterAndSize(new THREE.Vector3(), new THREE.Vector3(20, 20, 5));
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1);
    // The narrower of the two fields of view decides: a tablet held upright is narrower than it is tall.
    const verticalRad = THREE.MathUtils.degToRad(this.camera.fov);
    const horizontalRad = 2 * Math.atan(Math.tan(verticalRad / 2) * this.camera.aspect);
    const distance = radius / Math.sin(Math.min(verticalRad, horizontalRad) / 2);
    const direction = new THREE.Vector3(-0.6, -0.6, 0.55).normalize();
    this.controls.target.copy(centre);
    this.camera.position.copy(centre).addScaledVector(direction, distance);
    this.camera.near = Math.max(distance / 1000, 0.01);
    this.camera.far = distance * 10 + 100;
    this.camera.updateProjectionMatrix();
    this.changed();
  }

  // ---- screen ↔ world ---------------------------------------------------------------------------

  // Canvas CSS pixel coordinates of a world point; visible is false behind the camera or off the canvas.
  projectToCanvas(world) {
    this.camera.updateMatrixWorld();
    const ndc = world.clone().project(this.camera);
    const width = this.canvas.clientWidth;
    const height = this.canvas.clientHeight;
    const x = (ndc.x * 0.5 + 0.5) * width;
    const y = (0.5 - ndc.y * 0.5) * height;
    const inFront = ndc.z > -1 && ndc.z < 1;
    return { x, y, visible: inFront && x >= 0 && y >= 0 && x <= width && y <= height };
  }

  // Page (client) coordinates of a world point, for a test to tap.
  project(x, y, z) {
    const p = this.projectToCanvas(new THREE.Vector3(x, y, z));
    const rect = this.canvas.getBoundingClientRect();
    return { x: rect.left + p.x, y: rect.top + p.y, visible: p.visible };
  }

  // Drawn radius of a model point at view depth `depth` in CSS pixels (the shader's size rule).
  pointRadiusPx(depth) {
    const u = this.palette.uniforms;
    const size = Math.min(Math.max(u.pointSizeM.value * u.pixelsPerMetre.value / Math.max(depth, 1e-3), 2), 64);
    return size / 2 / this.renderer.getPixelRatio();
  }

  // The one walk over the model's points that every query below shares: visit(tile, i, x, y, z, t) for every
  // `stride`-th point of each tile that keepTile(tile) accepts (t: its temperature, °C).
  forEachPoint(keepTile, visit, stride = 1) {
    for (const tile of this.tiles.values()) {
      if (!keepTile(tile)) continue;
      const p = tile.position;
      const t = tile.attributes.temperature_c;
      for (let i = 0; i < tile.count; i += stride) visit(tile, i, p[3 * i], p[3 * i + 1], p[3 * i + 2], t[i]);
    }
  }

  // The model voxel a tap at (clientX, clientY) lands on: of the drawn points covering that pixel, the one
  // nearest the camera (what the eye sees there); failing that, the nearest drawn point within a finger's
  // width. Returns {tile, index, screenDistancePx, covering} or null (covering: the point is drawn over the pixel).
  voxelAt(clientX, clientY) {
    const rect = this.canvas.getBoundingClientRect();
    const sx = clientX - rect.left;
    const sy = clientY - rect.top;
    const width = this.canvas.clientWidth;
    const height = this.canvas.clientHeight;
    this.camera.updateMatrixWorld();
    const m = new THREE.Matrix4().multiplyMatrices(this.camera.projectionMatrix, this.camera.matrixWorldInverse).elements;
    let covering = null;
    let nearest = null;
    this.forEachPoint((tile) => this.tileNearScreenPoint(tile, sx, sy), (tile, i, x, y, z, t) => {
      const w = m[3] * x + m[7] * y + m[11] * z + m[15];
      if (w <= this.camera.near) return;
      const px = ((m[0] * x + m[4] * y + m[8] * z + m[12]) / w * 0.5 + 0.5) * width;
      const py = (0.5 - (m[1] * x + m[5] * y + m[9] * z + m[13]) / w * 0.5) * height;
      const d2 = (px - sx) ** 2 + (py - sy) ** 2;
      const radius = this.pointRadiusPx(w);
      if (d2 > TAP_TOLERANCE_PX ** 2 && d2 > radius * radius) return;
      if (!this.palette.visible(t)) return;
      if (d2 <= radius * radius) {
        if (!covering || w < covering.depth) covering = { tile, index: i, depth: w, d2 };
      } else if (!nearest || d2 < nearest.d2) {
        nearest = { tile, index: i, depth: w, d2 };
      }
    });
    const hit = covering ?? nearest;
    return hit ? { tile: hit.tile, index: hit.index, screenDistancePx: Math.sqrt(hit.d2), covering: hit === covering } : null;
  }

  tileNearScreenPoint(tile, sx, sy) {
    const { min, max } = tile.box;
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    for (let c = 0; c < 8; c++) {
      const corner = new THREE.Vector3(c & 1 ? max.x : min.x, c & 2 ? max.y : min.y, c & 4 ? max.z : min.z);
      const view = corner.clone().applyMatrix4(this.camera.matrixWorldInverse);
      if (view.z > -this.camera.near) return true;  // partly behind the camera: keep it, let the points decide
      const p = this.projectToCanvas(corner);
      minX = Math.min(minX, p.x);
      minY = Math.min(minY, p.y);
      maxX = Math.max(maxX, p.x);
      maxY = Math.max(maxY, p.y);
    }
    const margin = TAP_TOLERANCE_PX + 32;
    return sx >= minX - margin && sx <= maxX + margin && sy >= minY - margin && sy <= maxY + margin;
  }

  // Temperatures of a sample of the drawn model points inside the view (for the auto range).
  temperaturesInView(maxSamples = 200000) {
    this.camera.updateMatrixWorld();
    const projection = new THREE.Matrix4().multiplyMatrices(this.camera.projectionMatrix, this.camera.matrixWorldInverse);
    const frustum = new THREE.Frustum().setFromProjectionMatrix(projection);
    const inView = (tile) => frustum.intersectsBox(tile.box);
    const total = [...this.tiles.values()].filter(inView).reduce((n, tile) => n + tile.count, 0);
    const m = projection.elements;
    const values = [];
    this.forEachPoint(inView, (tile, i, x, y, z, t) => {
      const w = m[3] * x + m[7] * y + m[11] * z + m[15];
      if (w <= 0) return;
      const cx = m[0] * x + m[4] * y + m[8] * z + m[12];
      const cy = m[1] * x + m[5] * y + m[9] * z + m[13];
      if (Math.abs(cx) <= w && Math.abs(cy) <= w) values.push(t);
    }, Math.max(1, Math.ceil(total / maxSamples)));
    return Float32Array.from(values);
  }

  // The drawn voxel nearest `point` within radius_m, or null.
  nearestVoxel(point, radiusM) {
    let best = null;
    const r2 = radiusM * radiusM;
    this.forEachPoint((tile) => tile.box.distanceToPoint(point) <= radiusM, (tile, i, x, y, z, t) => {
      const d2 = (x - point.x) ** 2 + (y - point.y) ** 2 + (z - point.z) ** 2;
      if (d2 <= r2 && (!best || d2 < best.d2) && this.palette.visible(t)) best = { tile, index: i, d2 };
    });
    return best;
  }

  // Calls visit(tile, index) for every drawn voxel inside box.
  forEachVoxelIn(box, visit) {
    const { min, max } = box;
    this.forEachPoint((tile) => tile.box.intersectsBox(box), (tile, i, x, y, z, t) => {
      if (x < min.x || y < min.y || z < min.z || x > max.x || y > max.y || z > max.z) return;
      if (this.palette.visible(t)) visit(tile, i);
    });
  }

  // A PNG of exactly what is on screen.
  screenshot() {
    this.render();
    return new Promise((resolve, reject) => {
      this.canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('canvas gave no PNG'))), 'image/png');
    });
  }
}
