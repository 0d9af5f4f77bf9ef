#!/usr/bin/env bash
# Online refinement of T_cam_lidar (issue 14 §5) on the demo's overpass walk (30 s, the anomaly test's
# recording): the daemon replays it with a rig whose T_cam_lidar is 1 deg / 2 cm off the simulator's truth and
# calibration.online in apply mode; the rig it saves must be within 0.3 deg of the truth (the translation is
# held: the walk's far edges do not observe it, see common/calib/online/README.md), as revision 1 with the
# refinement's provenance. With the true rig nothing may change (no drift). A rule across the online keys is
# refused by name.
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

log "a rule across the online keys is refused by name"
rc=0
"$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --rig "$S_TRUTH/rig.yaml" --check-config \
  --set calibration.online.min_views=50 > "$WORK/check.log" 2>&1 || rc=$?
expect_eq "$rc" 2 "--check-config exit code"
grep -q "calibration.online.min_views" "$WORK/check.log" || fail "the refusal names the key: $(cat "$WORK/check.log")"
log "ok"
