// The page's one WebSocket to the gateway (clients/view/PROTOCOL.md). A tablet walks in and out of Wi-Fi, so
// the socket reconnects by itself with a growing, jittered delay, and a socket that stops answering pings is
// treated as dropped even when the browser has not noticed yet.

export const PROTOCOL_VERSION = 1;

const textDecoder = new TextDecoder();

// Binary frame: u32 LE header length H, H bytes of JSON header, then the payload. Returns {header, payload}
// with payload a view into `buffer` (no copy); throws naming what was wrong.
export function parseBinaryFrame(buffer) {
  if (buffer.byteLength < 4) throw new Error(`binary frame of ${buffer.byteLength} bytes: shorter than its length field`);
  const headerLength = new DataView(buffer).getUint32(0, true);
  if (headerLength > buffer.byteLength - 4) {
    throw new Error(`binary frame: header length ${headerLength} but only ${buffer.byteLength - 4} bytes follow`);
  }
  const header = JSON.parse(textDecoder.decode(new Uint8Array(buffer, 4, headerLength)));
  if (typeof header !== 'object' || header === null || typeof header.type !== 'string') {
    throw new Error('binary frame: header is not an object with a type');
  }
  return { header, payload: new Uint8Array(buffer, 4 + headerLength) };
}

export class Connection {
  // onMessage(message, payload|null) for every frame; onState(state) with 'connecting' | 'open' | 'closed'.
  constructor({ url, onMessage, onState, onError, backoff = {} }) {
    this.url = url;
    this.onMessage = onMessage;
    this.onState = onState;
    this.onError = onError ?? ((e) => console.warn(e));
    this.initialDelayMs = backoff.initialDelayMs ?? 500;
    this.maxDelayMs = backoff.maxDelayMs ?? 10000;
    this.pingIntervalMs = backoff.pingIntervalMs ?? 5000;
    this.deadAfterMs = backoff.deadAfterMs ?? 15000;
    this.delayMs = this.initialDelayMs;
    this.socket = null;
    this.state = 'closed';
    this.opens = 0;
    this.lastHeardMs = 0;
    this.rttMs = null;
    this.stopped = false;
    this.retryTimer = null;
    this.pingTimer = null;
  }

  start() {
    this.stopped = false;
    this.open();
  }

  // Closes for good (or until start()).
  stop() {
    this.stopped = true;
    clearTimeout(this.retryTimer);
    clearInterval(this.pingTimer);
    if (this.socket) this.socket.close(1000, 'page closed it');
  }

  // Reconnects at once to another URL (the fleet picker choosing a rig).
  switchTo(url) {
    this.url = url;
    this.delayMs = this.initialDelayMs;
    if (this.socket) this.socket.close(1000, 'switching rig');
    else this.open();
  }

  send(object) {
    if (this.socket && this.socket.readyState === WebSocket.OPEN) {
      this.socket.send(JSON.stringify(object));
      return true;
    }
    return false;
  }

  open() {
    clearTimeout(this.retryTimer);
    this.setState('connecting');
    let socket;
    try {
      socket = new WebSocket(this.url);
    } catch (e) {
      this.onError(new Error(`WebSocket ${this.url}: ${e.message}`));
      this.scheduleRetry();
      return;
    }
    socket.binaryType = 'arraybuffer';
    this.socket = socket;
    socket.onopen = () => {
      this.opens += 1;
      this.lastHeardMs = performance.now();
      this.setState('open');
      clearInterval(this.pingTimer);
      this.pingTimer = setInterval(() => this.ping(), this.pingIntervalMs);
    };
    socket.onmessage = (event) => this.receive(event.data);
    socket.onclose = () => {
      if (this.socket !== socket) return;
      this.socket = null;
      clearInterval(this.pingTimer);
      this.setState('closed');
      if (!this.stopped) this.scheduleRetry();
    };
    // onerror is always followed by onclose, which does the work.
    socket.onerror = () => {};
  }

  scheduleRetry() {
    const jitter = 0.75 + Math.random() * 0.5;
    const wait = Math.min(this.delayMs, this.maxDelayMs) * jitter;
    this.delayMs = Math.min(this.delayMs * 2, this.maxDelayMs);
    this.retryTimer = setTimeout(() => this.open(), wait);
  }

  ping() {
    if (performance.now() - this.lastHeardMs > this.deadAfterMs && this.socket) {
      // Silent for too long: the link is gone even if TCP has not said so.
      this.socket.close(4000, 'no answer to pings');
      return;
    }
    this.send({ type: 'ping', t: performance.now() });
  }

  receive(data) {
    this.lastHeardMs = performance.now();
    let message;
    let payload = null;
    try {
      if (typeof data === 'string') {
        message = JSON.parse(data);
        if (typeof message !== 'object' || message === null || typeof message.type !== 'string') {
          throw new Error('text frame is not an object with a type');
        }
      } else {
        ({ header: message, payload } = parseBinaryFrame(data));
      }
    } catch (e) {
      this.onError(new Error(`gateway sent a frame the page cannot read: ${e.message}`));
      return;
    }
    if (message.type === 'hello') this.delayMs = this.initialDelayMs;
    if (message.type === 'pong' && typeof message.t === 'number') this.rttMs = performance.now() - message.t;
    this.onMessage(message, payload);
  }

  setState(state) {
    if (this.state === state) return;
    this.state = state;
    this.onState(state);
  }
}

// ws://host/ws or wss://, with ?rig= when one rig is chosen.
export function socketUrl(location, rig) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  const query = rig ? `?rig=${encodeURIComponent(rig)}` : '';
  return `${scheme}//${location.host}/ws${query}`;
}
