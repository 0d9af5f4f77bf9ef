#!/usr/bin/env bash
# thermolio-analyze traj as scripts use it: a truth folder and an estimate in another world frame with a
# known offset and noise -> exit 0, the table, JSON with the documented keys and figures, a PNG; bad input
# (missing file, malformed line, times going back, no overlap, no truth given) -> exit 2 with a message
# naming the file (and line); an unwritable output -> exit 1.
source "$(dirname "$0")/lib.sh"
A="$BIN/thermolio-analyze"

# Truth at 200 Hz and an estimate at 10 Hz over 40 s, at epoch stamps; the estimate is the truth rotated
# by 30 deg about z and shifted, with 1 cm (per axis) of deterministic noise.
mkdir -p "$WORK/run.truth"
python3 - "$WORK/run.truth/trajectory.tum" "$WORK/est.tum" <<'PY'
import math, random, sys
random.seed(3)
def pose(t):
    return (8 * math.cos(0.3 * t), 4 * math.sin(0.6 * t), 1.5 + 0.3 * math.sin(t)), 0.3 * t
def stamp(ns):
    return "%d.%09d" % divmod(1_700_000_000 * 10**9 + ns, 10**9)
with open(sys.argv[1], "w") as f:
    f.write("# timestamp tx ty tz qx qy qz qw\n")
    for k in range(200 * 40 + 1):
        (x, y, z), yaw = pose(k / 200)
        f.write(f"{stamp(k * 5_000_000)} {x} {y} {z} 0 0 {math.sin(yaw / 2)} {math.cos(yaw / 2)}\n")
c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
sq = 0
with open(sys.argv[2], "w") as f:
    for k in range(10 * 40):
        ns = k * 100_000_000 + 1_234_567
        (x, y, z), yaw = pose(ns * 1e-9)
        n = [random.gauss(0, 0.01) for _ in range(3)]
        sq += sum(v * v for v in n)
        yaw += math.radians(30)
        f.write(f"{stamp(ns)} {c * x - s * y + 5 + n[0]} {s * x + c * y - 2 + n[1]} {z + 0.5 + n[2]} "
                f"0 0 {math.sin(yaw / 2)} {math.cos(yaw / 2)}\n")
print(math.sqrt(sq / 400))
PY

run_rc rc "$A" traj --estimate "$WORK/est.tum" --truth-dir "$WORK/run.truth" --name walk \
  --json "$WORK/report.json" --png "$WORK/plot.png"
expect_eq "$rc" 0 "exit code of a good evaluation ($rc_OUT)"
expect_contains "$rc_OUT" "trajectory evaluation: walk" "table title"
expect_contains "$rc_OUT" "ATE position" "table ATE row"
expect_contains "$rc_OUT" "RPE 10 m translation" "table RPE row"
[[ -s "$WORK/plot.png" ]] || fail "no plot written"
expect_eq "$(head -c 8 "$WORK/plot.png" | od -An -tx1 | tr -d ' \n')" "89504e470d0a1a0a" "the plot is a PNG"
# One python for every JSON check (each start costs ~1 s on a loaded machine).
python3 - "$WORK/report.json" <<'PY' || fail "report.json: see above"
import json, sys
d = json.load(open(sys.argv[1]))
problems = []
def check(ok, what):
    if not ok: problems.append(what)
check(d["poses"] == 400, f"poses {d['poses']} != 400")
check(d["skipped"] == 0, f"skipped {d['skipped']}")
check(d["name"] == "walk", f"name {d['name']}")
# ATE = the noise (~1.7 cm for 1 cm per axis); the alignment undoes the 30 deg.
check(0.015 < d["ate_rmse_m"] < 0.020, f"ate_rmse_m {d['ate_rmse_m']}")
check(abs(d["alignment_angle_deg"] - 30) < 0.05, f"alignment_angle_deg {d['alignment_angle_deg']}")
for key in ["ate_mean_m", "ate_median_m", "ate_max_m", "ate_rot_rmse_deg", "rpe_1m_trans_pct",
            "rpe_10m_trans_pct", "rpe_1m_rot_deg_per_m", "rpe_10m_segments", "end_drift_m", "end_drift_pct",
            "path_length_m", "duration_s"]:
    check(key in d, f"no key {key}")
for p in problems: print("report.json:", p)
sys.exit(1 if problems else 0)
PY

# A truth file given directly, with a label defaulting to the estimate's name; no outputs asked.
run_rc rc "$A" traj -e "$WORK/est.tum" -t "$WORK/run.truth/trajectory.tum"
expect_eq "$rc" 0 "exit code with --truth ($rc_OUT)"
expect_contains "$rc_OUT" "trajectory evaluation: est" "default label"

bad_input() {  # description, expected text, command args...
  local what="$1" text="$2"; shift 2
  run_rc rc "$A" traj "$@"
  expect_eq "$rc" 2 "exit code for $what ($rc_OUT)"
  expect_contains "$rc_OUT" "$text" "message for $what"
}
bad_input "a missing estimate" "$WORK/nope.tum: cannot open for reading" -e "$WORK/nope.tum" --truth-dir "$WORK/run.truth"
bad_input "a missing truth folder" "$WORK/nope.truth: not a folder" -e "$WORK/est.tum" --truth-dir "$WORK/nope.truth"
bad_input "no truth" "--truth or --truth-dir" -e "$WORK/est.tum"
bad_input "both truths" "excludes" -e "$WORK/est.tum" -t "$WORK/est.tum" --truth-dir "$WORK/run.truth"

{ head -n 5 "$WORK/est.tum"; echo "1700000000.9 1 2 3"; } > "$WORK/short.tum"
bad_input "a short line" "$WORK/short.tum:6: expected 8 numbers" -e "$WORK/short.tum" --truth-dir "$WORK/run.truth"
{ head -n 5 "$WORK/est.tum"; head -n 1 "$WORK/est.tum"; } > "$WORK/back.tum"
bad_input "a stamp going back" "$WORK/back.tum:6: stamp 1700000000.001234567 s is not after the previous pose's (line 5)" \
  -e "$WORK/back.tum" --truth-dir "$WORK/run.truth"
sed 's/^1700000000/1700000100/; s/^1700000001/1700000101/; s/^1700000002/1700000102/; s/^1700000003/1700000103/' \
  "$WORK/est.tum" | grep '^17000001' > "$WORK/later.tum"
bad_input "no overlap" "$WORK/later.tum: only 0 of" -e "$WORK/later.tum" --truth-dir "$WORK/run.truth"

# The figures are computed but an output cannot be written: exit 1, the JSON still written.
run_rc rc "$A" traj -e "$WORK/est.tum" --truth-dir "$WORK/run.truth" --json "$WORK/r2.json" --png "$WORK/no/dir/p.png"
expect_eq "$rc" 1 "exit code for an unwritable plot ($rc_OUT)"
expect_contains "$rc_OUT" "$WORK/no/dir/p.png" "message names the plot path"
[[ -s "$WORK/r2.json" ]] || fail "the JSON was not written beside a failing plot"

log "ok"
