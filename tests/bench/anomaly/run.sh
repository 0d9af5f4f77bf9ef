#!/usr/bin/env bash
# Anomaly detection speed on what a user runs: the demo's own walk (the simulator's default scene and
# trajectory, the overpass at 12:45), the hall walk at 22:10 and the residential block (thermal bridges), camera
# at its default 50 Hz, replayed into sessions with the default daemon config. Prints per scene: voxels, the
# offline `thermolio-analyze anomalies` time (its own load/detect split and the wall clock), anomalies and
# set-aside regions, and the daemon's live examinations during the replay (as fast as possible: count, the
# last one's voxels, changed voxels and seconds, the longest).
# Then the live path at the map's update rate (issue 13 §8):
#   - the demo walk replayed as recorded (rate 1) with anomaly.interval_s=LIVE_INTERVAL_S (default 0.2): the
#     daemon's examinations' changed voxels and seconds (median, p90, max) from its debug log;
#   - bench_anomaly_incremental: a synthetic corridor walk grown to 0.5, 1.0 and 1.65 M voxels, per update
#     (20 000 voxels observed again or new, then 5 000) the incremental examination's milliseconds beside a
#     full examination of the same map.
# Usage: tests/bench/anomaly/run.sh [BUILD_DIR]   (default: build)
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
bin="${1:-$top/build}/bin"
live_interval_s="${LIVE_INTERVAL_S:-0.2}"
work="$(mktemp -d /tmp/thermolio-bench-anomaly.XXXXXX)"
trap 'rm -rf "$work"' EXIT
export CYCLONEDDS_URI="file://$top/deploy/cyclonedds/loopback.xml,<Domain Id=\"$(( 150 + RANDOM % 50 ))\"/>"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%-22s %9s %8s %8s %8s %9s %9s  %s\n" scene voxels load_s detect_s wall_s anomalies set_aside "live examinations"
for run in "overpass::" "hall:hall-walk:32" "residential:residential-walk:30"; do
  IFS=: read -r scene trajectory duration <<< "$run"
  args=(--scene "$scene" --seed 5 --record "$work/$scene.mcap")
  [[ -n "$trajectory" ]] && args+=(--trajectory "$trajectory")
  [[ -n "$duration" ]] && args+=(--duration "$duration")
  "$bin/thermolio-sim" "${args[@]}" > "$work/$scene-sim.log" 2>&1
  "$bin/thermolio-daemon" --config "$top/deploy/config/sim.yaml" --rig "$work/$scene.mcap.truth/rig.yaml" \
    --replay "$work/$scene.mcap" --save-out "$work/$scene" > "$work/$scene-daemon.log" 2>&1
  t0=$(date +%s.%N)
  "$bin/thermolio-analyze" anomalies --session "$work/$scene" --json > "$work/$scene.json" 2> /dev/null
  t1=$(date +%s.%N)
  live=$(grep -o "anomaly: [0-9]* examinations.*" "$work/$scene-daemon.log" | head -1)
  python3 - "$work/$scene.json" "$scene${trajectory:+ ($trajectory)}" "$t0" "$t1" "$live" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
wall = float(sys.argv[4]) - float(sys.argv[3])
print(f"{sys.argv[2]:22s} {r['voxels']:9d} {r['timings_s']['load']:8.2f} {r['timings_s']['detect']:8.2f} {wall:8.2f} "
      f"{len(r['anomalies']):9d} {len(r['set_aside']):9d}  {sys.argv[5]}")
PY
done

echo
echo "live, the demo walk replayed as recorded, anomaly.interval_s=$live_interval_s:"
"$bin/thermolio-daemon" --config "$top/deploy/config/sim.yaml" --rig "$work/overpass.mcap.truth/rig.yaml" \
  --replay "$work/overpass.mcap" --replay-rate 1 --exit-when-done --log-level debug \
  --set "anomaly.interval_s=$live_interval_s" > "$work/live-daemon.log" 2>&1
python3 - "$work/live-daemon.log" <<'PY'
import re, sys
rows = [(int(m.group(1)), int(m.group(2)), float(m.group(3)) + float(m.group(4)), float(m.group(5)))
        for m in re.finditer(r"anomaly: \d+ tiles \((\d+) voxels, (\d+) changed\) copied in ([0-9.]+) s, "
                             r"examined in ([0-9.]+) s \(CPU ([0-9.]+) s", open(sys.argv[1]).read())]
if not rows:
    sys.exit("no examinations in the daemon's log")
def q(values, f):
    values = sorted(values)
    return values[int(f * (len(values) - 1))]
rows = rows[:-1]  # the last is finish()'s, matching every tile again
copied, changed, seconds, cpu = zip(*rows)
print(f"  {len(rows)} examinations; voxels copied (whole changed tiles) median {q(copied, .5)}, changed median "
      f"{q(changed, .5)} p90 {q(changed, .9)} max {max(changed)}; wall ms median {1e3 * q(seconds, .5):.1f} "
      f"p90 {1e3 * q(seconds, .9):.1f} max {1e3 * max(seconds):.1f}; CPU ms median {1e3 * q(cpu, .5):.1f} "
      f"p90 {1e3 * q(cpu, .9):.1f} max {1e3 * max(cpu):.1f}")
PY

echo
"$bin/bench_anomaly_incremental" --sizes 500000,1000000,1650000 --updates 20 --step-m 0.1 --view-m 1.0
echo
"$bin/bench_anomaly_incremental" --sizes 1650000 --updates 20 --step-m 0.03 --view-m 0.25
