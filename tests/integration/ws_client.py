"""A deliberately raw WebSocket client (RFC 6455) for the gateway tests: it can send what no browser sends
(oversize, binary, unmasked or malformed frames), and it reads the gateway's frames as PROTOCOL.md defines
them (text: JSON; binary: u32 LE header length, JSON header, payload). The well-behaved client of the tests
is the real browser (tests/browser); this one is for hostile input and for counting bytes."""
import base64
import json
import os
import socket
import struct
import time


class Closed(Exception):
    def __init__(self, code, reason):
        super().__init__(f"closed by the server: {code} {reason}")
        self.code = code
        self.reason = reason


class Page:
    def __init__(self, port, path="/ws", host="127.0.0.1", timeout=10.0):
        self.sock = socket.create_connection((host, port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {path} HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
        buf = b""
        while b"\r\n\r\n" not in buf:
            data = self.sock.recv(4096)
            if not data:
                raise ConnectionError("the server closed during the handshake")
            buf += data
        head, self.rest = buf.split(b"\r\n\r\n", 1)
        self.status_line = head.split(b"\r\n")[0].decode()
        self.bytes_received = 0

    def _exact(self, n):
        while len(self.rest) < n:
            data = self.sock.recv(1 << 20)
            if not data:
                raise ConnectionError("connection closed")
            self.rest += data
        out, self.rest = self.rest[:n], self.rest[n:]
        return out

    def frame(self):
        """(opcode, payload) of the next whole message."""
        b0, b1 = self._exact(2)
        n = b1 & 127
        if n == 126:
            n = struct.unpack(">H", self._exact(2))[0]
        elif n == 127:
            n = struct.unpack(">Q", self._exact(8))[0]
        payload = self._exact(n)
        self.bytes_received += n
        op = b0 & 15
        if op == 8:
            code = struct.unpack(">H", payload[:2])[0] if len(payload) >= 2 else None
            raise Closed(code, payload[2:].decode(errors="replace"))
        if op == 9:  # ping: answer it, as a browser does
            self.send(payload, opcode=10)
            return self.frame()
        return op, payload

    def message(self):
        """The next text or binary message as (header dict, payload bytes)."""
        op, payload = self.frame()
        if op == 1:
            return json.loads(payload), b""
        if op == 2:
            n = struct.unpack("<I", payload[:4])[0]
            return json.loads(payload[4:4 + n]), payload[4 + n:]
        raise ValueError(f"unexpected opcode {op}")

    def until(self, predicate, timeout=20.0):
        """Reads messages until predicate(header, payload) holds; returns every message read."""
        seen = []
        deadline = time.time() + timeout
        while time.time() < deadline:
            self.sock.settimeout(max(0.1, deadline - time.time()))
            m = self.message()
            seen.append(m)
            if predicate(*m):
                return seen
        raise TimeoutError(f"condition not met in {timeout} s; types seen: "
                           f"{sorted(set(h.get('type') for h, _ in seen))}")

    def send(self, data, opcode=1, mask=True, fin=True):
        if isinstance(data, str):
            data = data.encode()
        header = bytes([(0x80 if fin else 0) | opcode])
        m = 0x80 if mask else 0
        if len(data) < 126:
            header += bytes([m | len(data)])
        elif len(data) < 65536:
            header += bytes([m | 126]) + struct.pack(">H", len(data))
        else:
            header += bytes([m | 127]) + struct.pack(">Q", len(data))
        if mask:
            key = os.urandom(4)
            data = bytes(b ^ key[i % 4] for i, b in enumerate(data))
            header += key
        self.sock.sendall(header + data)

    def send_json(self, obj):
        self.send(json.dumps(obj))

    def close(self):
        try:
            self.send(struct.pack(">H", 1000), opcode=8)
        except OSError:
            pass
        self.sock.close()
