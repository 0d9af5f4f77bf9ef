#!/usr/bin/env bash
# A drone rig: a Mid-70 (no IMU of its own) and the flight controller's IMU over MAVLink (issue 14 §2). The
# simulator serves the LiDAR and a PX4-like flight controller streaming HIGHRES_IMU to a companion port.
#  1. node-mavlink (tests/mavlink-peer, an independent MAVLink implementation generated from the XML) reads
#     that stream: every frame valid, HEARTBEAT from a PX4 autopilot, HIGHRES_IMU at 200 Hz with gravity's
#     magnitude on the still rig and increasing stamps, TIMESYNC requests answered.
#  2. The daemon with sensors.imu.driver: mavlink takes the LiDAR from the Livox emulator and the IMU from the
#     flight controller: Health has one "imu" entry, streaming, with the TIMESYNC offset; the LIO leaves
#     "waiting for IMU" and tracks.
# resource-lock: gige_loopback
# (the Livox ports 55000/65000 on 127.0.0.1 are fixed: one user at a time.)
source "$(dirname "$0")/lib.sh"
PEER="$THERMOLIO_SOURCE_DIR/tests/mavlink-peer"
[[ -d "$PEER/node_modules" ]] || fail "tests/mavlink-peer/node_modules missing: run deploy/install-deps.sh"
free_port() { python3 -c "import socket; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])"; }
SIM=("$BIN/thermolio-sim" --scene overpass --trajectory hold --lidar mid70 --imu external --live --duration 0
     --thermal-rate-hz 0)

PORT=$(free_port)
log "1. the simulator's flight controller, read by node-mavlink on port $PORT"
start sim1 "${SIM[@]}" --mavlink-port "$PORT"
sleep 1
node "$PEER/listen.mjs" --port "$PORT" --seconds 3 > "$WORK/peer.json" || fail "node-mavlink peer failed"
cat "$WORK/peer.json"
python3 - "$WORK/peer.json" <<'PY' || fail "the flight controller's stream, as node-mavlink reads it (above)"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["invalid"] == 0 and d["unknown"] == 0, d
assert d["valid"] >= 500, d
assert d["messages"].get("HEARTBEAT", 0) >= 2 and d["autopilot"] == 12 and d["system_id"] == 1, d  # PX4
assert d["messages"].get("SYSTEM_TIME", 0) >= 2, d
assert 180 <= d["imu_rate_hz"] <= 220, d
assert d["imu_time_monotonic"], d
# The rig holds still: the accelerometer measures gravity (noise and bias of the IMU model aside).
assert 9.5 <= d["acc_norm_m_s2"]["min"] and d["acc_norm_m_s2"]["max"] <= 10.1, d
assert d["timesync_answers"] >= 5 and d["timesync_round_trip_ms"] < 50, d
PY
stop_and_wait sim1 INT 10

PORT=$(free_port)
log "2. the daemon: LiDAR from the Livox emulator, IMU from the flight controller on port $PORT"
start sim2 "${SIM[@]}" --mavlink-port "$PORT" --truth "$WORK/truth"
for _ in $(seq 50); do [[ -s "$WORK/truth/rig.yaml" ]] && break; sleep 0.1; done
start daemon "$BIN/thermolio-daemon" -c "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --rig "$WORK/truth/rig.yaml" \
  --set sensors.imu.driver=mavlink --set sensors.imu.listen_address=127.0.0.1 --set "sensors.imu.listen_port=$PORT" \
  --set sensors.camera.driver=none
CTL=("$BIN/thermolio-ctl" status --device sim-rig --json --timeout 2)
status_is() {
  "${CTL[@]}" > "$WORK/status.json" 2>/dev/null || return 1
  python3 - "$1" "$WORK/status.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[2]))["result"]
s = {}
for e in d["sensors"]:
    s.setdefault(e["name"], []).append(e)
lio = d.get("lio", {})
sys.exit(0 if eval(sys.argv[1], {"s": s, "lio": lio}) else 1)
PY
}
wait_until 30 "lidar and imu streaming" status_is "s['lidar'][0]['state'] == 'streaming' and s['imu'][0]['state'] == 'streaming'"
# The rate is estimated over a window: right after the first TIMESYNC a CI run read 171 samples at 0 Hz.
wait_until 20 "the TIMESYNC offset and the IMU rate in Health" \
  status_is "'TIMESYNC offset' in s['imu'][0]['detail'] and s['imu'][0]['rate_hz'] > 100"
python3 - "$WORK/status.json" <<'PY' || fail "Health with the MAVLink IMU (above)"
import json, sys
d = json.load(open(sys.argv[1]))["result"]
imu = [e for e in d["sensors"] if e["name"] == "imu"]
print("imu:", imu)
assert len(imu) == 1, "one imu entry, the MAVLink driver's"
assert imu[0]["rate_hz"] > 100, imu
assert "PX4" in imu[0]["detail"], imu
PY
wait_until 30 "the LIO tracking on the external IMU" status_is "lio.get('status') in ('tracking', 'degenerate') and 'LiDAR-only' not in lio.get('mode', '')"
"${CTL[@]}" | python3 -c "import json,sys; d=json.load(sys.stdin)['result']; print('lio:', d.get('lio'))"
stop_and_wait daemon INT 15
stop_and_wait sim2 INT 10
log "ok"
