#!/usr/bin/env bash
# Driving a live rig's calibration (issue 6 §4) over the real DDS: the simulator live on the wire, the daemon
# on it (deploy/config/sim.yaml) with --rig a copy of the simulator's truth rig, and thermolio-calib:
#   show            revision 0 from the command and from thermolio/calibration (transient local)
#   apply           revision 1 on the topic and in the file, the old file kept as RIG.previous, the fusion
#                   fusing with revision 1
#   bad rigs        malformed YAML, an unknown key, another image size, more parts than the daemon takes:
#                   refused with the reason, revision 1 stays (command, topic, file), the daemon alive
#   rollback        revision 2 with the truth's parameters back
#   capture         3 s of raw streams into an MCAP while other commands are answered (procedure intrinsic: no
#                   solver on the rig, the file is what comes back); the file reads back
#                   with @mcap/core (counts and stamps as the daemon replied) and through
#                   `thermolio-daemon --replay` (every sample delivered)
# resource-lock: gige_loopback
# (GigE Vision's GVCP port 3956 and the Livox ports 55000/65000 on 127.0.0.1 are fixed: one user at a time.)
source "$(dirname "$0")/lib.sh"
READER="$THERMOLIO_SOURCE_DIR/tests/mcap-reader"
[[ -d "$READER/node_modules" ]] || fail "tests/mcap-reader/node_modules missing: run deploy/install-deps.sh"
CALIB=("$BIN/thermolio-calib")
DEV=(--device sim-rig --timeout 10)
cd "$WORK"  # the daemon's output.directory ("out") lands in the work dir

log "simulator live; its truth rig copied for the daemon"
start sim "$BIN/thermolio-sim" --scene overpass --live --duration 0 --truth "$WORK/truth"
wait_until 20 "the simulator's truth rig" test -s "$WORK/truth/rig.yaml"
mkdir -p "$WORK/rig"
cp "$WORK/truth/rig.yaml" "$WORK/rig/rig.yaml"
RIG="$WORK/rig/rig.yaml"
start daemon "$BIN/thermolio-daemon" -c "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --rig "$RIG"

# show_json: `thermolio-calib show --json` into $WORK/show.json; fails on a non-zero exit.
show_json() { "${CALIB[@]}" show "${DEV[@]}" --json > "$WORK/show.json"; }
topic_json() { "${CALIB[@]}" show --topic "${DEV[@]}" --json > "$WORK/topic.json"; }
field() { json "$1" < "$2"; }
wait_until 30 "the daemon answers calib-show" show_json
expect_eq "$(field "d['revision']" show.json)" 0 "revision at start"
expect_eq "$(field "d['rig_file']" show.json)" "$RIG" "rig file in force"
topic_json || fail "thermolio/calibration: $(cat "$WORK/topic.json")"
expect_eq "$(field "d['version']" topic.json)" r0 "thermolio/calibration version at start"
expect_eq "$(field "d['revision']" topic.json)" 0 "thermolio/calibration revision at start"

wait_until 30 "sensors streaming" bash -c "'$BIN/thermolio-ctl' status --device sim-rig --json --timeout 3 | python3 -c \"import json,sys; d=json.load(sys.stdin); s={e['name']: e for e in d['result']['sensors']}; sys.exit(0 if all(s[n]['state']=='streaming' for n in ('lidar','imu','thermal')) else 1)\""

log "apply: a recalibrated rig (T_cam_lidar x + 5 mm, fx + 1 px, a source of its own)"
python3 - "$RIG" "$WORK/new-rig.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
def bump(key, delta, text):
    m = re.search(r"(\n\s*%s: )([-0-9.e]+)" % key, text)
    return text[:m.start(2)] + repr(float(m.group(2)) + delta) + text[m.end(2):]
text = bump("fx_px", 1.0, text)
m = re.search(r"(T_cam_lidar:\n\s*translation_m: \[)([-0-9.e]+)", text)
text = text[:m.start(2)] + repr(float(m.group(2)) + 0.005) + text[m.end(2):]
text = text.replace('version: "1"\n', 'version: "1"\ncalibration:\n  revision: 41\n  source: "integration test recalibration"\n', 1)
open(sys.argv[2], "w").write(text)
PY
run_rc rc "${CALIB[@]}" apply "$WORK/new-rig.yaml" "${DEV[@]}" --json
expect_eq "$rc" 0 "apply exit code ($rc_OUT)"
echo "$rc_OUT" > "$WORK/apply.json"
expect_eq "$(field "d['revision']" apply.json)" 1 "applied revision (the file's own 41 is not taken)"
expect_eq "$(field "d['replaces_revision']" apply.json)" 0 "replaced revision"
topic_json || fail "thermolio/calibration after apply"
expect_eq "$(field "d['version']" topic.json)" r1 "thermolio/calibration version after apply"
fx_truth=$(python3 -c "import re; print(float(re.search(r'fx_px: ([-0-9.e]+)', open('$WORK/truth/rig.yaml').read()).group(1)))")
python3 -c "import json; d=json.load(open('$WORK/topic.json')); assert abs(d['fx_px'] - ($fx_truth + 1.0)) < 1e-9, d['fx_px']" \
  || fail "thermolio/calibration carries fx + 1 px"
grep -q "^  revision: 1$" "$RIG" || fail "the rig file carries revision 1: $(head -12 "$RIG")"
grep -q 'source: "integration test recalibration"' "$RIG" || fail "the rig file keeps the applied file's source"
cmp -s "$WORK/truth/rig.yaml" "$RIG.previous" || fail "the replaced rig is kept as $RIG.previous"
fusion_at() { show_json && [[ "$(field "d['fusion_revision']" show.json)" == "$1" ]]; }
wait_until 5 "the fusion fuses with revision 1" fusion_at 1
grep -q "fusion: fusing with calibration revision 1" "$WORK/daemon.log" || fail "the fusion stage's log does not say it took revision 1"

log "bad rigs are refused with the reason; revision 1 stays"
printf 'version: "1"\nlidar: {model: [avia\n' > "$WORK/malformed.yaml"
sed 's/^lidar:/colour: "blue"\nlidar:/' "$WORK/new-rig.yaml" > "$WORK/unknown-key.yaml"
sed 's/width_px: 640/width_px: 320/; s/height_px: 512/height_px: 256/' "$WORK/new-rig.yaml" > "$WORK/small.yaml"
python3 -c "
t = open('$WORK/new-rig.yaml').read()
open('$WORK/huge.yaml', 'w').write(t + '#' * (260000 - len(t)) + '\n')"
for case in "malformed.yaml:rig_yaml" "unknown-key.yaml:colour" "small.yaml:320 x 256" "huge.yaml:at most 64 arguments"; do
  file="${case%%:*}" why="${case#*:}"
  run_rc rc "${CALIB[@]}" apply "$WORK/$file" "${DEV[@]}"
  expect_eq "$rc" 3 "apply $file: exit code ($rc_OUT)"
  expect_contains "$rc_OUT" "$why" "apply $file: the reason"
  log "  $file refused: $(echo "$rc_OUT" | head -c 200)"
done
show_json || fail "the daemon answers after the refusals"
expect_eq "$(field "d['revision']" show.json)" 1 "revision after the refusals"
topic_json && expect_eq "$(field "d['version']" topic.json)" r1 "thermolio/calibration after the refusals"
grep -q "^  revision: 1$" "$RIG" || fail "the rig file still carries revision 1"
kill -0 "$(pid_of daemon)" || fail "the daemon died"

log "rollback: the truth's parameters back, as revision 2"
run_rc rc "${CALIB[@]}" rollback "${DEV[@]}"
expect_eq "$rc" 0 "rollback exit code ($rc_OUT)"
expect_contains "$rc_OUT" "revision 2 in force" "rollback message"
topic_json || fail "thermolio/calibration after rollback"
expect_eq "$(field "d['version']" topic.json)" r2 "thermolio/calibration version after rollback"
python3 -c "import json; d=json.load(open('$WORK/topic.json')); assert abs(d['fx_px'] - $fx_truth) < 1e-9, d['fx_px']" \
  || fail "rollback restores fx"
wait_until 5 "the fusion fuses with revision 2" fusion_at 2

log "capture: 3 s of raw streams while other commands are answered"
# procedure intrinsic: the daemon only records it (no solver on the rig; an extrinsic capture of this walk
# through the overpass would be solved and refused - test_calib_extrinsic_live.sh covers that path).
"${CALIB[@]}" capture --procedure intrinsic --duration-s 3 "${DEV[@]}" --json > "$WORK/capture.json" 2> "$WORK/capture.log" &
capture_pid=$!
capturing() { show_json && [[ "$(field "(d['capture'] or {}).get('state')" show.json)" == recording ]]; }
wait_until 10 "calib-show answering while the capture records" capturing
wait "$capture_pid" || fail "capture exit code $? ($(cat "$WORK/capture.json" "$WORK/capture.log"))"
expect_eq "$(field "d['state']" capture.json)" done "capture state"
CAP="$(field "d['file']" capture.json)"
[[ -s "$CAP" ]] || fail "capture file $CAP missing"
for t in lidar imu thermal; do eval "n_$t=\$(field \"d['counts']['raw/$t']\" capture.json)"; done
log "captured $CAP: raw/lidar $n_lidar, raw/imu $n_imu, raw/thermal $n_thermal"
(( n_lidar > 2000 && n_imu > 200 && n_thermal > 10 )) || fail "too few samples for 3 s of the simulator"

log "the capture reads back: @mcap/core, then thermolio-daemon --replay"
node "$READER/check-mcap.mjs" "$CAP" --json > "$WORK/check.json" || fail "@mcap/core: $(head -c 1500 "$WORK/check.json")"
for t in lidar imu thermal; do
  expect_eq "$(field "d['files'][0]['topics']['thermolio/raw/$t']['messageCount']" check.json)" "$(eval echo \$n_$t)" "raw/$t messages in the file"
done
n=$(node "$READER/fields-mcap.mjs" "$CAP" --topic thermolio/raw/lidar --fields stamp_ns --out "$WORK/lidar.jsonl") \
  || fail "decoding raw/lidar with @foxglove/omgidl-serialization"
expect_eq "$n" "$n_lidar" "raw/lidar decoded"
python3 - "$WORK/lidar.jsonl" "$WORK/capture.json" <<'PY' || fail "first/last raw/lidar stamps vs the reply"
import json, sys
stamps = [int(json.loads(l)[0]) for l in open(sys.argv[1])]
cap = json.load(open(sys.argv[2]))
assert cap["first_stamp_ns"] <= min(stamps) and max(stamps) <= cap["last_stamp_ns"], (min(stamps), max(stamps), cap)
assert 2.0 < (max(stamps) - min(stamps)) / 1e9 < 4.0, (max(stamps) - min(stamps)) / 1e9
PY
cat > "$WORK/replay.yaml" <<YAML
device_id: "capture-replay"
pipeline: {start_on_launch: true}
lio: {enabled: false}
YAML
start replay "$BIN/thermolio-daemon" -c "$WORK/replay.yaml" --rig "$RIG" --replay "$CAP" --replay-rate 0
replayed() {
  "$BIN/thermolio-ctl" status --device capture-replay --json --timeout 3 > "$WORK/replay-status.json" || return 1
  python3 - "$WORK/replay-status.json" "$n_lidar" "$n_imu" "$n_thermal" <<'PY'
import json, sys
s = {e["name"]: e for e in json.load(open(sys.argv[1]))["result"]["sensors"]}
sys.exit(0 if [s[n]["received"] for n in ("lidar", "imu", "thermal")] == [int(v) for v in sys.argv[2:5]] else 1)
PY
}
wait_until 30 "the replay delivers every captured sample" replayed
stop_and_wait replay INT 10; expect_eq "$STOP_RC" 0 "replay daemon exit code"

log "stop"
stop_and_wait daemon INT 10; expect_eq "$STOP_RC" 0 "daemon exit code"
stop_and_wait sim INT 10; expect_eq "$STOP_RC" 0 "simulator exit code"
log "ok"
