#!/usr/bin/env bash
# thermolio-analyze epochs on the paper's four epochs of the simulator's hall (09:00, 12:45, 16:01, 22:10):
# the hall walk recorded at each (32 s, camera at 10 Hz, seed 3: the same LiDAR data, so the same LIO frame),
# replayed into a site of four sessions; `epochs --site` with the classes from the night session; then
# score.py against the truth, with the maps' own dT error beside it (--map-floor). Prints the recording and
# replay times, the command's table and timings, and the figures. Keeps nothing unless KEEP=DIR is set (then
# the site and the outputs stay there).
# Usage: tests/bench/epochs/run.sh [BUILD_DIR]   (default: build)
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
bin="${1:-$top/build}/bin"
if [[ -n "${KEEP:-}" ]]; then
  work="$KEEP"; mkdir -p "$work"
else
  work="$(mktemp -d /tmp/thermolio-bench-epochs.XXXXXX)"
  trap 'rm -rf "$work"' EXIT
fi
export CYCLONEDDS_URI="file://$top/deploy/cyclonedds/loopback.xml,<Domain Id=\"$(( 150 + RANDOM % 50 ))\"/>"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
seconds() { python3 -c "print(f'{($2 - $1) / 1e9:.1f}')"; }
truths=()
for t in 09:00 12:45 16:01 22:10; do
  n="e${t/:/}"
  t0=$(date +%s%N)
  "$bin/thermolio-sim" --scene hall --trajectory hall-walk --time-of-day "$t" --duration 32 --thermal-rate-hz 10 \
    --seed 3 --record "$work/$n.mcap" > "$work/$n-sim.log" 2>&1
  t1=$(date +%s%N)
  "$bin/thermolio-daemon" --config "$top/deploy/config/sim.yaml" --rig "$work/$n.mcap.truth/rig.yaml" \
    --replay "$work/$n.mcap" --save-out "$work/site/$n" > "$work/$n-daemon.log" 2>&1
  t2=$(date +%s%N)
  rm -f "$work/$n.mcap"
  echo "$n: recorded in $(seconds "$t0" "$t1") s, replayed into a session in $(seconds "$t1" "$t2") s"
  truths+=(--truth "$n=$work/$n.mcap.truth")
done
t0=$(date +%s%N)
"$bin/thermolio-analyze" epochs --site "$work/site" --out "$work/out" --segment-from e2210 2> "$work/epochs.log"
t1=$(date +%s%N)
python3 - "$work/out/epochs.json" "$(seconds "$t0" "$t1")" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["timings_s"]
print(f"epochs: {sys.argv[2]} s wall clock; load {t['load']:.1f} s, segment {t['segment']:.1f} s, "
      f"compare {t['compare']:.2f} s, write {t['write']:.1f} s")
PY
python3 "$top/tests/bench/epochs/score.py" --sim "$bin/thermolio-sim" --out "$work/out" "${truths[@]}" \
  --sample 50000 --map-floor --json "$work/figures.json"
