#!/usr/bin/env bash
# A live rig's targetless extrinsic calibration end to end (issue 6 §3-4): the simulator live on the wire with
# its calibration scene seen from a still tripod (camera edge pixels integrated over their area), the daemon
# on it with a rig whose T_cam_lidar is 2 deg and 6 cm off the truth (a CAD pose), then
#   thermolio-calib capture --procedure extrinsic --duration-s 10 --apply
# records 10 s of raw streams on the rig, solves them there (daemon/calib/ProcedureSolvers: capture ->
# LiDAR edges -> thermal edges -> MLE on SE(3)) and applies the proposed rig. The rig in force afterwards
# (calib-show, thermolio/calibration) must be within 0.1 deg and 1 cm per axis of the truth.
# resource-lock: gige_loopback
source "$(dirname "$0")/lib.sh"
CALIB=("$BIN/thermolio-calib")
DEV=(--device sim-rig --timeout 10)
cd "$WORK"  # the daemon's output.directory ("out") lands in the work dir

log "simulator live: calibration scene, still tripod, 10 Hz camera with edge integration"
start sim "$BIN/thermolio-sim" --scene calibration --trajectory calib-tripod --live --duration 0 \
  --truth "$WORK/truth" --thermal-rate-hz 10 --thermal-edge-integration
wait_until 20 "the simulator's truth rig" test -s "$WORK/truth/rig.yaml"
mkdir -p "$WORK/rig"
# The rig's CAD pose: the truth's T_cam_lidar rotated 2 deg about a tilted axis and moved 6 cm.
python3 "$THERMOLIO_SOURCE_DIR/tests/integration/rig_extrinsic.py" perturb "$WORK/truth/rig.yaml" "$WORK/rig/rig.yaml" \
  2.0 0.6 -0.48 0.64 0.04 -0.03 0.03 || fail "perturbing the truth rig"
grep -q "T_cam_lidar" "$WORK/rig/rig.yaml" || fail "the perturbed rig"
sed 's/frame_rate_hz: 50.0/frame_rate_hz: 10.0/; /^lio:/,/^[a-z]/ s/enabled: true/enabled: false/' \
  "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" > "$WORK/daemon.yaml"
grep -q "frame_rate_hz: 10.0" "$WORK/daemon.yaml" || fail "the daemon config's camera rate was not set"
start daemon "$BIN/thermolio-daemon" -c "$WORK/daemon.yaml" --rig "$WORK/rig/rig.yaml"
wait_until 30 "sensors streaming" bash -c "'$BIN/thermolio-ctl' status --device sim-rig --json --timeout 3 | python3 -c \"import json,sys; d=json.load(sys.stdin); s={e['name']: e for e in d['result']['sensors']}; sys.exit(0 if all(s[n]['state']=='streaming' for n in ('lidar','thermal')) else 1)\""

# error_of FILE: rotation (deg) and per-axis translation (m) of FILE's T_cam_lidar against the truth's.
error_of() { python3 "$THERMOLIO_SOURCE_DIR/tests/integration/rig_extrinsic.py" error "$1" "$WORK/truth/rig.yaml"; }
log "before: $(error_of "$WORK/rig/rig.yaml") (deg, m per axis)"

log "capture 10 s on the rig, solve there, apply"
rc=0
"${CALIB[@]}" capture --procedure extrinsic --duration-s 10 --solve-timeout-s 240 --apply "${DEV[@]}" --json \
  > "$WORK/capture.json" 2> "$WORK/capture.log" || rc=$?
expect_eq "$rc" 0 "thermolio-calib capture --apply exit code ($(tail -n 20 "$WORK/capture.log"; head -c 2000 "$WORK/capture.json"))"
"${CALIB[@]}" show "${DEV[@]}" --yaml > "$WORK/in-force.yaml" || fail "calib-show after the apply"
read -r rot ex ey ez <<< "$(error_of "$WORK/in-force.yaml")"
log "after: rotation error $rot deg, translation error $ex $ey $ez m"
python3 -c "import sys; sys.exit(0 if $rot <= 0.1 and max($ex, $ey, $ez) <= 0.01 else 1)" \
  || fail "the applied T_cam_lidar is $rot deg / ($ex, $ey, $ez) m off the truth"
grep -q "^  revision: 1$" "$WORK/rig/rig.yaml" || fail "the rig file carries revision 1"
grep -q "calib-capture extrinsic on the rig" "$WORK/rig/rig.yaml" || fail "the rig file names where it came from"
kill -0 "$(pid_of daemon)" || fail "the daemon died"

log "stop"
stop_and_wait daemon INT 10; expect_eq "$STOP_RC" 0 "daemon exit code"
stop_and_wait sim INT 10; expect_eq "$STOP_RC" 0 "simulator exit code"
log "ok"
