#!/usr/bin/env bash
# thermolio-view's gateway against real processes (issue 12 §1, §4 and §6): two sensorless daemons on one loopback
# domain and the gateway with an operator token. GET /api/rigs lists both (objects with device_id); a command
# from the API round-trips to the right rig and its reply comes back (checked independently with thermolio-ctl);
# hostile input — path traversal, unknown API verbs and routes, a wrong or missing token, an oversize body,
# oversize, binary and malformed WebSocket messages, a frame no browser sends — gets clear errors and the
# gateway keeps serving. Then a gateway without a token is read-only, and one serving a recording of a known map
# (thermolio-test-make-map) has a timeline: a seek sends the whole model at its newest revision, and the model
# download holds the map's voxels and temperatures.
source "$(dirname "$0")/lib.sh"
VIEW="$BIN/thermolio-view"
CTL="$BIN/thermolio-ctl"

printf 'output:\n  directory: %s\n' "$WORK/rigs" > "$WORK/daemon.yaml"
for rig in rig-a rig-b; do start "$rig" "$BIN/thermolio-daemon" -c "$WORK/daemon.yaml" --device-id "$rig" --site bridge; done
# The web folder holds one app file; a secret lies beside it (what path traversal would reach).
mkdir -p "$WORK/web/js"
echo '<html>thermolio test app</html>' > "$WORK/web/index.html"
echo 'export const app = 1;' > "$WORK/web/js/app.js"
echo 'SECRET-OUTSIDE-THE-WEB-FOLDER' > "$WORK/secret.txt"
echo "  op-token-123  " > "$WORK/token"

# start_view NAME ARGS...: starts a gateway on a free port and sets PORT from the URL it prints.
start_view() {
  local name="$1"; shift
  start "$name" "$VIEW" --bind 127.0.0.1 --port 0 --web-root "$WORK/web" "$@"
  wait_until 20 "$name prints its URL" grep -q "open http://127.0.0.1:" "$WORK/$name.log"
  PORT=$(grep -o "open http://127.0.0.1:[0-9]*" "$WORK/$name.log" | head -1 | sed 's/.*://')
  URL="http://127.0.0.1:$PORT"
}
start_view view --operator-token-file "$WORK/token"
log "gateway at $URL"

# http METHOD PATH [curl args...]: sets CODE and BODY.
http() {
  local method="$1" path="$2"; shift 2
  BODY=$(curl -s --path-as-is -o - -w '\n%{http_code}' -X "$method" "$@" "$URL$path")
  CODE="${BODY##*$'\n'}"
  BODY="${BODY%$'\n'*}"
}

log "the app and the rigs"
http GET /
expect_eq "$CODE" 200 "GET /"
expect_contains "$BODY" "thermolio test app" "GET /"
wait_until 20 "two rigs in /api/rigs" bash -c "curl -s $URL/api/rigs | python3 -c 'import json,sys; sys.exit(0 if len(json.load(sys.stdin)) == 2 else 1)'"
http GET /api/rigs
expect_eq "$(echo "$BODY" | json "sorted(r['device_id'] for r in d)")" "['rig-a', 'rig-b']" "device ids"
expect_eq "$(echo "$BODY" | json "sorted(set(r['state'] for r in d))")" "['idle']" "both idle"
expect_eq "$(echo "$BODY" | json "d[0]['sensors'][0]['state']")" "not_configured" "sensor state word"
http GET /api/session
expect_eq "$(echo "$BODY" | json "(d['mode'], d['read_only'])")" "('live', False)" "session"

log "a command round-trips to one rig, and the rig says so to thermolio-ctl too"
http POST /api/rigs/rig-b/command -H "Authorization: Bearer op-token-123" -d '{"verb": "start"}'
expect_eq "$CODE" 200 "start rig-b ($BODY)"
expect_eq "$(echo "$BODY" | json "(d['ok'], d['device_id'], d['verb'])")" "(True, 'rig-b', 'start')" "start reply"
expect_contains "$(echo "$BODY" | json "d['request_id']")" "view-" "request id of the gateway's client"
expect_eq "$("$CTL" status -d rig-b --json | json "d['result']['state']")" "running" "rig-b after the page's start"
expect_eq "$("$CTL" status -d rig-a --json | json "d['result']['state']")" "idle" "rig-a untouched"
wait_until 10 "rig-b running in /api/rigs" bash -c "curl -s $URL/api/rigs | grep -q '\"device_id\":\"rig-b\"' && curl -s $URL/api/rigs | python3 -c 'import json,sys; sys.exit(0 if {r[\"device_id\"]: r[\"state\"] for r in json.load(sys.stdin)}[\"rig-b\"] == \"running\" else 1)'"
http POST /api/rigs/rig-b/command -H "Authorization: Bearer op-token-123" -d '{"verb": "save", "arguments": {"name": "pier-3"}}'
expect_eq "$CODE" 200 "save ($BODY)"
expect_eq "$(echo "$BODY" | json "d['ok']")" "True" "save ok"
[[ -d "$WORK/rigs/pier-3" ]] || fail "save name=pier-3 made no folder $WORK/rigs/pier-3 ($(ls "$WORK/rigs" 2>&1))"
http POST /api/rigs/rig-b/command -H "Authorization: Bearer op-token-123" -d '{"verb": "stop"}'
expect_eq "$(echo "$BODY" | json "d['ok']")" "True" "stop"

log "hostile HTTP: every refusal is a JSON error naming the problem"
check_error() {  # EXPECTED_CODE WHAT TEXT
  expect_eq "$CODE" "$1" "$2 ($BODY)"
  expect_contains "$(echo "$BODY" | json "d['error']")" "$3" "$2"
}
http POST /api/rigs/rig-a/command -d '{"verb": "start"}'
check_error 401 "no token" "needs the operator token"
http POST /api/rigs/rig-a/command -H "Authorization: Bearer wrong" -d '{"verb": "start"}'
check_error 401 "wrong token" "wrong operator token"
http POST /api/rigs/rig-a/command -H "Authorization: Bearer op-token-123" -d '{"verb": "shutdown"}'
check_error 400 "shutdown from a page" 'unknown verb "shutdown"'
http POST /api/rigs/rig-a/command -H "Authorization: Bearer op-token-123" -d '{"verb": "set-param", "arguments": {"x": "1"}}'
check_error 400 "set-param from a page" "unknown verb"
http POST /api/rigs/rig-a/command -H "Authorization: Bearer op-token-123" -d '{"verb": "save", "arguments": {"trajectory": "/etc/x"}}'
check_error 400 "an argument the page may not send" 'no argument "trajectory"'
http POST /api/rigs/rig-a/command -H "Authorization: Bearer op-token-123" -d '{"verb": '
check_error 400 "malformed JSON" "not JSON"
http POST /api/rigs/nobody/command -H "Authorization: Bearer op-token-123" -d '{"verb": "start"}'
check_error 404 "unknown rig" 'no rig "nobody"'
head -c 100000 /dev/zero | tr '\0' 'x' > "$WORK/big.txt"
http POST /api/rigs/rig-a/command -H "Authorization: Bearer op-token-123" --data-binary "@$WORK/big.txt"
check_error 413 "a 100 kB body" "body limit"
http GET /api/rigs/rig-a/erase
check_error 404 "unknown API route" "no API"
http DELETE /api/rigs
check_error 405 "DELETE" "GET only"
for path in "/../secret.txt" "/js/../../secret.txt" "/%2e%2e/secret.txt" "/..%2fsecret.txt" "/%2E%2E%5Csecret.txt" \
            "/js/%2e%2e/%2e%2e/secret.txt" "/index.html%00.js"; do
  http GET "$path"
  expect_eq "$CODE" 400 "GET $path"
  [[ "$BODY" != *SECRET* ]] || fail "GET $path returned the file outside the web folder"
done
http GET /nothing.js
expect_eq "$CODE" 404 "a missing file"

log "hostile WebSocket input; the gateway keeps serving"
python3 - "$PORT" <<'PY' || fail "WebSocket checks (above)"
import sys, json
from ws_client import Page, Closed
port = int(sys.argv[1])
p = Page(port)
assert p.status_line.startswith("HTTP/1.1 101"), p.status_line
hello, _ = p.message()
assert hello["type"] == "hello" and hello["mode"] == "live" and hello["read_only"] is False, hello
errors = []
p.send("this is not json")
p.send_json({"type": "format-disk"})
p.send_json({"type": "seek", "position_ns": 5})   # live: no timeline
p.send(b"\x00\x01binary", opcode=2)
p.send_json({"type": "ping", "t": 42})
seen = p.until(lambda h, _: h["type"] == "pong")
errors = [h["message"] for h, _ in seen if h["type"] == "error"]
print("errors:", errors)
assert len(errors) == 4, errors
assert any("JSON object" in e for e in errors) and any('"format-disk"' in e for e in errors), errors
assert any("recordings" in e for e in errors) and any("binary" in e for e in errors), errors
assert seen[-1][0]["t"] == 42
rigs = [h for h, _ in seen if h["type"] == "rigs"]
assert rigs and sorted(r["device_id"] for r in rigs[0]["rigs"]) == ["rig-a", "rig-b"], rigs
# Oversize: 100 kB in one message (the limit is 64 KiB): closed with 1009.
p.send("x" * 100_000)
try:
    p.until(lambda h, _: False, timeout=10)
    raise AssertionError("an oversize message did not close the socket")
except Closed as c:
    assert c.code == 1009, f"close code {c.code}"
    print("oversize: closed with", c.code)
# An unmasked frame (only servers send those): a protocol error closes this socket only.
q = Page(port)
q.message()
q.send("hello", mask=False)
try:
    q.until(lambda h, _: False, timeout=10)
    raise AssertionError("an unmasked frame was accepted")
except (Closed, ConnectionError) as c:
    print("unmasked frame:", c)
# A page that only asks for rig-a sees rig-a only, and the gateway is still there for it.
r = Page(port, "/ws?rig=rig-a")
h, _ = r.message()
assert h["rig"] == "rig-a", h
seen = r.until(lambda h, _: h["type"] == "health")
assert all(h.get("device_id", "rig-a") == "rig-a" for h, _ in seen if h["type"] == "health"), seen
r.close()
PY
http GET /api/rigs
expect_eq "$CODE" 200 "the gateway still answers after hostile input"
kill -0 "$(pid_of view)" || fail "the gateway died"

log "a gateway without a token is read-only"
start_view view_ro
http POST /api/rigs/rig-a/command -H "Authorization: Bearer op-token-123" -d '{"verb": "start"}'
check_error 403 "read-only gateway" "read-only"
http GET /api/session
expect_eq "$(echo "$BODY" | json "d['read_only']")" "True" "read-only session"
stop_and_wait view_ro INT 10
expect_eq "$STOP_RC" 0 "read-only gateway exit code on SIGINT"

log "a recording: timeline, seek, the whole model at its newest revision, the model download"
"$BIN/thermolio-test-make-map" --map "$WORK/map.tlmap" --recording "$WORK/tiles.mcap" > "$WORK/make-map.log" 2>&1 \
  || fail "thermolio-test-make-map: $(tail -3 "$WORK/make-map.log")"
start_view view_rec --recording "$WORK/tiles.mcap" --paused
http GET /api/session
expect_eq "$(echo "$BODY" | json "d['mode']")" "recording" "recording session"
python3 - "$PORT" <<'PY' || fail "recording checks (above)"
import sys
from ws_client import Page
p = Page(int(sys.argv[1]))
hello, _ = p.message()
t = hello["timeline"]
assert hello["mode"] == "recording" and t["playing"] is False and t["start_ns"] < t["end_ns"], hello
# What the page gets on connect: the model as of the start (paused there).
p.until(lambda h, _: h["type"] == "model" and h["phase"] == "end")
p.send_json({"type": "seek", "position_ns": t["end_ns"]})
p.until(lambda h, _: h["type"] == "model" and h["phase"] == "begin")
seen = p.until(lambda h, _: h["type"] == "model" and h["phase"] == "end")
end = seen[-1][0]
tiles = []
for h, payload in seen:
    if h["type"] == "tile":
        tiles.append(h)
        assert payload[:4] == b"TLCD", payload[:8]
assert len(tiles) == end["tiles"], (len(tiles), end)
assert {h["revision"] for h in tiles} == {2}, {h["revision"] for h in tiles}
assert sum(h["voxel_count"] for h in tiles) > 1000
print(f"seek to the end: {len(tiles)} tiles, {sum(h['voxel_count'] for h in tiles)} voxels, revision 2")
p.send_json({"type": "play", "rate": 1000})
seen = p.until(lambda h, _: h["type"] == "error")
assert "rate" in seen[-1][0]["message"], seen[-1]
PY
curl -s -f -o "$WORK/model.ply" "$URL/api/rigs/itest-rig/model.ply" || fail "GET model.ply"
python3 - "$WORK/model.ply" <<'PY' || fail "model download content (above)"
# Read with Python's struct, not with our own PLY reader.
import struct, sys
data = open(sys.argv[1], 'rb').read()
end = data.index(b'end_header\n') + len(b'end_header\n')
header = data[:end].decode().splitlines()
assert header[:2] == ['ply', 'format binary_little_endian 1.0'], header[:2]
count = next(int(l.split()[2]) for l in header if l.startswith('element vertex'))
types = {'float': 'f', 'double': 'd', 'uint': 'I', 'uchar': 'B', 'int': 'i', 'ushort': 'H'}
props = [(l.split()[2], types[l.split()[1]]) for l in header if l.startswith('property')]
names = [n for n, _ in props]
fmt = '<' + ''.join(t for _, t in props)
size = struct.calcsize(fmt)
assert len(data) - end == count * size, (count, size, len(data) - end)
t_index = names.index('temperature')
temps = sorted(struct.unpack_from(fmt, data, end + i * size)[t_index] for i in range(count))
hot = [t for t in temps if t > 30]
print(f"{count} voxels, {len(hot)} hot, median {temps[count // 2]:.2f} degC")
# The map: 15000 voxels, a 15 degC wall with a 35 degC patch (revision 2; revision 1 was 0 degC everywhere).
assert count == 15000, count
assert abs(temps[count // 2] - 15.0) < 0.05, temps[count // 2]
assert hot and abs(hot[len(hot) // 2] - 35.0) < 0.05, hot[:5]
assert min(temps) > 10, min(temps)
PY
# Back to the start: the model as it was then (revision 1, 0 degC everywhere) replaces the final one.
python3 - "$PORT" <<'PY' || fail "seek back (above)"
import sys
from ws_client import Page
p = Page(int(sys.argv[1]))
t = p.message()[0]["timeline"]
p.send_json({"type": "seek", "position_ns": t["start_ns"]})
p.until(lambda h, _: h["type"] == "timeline" and h["position_ns"] == t["start_ns"])
PY
curl -s -f -o "$WORK/model-start.ply" "$URL/api/rigs/itest-rig/model.ply" || fail "GET model.ply after the seek back"
python3 - "$WORK/model-start.ply" <<'PY' || fail "the model after the seek back (above)"
import struct, sys
data = open(sys.argv[1], 'rb').read()
end = data.index(b'end_header\n') + len(b'end_header\n')
header = data[:end].decode().splitlines()
props = [l.split() for l in header if l.startswith('property')]
fmt = '<' + ''.join({'float': 'f', 'double': 'd', 'uint': 'I', 'uchar': 'B'}[p[1]] for p in props)
t_index = [p[2] for p in props].index('temperature')
size = struct.calcsize(fmt)
temps = [struct.unpack_from(fmt, data, end + i * size)[t_index] for i in range((len(data) - end) // size)]
assert len(temps) == 15000 and max(abs(t) for t in temps) < 0.01, (len(temps), max(temps))
print("after the seek back: 15000 voxels at 0 degC (revision 1)")
PY
stop_and_wait view_rec INT 10
expect_eq "$STOP_RC" 0 "recording gateway exit code on SIGINT"
kill -0 "$(pid_of view)" || fail "the first gateway died"
stop_and_wait view TERM 10
expect_eq "$STOP_RC" 0 "gateway exit code on SIGTERM"
log "ok"
