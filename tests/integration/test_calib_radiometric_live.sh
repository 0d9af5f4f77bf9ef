#!/usr/bin/env bash
# The radiometric calibration of a live rig end to end (issue 6 §1 + §4) over the real DDS and wire protocols:
#   thermolio-sim --live in blackbody mode: the GigE camera looks at the simulated extended blackbody stepping
#                 through 26 (a warm-up the capture may cut), 30..50 C in 4 C steps, 10 s each (source time
#                 constant 0.5 s); the LiDAR and IMU go on in the scene; the controller's schedule
#                 (blackbody-schedule.csv, UTC windows) in its truth folder
#   the daemon    on it (deploy/config/sim.yaml with the camera at 5 Hz and no LIO), raw topics on
#   thermolio-calib radiometric --live --references schedule.csv: the daemon records the series through
#                 calib-capture, the MCAP it names is cut by the schedule and calibrated; scored against the
#                 simulator's truth rig (the camera's true response, K and B)
# Expected: the set points the capture covers whole (at least 5 of 30..50) settle, validation (38, 46) within
# 0.1 C, the fit within 0.1 C of the truth over its range, --write-rig writes the rig with the new radiometry.
# The run takes its drift-test window from a --config file (radiometric.settle.window_s 3 s: the set points
# dwell 10 s, the default window is 60 s).
# resource-lock: gige_loopback
# (GigE Vision's GVCP port 3956 and the Livox ports 55000/65000 on 127.0.0.1 are fixed: one user at a time.)
source "$(dirname "$0")/lib.sh"
CALIB=("$BIN/thermolio-calib")
cd "$WORK"  # the daemon's output.directory ("out") lands in the work dir

log "a --config file: --print-default-config with radiometric.settle.window_s 3 s (the dwells are 10 s)"
"${CALIB[@]}" radiometric --print-default-config | sed 's/^    window_s: 60.0$/    window_s: 3.0/' \
  > "$WORK/radiometric.yaml" || fail "--print-default-config"
grep -q "^    window_s: 3.0$" "$WORK/radiometric.yaml" || fail "no settle.window_s in $(head -c 1500 "$WORK/radiometric.yaml")"

log "simulator live in blackbody mode"
start sim "$BIN/thermolio-sim" --scene overpass --live --duration 0 --truth "$WORK/truth" --thermal-rate-hz 5 \
  --blackbody-set-points 26,30:4:50 --blackbody-dwell-s 10 --blackbody-time-constant-s 0.5
wait_until 20 "the simulator's truth rig and schedule" test -s "$WORK/truth/blackbody-schedule.csv"
SCHEDULE="$WORK/truth/blackbody-schedule.csv"
expect_eq "$(head -1 "$SCHEDULE")" "start_s,end_s,temperature_c,start_utc_ns,end_utc_ns" "schedule header"
expect_eq "$(($(wc -l < "$SCHEDULE") - 1))" 7 "set points in the schedule"
mkdir -p "$WORK/rig"
cp "$WORK/truth/rig.yaml" "$WORK/rig/rig.yaml"
sed 's/frame_rate_hz: 50.0/frame_rate_hz: 5.0/; /^lio:/,/^[a-z]/ s/enabled: true/enabled: false/' \
  "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" > "$WORK/daemon.yaml"
grep -q "frame_rate_hz: 5.0" "$WORK/daemon.yaml" || fail "the daemon config's camera rate was not set"
start daemon "$BIN/thermolio-daemon" -c "$WORK/daemon.yaml" --rig "$WORK/rig/rig.yaml"
wait_until 30 "the camera streaming" bash -c "'$BIN/thermolio-ctl' status --device sim-rig --json --timeout 3 | python3 -c \"import json,sys; d=json.load(sys.stdin); s={e['name']: e for e in d['result']['sensors']}; sys.exit(0 if s['thermal']['state']=='streaming' else 1)\""

log "thermolio-calib radiometric --live: capture on the rig until the schedule ends, then calibrate"
rc=0
"${CALIB[@]}" radiometric --live --references "$SCHEDULE" --device sim-rig --timeout 10 \
  --frame-interval-s 0.5 --config "$WORK/radiometric.yaml" --validate 38,46 --truth "$WORK/truth/rig.yaml" \
  --out "$WORK/calib-out" --write-rig "$WORK/calibrated.yaml" --json > "$WORK/result.json" 2> "$WORK/calib.log" || rc=$?
expect_eq "$rc" 0 "thermolio-calib radiometric --live exit code ($(tail -n 20 "$WORK/calib.log"))"
summary=$(python3 - "$WORK/result.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))  # stdout is one JSON object
assert d["input"] == "live" and d["verdict"] == "ok" and not d["refused"], d["verdict"]
used = [w["temperature_c"] for w in d["recording"]["windows"] if w["mean_frames"] > 0]
assert len(used) >= 5 and min(used) >= 30, used  # the warm-up is cut, 30..50 whole
assert d["recording"]["schedule_clock"] == "utc"
assert d["validation_points"] == 2, d["validation_points"]
assert all(p["settled"] for p in d["measurement"]["set_points"])  # in 10 s dwells: the 3 s window of --config
assert d["max_abs_error_c"] <= 0.1, d["max_abs_error_c"]          # validation
assert d["truth"]["max_abs_error_c"] <= 0.1, d["truth"]["max_abs_error_c"]
print("set points %s, K %.3f, B %.2f, validation max |dT| %.4f C, against the truth %.4f C, %s" % (
    used, d["gain_k"], d["offset_b"], d["max_abs_error_c"], d["truth"]["max_abs_error_c"], d["capture"]["file"]))
PY
) || fail "the live calibration's result: $(head -c 1500 "$WORK/result.json")"
log "$summary"
[[ -s "$WORK/calib-out/radiometric-band.png" ]] || fail "the plot radiometric-band.png"
grep -q "gain_k" "$WORK/calibrated.yaml" || fail "--write-rig wrote no radiometry"
kill -0 "$(pid_of daemon)" || fail "the daemon died"

log "a schedule that has ended is refused before any capture"
head -2 "$SCHEDULE" > "$WORK/ended.csv"
run_rc rc "${CALIB[@]}" radiometric --live --references "$WORK/ended.csv" --device sim-rig --timeout 10
expect_eq "$rc" 2 "an ended schedule: exit code ($rc_OUT)"

log "stop"
stop_and_wait daemon INT 10; expect_eq "$STOP_RC" 0 "daemon exit code"
stop_and_wait sim INT 10; expect_eq "$STOP_RC" 0 "simulator exit code"
log "ok"
