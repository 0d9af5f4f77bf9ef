#!/usr/bin/env bash
# Anomaly detection speed on what a user runs: the demo's own walk (the simulator's default scene and
# trajectory, the overpass at 12:45), the hall walk at 22:10 and the residential block (thermal bridges), camera at its default 50 Hz, replayed into
# sessions with the default daemon config. Prints per scene: voxels, the offline `thermolio-analyze
# anomalies` time (its own load/detect split and the wall clock), anomalies and set-aside regions, and the
# daemon's live examinations during the replay (count, the last one's voxels and seconds).
# Usage: tests/bench/anomaly/run.sh [BUILD_DIR]   (default: build)
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
bin="${1:-$top/build}/bin"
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
