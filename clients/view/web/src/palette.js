// Temperature → colour. The colour is computed in the points' shader from their temperature attribute, so a
// palette, range or isotherm change costs one uniform update, not a pass over a million points. The anchors
// are those of common/mapio/Colormap.cpp, so the page, the PNG render and the LAS colours agree.
import * as THREE from 'three';

const ANCHORS = {
  iron: [
    [0.0, 0, 0, 0], [0.1, 30, 0, 90], [0.25, 120, 0, 150], [0.4, 190, 30, 120],
    [0.55, 230, 80, 40], [0.7, 250, 140, 0], [0.85, 255, 210, 40], [1.0, 255, 255, 255],
  ],
  rainbow: [[0.0, 0, 0, 255], [0.25, 0, 255, 255], [0.5, 0, 255, 0], [0.75, 255, 255, 0], [1.0, 255, 0, 0]],
  grey: [[0.0, 0, 0, 0], [1.0, 255, 255, 255]],
};
export const PALETTES = Object.keys(ANCHORS);
export const LUT_SIZE = 256;
export const ISOTHERM_MODES = ['off', 'above', 'below', 'between'];
const ISOTHERM_COLOUR = new THREE.Color(0.2, 1.0, 0.35);
// Points without a temperature yet (a scan before the fusion painted it).
const UNPAINTED_COLOUR = new THREE.Color(0.55, 0.6, 0.65);

// [r, g, b] in 0..255 of palette `name` at t in [0, 1].
export function colourAt(name, t) {
  const anchors = ANCHORS[name];
  if (!anchors) throw new Error(`unknown palette "${name}"; known: ${PALETTES.join(', ')}`);
  const x = Number.isNaN(t) ? 0 : Math.min(1, Math.max(0, t));
  let i = 1;
  while (i + 1 < anchors.length && x > anchors[i][0]) i++;
  const a = anchors[i - 1];
  const b = anchors[i];
  const f = Math.min(1, Math.max(0, (x - a[0]) / (b[0] - a[0])));
  return [1, 2, 3].map((k) => Math.round(a[k] + f * (b[k] - a[k])));
}

function lutTexture(name) {
  const data = new Uint8Array(LUT_SIZE * 4);
  for (let i = 0; i < LUT_SIZE; i++) {
    const [r, g, b] = colourAt(name, i / (LUT_SIZE - 1));
    data.set([r, g, b, 255], i * 4);
  }
  const texture = new THREE.DataTexture(data, LUT_SIZE, 1, THREE.RGBAFormat);
  texture.magFilter = THREE.LinearFilter;
  texture.minFilter = THREE.LinearFilter;
  texture.colorSpace = THREE.NoColorSpace;
  texture.needsUpdate = true;
  return texture;
}

// numpy's "linear" percentile of a sorted Float32Array.
export function percentileOfSorted(sorted, pct) {
  if (sorted.length === 0) return NaN;
  const rank = (pct / 100) * (sorted.length - 1);
  const lo = Math.floor(rank);
  const hi = Math.min(lo + 1, sorted.length - 1);
  return sorted[lo] + (rank - lo) * (sorted[hi] - sorted[lo]);
}

const vertexShader = /* glsl */ `
  attribute float temperature;
  uniform float pointSizeM;
  uniform float sizeScale;
  uniform float pixelsPerMetre;
  uniform vec2 range;
  uniform float hideOutside;
  uniform float hasTemperature;
  uniform float depthBias;
  varying float vTemperature;
  void main() {
    vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
    gl_Position = projectionMatrix * viewPosition;
    gl_Position.z -= depthBias * gl_Position.w;
    vTemperature = temperature;
    bool outside = temperature < range.x || temperature > range.y;
    if (hasTemperature > 0.5 && hideOutside > 0.5 && outside) {
      gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: not drawn
      gl_PointSize = 0.0;
      return;
    }
    // At least 2 px: a 2 cm voxel seen from 30 m would be a fraction of a pixel, and the overview sparse.
    gl_PointSize = clamp(pointSizeM * sizeScale * pixelsPerMetre / max(-viewPosition.z, 1e-3), 2.0, 64.0);
  }
`;

const fragmentShader = /* glsl */ `
  uniform sampler2D lut;
  uniform vec2 range;
  uniform float isothermMode;
  uniform vec2 isotherm;
  uniform vec3 isothermColour;
  uniform float hasTemperature;
  uniform vec3 unpaintedColour;
  varying float vTemperature;
  void main() {
    vec2 fromCentre = gl_PointCoord - vec2(0.5);
    if (dot(fromCentre, fromCentre) > 0.25) discard;
    if (hasTemperature < 0.5) {
      gl_FragColor = vec4(unpaintedColour, 1.0);
      return;
    }
    float span = max(range.y - range.x, 1e-6);
    float f = clamp((vTemperature - range.x) / span, 0.0, 1.0);
    vec3 colour = texture2D(lut, vec2(f * ${(LUT_SIZE - 1) / LUT_SIZE} + ${0.5 / LUT_SIZE}, 0.5)).rgb;
    bool inIsotherm =
        (isothermMode > 0.5 && isothermMode < 1.5 && vTemperature >= isotherm.x) ||
        (isothermMode > 1.5 && isothermMode < 2.5 && vTemperature <= isotherm.x) ||
        (isothermMode > 2.5 && vTemperature >= isotherm.x && vTemperature <= isotherm.y);
    if (inIsotherm) colour = isothermColour;
    gl_FragColor = vec4(colour, 1.0);
  }
`;

// The palette state every points material shares: one set of uniforms, many materials.
export class Palette {
  constructor() {
    this.textures = Object.fromEntries(PALETTES.map((name) => [name, lutTexture(name)]));
    this.name = 'iron';
    this.auto = true;
    this.min = 15;
    this.max = 35;
    this.hideOutside = false;
    this.isothermMode = 'off';
    this.isothermLow = 30;
    this.isothermHigh = 35;
    this.uniforms = {
      lut: { value: this.textures.iron },
      range: { value: new THREE.Vector2(this.min, this.max) },
      hideOutside: { value: 0 },
      isothermMode: { value: 0 },
      isotherm: { value: new THREE.Vector2(this.isothermLow, this.isothermHigh) },
      isothermColour: { value: ISOTHERM_COLOUR },
      unpaintedColour: { value: UNPAINTED_COLOUR },
      pixelsPerMetre: { value: 500 },
      pointSizeM: { value: 0.1 },
    };
    this.listeners = [];
  }

  onChange(listener) {
    this.listeners.push(listener);
  }

  // Applies a partial change ({name, auto, min, max, hideOutside, isothermMode, isothermLow, isothermHigh}).
  set(change) {
    if (change.name !== undefined) {
      if (!this.textures[change.name]) throw new Error(`unknown palette "${change.name}"`);
      this.name = change.name;
    }
    if (change.isothermMode !== undefined && !ISOTHERM_MODES.includes(change.isothermMode)) {
      throw new Error(`unknown isotherm mode "${change.isothermMode}"; known: ${ISOTHERM_MODES.join(', ')}`);
    }
    for (const key of ['auto', 'hideOutside', 'isothermMode']) if (change[key] !== undefined) this[key] = change[key];
    for (const key of ['min', 'max', 'isothermLow', 'isothermHigh']) {
      if (change[key] !== undefined && Number.isFinite(change[key])) this[key] = change[key];
    }
    if (this.max <= this.min) this.max = this.min + 0.1;
    this.uniforms.lut.value = this.textures[this.name];
    this.uniforms.range.value.set(this.min, this.max);
    this.uniforms.hideOutside.value = this.hideOutside ? 1 : 0;
    this.uniforms.isothermMode.value = ISOTHERM_MODES.indexOf(this.isothermMode);
    this.uniforms.isotherm.value.set(this.isothermLow, this.isothermHigh);
    for (const listener of this.listeners) listener(this);
  }

  // Whether a point of this temperature is drawn (the shader's hide rule, for picking).
  visible(temperatureC) {
    return !this.hideOutside || (temperatureC >= this.min && temperatureC <= this.max);
  }

  // A points material sharing these uniforms; options: {hasTemperature, depthBias, sizeScale}.
  material({ hasTemperature = true, depthBias = 0, sizeScale = 1 } = {}) {
    const uniforms = {
      ...this.uniforms,
      hasTemperature: { value: hasTemperature ? 1 : 0 },
      depthBias: { value: depthBias },
      sizeScale: { value: sizeScale },
    };
    return new THREE.ShaderMaterial({ uniforms, vertexShader, fragmentShader });
  }

  snapshot() {
    return {
      name: this.name, auto: this.auto, min: this.min, max: this.max, hideOutside: this.hideOutside,
      isothermMode: this.isothermMode, isothermLow: this.isothermLow, isothermHigh: this.isothermHigh,
    };
  }
}

// The °C legend: the palette as a vertical bar with the range at its ends.
export function drawLegend(canvas, palette, minLabel, maxLabel) {
  const context = canvas.getContext('2d');
  const image = context.createImageData(canvas.width, canvas.height);
  for (let y = 0; y < canvas.height; y++) {
    const [r, g, b] = colourAt(palette.name, 1 - y / (canvas.height - 1));
    for (let x = 0; x < canvas.width; x++) image.data.set([r, g, b, 255], (y * canvas.width + x) * 4);
  }
  context.putImageData(image, 0, 0);
  minLabel.textContent = `${palette.min.toFixed(1)} °C`;
  maxLabel.textContent = `${palette.max.toFixed(1)} °C`;
}
