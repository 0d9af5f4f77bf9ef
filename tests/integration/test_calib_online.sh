#!/usr/bin/env bash
# Online refinement of T_cam_lidar (issue 14 §5) on the demo's overpass walk (30 s, the anomaly test's
# recording): the daemon replays it with a rig whose T_cam_lidar is 1 deg / 2 cm off the simulator's truth and
# calibration.online in apply mode; the rig it saves must be within 0.3 deg of the truth (the translation is
# held: the walk's far edges do not observe it, see common/calib/online/README.md), as revision 1 with the
# refinement's provenance. With the true rig nothing may change (no drift). Then the operator's path on a live
# daemon (the replay at real time, mode propose): `thermolio-calib show` lists the proposal, `accept-online`
# puts it in force, `rollback` takes it back. A rule across the online keys is refused by name.
# timeout-s: 400
source "$(dirname "$0")/lib.sh"

session_fixture S overpass-walk-30s --scene overpass --trajectory walk --duration 30 --thermal-rate-hz 10 --seed 3
RIG_ERROR=(python3 "$THERMOLIO_SOURCE_DIR/tests/integration/rig_extrinsic.py" error)

# replay NAME RIG MODE: the daemon replays the walk with RIG (a copy: the daemon writes what it puts in force
# into the rig file) and saves the session into $WORK/NAME.
replay() {
  local name="$1" rig="$2" mode="$3"
  mkdir -p "$WORK/$name" && cp "$rig" "$WORK/$name/rig.yaml"
  "$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --rig "$WORK/$name/rig.yaml" \
    --replay "$S_MCAP" --save-out "$WORK/$name/session" --set calibration.online.enabled=true \
    --set "calibration.online.mode=$mode" > "$WORK/$name.log" 2>&1 || fail "$name: daemon: $(tail -5 "$WORK/$name.log")"
  grep "calibration.online" "$WORK/$name.log" | sed 's/.*thermolio-daemon\] //' >&2
}

python3 "$THERMOLIO_SOURCE_DIR/tests/integration/rig_extrinsic.py" perturb "$S_TRUTH/rig.yaml" "$WORK/off.yaml" \
  1.0 0.6 -0.48 0.64 0.012 -0.010 0.012 || fail "perturbing the rig"
log "the wrong rig against the truth: $("${RIG_ERROR[@]}" "$WORK/off.yaml" "$S_TRUTH/rig.yaml") (deg, |m| per axis)"

log "replay with the wrong rig, calibration.online.mode apply"
replay off "$WORK/off.yaml" apply
read -r rot ex ey ez <<< "$("${RIG_ERROR[@]}" "$WORK/off/session/rig.yaml" "$S_TRUTH/rig.yaml")"
log "the saved rig against the truth: rotation $rot deg, translation $ex $ey $ez m"
python3 -c "import sys; sys.exit(0 if $rot <= 0.3 else 1)" || fail "the refined T_cam_lidar is $rot deg off the truth"
python3 - "$WORK/off/session/rig.yaml" "$WORK/off/rig.yaml.previous" <<'PY' || fail "the refined rig's provenance"
import sys, yaml
rig = yaml.safe_load(open(sys.argv[1]))["calibration"]
assert rig["revision"] == 1, rig
assert rig["source"].startswith("online refinement from"), rig
assert rig["applied_by"] == "calibration.online", rig
assert rig["replaces_revision"] == 0, rig
previous = yaml.safe_load(open(sys.argv[2]))
assert previous.get("calibration", {}).get("revision", 0) == 0, "the replaced rig is kept beside the file"
PY
grep -q "calib-accept-online: calibration revision 1 in force" "$WORK/off.log" || fail "the daemon's log names the change"

log "replay with the true rig: nothing may change"
replay right "$S_TRUTH/rig.yaml" apply
read -r rot ex ey ez <<< "$("${RIG_ERROR[@]}" "$WORK/right/session/rig.yaml" "$S_TRUTH/rig.yaml")"
expect_eq "$rot $ex $ey $ez" "0.0000 0.0000 0.0000 0.0000" "the true rig after the replay"
grep -q "calibration: calib-accept-online" "$WORK/right.log" && fail "a right rig was changed"
grep -Eq "calibration.online: [0-9]+ frames taken .* [1-9][0-9]* solves" "$WORK/right.log" \
  || fail "the refinement never solved on the true rig: $(grep 'calibration.online' "$WORK/right.log")"

log "live, mode propose: the proposal waits for thermolio-calib accept-online"
CALIB=("$BIN/thermolio-calib")
DEV=(--device sim-rig --timeout 10)
mkdir -p "$WORK/live" && cp "$WORK/off.yaml" "$WORK/live/rig.yaml"
(cd "$WORK/live" && exec "$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" \
  --rig "$WORK/live/rig.yaml" --replay "$S_MCAP" --replay-rate 1 --set calibration.online.enabled=true) \
  > "$WORK/live.log" 2>&1 &
BG_PIDS[live]=$!
proposal() { "${CALIB[@]}" show "${DEV[@]}" --json 2>/dev/null | python3 -c \
  "import json,sys; d=json.load(sys.stdin); p=d.get('online_proposal'); sys.exit(0 if p else 1)"; }
wait_until 90 "an online proposal in calib-show" proposal
"${CALIB[@]}" show "${DEV[@]}" --json > "$WORK/live-show.json" || fail "calib-show"
python3 - "$WORK/live-show.json" <<'PY' || fail "calib-show before the accept: $(head -c 1500 "$WORK/live-show.json")"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["revision"] == 0, "held, not applied"
p = d["online_proposal"]
assert p["summary"].startswith("online refinement from"), p
assert p["based_on_revision"] == 0 and p["details"]["views"] >= 4, p
assert d["online"]["mode"] == "propose" and d["online"]["proposals"] >= 1, d["online"]
PY
rc=0; "${CALIB[@]}" accept-online "${DEV[@]}" --json > "$WORK/accept.json" || rc=$?
expect_eq "$rc" 0 "accept-online exit code ($(cat "$WORK/accept.json"))"
"${CALIB[@]}" show "${DEV[@]}" --yaml > "$WORK/live-in-force.yaml" || fail "calib-show --yaml"
read -r rot ex ey ez <<< "$("${RIG_ERROR[@]}" "$WORK/live-in-force.yaml" "$S_TRUTH/rig.yaml")"
log "accepted: rotation $rot deg off the truth"
python3 -c "import sys; sys.exit(0 if $rot <= 0.3 else 1)" || fail "the accepted T_cam_lidar is $rot deg off the truth"
python3 - "$WORK/live-in-force.yaml" <<'PY' || fail "the accepted rig's provenance: $(grep -A6 '^calibration:' "$WORK/live-in-force.yaml")"
import sys, yaml
c = yaml.safe_load(open(sys.argv[1]))["calibration"]
assert c["revision"] == 1 and c["replaces_revision"] == 0, c
assert c["source"].startswith("online refinement from"), c
assert c["applied_by"] and c["applied_by"] != "calibration.online", "the client that accepted it: %r" % c
PY
rc=0; "${CALIB[@]}" accept-online "${DEV[@]}" > /dev/null 2> "$WORK/again.err" || rc=$?
[[ "$rc" != 0 ]] || fail "a second accept-online was accepted"
grep -q "no online proposal" "$WORK/again.err" || fail "the refusal says why: $(cat "$WORK/again.err")"
"${CALIB[@]}" rollback "${DEV[@]}" > /dev/null || fail "rollback"
"${CALIB[@]}" show "${DEV[@]}" --yaml > "$WORK/live-back.yaml" || fail "calib-show after the rollback"
read -r rot ex ey ez <<< "$("${RIG_ERROR[@]}" "$WORK/live-back.yaml" "$S_TRUTH/rig.yaml")"
expect_eq "$rot" "1.0000" "the rollback brings the wrong rig back (deg off the truth)"
stop_and_wait live INT 30

log "a rule across the online keys is refused by name"
rc=0
"$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --rig "$S_TRUTH/rig.yaml" --check-config \
  --set calibration.online.min_views=50 > "$WORK/check.log" 2>&1 || rc=$?
expect_eq "$rc" 2 "--check-config exit code"
grep -q "calibration.online.min_views" "$WORK/check.log" || fail "the refusal names the key: $(cat "$WORK/check.log")"
log "ok"
