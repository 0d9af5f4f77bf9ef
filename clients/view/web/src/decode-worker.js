// Draco decoding off the main thread: a tile of 10 000 voxels takes milliseconds, a late join brings hundreds
// of tiles at once, and the view must keep turning meanwhile. Arrays go back as transfers (no copy).
import DracoDecoderModule from 'draco3d/draco_decoder_nodejs.js';
import { ATTRIBUTES_BY_UNIQUE_ID, readContainer } from './tlcd.js';

const POSITION_UNIQUE_ID = 1;

const draco = fetch('draco_decoder.wasm')
  .then((response) => {
    if (!response.ok) throw new Error(`draco_decoder.wasm: HTTP ${response.status}`);
    return response.arrayBuffer();
  })
  .then((wasmBinary) => DracoDecoderModule({ wasmBinary }));

function readAttribute(module, decoder, cloud, uniqueId, components, count) {
  const attribute = decoder.GetAttributeByUniqueId(cloud, uniqueId);
  if (!attribute || attribute.ptr === 0) return null;
  const values = count * components;
  const bytes = values * 4;
  const pointer = module._malloc(bytes);
  try {
    if (!decoder.GetAttributeDataArrayForAllPoints(cloud, attribute, module.DT_FLOAT32, bytes, pointer)) {
      throw new Error(`Draco: attribute with unique id ${uniqueId} is not readable as float32`);
    }
    // HEAPF32 is read after the call: the heap may have grown (and moved) during it.
    return new Float32Array(module.HEAPF32.buffer, pointer, values).slice();
  } finally {
    module._free(pointer);
  }
}

function decode(module, bytes) {
  const container = readContainer(bytes);
  const attributes = {};
  if (container.pointCount === 0) {
    return { count: 0, position: new Float32Array(0), attributes };
  }
  const decoder = new module.Decoder();
  const cloud = new module.PointCloud();
  try {
    const status = decoder.DecodeArrayToPointCloud(container.payload, container.payload.length, cloud);
    if (!status.ok()) throw new Error(`Draco: ${status.error_msg()}`);
    const count = cloud.num_points();
    if (count !== container.pointCount) {
      throw new Error(`Draco stream has ${count} points, the container says ${container.pointCount}`);
    }
    const position = readAttribute(module, decoder, cloud, POSITION_UNIQUE_ID, 3, count);
    if (!position) throw new Error('Draco stream has no position (unique id 1)');
    for (const id of container.uniqueIds) {
      const values = readAttribute(module, decoder, cloud, id, 1, count);
      if (!values) throw new Error(`container flags say ${ATTRIBUTES_BY_UNIQUE_ID[id]} but Draco has no unique id ${id}`);
      attributes[ATTRIBUTES_BY_UNIQUE_ID[id]] = values;
    }
    return { count, position, attributes };
  } finally {
    module.destroy(cloud);
    module.destroy(decoder);
  }
}

self.onmessage = async (event) => {
  const { id, bytes } = event.data;
  try {
    const module = await draco;
    const result = decode(module, new Uint8Array(bytes));
    const transfers = [result.position.buffer, ...Object.values(result.attributes).map((a) => a.buffer)];
    self.postMessage({ id, ok: true, ...result }, transfers);
  } catch (e) {
    self.postMessage({ id, ok: false, error: e.message });
  }
};
