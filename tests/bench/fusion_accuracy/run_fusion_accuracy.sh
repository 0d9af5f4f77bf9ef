#!/usr/bin/env bash
# Fusion accuracy and bandwidth against the simulator's truth (issue 5, section 5). Prints figures; never
# fails on them (only on a tool that does not run).
#   tests/bench/fusion_accuracy/run_fusion_accuracy.sh [--bin build/bin] [--out DIR] [--quick]
# 1. Records (thermolio-sim --record): the overpass walk (30 s, Avia, 50 Hz camera) and the pillar pass
#    (sim/scenes/pillar.yaml + sim/trajectories/pillar-pass.yaml, 36 s).
# 2. Replays each through the daemon (deploy/config/sim.yaml, as fast as possible) with --trajectory-out and
#    --map-out, once with the true rig (FILE.truth/rig.yaml: K, B and the camera's true spectral response)
#    and once with a copy whose T_cam_lidar is off by 1 deg and 2 cm (perturb-rig), the reflected and sky
#    temperatures set to the scene's air and sky; the overpass also with the shipped config as it is; and
#    evaluates every map
#    (bench_fusion_accuracy evaluate: RMSE, occlusion leaks, defect centroids; JSON beside the maps).
# 3. Bandwidth: a Mid-70 overpass walk replayed at real time (--replay-rate 1) while thermolio-record
#    records thermolio/cloud and thermolio/map_tile; bytes/s and Mbit/s per topic from that recording.
# --quick: 12 s recordings (a smoke run of the whole chain).
set -euo pipefail
SRC="$(cd "$(dirname "$0")/../../.." && pwd)"
export THERMOLIO_SOURCE_DIR="$SRC"  # bench_fusion_accuracy finds run.yaml's relative scene paths there
BIN="$SRC/build/bin"
OUT=""
DURATION_OVERPASS=30
DURATION_PILLAR=36
DURATION_BANDWIDTH=30
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bin) BIN="$(cd "$2" && pwd)"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --quick) DURATION_OVERPASS=12; DURATION_PILLAR=12; DURATION_BANDWIDTH=12; shift ;;
    -h|--help) sed -n 2,16p "$0"; exit 0 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[[ -n "$OUT" ]] || OUT="$(mktemp -d /tmp/fusion-accuracy.XXXXXX)"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
for tool in thermolio-sim thermolio-daemon thermolio-record bench_fusion_accuracy; do
  [[ -x "$BIN/$tool" ]] || { echo "missing $BIN/$tool" >&2; exit 2; }
done
# A private loopback DDS domain: the bandwidth run's recorder sees only this daemon.
DOMAIN=$(( 1 + ($$ + RANDOM) % 200 ))
export CYCLONEDDS_URI="file://$SRC/deploy/cyclonedds/loopback.xml,<Domain Id=\"$DOMAIN\"/>"
cd "$SRC"   # run.yaml keeps the scene paths as given, relative to here
log() { echo "[$(date +%H:%M:%S)] $*" >&2; }

record() {  # name scene trajectory duration [sim options...]
  local name=$1 scene=$2 trajectory=$3 duration=$4; shift 4
  if [[ -s "$OUT/$name.mcap" && -s "$OUT/$name.mcap.truth/trajectory.tum" ]]; then
    log "$name: recording exists, kept"; return
  fi
  log "$name: thermolio-sim --scene $scene --trajectory $trajectory --duration $duration $*"
  "$BIN/thermolio-sim" --scene "$scene" --trajectory "$trajectory" --duration "$duration" "$@" \
    --record "$OUT/$name.mcap" > "$OUT/$name.sim.log" 2>&1 || { tail -5 "$OUT/$name.sim.log" >&2; exit 1; }
}

EXTRA=()  # more daemon options for the next replay_and_evaluate
replay_and_evaluate() {  # name label rig_file
  local name=$1 label=$2 rig=$3
  log "$label: daemon replay (rig $(basename "$rig"))"
  local t0=$(date +%s%N)
  "$BIN/thermolio-daemon" --config "${CONFIG:-deploy/config/sim.yaml}" --replay "$OUT/$name.mcap" --rig "$rig" \
    --trajectory-out "$OUT/$label.tum" --map-out "$OUT/$label.ply" "${EXTRA[@]}" > "$OUT/$label.daemon.log" 2>&1 \
    || { log "$label: daemon failed: $(tail -3 "$OUT/$label.daemon.log")"; return 0; }
  local wall=$(( ($(date +%s%N) - t0) / 1000000 ))
  log "$label: replay took $wall ms"
  [[ -s "$OUT/$label.ply" ]] || { log "$label: no map written"; return 0; }
  "$BIN/bench_fusion_accuracy" evaluate --map "$OUT/$label.ply" --trajectory "$OUT/$label.tum" \
    --truth "$OUT/$name.mcap.truth" --json "$OUT/$label.json" --label "$label" | grep -v '^JSON ' \
    | tee "$OUT/$label.txt"
}

record overpass overpass walk "$DURATION_OVERPASS"
record pillar sim/scenes/pillar.yaml sim/trajectories/pillar-pass.yaml "$DURATION_PILLAR"
# The true calibration: the truth's rig.yaml (K, B and the camera's true spectral response).
# The reflected temperatures an inspector sets on site: the air temperature for what walls reflect, the sky's
# for upward faces (fusion.reflect_sky_on_upward_surfaces, on in deploy/config/sim.yaml).
config_with_reflected() {  # name -> $OUT/$name.sim.yaml
  local name=$1 air sky
  air=$("$BIN/bench_fusion_accuracy" air-temperature --truth "$OUT/$name.mcap.truth")
  sky=$("$BIN/bench_fusion_accuracy" air-temperature --sky --truth "$OUT/$name.mcap.truth")
  python3 - "$SRC/deploy/config/sim.yaml" "$OUT/$name.sim.yaml" "$air" "$sky" <<'PY2'
import re, sys
src, dst, air, sky = sys.argv[1:]
text = open(src).read()
for key, value in (("reflected_temperature_c", air), ("sky_temperature_c", sky)):
    text, n = re.subn(r"^(  %s:) *[-0-9.]+" % key, r"\g<1> " + value, text, flags=re.M)
    if n != 1: sys.exit(f"{src}: fusion.{key} not found once")
open(dst, "w").write(text)
PY2
  log "$name: fusion.reflected_temperature_c $air (the scene's air), fusion.sky_temperature_c $sky"
}
for name in overpass pillar; do
  cp "$OUT/$name.mcap.truth/rig.yaml" "$OUT/$name.rig-true.yaml"
  "$BIN/bench_fusion_accuracy" perturb-rig --in "$OUT/$name.rig-true.yaml" \
    --out "$OUT/$name.rig-perturbed.yaml" --rotation-deg 1 --translation-m 0.02 >&2
  config_with_reflected "$name"
  CONFIG="$OUT/$name.sim.yaml" replay_and_evaluate "$name" "$name-true-rig" "$OUT/$name.rig-true.yaml"
  CONFIG="$OUT/$name.sim.yaml" replay_and_evaluate "$name" "$name-perturbed-rig" "$OUT/$name.rig-perturbed.yaml"
  # The same wrong rig with the online refinement putting what it finds in force (issue 14 §5): the map keeps
  # what was painted before the correction. The daemon rewrites the rig file it was given, so a copy.
  cp "$OUT/$name.rig-perturbed.yaml" "$OUT/$name.rig-online.yaml"
  EXTRA=(--set calibration.online.enabled=true --set calibration.online.mode=apply)
  CONFIG="$OUT/$name.sim.yaml" replay_and_evaluate "$name" "$name-perturbed-rig-online" "$OUT/$name.rig-online.yaml"
  EXTRA=()
  log "$name-perturbed-rig-online: $(grep -h 'calibration.online: online refinement from\|calibration.online: .* frames taken' "$OUT/$name-perturbed-rig-online.daemon.log" | sed 's/.*calibration.online: //')"
  log "$name-perturbed-rig-online: T_cam_lidar against the truth before $(python3 "$SRC/tests/integration/rig_extrinsic.py" error "$OUT/$name.rig-perturbed.yaml" "$OUT/$name.rig-true.yaml"), after $(python3 "$SRC/tests/integration/rig_extrinsic.py" error "$OUT/$name.rig-online.yaml" "$OUT/$name.rig-true.yaml") (deg, |m| per axis)"
done
# The shipped configuration as it is (the overpass's reflected and sky temperatures at 12:45) on the overpass.
CONFIG="$SRC/deploy/config/sim.yaml" replay_and_evaluate overpass overpass-true-rig-default-config "$OUT/overpass.rig-true.yaml"

# Bandwidth at the Mid-70 rate, real time.
record overpass-mid70 overpass walk "$DURATION_BANDWIDTH" --lidar mid70
rm -rf "$OUT/bandwidth"
log "bandwidth: recorder on thermolio/cloud + thermolio/map_tile, daemon replays the Mid-70 walk at real time"
"$BIN/thermolio-record" --output "$OUT/bandwidth" --topics cloud map_tile --status-interval-s 0 \
  > "$OUT/bandwidth.record.log" 2>&1 &
rec_pid=$!
sleep 1
"$BIN/thermolio-daemon" --config deploy/config/sim.yaml --replay "$OUT/overpass-mid70.mcap" --replay-rate 1 \
  --rig "$OUT/overpass-mid70.mcap.truth/rig.yaml" \
  --exit-when-done > "$OUT/bandwidth.daemon.log" 2>&1 || log "bandwidth: daemon exit $?"
sleep 2   # map tiles are sent at <= 1 Hz: the last ones arrive after the replay
kill -INT "$rec_pid"; wait "$rec_pid" || true
files=("$OUT"/bandwidth/*.mcap)
if [[ -s "${files[0]}" ]]; then
  "$BIN/bench_fusion_accuracy" topic-rate "${files[@]}" --topics thermolio/cloud thermolio/map_tile \
    --span-s "$DURATION_BANDWIDTH" --json "$OUT/bandwidth.json" | grep -v '^JSON ' | tee "$OUT/bandwidth.txt"
else
  log "bandwidth: the recorder wrote nothing"
fi

log "summary (JSON in $OUT)"
python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
print(f"{'run':34} {'voxels':>9} {'RMSE':>7} {'mean':>7} {'p95':>7} {'<=0.5':>7} {'smooth':>7} {'low-e RMSE':>10} {'leaks':>6} {'ATE m':>7}")
for label in ["overpass-true-rig", "overpass-perturbed-rig", "overpass-perturbed-rig-online", "overpass-true-rig-default-config",
              "pillar-true-rig", "pillar-perturbed-rig", "pillar-perturbed-rig-online"]:
    p = os.path.join(out, label + ".json")
    if not os.path.exists(p):
        print(f"{label:34} (not run)"); continue
    j = json.load(open(p))
    e, l = j["temperature_error"], j["temperature_error_low_emissivity_specular"]
    leaks = j.get("occlusion", {}).get("leaks_signature_and_occluded_view", "-")
    sm = j["temperature_error_away_from_sharp_edges"]
    print(f"{label:34} {e['count']:>9} {e['rmse_c']:>7.3f} {e['mean_error_c']:>+7.3f} {e['p95_abs_error_c']:>7.3f} "
          f"{100*e['within_0_5_c']:>6.1f}% {sm['rmse_c']:>7.3f} {l['rmse_c'] if l['count'] else float('nan'):>10.3f} {leaks:>6} {j['alignment']['ate_rmse_m']:>7.3f}")
    for d in j["defects"]:
        if "centroid_error_m" in d:
            print(f"    defect {d['kind']:12} on {d['surface']:10} centroid error {1000*d['centroid_error_m']:6.1f} mm "
                  f"(coverage alone: {1000*d.get('truth_sampled_centroid_error_m', float('nan')):6.1f} mm)")
        else:
            print(f"    defect {d['kind']:12} on {d['surface']:10} {d['status']}")
p = os.path.join(out, "bandwidth.json")
if os.path.exists(p):
    j = json.load(open(p))
    print(f"bandwidth (Mid-70, real time): cloud + map_tile {j['total_mbit_s']:.2f} Mbit/s (target <= 4)")
PY
