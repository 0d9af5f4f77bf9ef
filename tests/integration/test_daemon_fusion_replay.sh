#!/usr/bin/env bash
# The issue's command-line contract for the fusion (issue 5, section 6), on a short simulator recording of
# the overpass walk (2 s still start, then walking along the west side face; Avia with its IMU, the LWIR
# camera at 10 Hz to keep the file small):
#   thermolio-daemon --config deploy/config/sim.yaml --replay FILE.mcap --trajectory-out EST.tum --map-out MAP.ply
# exits 0 by itself and writes MAP.ply (binary PLY with a temperature property) and MAP.tlmap beside it. The
# map's temperatures are compared with the simulator's truth (`thermolio-sim truth-temperature`) at a sample
# of voxels, after mapping the LIO world onto the scene with the truth pose at the first estimated pose: a
# loose bound (the accuracy figures are the benchmark's). A recorder (a separate process) receives
# thermolio/map_tile and thermolio/cloud, the clouds with temperatures (counted with `thermolio-record info`),
# and thermolio/thermal_image (preview.rate_hz set to 8 Hz): PNGs of the camera's size, decoded here by a
# reader of our own (zlib), at about 8 Hz of wall time, grey 0 and 255 at the 1st and 99th percentiles, and
# a temperature range that holds the surfaces the simulator says were seen.
source "$(dirname "$0")/lib.sh"
SECONDS_SIM=8

log "record $SECONDS_SIM s of the overpass walk (thermal 10 Hz)"
"$BIN/thermolio-sim" --scene overpass --trajectory walk --duration "$SECONDS_SIM" --thermal-rate-hz 10 --seed 5 \
  --record "$WORK/op.mcap" > "$WORK/sim.log" 2>&1 || fail "thermolio-sim --record: $(tail -3 "$WORK/sim.log")"
TRUTH="$WORK/op.mcap.truth"
[[ -s "$TRUTH/trajectory.tum" ]] || fail "no ground truth in $TRUTH"

log "a recorder for map_tile and cloud, then the daemon replays with --map-out"
start rec "$BIN/thermolio-record" --output "$WORK/rec" --topics map_tile,cloud,thermal_image --status-interval-s 0
sleep 1  # the recorder is up before the daemon publishes (cloud is volatile)
# The simulator's camera (intrinsics, radiometry) is the truth rig's, not the built-in default rig's.
start daemon "$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --rig "$TRUTH/rig.yaml" \
  --replay "$WORK/op.mcap" --trajectory-out "$WORK/est.tum" --map-out "$WORK/map.ply" --set preview.rate_hz=8
wait_exit daemon 200
expect_eq "$STOP_RC" 0 "daemon exit code after the replay"
grep -q "map: .* voxels written to $WORK/map.ply and $WORK/map.tlmap" "$WORK/daemon.log" || fail "no 'map ... written' in the log"
grep -q "fusion: .* frames fused" "$WORK/daemon.log" || fail "no fusion summary in the log"
[[ -s "$WORK/map.tlmap" ]] || fail "no $WORK/map.tlmap beside the PLY"
sleep 1
stop_and_wait rec INT 10; expect_eq "$STOP_RC" 0 "recorder"
recorded=("$WORK"/rec/*.mcap)
[[ -s "${recorded[0]}" ]] || fail "the recorder wrote no file"
"$BIN/thermolio-record" info --json "${recorded[0]}" > "$WORK/info.json" || fail "thermolio-record info"

log "the map against the simulator's truth"
python3 - "$WORK/map.ply" "$WORK/est.tum" "$TRUTH/trajectory.tum" "$WORK/sample.txt" <<'PY' || fail "map checks (above)"
import bisect, math, random, struct, sys
from tum_poses import aligner, read_tum
ply_path, est_path, truth_path, sample_path = sys.argv[1:]
data = open(ply_path, 'rb').read()
end = data.index(b'end_header\n') + len(b'end_header\n')
header = data[:end].decode().splitlines()
assert header[0] == 'ply' and header[1] == 'format binary_little_endian 1.0', header[:2]
count = next(int(l.split()[2]) for l in header if l.startswith('element vertex'))
types = {'float': 'f', 'double': 'd', 'uint': 'I', 'uchar': 'B', 'int': 'i', 'ushort': 'H'}
props = [(l.split()[2], types[l.split()[1]]) for l in header if l.startswith('property')]
names = [n for n, _ in props]
assert 'temperature' in names, f"no temperature property: {names}"
fmt = '<' + ''.join(t for _, t in props)
size = struct.calcsize(fmt)
assert len(data) - end == count * size, f"{count} vertices of {size} B do not fill the body ({len(data) - end} B)"
rows = [dict(zip(names, struct.unpack_from(fmt, data, end + i * size))) for i in range(count)]
print(f"{count} voxels, properties {' '.join(names)}")
assert count > 5000, f"only {count} voxels after {6} s of walking past the overpass"
temps = sorted(r['temperature'] for r in rows)
median = temps[len(temps) // 2]
print(f"temperature median {median:.2f} degC, 1 % {temps[len(temps) // 100]:.2f}, 99 % {temps[len(temps) * 99 // 100]:.2f}")
assert all(math.isfinite(t) and -40 < t < 150 for t in temps), "temperatures outside the camera's range"
assert all(r['observations'] >= 1 for r in rows)

est, truth = read_tum(est_path), read_tum(truth_path)
tt = [r[0] for r in truth]
t0, pe0, qe0 = est[0]
i = min(max(bisect.bisect_left(tt, t0), 0), len(tt) - 1)
_, pt0, qt0 = truth[i]
to_scene = aligner(pe0, qe0, pt0, qt0)  # LIO world -> scene
random.seed(1)
sample = random.sample(rows, min(400, len(rows)))
with open(sample_path, 'w') as out:
    for r in sample:
        x, y, z = to_scene([r['x'], r['y'], r['z']])
        out.write(f"{int(r['last_time'] * 1e9)} {x:.4f} {y:.4f} {z:.4f} {r['temperature']:.3f}\n")
PY
cut -d' ' -f1-4 "$WORK/sample.txt" | "$BIN/thermolio-sim" truth-temperature --truth "$TRUTH" --tolerance-m 0.15 \
  > "$WORK/truth.txt" 2> "$WORK/truth.log" || fail "thermolio-sim truth-temperature: $(tail -3 "$WORK/truth.log")"
python3 - "$WORK/sample.txt" "$WORK/truth.txt" <<'PY' || fail "map temperatures against the truth (above)"
import math, sys
est = [float(l.split()[4]) for l in open(sys.argv[1])]
# "stamp_ns x_m y_m z_m temperature_c surface distance_m" per input line, after a '#' header.
truth = [l.split() for l in open(sys.argv[2]) if not l.startswith('#')]
assert len(truth) == len(est), f"{len(truth)} truth lines for {len(est)} samples"
def value(f):
    try:
        v = float(f[4])
        return v if math.isfinite(v) else None
    except (ValueError, IndexError):
        return None
pairs = [(e, value(t)) for e, t in zip(est, truth) if value(t) is not None]
print(f"{len(pairs)} of {len(est)} sampled voxels lie on a scene surface")
assert len(pairs) > 0.7 * len(est), "most voxels are not on a surface of the scene: the map is misplaced"
errors = sorted(abs(e - t) for e, t in pairs)
median = errors[len(errors) // 2]
print(f"|error| median {median:.3f} degC, 90 % {errors[len(errors) * 9 // 10]:.3f} degC")
# The absolute error is the radiometric calibration's: the simulated camera has its own (true) spectral
# response, not the rig file's 8-14 um rectangle that its K and B assume (sim/thermal/MicrobolometerResponse.hpp),
# so this DN -> degC is off by a few kelvin until thermolio-calib fits K and B (the benchmark's business): ~6 K
# here, nearly the same at every temperature of this scene. What the fusion decides is which surface each
# voxel shows: then truth - estimate is that same offset everywhere. Painting the wrong surface (a bad pose, a
# wrong extrinsic, a leak through an occluder, a frame matched to the wrong time) scatters it.
offsets = sorted(t - e for e, t in pairs)
offset = offsets[len(offsets) // 2]
dev = sorted(abs(t - e - offset) for e, t in pairs)
n = len(dev)
print(f"truth - estimate: median {offset:.3f} degC; deviation from it median {dev[n // 2]:.3f}, 90 % {dev[n * 9 // 10]:.3f} degC")
truths = sorted(t for _, t in pairs)
with open(sys.argv[2] + '.summary', 'w') as out:  # for the preview's checks below
    out.write(f"{offset} {truths[len(truths) // 20]} {truths[len(truths) // 2]} {truths[len(truths) * 19 // 20]}\n")
assert abs(offset) < 10.0, f"median offset {offset:.3f} degC"
assert dev[n // 2] < 0.3, f"median deviation {dev[n // 2]:.3f} degC: voxels painted from other surfaces"
assert dev[n * 9 // 10] < 1.5, f"90th percentile deviation {dev[n * 9 // 10]:.3f} degC"
PY

log "map tiles and painted clouds were published"
python3 - "$WORK/info.json" <<'PY' || fail "recorded topics (above)"
import json, sys
info = json.load(open(sys.argv[1]))
def count(topic):
    return sum(f.get('topics', {}).get(topic, 0) for f in info)
tiles, clouds = count('thermolio/map_tile'), count('thermolio/cloud')
print(f"recorded {tiles} map tiles, {clouds} clouds")
assert tiles >= 1, f"no thermolio/map_tile recorded: {json.dumps(info)[:400]}"
# cloud is best effort (keep last 2): a reader may miss some of an as-fast-as-possible replay.
assert clouds >= 20, f"only {clouds} clouds for 8 s of 10 Hz scans"
PY
READER="$THERMOLIO_SOURCE_DIR/tests/mcap-reader"
if [[ -d "$READER/node_modules" ]]; then
  node "$READER/fields-mcap.mjs" "${recorded[0]}" --topic thermolio/cloud --fields stamp_ns,point_count,has_temperature \
    --out "$WORK/cloud.jsonl" > /dev/null || fail "cloud messages do not decode"
  python3 - "$WORK/cloud.jsonl" <<'PY' || fail "clouds (above)"
import json, sys
clouds = [json.loads(l) for l in open(sys.argv[1])]
painted = sum(c[2] is True for c in clouds)
print(f"{painted} of {len(clouds)} clouds carry temperatures")
# The first ~2 s the LIO initialises (no pose, nothing painted); afterwards the camera sees what the LiDAR sees.
assert painted > 0.4 * len(clouds), f"only {painted} of {len(clouds)} clouds painted"
PY
fi
log "thermal previews: PNGs of the camera's size at about preview.rate_hz, ranges against the truth"
"$BIN/thermolio-test-thermal-images" "${recorded[0]}" --out "$WORK/previews" > "$WORK/previews.jsonl" \
  2> "$WORK/previews.log" || fail "thermolio-test-thermal-images: $(tail -3 "$WORK/previews.log")"
python3 - "$WORK/previews.jsonl" "$TRUTH/rig.yaml" "$WORK/truth.txt.summary" <<'PY' || fail "thermal previews (above)"
import json, re, struct, sys, zlib
images = [json.loads(l) for l in open(sys.argv[1])]
rig = open(sys.argv[2]).read()
width, height = (int(re.search(rf"{k}:\s*(\d+)", rig).group(1)) for k in ("width_px", "height_px"))
offset, truth_p5, truth_median, truth_p95 = map(float, open(sys.argv[3]).read().split())

def png_grey(path):
    # An 8-bit greyscale PNG by the specification (signature, IHDR, IDAT, the five row filters): a reader
    # that shares nothing with OpenCV's encoder.
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', f"{path}: not a PNG"
    pos, idat, header = 8, b'', None
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            header = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    w, h, depth, colour, _, _, interlace = header
    assert (depth, colour, interlace) == (8, 0, 0), f"{path}: depth {depth}, colour type {colour}, interlace {interlace}"
    raw, rows, previous = zlib.decompress(idat), [], bytes(w)
    for y in range(h):
        f, line = raw[y * (w + 1)], bytearray(raw[y * (w + 1) + 1:(y + 1) * (w + 1)])
        for x in range(w):
            a = line[x - 1] if x else 0
            b, c = previous[x], previous[x - 1] if x else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return w, h, b''.join(rows)

print(f"{len(images)} previews, {sum(i['bytes'] for i in images) / max(1, len(images)) / 1e3:.0f} kB each on average")
assert len(images) >= 4, f"only {len(images)} thermal previews"
assert all(i['device_id'] == 'sim-rig' and i['encoding'] == 'png' for i in images), images[0]
# The schedule gives rate_hz on average (single gaps are whole frame periods of the replayed 10 Hz camera).
rate = (len(images) - 1) / ((images[-1]['log_time_ns'] - images[0]['log_time_ns']) / 1e9)
print(f"received at {rate:.2f} Hz on average (the recorder's receive times)")
assert 5.5 < rate < 10.5, f"previews at {rate:.2f} Hz, preview.rate_hz is 8"
assert all(b['stamp_ns'] > a['stamp_ns'] for a, b in zip(images, images[1:])), "exposure stamps not increasing"
print(f"the seen surfaces (map voxels, truth): 5 % {truth_p5:.2f}, median {truth_median:.2f}, 95 % {truth_p95:.2f} degC; "
      f"the rig's calibration is {offset:.3f} K off the simulated camera")
for i in images[::max(1, len(images) // 4)]:
    w, h, grey = png_grey(i['file'])
    assert (w, h) == (width, height) == (i['width'], i['height']), f"{w} x {h} px, the camera {width} x {height}"
    n = w * h
    low, high = grey.count(0) / n, grey.count(255) / n
    lo, hi = i['min_temperature_c'], i['max_temperature_c']
    print(f"frame {i['frame_number']}: {lo:.2f} .. {hi:.2f} degC, grey 0 {100 * low:.1f} %, 255 {100 * high:.1f} %")
    # The automatic range: at least 1 % of the pixels at or below grey 0, 1 % at or above 255.
    assert low >= 0.009 and high >= 0.009, "grey 0 / 255 are not the 1st / 99th percentiles"
    assert low + high < 0.5, "most of the image is clipped"
    # The rig file's DN -> degC is `offset` off the simulator's true camera (the map check above): corrected
    # by it, the range holds most of what the map says the camera saw, and is no wider than sky to sun.
    assert lo + offset < truth_p5 + 1.0 and hi + offset > truth_p95 - 1.0, \
        f"range {lo + offset:.2f} .. {hi + offset:.2f} degC (offset-corrected) misses the seen surfaces' {truth_p5:.2f} .. {truth_p95:.2f}"
    assert lo + offset > 0.0 and hi + offset < 90.0, f"range {lo + offset:.2f} .. {hi + offset:.2f} degC for a summer noon"
PY

log "save: map.tlmap and map.ply of the map so far into the saved folder"
{ cat "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml"; printf 'output:\n  directory: "%s"\n' "$WORK/out"; } > "$WORK/save.yaml"
start daemon2 "$BIN/thermolio-daemon" --config "$WORK/save.yaml" --rig "$TRUTH/rig.yaml" --replay "$WORK/op.mcap" --replay-rate 0
wait_until 20 "daemon answers" "$BIN/thermolio-ctl" status --device sim-rig --timeout 2
want=$(python3 -c "import sys; d = open(sys.argv[1], 'rb').read(4096).decode('latin-1'); print(int(d.split('element vertex ')[1].split()[0]) * 9 // 10)" "$WORK/map.ply")
saved_enough() {
  "$BIN/thermolio-ctl" save --device sim-rig --name s1 --timeout 10 > "$WORK/save.txt" 2>&1 || return 1
  [[ -s "$WORK/out/s1/map.ply" && -s "$WORK/out/s1/map.tlmap" ]] || return 1
  python3 -c "import sys; d = open(sys.argv[1], 'rb').read(4096).decode('latin-1'); sys.exit(0 if int(d.split('element vertex ')[1].split()[0]) >= int(sys.argv[2]) else 1)" \
    "$WORK/out/s1/map.ply" "$want"
}
wait_until 60 "a saved map with at least $want voxels" saved_enough
stop_and_wait daemon2 INT 20; expect_eq "$STOP_RC" 0 "daemon exit code on SIGINT"
log "ok"
