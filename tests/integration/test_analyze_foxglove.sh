#!/usr/bin/env bash
# thermolio-analyze foxglove on a real recording: the simulator's overpass walk replayed through the daemon
# (LIO + fusion) while thermolio-record records pose, cloud, map_tile, calibration and health; and on a
# recording of thermal preview images (thermolio-test-make-images: the daemon does not publish them yet).
# The output is checked by tests/mcap-reader/foxglove-mcap.mjs, which decodes the Foxglove channels with
# Foxglove's own published definitions (@foxglove/schemas), not with the schema text we embed, and checks
# that every original channel and message is in the output unchanged. Then: transforms world -> body ->
# lidar, camera with the calibration's values; one pose per pose message; painted scans with temperatures; the
# map; PNG and JPEG images as recorded. Bad input -> exit 2 naming it; an unwritable output -> exit 1.
source "$(dirname "$0")/lib.sh"
READER="$THERMOLIO_SOURCE_DIR/tests/mcap-reader"
[[ -d "$READER/node_modules/@foxglove/schemas" ]] || fail "tests/mcap-reader/node_modules lacks @foxglove/schemas: run deploy/install-deps.sh"
A="$BIN/thermolio-analyze"

log "record 5 s of the overpass walk, replay it through the daemon and record what it publishes"
"$BIN/thermolio-sim" --scene overpass --trajectory walk --duration 5 --thermal-rate-hz 10 --seed 5 \
  --record "$WORK/op.mcap" > "$WORK/sim.log" 2>&1 || fail "thermolio-sim --record: $(tail -3 "$WORK/sim.log")"
start rec "$BIN/thermolio-record" --output "$WORK/rec" --topics pose,cloud,map_tile,calibration,health \
  --status-interval-s 0
sleep 1  # the recorder is up before the daemon publishes (cloud is volatile)
start daemon "$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" \
  --rig "$WORK/op.mcap.truth/rig.yaml" --replay "$WORK/op.mcap" --exit-when-done
wait_exit daemon 200
expect_eq "$STOP_RC" 0 "daemon exit code after the replay"
sleep 1
stop_and_wait rec INT 10; expect_eq "$STOP_RC" 0 "recorder"
recorded=("$WORK"/rec/*.mcap)
IN="${recorded[0]}"
[[ -s "$IN" ]] || fail "the recorder wrote no file"

log "convert and check against Foxglove's definitions"
run_rc R "$A" foxglove "$IN" "$WORK/fox.mcap" --clouds thermal,lidar --map-interval-s 1
expect_eq "$R" 0 "thermolio-analyze foxglove ($R_OUT)"
expect_contains "$R_OUT" "Foxglove messages added" "summary"
node "$READER/foxglove-mcap.mjs" "$WORK/fox.mcap" --original "$IN" --json > "$WORK/fox.json" \
  || fail "foxglove-mcap.mjs: $(head -c 2500 "$WORK/fox.json")"
node "$READER/decode-mcap.mjs" "$IN" --json > "$WORK/in.json" || fail "decode-mcap.mjs of the input"
"$BIN/thermolio-record" info --json "$IN" > "$WORK/info.json" || fail "thermolio-record info"
python3 - "$WORK/fox.json" "$WORK/in.json" "$WORK/info.json" <<'PY' || fail "Foxglove channels (above)"
import json, math, sys
fox, decoded, info = (json.load(open(p)) for p in sys.argv[1:4])
t = fox["topics"]
def count(topic):
    return sum(f.get("topics", {}).get(topic, 0) for f in info)
problems = []
def check(ok, what):
    if not ok: problems.append(what)
# sim.yaml publishes only the painted scans (no foxglove/lidar_cloud then): --clouds thermal,lidar must still
# account for every recorded cloud.
for topic in ["foxglove/tf", "foxglove/pose", "foxglove/trajectory", "foxglove/thermal_cloud", "foxglove/map"]:
    check(t.get(topic, {}).get("count", 0) > 0, f"no {topic} messages: {sorted(t)}")
if problems:
    print("\n".join(problems)); sys.exit(1)
poses = count("thermolio/pose")
check(t["foxglove/pose"]["count"] == poses, f"{t['foxglove/pose']['count']} PoseInFrame for {poses} poses")
pairs = t["foxglove/tf"]["pairs"]
for pair in ["world->body", "body->lidar", "body->camera"]:
    check(pair in pairs, f"no transform {pair}: {pairs}")
check(pairs.get("world->body") == poses, f"world->body {pairs.get('world->body')} times for {poses} poses")
# body -> lidar is the calibration's lidar_to_imu as it stands (quaternion reordered x, y, z, w).
cal = decoded[0]["topics"]["thermolio/calibration"]["first"]["lidar_to_imu"]
tf = t["foxglove/tf"]["lastTransform"]["body->lidar"]
for k in "xyz":
    check(abs(tf["translation"][k] - cal["translation_m"][k]) < 1e-9, f"body->lidar translation {tf} vs {cal}")
    check(abs(tf["rotation"][k] - cal["rotation"][k]) < 1e-9 or abs(tf["rotation"][k] + cal["rotation"][k]) < 1e-9,
          f"body->lidar rotation {tf} vs {cal}")
check(t["foxglove/pose"]["frames"] == ["world"], f"pose frames {t['foxglove/pose']['frames']}")
clouds = count("thermolio/cloud")
lidar = t.get("foxglove/lidar_cloud", {"count": 0, "fields": []})
check(t["foxglove/thermal_cloud"]["count"] + lidar["count"] == clouds,
      f"{t['foxglove/thermal_cloud']['count']} + {lidar['count']} clouds for {clouds} recorded")
for topic in ["foxglove/thermal_cloud", "foxglove/map"]:
    c = t[topic]
    check(c["fields"][:4] == ["x:7@0", "y:7@4", "z:7@8", "temperature_c:7@12"], f"{topic} fields {c['fields']}")
    r = c["ranges"]["temperature_c"]
    check(-40 < r["min"] < r["max"] < 150, f"{topic} temperatures {r}")
    check(c["frames"] == ["world"], f"{topic} frames {c['frames']}")
check("temperature_c:7@12" not in lidar["fields"], "lidar scans with temperatures")
check("intensity:7@16" in t["foxglove/thermal_cloud"]["fields"], f"no intensity: {t['foxglove/thermal_cloud']['fields']}")
# The last map message holds the whole map (the daemon's log says how many voxels: checked below).
check(t["foxglove/map"]["lastPoints"] > 1000, f"last map message has {t['foxglove/map']['lastPoints']} points")
check(t["foxglove/trajectory"]["lastPoses"] >= 2, f"trajectory of {t['foxglove/trajectory']['lastPoses']} poses")
check(fox["original"]["messages"] == sum(sum(f.get("topics", {}).values()) for f in info),
      f"original {fox['original']}")
print(f"{poses} poses, {clouds} clouds, {t['foxglove/map']['count']} map messages "
      f"(last {t['foxglove/map']['lastPoints']} voxels), transforms {pairs}")
for p in problems: print(p)
sys.exit(1 if problems else 0)
PY
voxels="$(sed -n 's/.*fusion: .* map \([0-9]*\) voxels in.*/\1/p' "$WORK/daemon.log")"
expect_eq "$(json "d['topics']['foxglove/map']['lastPoints']" < "$WORK/fox.json")" "$voxels" "voxels of the last map message"

log "--map final: one map message, at the recording's start; --clouds none; rate limit"
run_rc R "$A" foxglove "$IN" "$WORK/final.mcap" --map final --clouds none -q
expect_eq "$R" 0 "--map final ($R_OUT)"
node "$READER/foxglove-mcap.mjs" "$WORK/final.mcap" --original "$IN" --json > "$WORK/final.json" \
  || fail "foxglove-mcap.mjs --map final: $(head -c 1500 "$WORK/final.json")"
python3 - "$WORK/final.json" "$WORK/fox.json" <<'PY' || fail "--map final (above)"
import json, sys
final, growing = (json.load(open(p))["topics"] for p in sys.argv[1:3])
assert final["foxglove/map"]["count"] == 1, final["foxglove/map"]["count"]
assert final["foxglove/map"]["lastPoints"] == growing["foxglove/map"]["lastPoints"], "final map != last growing map"
assert "foxglove/thermal_cloud" not in final and "foxglove/lidar_cloud" not in final, sorted(final)
PY

log "thermal images"
"$BIN/thermolio-test-make-images" --out "$WORK/images.mcap" --frames 8 > "$WORK/images.log" 2>&1 \
  || fail "thermolio-test-make-images: $(cat "$WORK/images.log")"
expect_eq "$(cat "$WORK/images.log")" "4 png, 2 jpeg, 2 png16" "images written"
run_rc R "$A" foxglove "$WORK/images.mcap" "$WORK/images-fox.mcap"
expect_eq "$R" 0 "convert the images ($R_OUT)"
expect_contains "$R_OUT" "2 thermal images of encoding 'png16' not converted" "png16 left out"
node "$READER/foxglove-mcap.mjs" "$WORK/images-fox.mcap" --original "$WORK/images.mcap" --json > "$WORK/img.json" \
  || fail "foxglove-mcap.mjs images: $(head -c 1500 "$WORK/img.json")"
python3 - "$WORK/img.json" <<'PY' || fail "images (above)"
import json, math, sys
t = json.load(open(sys.argv[1]))["topics"]
img = t["foxglove/thermal_image"]
assert img["formats"] == {"png": 4, "jpeg": 2}, img["formats"]
assert img["frames"] == ["camera"], img["frames"]
# body -> camera = T_imu_lidar * T_cam_lidar^-1 from the tool's calibration values, computed here with plain
# quaternion algebra (Hamilton, w first).
def qmul(a, b):
    aw, ax, ay, az = a; bw, bx, by, bz = b
    return (aw*bw - ax*bx - ay*by - az*bz, aw*bx + ax*bw + ay*bz - az*by,
            aw*by - ax*bz + ay*bw + az*bx, aw*bz + ax*by - ay*bx + az*bw)
def rot(q, v):
    w, x, y, z = qmul(qmul(q, (0, *v)), (q[0], -q[1], -q[2], -q[3]))
    return (x, y, z)
h = math.sqrt(0.5)
q_il, t_il = (h, 0, 0, h), (0.05, 0, 0.03)
q_cl, t_cl = (0.5, -0.5, 0.5, -0.5), (0, 0, -0.08)
q_lc = (q_cl[0], -q_cl[1], -q_cl[2], -q_cl[3])
t_lc = tuple(-c for c in rot(q_lc, t_cl))
q_ic = qmul(q_il, q_lc)
t_ic = tuple(a + b for a, b in zip(rot(q_il, t_lc), t_il))
tf = t["foxglove/tf"]["lastTransform"]["body->camera"]
got_t = [tf["translation"][k] for k in "xyz"]
got_q = [tf["rotation"][k] for k in "wxyz"]
sign = 1 if sum(a * b for a, b in zip(got_q, q_ic)) >= 0 else -1
assert all(abs(a - b) < 1e-9 for a, b in zip(got_t, t_ic)), (got_t, t_ic)
assert all(abs(a - sign * b) < 1e-9 for a, b in zip(got_q, q_ic)), (got_q, q_ic)
PY
# The CompressedImage bytes are the recorded PNG/JPEG bytes, in order.
(cd "$READER" && node --input-type=module -e '
import { createHash } from "node:crypto";
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { fileReadable, omgidlMessageReader } from "./indexed-file.mjs";
const handle = await open(process.argv[1], "r");
const reader = await McapIndexedReader.Initialize({ readable: fileReadable(handle),
  decompressHandlers: await loadDecompressHandlers() });
const hashes = [];
for await (const m of reader.readMessages({ topics: ["thermolio/thermal_image"] })) {
  const channel = reader.channelsById.get(m.channelId);
  const image = omgidlMessageReader(reader.schemasById.get(channel.schemaId)).readMessage(m.data);
  if (image.encoding !== "png16") hashes.push(createHash("sha256").update(image.data).digest("hex"));
}
console.log(JSON.stringify(hashes));
await handle.close();
' "$WORK/images.mcap") > "$WORK/img-in-hashes.json" || fail "hashing the recorded images"
python3 - "$WORK/img.json" "$WORK/img-in-hashes.json" <<'PY' || fail "image bytes (above)"
import json, sys
out = json.load(open(sys.argv[1]))["topics"]["foxglove/thermal_image"]["sha256"]
recorded = json.load(open(sys.argv[2]))
assert out == recorded, f"CompressedImage data {out} != recorded {recorded}"
PY

log "bad input and output"
run_rc R "$A" foxglove "$WORK/missing.mcap" "$WORK/x.mcap"
expect_eq "$R" 2 "missing input"
expect_contains "$R_OUT" "$WORK/missing.mcap: no such file" "missing-input message"
head -c 7 "$IN" > "$WORK/cut.mcap"
run_rc R "$A" foxglove "$WORK/cut.mcap" "$WORK/x.mcap"
expect_eq "$R" 2 "not an MCAP file"
expect_contains "$R_OUT" "cut.mcap" "not-MCAP message names the file"
[[ ! -e "$WORK/x.mcap" ]] || fail "an output was left for bad input"
run_rc R "$A" foxglove "$WORK/fox.mcap" "$WORK/x.mcap"
expect_eq "$R" 2 "converting a converted file"
expect_contains "$R_OUT" "already holds Foxglove channels" "converted-input message"
run_rc R "$A" foxglove "$IN" "$IN"
expect_eq "$R" 2 "output = input"
run_rc R "$A" foxglove "$IN" "$WORK/no/such/dir/x.mcap"
expect_eq "$R" 1 "unwritable output"
expect_contains "$R_OUT" "$WORK/no/such/dir/x.mcap" "unwritable-output message"
run_rc R "$A" foxglove "$IN" "$WORK/x.mcap" --map sometimes
expect_eq "$R" 2 "bad --map"
log "ok"
