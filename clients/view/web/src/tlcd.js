// The TLCD container around the daemon's Draco bytes (common/codec/CloudContainer.hpp). Checked here before
// Draco sees anything: Draco trusts sizes it reads from its stream, the container's length and CRC do not.

export const TLCD_HEADER_BYTES = 20;
export const TLCD_VERSION = 1;
const KD_TREE_FLAG = 1 << 8;

// Draco unique id → attribute name (PROTOCOL.md, common/codec/CloudAttributes.hpp).
export const ATTRIBUTES_BY_UNIQUE_ID = {
  2: 'temperature_c',
  3: 'intensity',
  4: 'time_s',
  5: 'temperature_std_c',
  6: 'temperature_min_c',
  7: 'temperature_max_c',
  8: 'observations',
  9: 'first_time_s',
  10: 'last_time_s',
  11: 'voxel_size_m',
};
// Container flag bit of each attribute's unique id (bit 8 is the kd-tree method, so last_time_s is bit 9).
const FLAG_BIT_BY_UNIQUE_ID = { 2: 0, 3: 1, 4: 2, 5: 3, 6: 4, 7: 5, 8: 6, 9: 7, 10: 9, 11: 10 };
const KNOWN_FLAGS = Object.values(FLAG_BIT_BY_UNIQUE_ID).reduce((m, bit) => m | (1 << bit), KD_TREE_FLAG);

let crcTable = null;
function crc32(chunks) {
  if (!crcTable) {
    crcTable = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crcTable[n] = c >>> 0;
    }
  }
  let crc = 0xffffffff;
  for (const bytes of chunks) {
    for (let i = 0; i < bytes.length; i++) crc = crcTable[(crc ^ bytes[i]) & 0xff] ^ (crc >>> 8);
  }
  return (crc ^ 0xffffffff) >>> 0;
}

// Returns {flags, pointCount, payload, uniqueIds} or throws naming the first thing wrong.
export function readContainer(bytes) {
  if (bytes.length < TLCD_HEADER_BYTES) throw new Error(`TLCD: ${bytes.length} bytes, shorter than the 20-byte header`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = String.fromCharCode(bytes[0], bytes[1], bytes[2], bytes[3]);
  if (magic !== 'TLCD') throw new Error(`TLCD: magic "${magic}" is not "TLCD"`);
  const version = view.getUint16(4, true);
  if (version !== TLCD_VERSION) throw new Error(`TLCD: version ${version}, this page reads ${TLCD_VERSION}`);
  const flags = view.getUint16(6, true);
  if (flags & ~KNOWN_FLAGS) throw new Error(`TLCD: unknown flag bits 0x${(flags & ~KNOWN_FLAGS).toString(16)}`);
  const pointCount = view.getUint32(8, true);
  const payloadLength = view.getUint32(12, true);
  if (payloadLength !== bytes.length - TLCD_HEADER_BYTES) {
    throw new Error(`TLCD: header says ${payloadLength} payload bytes, ${bytes.length - TLCD_HEADER_BYTES} arrived`);
  }
  const payload = bytes.subarray(TLCD_HEADER_BYTES);
  const crc = crc32([bytes.subarray(0, 16), payload]);
  if (crc !== view.getUint32(16, true)) throw new Error('TLCD: CRC-32 does not match (damaged bytes)');
  const uniqueIds = Object.entries(FLAG_BIT_BY_UNIQUE_ID)
    .filter(([, bit]) => flags & (1 << bit))
    .map(([id]) => Number(id));
  return { flags, pointCount, payload, uniqueIds };
}
