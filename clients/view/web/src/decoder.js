// The main thread's side of the decoding worker: one promise per cloud, in the order they were sent.

export class CloudDecoder {
  constructor(workerUrl = 'decode-worker.js') {
    this.worker = new Worker(workerUrl);
    this.pending = new Map();
    this.nextId = 1;
    this.worker.onmessage = (event) => {
      const { id, ok, error, ...result } = event.data;
      const entry = this.pending.get(id);
      if (!entry) return;
      this.pending.delete(id);
      if (ok) entry.resolve(result);
      else entry.reject(new Error(error));
    };
    this.worker.onerror = (event) => {
      const error = new Error(`decoding worker failed: ${event.message}`);
      for (const entry of this.pending.values()) entry.reject(error);
      this.pending.clear();
    };
  }

  get queued() {
    return this.pending.size;
  }

  // payload: Uint8Array of the TLCD bytes (a copy is transferred, the caller's frame buffer stays intact).
  decode(payload) {
    const id = this.nextId++;
    const bytes = payload.slice().buffer;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage({ id, bytes }, [bytes]);
    });
  }
}
