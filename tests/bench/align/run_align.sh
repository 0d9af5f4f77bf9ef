#!/usr/bin/env bash
# Benchmark of `thermolio-analyze align` (issue 13 section 2; target: two 1.5 M-voxel sessions in <= 30 s
# on one core): two hall sessions made by the simulator and the daemon (hall-walk and hall-loop, which start
# 3.2 m and 31 deg apart; cached), registered with the program pinned to one core, and one table: voxels,
# points per level, the wall time of every stage from the program's own --json timings, CPU time and peak
# RSS (/usr/bin/time), the figures, and the error against the simulator's truth. Prints figures, passes or
# fails on nothing but set-up errors.
#
#   tests/bench/align/run_align.sh [--bin DIR] [--out DIR] [--walk-s 16] [--loop-s 15] [--repeat 3] [--core 0]
#     --bin DIR      where thermolio-sim, thermolio-daemon and thermolio-analyze are (default: build/bin)
#     --out DIR      cache of the sessions and the results (default: build/align-bench)
#     --walk-s S     simulated seconds of hall-walk (16: ~1.5 M voxels with the thermal camera at 10 Hz)
#     --loop-s S     simulated seconds of hall-loop (15: ~1.5 M voxels)
#     --repeat N     alignments timed (the table shows each and the median)
#     --core C       the core the alignment is pinned to (taskset)
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../../.." && pwd)"
BIN="$ROOT/build/bin" OUT="$ROOT/build/align-bench" WALK_S=16 LOOP_S=15 REPEAT=3 CORE=0
usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }
while (( $# )); do
  case "$1" in
    --bin) BIN="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --walk-s) WALK_S="$2"; shift 2 ;;
    --loop-s) LOOP_S="$2"; shift 2 ;;
    --repeat) REPEAT="$2"; shift 2 ;;
    --core) CORE="$2"; shift 2 ;;
    -h|--help) usage 0 ;;
    *) echo "run_align.sh: unknown option '$1'" >&2; usage 2 ;;
  esac
done
for p in thermolio-sim thermolio-daemon thermolio-analyze; do
  [[ -x "$BIN/$p" ]] || { echo "run_align.sh: no $BIN/$p (say --bin DIR; build it first)" >&2; exit 2; }
done
[[ -x /usr/bin/time && -x /usr/bin/taskset ]] || { echo "run_align.sh: needs /usr/bin/time and taskset" >&2; exit 2; }
mkdir -p "$OUT"
export CYCLONEDDS_URI="file://$ROOT/deploy/cyclonedds/loopback.xml,<Domain Id=\"$(( 1 + ($$ % 200) ))\"/>"
log() { echo "[align-bench $(date -u +%H:%M:%S)] $*" >&2; }

# session NAME TRAJECTORY SECONDS SEED: prints the saved session's folder, making it unless cached (keyed by
# the options, the trajectory and scene files and the two programs).
session() {
  local name="$1" trajectory="$2" seconds="$3" seed="$4"
  local args=(--scene hall --trajectory "$trajectory" --duration "$seconds" --thermal-rate-hz 10 --seed "$seed")
  local key
  key=$( { printf '%s\n' "${args[@]}"; cat "$ROOT/sim/trajectories/$trajectory.yaml" "$ROOT/sim/scenes/hall.yaml";
           sha256sum < "$BIN/thermolio-sim"; sha256sum < "$BIN/thermolio-daemon"; } | sha256sum | cut -c1-16)
  local dir="$OUT/$name-${seconds}s-$key"
  if [[ ! -f "$dir/complete" ]]; then
    rm -rf "$dir"; mkdir -p "$dir"
    log "making $name ($trajectory, $seconds s) in $dir"
    "$BIN/thermolio-sim" "${args[@]}" --record "$dir/rec.mcap" > "$dir/sim.log" 2>&1 ||
      { echo "thermolio-sim failed: $(tail -3 "$dir/sim.log")" >&2; return 1; }
    "$BIN/thermolio-daemon" --config "$ROOT/deploy/config/sim.yaml" --rig "$dir/rec.mcap.truth/rig.yaml" \
      --replay "$dir/rec.mcap" --save-out "$dir/session" > "$dir/daemon.log" 2>&1 ||
      { echo "thermolio-daemon failed: $(tail -3 "$dir/daemon.log")" >&2; return 1; }
    rm -f "$dir/rec.mcap"
    touch "$dir/complete"
  fi
  echo "$dir"
}

walk=$(session walk hall-walk "$WALK_S" 3)
loop=$(session loop hall-loop "$LOOP_S" 4)
res="$OUT/results"
rm -rf "$res"; mkdir -p "$res"
for i in $(seq 1 "$REPEAT"); do
  log "alignment $i of $REPEAT (core $CORE)"
  /usr/bin/time -v -o "$res/time-$i.txt" taskset -c "$CORE" "$BIN/thermolio-analyze" align \
    --session "$walk/session" --session "$loop/session" --json -q > "$res/align-$i.json" 2> "$res/align-$i.err" ||
    { echo "alignment $i exited $?: $(tail -3 "$res/align-$i.err")" >&2; }
done

PYTHONPATH="$ROOT/tests/integration" python3 - "$walk" "$loop" "$res" "$REPEAT" <<'PY'
import json, math, os, re, statistics, sys
from tum_poses import compose, inverse, read_tum, world_from_lio
walk, loop, res, repeat = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
load = open("/proc/loadavg").read().split()[:3]
runs = []
for i in range(1, repeat + 1):
    try:
        d = json.load(open(f"{res}/align-{i}.json"))
    except (OSError, ValueError):
        continue
    t = open(f"{res}/time-{i}.txt").read()
    cpu = float(re.search(r"User time \(seconds\): (\S+)", t).group(1)) + float(re.search(r"System time \(seconds\): (\S+)", t).group(1))
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) / 1024
    runs.append((d, cpu, rss))
if not runs:
    sys.exit("no alignment produced a result")
d0 = runs[0][0]
p = d0["points"]
print(f"align benchmark: B = hall-loop ({p['voxels_b'] / 1e6:.2f} M voxels) onto A = hall-walk ({p['voxels_a'] / 1e6:.2f} M voxels), "
      f"one core; load average {' '.join(load)}")
print(f"  levels: fine {p['fine_leaf_m']} m {p['fine_a']} / {p['fine_b']} points, coarse {p['coarse_leaf_m']} m "
      f"{p['coarse_a']} / {p['coarse_b']} points; keypoints {d0['global']['keypoints_a']} / {d0['global']['keypoints_b']}, "
      f"{d0['global']['pairs']} pairs")
stages = ["load", "thin", "normals", "global", "gicp_coarse", "gicp_fine", "checks", "total"]
# Per stage the median over the runs of the wall clock and of the process's CPU time (the program's own
# figures); on a shared core the CPU time is what the stage costs.
print("| stage | " + " | ".join(stages) + " |")
print("|---" * (len(stages) + 1) + "|")
for key, label in (("timings_s", "wall s"), ("cpu_s", "CPU s")):
    print(f"| {label} (median of {len(runs)}) | " +
          " | ".join(f"{statistics.median(d[key].get(s, float('nan')) for d, _, _ in runs):.2f}" for s in stages) + " |")
for i, (d, cpu, rss) in enumerate(runs, 1):
    print(f"  run {i}: wall {d['timings_s']['total']:.2f} s, CPU {cpu:.2f} s (/usr/bin/time, user + sys), peak RSS {rss:.0f} MB, "
          f"{d['status']}")
f = d0["figures"]
print(f"  figures: overlap {f['overlap']:.3f}, RMSE {f['rmse_m'] * 100:.2f} cm, constraint {f['constraint']:.3f}, structure ratio "
      f"{f['structure_ratio']:.2f}, tilt {f['tilt_deg']:.2f} deg, peak ratio {f['peak_ratio']}, refusals: {d0['refusals'] or 'none'}")
if d0["transform"]:
    W = [world_from_lio(read_tum(f"{s}/session/trajectory.tum"), read_tum(f"{s}/rec.mcap.truth/trajectory.tum")) for s in (walk, loop)]
    R, t = compose(*inverse(*W[0]), *W[1])
    M = d0["transform"]
    Re, te = [r[:3] for r in M[:3]], [r[3] for r in M[:3]]
    E = [[sum(R[k][i] * Re[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    angle = math.degrees(math.acos(max(-1.0, min(1.0, (E[0][0] + E[1][1] + E[2][2] - 1) / 2))))
    print(f"  against the trajectory truth: translation {math.dist(t, te) * 100:.2f} cm, rotation {angle:.3f} deg "
          f"(sessions {math.hypot(t[0], t[1]):.2f} m, {abs(math.degrees(math.atan2(R[1][0], R[0][0]))):.1f} deg apart)")
PY
