#!/usr/bin/env bash
# Extrinsic calibration from files (issue 14 §4, livox_camera_calib's input): the simulator's calibration
# scene recorded from the still tripod (edge pixels integrated over their area), the capture exported with
#   thermolio-calib export-still --recording F.mcap --rig RIG --out DIR
# as PCD / PLY / LAS clouds and 16-bit raw DN / 8-bit grey / 8-bit colour PNGs, then
#   thermolio-calib extrinsic --cloud C --image I --rig PERTURBED --json
# from a rig 5 deg and 10 cm off the truth, for each cloud format and image kind, from two still positions at
# once, and from 5 deg mostly about one camera axis and from 10 deg. Each estimate (its 4x4 T_cam_lidar, checked here in Python against the truth rig) must
# be within 0.1 deg and 1 cm per axis, and the 16-bit files must give what the recording gives
# (extrinsic --recording on the same capture, same start). Bad files are refused naming the file.
# labels: slow
# timeout-s: 1500
source "$(dirname "$0")/lib.sh"
CALIB="$BIN/thermolio-calib"
SIM="$BIN/thermolio-sim"
DURATION=10

record() {  # record NAME TRAJECTORY: a still capture into $WORK/NAME.mcap (+ NAME.mcap.truth/rig.yaml)
  "$SIM" --scene calibration --trajectory "$2" --duration "$DURATION" --thermal-rate-hz 50 --seed 1 \
    --thermal-edge-integration --record "$WORK/$1.mcap" >"$WORK/sim-$1.log" 2>&1 || fail "thermolio-sim --record ($1)"
  [[ -s "$WORK/$1.mcap.truth/rig.yaml" ]] || fail "no truth rig beside $1.mcap"
}

log "recording the calibration scene from the tripod and from a second still position"
record a calib-tripod
sed 's/position: \[0.0, 0.0, 1.5\], look_at: \[6.0, 0.0, 0.9\]/position: [0.6, -0.9, 1.3], look_at: [6.0, 0.8, 1.1]/' \
  "$THERMOLIO_SOURCE_DIR/sim/trajectories/calib-tripod.yaml" > "$WORK/second.yaml"
grep -q "0.6, -0.9, 1.3" "$WORK/second.yaml" || fail "the second position's trajectory"
record b "$WORK/second.yaml"
TRUTH="$WORK/a.mcap.truth/rig.yaml"
cmp -s <(grep -A3 T_cam_lidar "$TRUTH") <(grep -A3 T_cam_lidar "$WORK/b.mcap.truth/rig.yaml") ||
  fail "the two recordings' truth rigs differ in T_cam_lidar"

perturb() {  # perturb OUT DEG AX AY AZ: the truth's T_cam_lidar rotated DEG about (AX, AY, AZ) (camera frame), moved 10 cm
  python3 - "$TRUTH" "$@" <<'PY'
import math, re, sys
text = open(sys.argv[1]).read()
block = re.search(r"T_cam_lidar:\n\s*translation_m: \[([^\]]*)\]\n\s*rotation_xyzw: \[([^\]]*)\]", text)
t = [float(v) for v in block.group(1).split(",")]
x, y, z, w = [float(v) for v in block.group(2).split(",")]
angle_deg = float(sys.argv[3])
axis = [float(v) for v in sys.argv[4:7]]
n = math.sqrt(sum(a * a for a in axis)); axis = [a / n for a in axis]
h = math.radians(angle_deg) / 2
dx, dy, dz, dw = [a * math.sin(h) for a in axis] + [math.cos(h)]
q = (dw * x + dx * w + dy * z - dz * y, dw * y - dx * z + dy * w + dz * x, dw * z + dx * y - dy * x + dz * w,
     dw * w - dx * x - dy * y - dz * z)
d = [0.06, -0.05, 0.06]
s = 0.10 / math.sqrt(sum(v * v for v in d))
t = [t[i] + s * d[i] for i in range(3)]
out = (text[:block.start(1)] + "%r, %r, %r" % tuple(t) + text[block.end(1):block.start(2)] +
       "%r, %r, %r, %r" % q + text[block.end(2):])
open(sys.argv[2], "w").write(out)
PY
}
# 5 deg about a tilted axis (at most 3.2 deg about any one camera axis), mostly about the camera's x axis
# (4.75 deg: beyond the +-4 deg coarse grid the solver had before issue 14), and 10 deg about another axis.
perturb "$WORK/rig.yaml" 5 0.48 0.6 -0.64
perturb "$WORK/rig-x.yaml" 5 0.95 0.1 -0.3
perturb "$WORK/rig-10.yaml" 10 -0.6 0.64 0.48
RIG="$WORK/rig.yaml"

# check_estimate FILE.json LABEL START_DEG: the estimate's 4x4 T_cam_lidar against the truth rig (own reader,
# own maths), and the reported correction against the start's; prints "rotation_deg tx ty tz" of the error.
check_estimate() {
  python3 - "$1" "$TRUTH" "$2" "$3" <<'PY'
import json, math, re, sys
report = json.load(open(sys.argv[1]))
label = sys.argv[3]
if not report.get("converged"):
    sys.exit("%s: not converged: %s" % (label, report.get("verdict")))
T = report["T_cam_lidar"]
assert len(T) == 4 and all(len(r) == 4 for r in T), "T_cam_lidar is not 4x4"
assert [round(v, 9) for v in T[3]] == [0, 0, 0, 1], "last row of T_cam_lidar: %s" % T[3]
text = open(sys.argv[2]).read()
block = re.search(r"T_cam_lidar:\n\s*translation_m: \[([^\]]*)\]\n\s*rotation_xyzw: \[([^\]]*)\]", text)
t = [float(v) for v in block.group(1).split(",")]
x, y, z, w = [float(v) for v in block.group(2).split(",")]
R = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
trace = sum(T[i][j] * R[i][j] for i in range(3) for j in range(3))  # trace(R_est R_truth^T)
angle = math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1) / 2))))
dt = [T[i][3] - t[i] for i in range(3)]
print("%.4f %.4f %.4f %.4f" % (angle, dt[0], dt[1], dt[2]))
if angle > 0.1 or max(abs(v) for v in dt) > 0.01:
    sys.exit("%s: error %.4f deg, translation %s m (limits 0.1 deg, 0.01 m per axis)" % (label, angle, dt))
# The reported correction is the one from the start (START_DEG, 10 cm) to the estimate.
start_deg = float(sys.argv[4])
if not (abs(report["rotation_deg"] - start_deg) < 1.0 and 0.05 < report["translation_m"] < 0.15):
    sys.exit("%s: correction %.3f deg %.3f m, expected about %g deg and 0.1 m" % (label, report["rotation_deg"],
                                                                                   report["translation_m"], start_deg))
PY
}

log "the recording path (the reference): extrinsic --recording from the perturbed rig"
t0=$(date +%s)
"$CALIB" extrinsic --recording "$WORK/a.mcap" --rig "$RIG" --duration-s "$DURATION" --json --no-figures \
  --out "$WORK/out-rec" >"$WORK/rec.json" 2>"$WORK/rec.log" || fail "extrinsic --recording (rc $?)"
REC_ERR=$(check_estimate "$WORK/rec.json" recording 5) || fail "the recording path misses the target"
log "  $(( $(date +%s) - t0 )) s; error vs truth (deg, m x y z): $REC_ERR"

log "export-still: the captures as files"
"$CALIB" export-still --recording "$WORK/a.mcap" --rig "$RIG" --duration-s "$DURATION" --out "$WORK/a" --json \
  >"$WORK/export-a.json" 2>"$WORK/export-a.log" || fail "export-still a"
"$CALIB" export-still --recording "$WORK/b.mcap" --rig "$RIG" --duration-s "$DURATION" --out "$WORK/b" --json \
  >"$WORK/export-b.json" 2>"$WORK/export-b.log" || fail "export-still b"
for f in still.pcd still.ply still.las still_dn16.png still_grey8.png still_colour.png; do
  [[ -s "$WORK/a/$f" ]] || fail "export-still wrote no $f"
done
python3 - "$WORK/a" "$(json 'd["points"]' < "$WORK/export-a.json")" <<'PY'
# The files as an independent reader sees them: PNG headers (bit depth, colour type, size) and the point
# count in the PCD header and the LAS header.
import struct, sys
d, points = sys.argv[1], int(sys.argv[2])
def png(name):
    b = open("%s/%s" % (d, name), "rb").read(33)
    assert b[:8] == b"\x89PNG\r\n\x1a\n", name
    w, h, depth, colour = struct.unpack(">IIBB", b[16:26])
    return w, h, depth, colour
assert png("still_dn16.png") == (640, 512, 16, 0), png("still_dn16.png")
assert png("still_grey8.png") == (640, 512, 8, 0), png("still_grey8.png")
assert png("still_colour.png") == (640, 512, 8, 2), png("still_colour.png")
header = open(d + "/still.pcd", "rb").read(400).split(b"\nDATA")[0].decode()
assert "POINTS %d" % points in header, header
las = open(d + "/still.las", "rb").read(375)
assert las[:4] == b"LASF"
assert struct.unpack("<Q", las[247:255])[0] == points, "LAS point count"
PY
[[ $? -eq 0 ]] || fail "the exported files"

run_files() {  # run_files LABEL RIG START_DEG --cloud C --image I [...]: extrinsic on files, report in $WORK/LABEL.json
  local label="$1" rig="$2" start_deg="$3"; shift 3
  local t0; t0=$(date +%s)
  "$CALIB" extrinsic "$@" --rig "$rig" --json --no-figures --out "$WORK/out-$label" \
    --write-rig "$WORK/$label-rig.yaml" >"$WORK/$label.json" 2>"$WORK/$label.log" || fail "extrinsic $label (rc $?)"
  local err; err=$(check_estimate "$WORK/$label.json" "$label" "$start_deg") || fail "$label misses the target"
  log "  $label: $(( $(date +%s) - t0 )) s; error vs truth (deg, m x y z): $err"
  [[ -s "$WORK/$label-rig.yaml" ]] || fail "$label: --write-rig wrote nothing"
}

log "extrinsic from files, 5 deg (and once 10 deg) / 10 cm off"
run_files pcd-dn16 "$RIG" 5 --cloud "$WORK/a/still.pcd" --image "$WORK/a/still_dn16.png"
run_files ply-grey8 "$RIG" 5 --cloud "$WORK/a/still.ply" --image "$WORK/a/still_grey8.png"
run_files las-colour "$RIG" 5 --cloud "$WORK/a/still.las" --image "$WORK/a/still_colour.png"
run_files pcd-dn16-x "$WORK/rig-x.yaml" 5 --cloud "$WORK/a/still.pcd" --image "$WORK/a/still_dn16.png"
run_files pcd-dn16-10deg "$WORK/rig-10.yaml" 10 --cloud "$WORK/a/still.pcd" --image "$WORK/a/still_dn16.png"
run_files two-pairs "$RIG" 5 --cloud "$WORK/a/still.pcd" --image "$WORK/a/still_dn16.png" \
  --cloud "$WORK/b/still.pcd" --image "$WORK/b/still_dn16.png"

python3 - "$WORK" <<'PY'
# The image kinds as the reports name them; two pairs are both used; the 16-bit files of the recording's
# capture give the recording's result (the same points, the mean DN rounded to whole DN).
import json, sys
w = sys.argv[1]
load = lambda n: json.load(open("%s/%s.json" % (w, n)))
assert load("pcd-dn16")["capture"]["image_kind"] == "raw_dn16"
assert load("ply-grey8")["capture"]["image_kind"] == "grey8"
assert load("las-colour")["capture"]["image_kind"] == "colour8"
two = load("two-pairs")
pairs = two["pairs"]
assert len(pairs) == 2 and all(p["image_kind"] == "raw_dn16" for p in pairs), pairs
per_pair = two["solution"]["matches_per_pair"]
assert len(per_pair) == 2 and min(per_pair) > 100 and sum(per_pair) == two["solution"]["matches"], per_pair
print("two pairs: %s matches" % per_pair)
rec, files = load("rec"), load("pcd-dn16")
assert rec["capture"]["points"] == files["capture"]["points"], (rec["capture"], files["capture"])
a, b = rec["T_cam_lidar"], files["T_cam_lidar"]
dt = max(abs(a[i][3] - b[i][3]) for i in range(3))
dr = max(abs(a[i][j] - b[i][j]) for i in range(3) for j in range(3))
assert dt < 0.002 and dr < 0.0005, "recording and 16-bit files differ: %.4f m, %.5f in R" % (dt, dr)
print("recording vs 16-bit files: %.2f mm, %.5f in R" % (1000 * dt, dr))
PY
[[ $? -eq 0 ]] || fail "the reports"

log "bad input is refused with exit code 2 naming the file"
expect_refused() {  # expect_refused TEXT ARGS...: exit code 2, stderr contains TEXT
  local text="$1"; shift
  set +e
  "$CALIB" extrinsic "$@" --no-figures --out "$WORK/out-bad" >/dev/null 2>"$WORK/bad.log"
  local rc=$?
  set -e
  [[ $rc -eq 2 ]] || fail "extrinsic $*: exit code $rc, expected 2"
  grep -qF -- "$text" "$WORK/bad.log" || fail "extrinsic $*: stderr lacks '$text': $(cat "$WORK/bad.log")"
}
printf '# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n' > "$WORK/empty.pcd"
expect_refused "$WORK/empty.pcd: the point cloud is empty" --cloud "$WORK/empty.pcd" --image "$WORK/a/still_dn16.png" --rig "$RIG"
printf '# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n3000 200 -100\n6500 -800 300\n' > "$WORK/mm.pcd"
expect_refused "$WORK/mm.pcd: none of its 2 points lies 0.3 .. 60 m" --cloud "$WORK/mm.pcd" --image "$WORK/a/still_dn16.png" --rig "$RIG"
sed 's/width_px: 640/width_px: 320/' "$RIG" > "$WORK/small-rig.yaml"
expect_refused "$WORK/a/still_dn16.png: 640x512 image but the rig's camera is 320x512" \
  --cloud "$WORK/a/still.pcd" --image "$WORK/a/still_dn16.png" --rig "$WORK/small-rig.yaml"
expect_refused "1 --cloud but 2 --image" --cloud "$WORK/a/still.pcd" --image "$WORK/a/still_dn16.png" \
  --image "$WORK/b/still_dn16.png" --rig "$RIG"
cp "$WORK/a/still.pcd" "$WORK/cloud.xyz"
expect_refused "unknown point cloud extension '.xyz'" --cloud "$WORK/cloud.xyz" --image "$WORK/a/still_dn16.png" --rig "$RIG"
echo "not an image" > "$WORK/broken.png"
expect_refused "$WORK/broken.png: cannot read the image" --cloud "$WORK/a/still.pcd" --image "$WORK/broken.png" --rig "$RIG"
log "ok"
