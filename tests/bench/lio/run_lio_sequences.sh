#!/usr/bin/env bash
# The LIO benchmark of issue 4: every benchmark sequence recorded by the simulator (once; cached by a hash
# of its options and input files), replayed through the daemon as fast as possible, its trajectory scored
# against the simulator's ground truth, and ONE table of the figures against the targets:
#   ATE RMSE <= 3 cm, end drift <= 0.3 % of the path, no divergence, per-scan median <= 10 ms, p99 <= 30 ms.
#
#   tests/bench/lio/run_lio_sequences.sh [--bin DIR] [--out DIR] [--only NAME[,NAME...]] [--long]
#                                        [--long-minutes N] [--config FILE] [--keep-going] [--list]
#     --bin DIR       where thermolio-sim, thermolio-daemon and thermolio-analyze are (default: build/bin,
#                     else the newest build*/bin holding all three)
#     --out DIR       cache of recordings and results (default: build/lio-sequences)
#     --only NAMES    run only these sequences (see --list)
#     --long          also the memory run: overpass-loop looped for --long-minutes (default 30) with the
#                     Mid-70 + external IMU (~1.5 MB/s: ~2.6 GB for 30 min), RSS over time (first vs last 10
#                     minutes) for "memory flat"
#     --config FILE   daemon configuration (default: deploy/config/sim.yaml)
#     --record-only   only record (fill the cache), no daemon or analyze needed
#     --list          print the sequences
# Exit code 0 when every sequence that ran passes, 1 when one fails, 2 on a usage or set-up error.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../../.." && pwd)"
BIN="" OUT="$ROOT/build/lio-sequences" ONLY="" LONG=0 LONG_MIN=30 CONFIG="$ROOT/deploy/config/sim.yaml" LIST=0 RECORD_ONLY=0

usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }
while (( $# )); do
  case "$1" in
    --bin) BIN="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --only) ONLY="$2"; shift 2 ;;
    --long) LONG=1; shift ;;
    --long-minutes) LONG_MIN="$2"; shift 2 ;;
    --config) CONFIG="$2"; shift 2 ;;
    --list) LIST=1; shift ;;
    --record-only) RECORD_ONLY=1; shift ;;
    -h|--help) usage 0 ;;
    *) echo "run_lio_sequences.sh: unknown option '$1'" >&2; usage 2 ;;
  esac
done

# name | trajectory | scene | lidar | imu | packet loss | seconds
# imu none: the paper's Mid-70 on its own; the daemon runs LiDAR-only (lio.motion_model auto -> constant
# velocity), scored against the same targets beside the same sequence with the IMU.
SEQUENCES=(
  "overpass-loop-mid70|overpass-loop|overpass|mid70|external|0|120"
  "overpass-loop-mid70-noimu|overpass-loop|overpass|mid70|none|0|120"
  "overpass-loop-avia|overpass-loop|overpass|avia|builtin|0|120"
  "hall-loop-mid70|hall-loop|hall|mid70|external|0|120"
  "hall-loop-mid70-noimu|hall-loop|hall|mid70|none|0|120"
  "hall-loop-avia|hall-loop|hall|avia|builtin|0|120"
  "fast-turns-avia|fast-turns|overpass|avia|builtin|0|120"
  "overpass-loop-avia-loss5|overpass-loop|overpass|avia|builtin|0.05|120"
  # What a user runs: the demo's own walk (60 s: out along the open road, where geometry constrains only the
  # ground, and back), the hall walk over 60 s.
  "walk-avia|walk|overpass|avia|builtin|0|60"
  "hall-walk-avia|hall-walk|hall|avia|builtin|0|60"
  # Structures nobody tuned on: a culvert headwall with splayed wing walls and a pipe, and a 56 m plain
  # retaining wall (translation along it is unobservable from geometry).
  "culvert-walk-avia|culvert-walk|culvert|avia|builtin|0|45"
  "retaining-wall-walk-avia|retaining-wall-walk|retaining-wall|avia|builtin|0|58"
)
(( LONG )) && SEQUENCES+=("long-overpass-mid70|overpass-loop|overpass|mid70|external|0|$(( LONG_MIN * 60 ))")
if (( LIST )); then printf '%s\n' "${SEQUENCES[@]}" | tr '|' '\t'; exit 0; fi

NEEDED=(thermolio-sim thermolio-daemon thermolio-analyze)
(( RECORD_ONLY )) && NEEDED=(thermolio-sim)
if [[ -z "$BIN" ]]; then
  for d in "$ROOT/build/bin" $(ls -dt "$ROOT"/build*/bin 2>/dev/null); do
    all=1; for p in "${NEEDED[@]}"; do [[ -x "$d/$p" ]] || all=0; done
    if (( all )); then BIN="$d"; break; fi
  done
fi
for p in "${NEEDED[@]}"; do
  [[ -n "$BIN" && -x "$BIN/$p" ]] || { echo "run_lio_sequences.sh: no $p (say --bin DIR; build it first)" >&2; exit 2; }
done
[[ -f "$CONFIG" ]] || { echo "run_lio_sequences.sh: no config $CONFIG" >&2; exit 2; }
mkdir -p "$OUT"
# The daemon opens DDS: a private loopback domain, so the benchmark never talks to a running rig.
export CYCLONEDDS_URI="file://$ROOT/deploy/cyclonedds/loopback.xml,<Domain Id=\"$(( 1 + ($$ % 200) ))\"/>"
TIME_BIN=""; [[ -x /usr/bin/time ]] && TIME_BIN=/usr/bin/time

log() { echo "[lio-bench $(date -u +%H:%M:%S)] $*" >&2; }

# record SEQ_FIELDS...: prints the recording's path, recording it unless the cache has it.
record() {
  local trajectory="$1" scene="$2" lidar="$3" imu="$4" loss="$5" seconds="$6"
  local args=(--scene "$scene" --trajectory "$trajectory" --lidar "$lidar" --imu "$imu" --lidar-packet-loss "$loss"
              --duration "$seconds" --thermal-rate-hz 0 --seed 1)
  # The key: the options, the simulator's inputs and the simulator itself.
  local key
  key=$( { printf '%s\n' "${args[@]}"; cat "$ROOT/sim/trajectories/$trajectory.yaml" "$ROOT/sim/scenes/$scene.yaml";
           sha256sum < "$BIN/thermolio-sim"; } | sha256sum | cut -c1-16)
  local dir="$OUT/rec-$trajectory-$lidar-$imu-loss$loss-${seconds}s-$key"
  if [[ ! -f "$dir/complete" ]]; then
    rm -rf "$dir"; mkdir -p "$dir"
    log "recording $trajectory ($lidar, IMU $imu, loss $loss, $seconds s) into $dir"
    "$BIN/thermolio-sim" "${args[@]}" --record "$dir/seq.mcap" > "$dir/sim.log" 2>&1 ||
      { echo "thermolio-sim failed: $(tail -3 "$dir/sim.log")" >&2; return 1; }
    printf '%s\n' "${args[@]}" > "$dir/complete"
  fi
  echo "$dir/seq.mcap"
}

ANY_FAIL=0
RESULTS=()
for seq in "${SEQUENCES[@]}"; do
  IFS='|' read -r name trajectory scene lidar imu loss seconds <<< "$seq"
  if [[ -n "$ONLY" && ",$ONLY," != *",$name,"* ]]; then continue; fi
  mcap=$(record "$trajectory" "$scene" "$lidar" "$imu" "$loss" "$seconds") || { ANY_FAIL=1; continue; }
  (( RECORD_ONLY )) && { log "$name: $mcap"; continue; }
  res="$OUT/results/$name"
  rm -rf "$res"; mkdir -p "$res"
  log "$name: daemon replay"
  rc=0
  daemon=("$BIN/thermolio-daemon" --config "$CONFIG" --replay "$mcap" --trajectory-out "$res/estimate.tum"
          --lio-stats-out "$res/lio-stats.csv")
  if [[ -n "$TIME_BIN" ]]; then
    "$TIME_BIN" -v -o "$res/time.txt" "${daemon[@]}" > "$res/daemon.log" 2>&1 || rc=$?
  else
    "${daemon[@]}" > "$res/daemon.log" 2>&1 || rc=$?
  fi
  echo "$rc" > "$res/daemon.rc"
  if [[ -s "$res/estimate.tum" ]]; then
    log "$name: analyze"
    "$BIN/thermolio-analyze" traj --estimate "$res/estimate.tum" --truth "$mcap.truth/trajectory.tum" \
      --json "$res/traj.json" --png "$res/traj.png" > "$res/analyze.log" 2>&1 || echo "$?" > "$res/analyze.rc"
  fi
  RESULTS+=("$name|$lidar|$seconds|$res|$mcap")
done
(( RECORD_ONLY )) && exit $ANY_FAIL
(( ${#RESULTS[@]} )) || { echo "run_lio_sequences.sh: no sequence ran (see --list)" >&2; exit 2; }

python3 - "${RESULTS[@]}" <<'PY' || ANY_FAIL=1
import csv, json, math, os, re, statistics, sys

TARGET = dict(ate_m=0.03, drift_pct=0.3, median_ms=10.0, p99_ms=30.0)

def pct(v, q):
    v = sorted(v)
    if not v: return float("nan")
    k = (len(v) - 1) * q
    lo, hi = math.floor(k), math.ceil(k)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)

def stats(path):
    """Per-scan rows of the daemon's --lio-stats-out CSV (columns by name)."""
    if not os.path.exists(path): return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows

def col(row, *names):
    for n in names:
        for k in row:
            if k.strip().lower() == n: return row[k]
    return None

def num(x):
    try: return float(x)
    except (TypeError, ValueError): return float("nan")

table, failed, notes = [], False, []
for arg in sys.argv[1:]:
    name, lidar, seconds, res, mcap = arg.split("|")
    rc = open(f"{res}/daemon.rc").read().strip()
    traj = {}
    if os.path.exists(f"{res}/traj.json"):
        traj = json.load(open(f"{res}/traj.json"))
    rows = stats(f"{res}/lio-stats.csv") or []
    status = [str(col(r, "status") or "").lower() for r in rows]
    # Time the scans the filter updates on (not the ones queued while it initialises).
    updating = [r for r, s in zip(rows, status) if s not in ("notstarted", "initialising")] or rows
    ms = [num(col(r, "processing_ms")) for r in updating]
    ms = [m for m in ms if not math.isnan(m)]
    diverged = any("diverg" in s for s in status)
    degenerate = sum("degenerate" in s for s in status)
    rss = [num(col(r, "rss_bytes")) for r in rows]
    peak = float("nan")
    if os.path.exists(f"{res}/time.txt"):
        m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f"{res}/time.txt").read())
        if m: peak = int(m.group(1)) / 1024.0
    if math.isnan(peak) and rss: peak = max(r for r in rss if not math.isnan(r)) / 2**20
    ate, rpe1, rpe10, drift, length = (num(traj.get(k)) for k in
        ("ate_rmse_m", "rpe_1m_trans_pct", "rpe_10m_trans_pct", "end_drift_pct", "path_length_m"))
    med, p99 = pct(ms, 0.5), pct(ms, 0.99)
    # Does the degeneracy flag catch the drift? (thermolio-analyze traj: the estimate's degenerate stretches
    # against the drift of 1 s windows; a fast drift outside them is degeneracy the LIO did not report.)
    degen_s, caught, worst = (num(traj.get(k)) for k in ("degenerate_s", "drift_caught_pct", "worst_tracking_drift_m_s"))
    checks = {
        "exit": rc == "0",
        "trajectory": bool(traj),
        "ATE": ate <= TARGET["ate_m"],
        "drift": drift <= TARGET["drift_pct"],
        "median": med <= TARGET["median_ms"],
        "p99": p99 <= TARGET["p99_ms"],
        "not diverged": not diverged and bool(rows),
    }
    ok = all(checks.values())
    failed |= not ok
    why = ",".join(k for k, v in checks.items() if not v)
    f = lambda v, p=1: "-" if math.isnan(v) else f"{v:.{p}f}"
    table.append([name, lidar, f"{float(seconds):.0f} s", f(length), f(ate * 100, 2), f(rpe1, 2), f(rpe10, 2),
                  f(drift, 3), f(degen_s), f(caught, 0), f(worst * 100), f(med, 2), f(p99, 2), f(peak, 0),
                  "diverged" if diverged else (("tracking" + (f" ({degenerate} degen.)" if degenerate else ""))
                                               if rows else "no stats"),
                  "PASS" if ok else "FAIL " + why])
    # Memory flat: RSS of the first vs the last 10 minutes of a long run (scan stamps in ns).
    stamps = [num(col(r, "stamp", "stamp_ns")) for r in rows]
    if float(seconds) >= 1200 and rows:
        t0 = min(stamps)
        first = [r for s, r in zip(stamps, rss) if (s - t0) * 1e-9 <= 600 and not math.isnan(r)]
        last = [r for s, r in zip(stamps, rss) if (max(stamps) - s) * 1e-9 <= 600 and not math.isnan(r)]
        if first and last:
            a, b = max(first) / 2**20, max(last) / 2**20
            flat = b <= a * 1.10 + 16
            failed |= not flat
            notes.append(f"{name}: peak RSS first 10 min {a:.0f} MB, last 10 min {b:.0f} MB "
                         f"({(b - a) / a * 100:+.1f} %): {'memory flat' if flat else 'MEMORY GROWS'}")

head = ["sequence", "lidar", "duration", "path m", "ATE RMSE cm", "RPE 1 m %", "RPE 10 m %", "end drift %",
        "degen. s", "drift caught %", "worst tracking drift cm/s", "median ms", "p99 ms", "peak RSS MB", "status", "result"]
w = [max(len(str(r[i])) for r in table + [head]) for i in range(len(head))]
line = lambda r: "| " + " | ".join(str(c).ljust(w[i]) for i, c in enumerate(r)) + " |"
print(line(head))
print("|" + "|".join("-" * (x + 2) for x in w) + "|")
for r in table: print(line(r))
print(f"targets: ATE <= {TARGET['ate_m']*100:.0f} cm, end drift <= {TARGET['drift_pct']} %, per-scan median <= "
      f"{TARGET['median_ms']:.0f} ms, p99 <= {TARGET['p99_ms']:.0f} ms, no divergence; load average "
      f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
for n in notes: print(n)
sys.exit(1 if failed else 0)
PY
exit $ANY_FAIL
