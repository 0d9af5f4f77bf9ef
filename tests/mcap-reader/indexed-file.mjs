// What the readers here share: an MCAP file opened for @mcap/core's McapIndexedReader (its IReadable over a
// file handle, a short read an error naming the offset), and a channel schema's `omgidl` text turned into
// the message reader Foxglove uses.
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

// size: the file's size in bytes (a bigint or number); the handle's own size when left out.
export function fileReadable(handle, size) {
  return {
    size: async () => BigInt(size ?? (await handle.stat()).size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      const { bytesRead } = await handle.read(buffer, 0, buffer.length, Number(offset));
      if (bytesRead !== buffer.length) throw new Error(`short read at ${offset}: ${bytesRead} of ${length} bytes`);
      return buffer;
    },
  };
}

// Throws when the IDL does not parse.
export function omgidlMessageReader(schema) {
  return new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data)));
}
