#!/usr/bin/env bash
# thermolio-sim --record (the issue's command-line contract, shortened): the MCAP file is complete and every
# message decodes as Foxglove decodes it (independent readers); the same seed gives the same bytes; the
# ground truth folder holds a TUM trajectory and the rig; the true-temperature query answers. Then the
# daemon replays the recording (--replay, started by `thermolio-ctl start`) and a recorder records what it
# publishes: the raw samples equal the simulator's byte for byte, and a second replay gives the same output.
source "$(dirname "$0")/lib.sh"
READER="$THERMOLIO_SOURCE_DIR/tests/mcap-reader"
[[ -d "$READER/node_modules" ]] || fail "tests/mcap-reader/node_modules missing: run deploy/install-deps.sh"
RAW=thermolio/raw/lidar,thermolio/raw/imu,thermolio/raw/thermal

SIM=("$BIN/thermolio-sim" --scene overpass --trajectory walk --duration 2 --thermal-rate-hz 10 --seed 5)
log "record twice with the same seed"
"${SIM[@]}" --record "$WORK/a.mcap" > "$WORK/sim-a.log" 2>&1 || fail "thermolio-sim --record: $(tail -5 "$WORK/sim-a.log")"
"${SIM[@]}" --record "$WORK/b.mcap" --truth "$WORK/b-truth" > "$WORK/sim-b.log" 2>&1 || fail "second record"
cmp -s "$WORK/a.mcap" "$WORK/b.mcap" || fail "same seed, different files"
"${SIM[@]:0:${#SIM[@]}-1}" 6 --record "$WORK/c.mcap" > "$WORK/sim-c.log" 2>&1 || fail "third record"
cmp -s "$WORK/a.mcap" "$WORK/c.mcap" && fail "another seed gave the same file"

log "independent readers: complete, counts as simulated, every message decodes"
node "$READER/check-mcap.mjs" "$WORK/a.mcap" --json > "$WORK/check.json" || fail "@mcap/core: $(head -c 1500 "$WORK/check.json")"
count() { json "d['files'][0]['topics']['thermolio/raw/$1']['messageCount']" < "$WORK/check.json"; }
# 2 s of an Avia (240 000 points/s in 96-point packets), its 200 Hz IMU and 10 Hz frames.
expect_eq "$(count lidar)" 5000 "raw/lidar packets"
expect_eq "$(count imu)" 400 "raw/imu samples"
expect_eq "$(count thermal)" 20 "raw/thermal frames"
node "$READER/decode-mcap.mjs" "$WORK/a.mcap" --json > "$WORK/decode.json" || fail "omgidl decoding: $(head -c 1500 "$WORK/decode.json")"
expect_eq "$(json "d[0]['topics']['thermolio/raw/thermal']['first']['width']" < "$WORK/decode.json")" 640 "frame width"
expect_eq "$(json "d[0]['topics']['thermolio/raw/thermal']['first']['pixel_format']" < "$WORK/decode.json")" Mono16 "pixel format"
expect_eq "$(json "d[0]['topics']['thermolio/raw/lidar']['first']['sensor_model']" < "$WORK/decode.json")" avia "LiDAR model"
expect_eq "$(json "len(d[0]['topics']['thermolio/raw/lidar']['first']['packet'])" < "$WORK/decode.json")" 1362 "type-2 packet size"
# At rest on a level floor an IMU reads about +1 g up; walking adds < 0.5 g.
z="$(json "d[0]['topics']['thermolio/raw/imu']['first']['linear_acceleration_g']['z']" < "$WORK/decode.json")"
python3 -c "import sys; sys.exit(0 if 0.5 < $z < 1.5 else 1)" || fail "IMU z acceleration $z g"

log "ground truth"
truth="$WORK/a.mcap.truth"
for f in trajectory.tum rig.yaml clocks.yaml run.yaml scene.yaml trajectory.yaml; do [[ -s "$truth/$f" ]] || fail "no $truth/$f"; done
poses=$(grep -vc '^#' "$truth/trajectory.tum")
expect_eq "$poses" 400 "TUM poses at 200 Hz for 2 s"
python3 - "$truth/trajectory.tum" <<'PY' || fail "trajectory.tum is not TUM"
import math, sys
rows = [l.split() for l in open(sys.argv[1]) if not l.startswith('#')]
assert all(len(r) == 8 for r in rows), "8 fields"
t = [float(r[0]) for r in rows]
assert all(b > a for a, b in zip(t, t[1:])), "increasing stamps"
assert all(abs(math.sqrt(sum(float(x) ** 2 for x in r[4:])) - 1) < 1e-9 for r in rows), "unit quaternions"
# walk.yaml starts with a 2 s still hold (start_hold_s) for the LIO's initialisation: hand tremor only,
# millimetres, yet not frozen.
d = math.dist([float(x) for x in rows[0][1:4]], [float(x) for x in rows[-1][1:4]])
assert 1e-5 < d < 0.01, f"moved {d} m during the hold"
PY
epoch=$(awk '/^epoch_ns:/{print $2}' "$truth/run.yaml")
[[ "$epoch" =~ ^[0-9]+$ ]] || fail "run.yaml has no epoch_ns"
# The deck's underside at noon-ish, and a point in the open air (no surface within 5 cm).
answer="$(printf '%s 0 3 5.0\n%s 0 3 3.0\n' "$epoch" "$epoch" | "$BIN/thermolio-sim" truth-temperature --truth "$truth")"
row=$(echo "$answer" | grep -v '^#' | head -1)
temp=$(echo "$row" | awk '{print $5}')
python3 -c "import sys; sys.exit(0 if 15 < $temp < 60 else 1)" || fail "deck underside temperature: $row"
expect_contains "$(echo "$answer" | grep -v '^#' | sed -n 2p)" "nan" "a point in the air has no temperature"

log "replay through the daemon, twice; the raw topics it publishes equal the recording's"
node "$READER/hash-mcap.mjs" "$WORK/a.mcap" --topics "$RAW" > "$WORK/hash-sim.json"
# Without --topics every topic is digested, the raw ones as with it.
node "$READER/hash-mcap.mjs" "$WORK/a.mcap" > "$WORK/hash-all.json" || fail "hash of every topic"
python3 - "$WORK/hash-all.json" "$WORK/hash-sim.json" "$RAW" <<'PY' || fail "every-topic digest vs the raw topics' digest"
import json, sys
every, raw = (json.load(open(p)) for p in sys.argv[1:3])
assert all(every[t] == raw[t] for t in sys.argv[3].split(",")), (every, raw)
PY
for run in 1 2; do
  start rec$run "$BIN/thermolio-record" --output "$WORK/replay$run" --topics raw/lidar,raw/imu,raw/thermal --status-interval-s 0
  start daemon$run "$BIN/thermolio-daemon" --config /dev/null --device-id sim-rig --rig "$truth/rig.yaml" --replay "$WORK/a.mcap" \
    --replay-rate 0 --raw --exit-when-done
  wait_until 20 "daemon $run answers" "$BIN/thermolio-ctl" status --device sim-rig --timeout 2
  sleep 1  # the recorder's readers match the daemon's raw writers
  "$BIN/thermolio-ctl" start --device sim-rig --timeout 5 > "$WORK/start$run.txt" || fail "ctl start: $(cat "$WORK/start$run.txt")"
  wait_exit daemon$run 120; expect_eq "$STOP_RC" 0 "daemon $run exits when the replay is done"
  sleep 1
  stop_and_wait rec$run INT 10; expect_eq "$STOP_RC" 0 "recorder $run"
  f=("$WORK"/replay$run/*.mcap)
  node "$READER/hash-mcap.mjs" "${f[0]}" --topics "$RAW" > "$WORK/hash-replay$run.json" || fail "hash replay $run"
done
expect_eq "$(cat "$WORK/hash-replay1.json")" "$(cat "$WORK/hash-sim.json")" "replayed raw samples vs the simulator's"
expect_eq "$(cat "$WORK/hash-replay2.json")" "$(cat "$WORK/hash-replay1.json")" "second replay vs first"
log "ok"
