// A small reader of binary little-endian PLY vertex tables, written here rather than taken from the code
// under test: the gateway's model.ply is the daemon's file, and the page's reading of a voxel is checked
// against it.

const TYPES = {
  char: ['getInt8', 1], int8: ['getInt8', 1], uchar: ['getUint8', 1], uint8: ['getUint8', 1],
  short: ['getInt16', 2], int16: ['getInt16', 2], ushort: ['getUint16', 2], uint16: ['getUint16', 2],
  int: ['getInt32', 4], int32: ['getInt32', 4], uint: ['getUint32', 4], uint32: ['getUint32', 4],
  float: ['getFloat32', 4], float32: ['getFloat32', 4], double: ['getFloat64', 8], float64: ['getFloat64', 8],
};

// Returns {count, columns: {name: Float64Array}, comments}; throws naming what it cannot read.
export function readPly(buffer) {
  const bytes = new Uint8Array(buffer.buffer ?? buffer, buffer.byteOffset ?? 0, buffer.byteLength);
  const marker = new TextEncoder().encode('end_header\n');
  let end = -1;
  for (let i = 0; i + marker.length <= Math.min(bytes.length, 65536); i++) {
    if (marker.every((b, k) => bytes[i + k] === b)) {
      end = i + marker.length;
      break;
    }
  }
  if (end < 0) throw new Error('PLY: no end_header in the first 64 KiB');
  const lines = new TextDecoder().decode(bytes.subarray(0, end)).split('\n').map((l) => l.trim());
  if (lines[0] !== 'ply') throw new Error('PLY: does not start with "ply"');
  if (!lines.includes('format binary_little_endian 1.0')) throw new Error('PLY: not binary_little_endian 1.0');
  const elements = [];
  const comments = [];
  for (const line of lines) {
    const words = line.split(/\s+/);
    if (words[0] === 'comment') comments.push(line.slice(8));
    else if (words[0] === 'element') elements.push({ name: words[1], count: Number(words[2]), properties: [] });
    else if (words[0] === 'property') {
      if (words[1] === 'list') throw new Error(`PLY: list property "${words[4]}" not supported`);
      if (!TYPES[words[1]]) throw new Error(`PLY: unknown property type "${words[1]}"`);
      elements.at(-1).properties.push({ type: words[1], name: words[2] });
    }
  }
  if (elements[0]?.name !== 'vertex') throw new Error('PLY: the first element is not "vertex"');
  const { count, properties } = elements[0];
  const stride = properties.reduce((n, p) => n + TYPES[p.type][1], 0);
  if (end + count * stride > bytes.length) {
    throw new Error(`PLY: ${count} vertices of ${stride} bytes need ${count * stride} bytes, ${bytes.length - end} follow the header`);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset + end, count * stride);
  const columns = Object.fromEntries(properties.map((p) => [p.name, new Float64Array(count)]));
  let offset = 0;
  for (let i = 0; i < count; i++) {
    for (const p of properties) {
      const [getter, size] = TYPES[p.type];
      columns[p.name][i] = view[getter](offset, true);
      offset += size;
    }
  }
  return { count, columns, comments };
}

// Nearest-voxel lookup over a PLY's x, y, z by a hash grid of cellM-sized cells.
export class VoxelIndex {
  constructor(ply, cellM) {
    this.ply = ply;
    this.cellM = cellM;
    this.cells = new Map();
    const { x, y, z } = ply.columns;
    for (let i = 0; i < ply.count; i++) {
      const key = this.key(x[i], y[i], z[i]);
      let list = this.cells.get(key);
      if (!list) this.cells.set(key, (list = []));
      list.push(i);
    }
  }

  key(x, y, z) {
    return `${Math.floor(x / this.cellM)},${Math.floor(y / this.cellM)},${Math.floor(z / this.cellM)}`;
  }

  // {index, distanceM} of the voxel nearest [x, y, z] within one cell, or null.
  nearest([x, y, z]) {
    const { columns } = this.ply;
    let best = null;
    const [cx, cy, cz] = [x, y, z].map((v) => Math.floor(v / this.cellM));
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (let dz = -1; dz <= 1; dz++) {
          for (const i of this.cells.get(`${cx + dx},${cy + dy},${cz + dz}`) ?? []) {
            const d = Math.hypot(columns.x[i] - x, columns.y[i] - y, columns.z[i] - z);
            if (!best || d < best.distanceM) best = { index: i, distanceM: d };
          }
        }
      }
    }
    return best;
  }
}
