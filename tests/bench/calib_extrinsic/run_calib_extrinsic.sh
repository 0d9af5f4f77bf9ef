#!/usr/bin/env bash
# Targetless LiDAR-thermal extrinsic calibration on the simulator (issue 6, section 3): one capture of the
# calibration scene (sim/scenes/calibration.yaml) from the static tripod (sim/trajectories/calib-tripod.yaml,
# 15 s, Avia + 50 Hz camera, NETD 35 mK), then --trials random initial errors up to --init-error-deg and
# --init-error-m, each solved by the noise-model solver and the unweighted point-to-line baseline. Prints the
# per-trial table and the per-axis statistics (the paper's Fig. 5). Prints figures; never fails on them
# (only on a tool that does not run).
#   tests/bench/calib_extrinsic/run_calib_extrinsic.sh [--bin build/bin] [--out DIR] [--trials N] [--seed S]
#       [--init-error-deg A] [--init-error-m D] [--duration-s T] [--trajectory calib-tripod|calib-tripod-wind|FILE]
set -euo pipefail
SRC="$(cd "$(dirname "$0")/../../.." && pwd)"
BIN="$SRC/build/bin"
OUT=""
TRIALS=20
SEED=1
DEG=3
M=0.10
DURATION=15
TRAJECTORY=calib-tripod
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bin) BIN="$(cd "$2" && pwd)"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --trials) TRIALS="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --init-error-deg) DEG="$2"; shift 2 ;;
    --init-error-m) M="$2"; shift 2 ;;
    --duration-s) DURATION="$2"; shift 2 ;;
    --trajectory) TRAJECTORY="$2"; shift 2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[[ -n "$OUT" ]] || OUT="$(mktemp -d /tmp/calib-extrinsic.XXXXXX)"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
[[ -x "$BIN/thermolio-calib" ]] || { echo "missing $BIN/thermolio-calib" >&2; exit 2; }
command -v jq >/dev/null || { echo "needs jq" >&2; exit 2; }

start=$(date +%s)
set +e
"$BIN/thermolio-calib" extrinsic --sim --sim-trajectory "$TRAJECTORY" --seed "$SEED" --duration-s "$DURATION" --trials "$TRIALS" \
  --init-error-deg "$DEG" --init-error-m "$M" --work-dir "$OUT/work" --out "$OUT/figures" --json \
  >"$OUT/report.json" 2>"$OUT/log.txt"
rc=$?
set -e
wall=$(( $(date +%s) - start ))
if [[ $rc -ne 0 ]]; then
  echo "thermolio-calib extrinsic exited $rc (log: $OUT/log.txt)"
  tail -5 "$OUT/log.txt"
  [[ -s "$OUT/report.json" ]] && jq -r '.verdict // empty' "$OUT/report.json"
  exit 1
fi
R="$OUT/report.json"
echo "capture: $(jq -r '.capture.points' "$R") LiDAR points over $(jq -r '.capture.lidar_duration_s' "$R") s," \
  "$(jq -r '.capture.thermal_frames' "$R") thermal frames; $(jq -r '.lidar_edges.planes' "$R") planes," \
  "$(jq -r '.lidar_edges.lines' "$R") edge lines, $(jq -r '.lidar_edges.points' "$R") edge points;" \
  "$(jq -r '.thermal_edges.pixels' "$R") thermal edge pixels"
echo
echo "trial  init_deg init_m  | noise model: rot_deg  rx      ry      rz      | tx_m     ty_m     tz_m     ok | unweighted: rot_deg  tx_m     ty_m     tz_m     ok"
jq -r '.trials.rows[] | [ .trial, .initial_error.rotation_error_deg, .initial_error.translation_error_m,
    .noise_model.rotation_error_deg, .noise_model.rotation_error_axis_deg[0], .noise_model.rotation_error_axis_deg[1],
    .noise_model.rotation_error_axis_deg[2], .noise_model.translation_error_axis_m[0],
    .noise_model.translation_error_axis_m[1], .noise_model.translation_error_axis_m[2],
    (if .noise_model.within_tolerance then "y" else "N" end),
    .unweighted.rotation_error_deg, .unweighted.translation_error_axis_m[0], .unweighted.translation_error_axis_m[1],
    .unweighted.translation_error_axis_m[2], (if .unweighted.within_tolerance then "y" else "N" end) ]
  | @tsv' "$R" |
  awk -F'\t' '{ printf "%5d  %7.2f  %6.3f | %20.4f %+7.4f %+7.4f %+7.4f | %+8.4f %+8.4f %+8.4f  %s | %19.4f %+8.4f %+8.4f %+8.4f  %s\n",
               $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16 }'
echo
for solver in noise_model unweighted; do
  jq -r --arg s "$solver" '.trials[$s] as $t |
    "\($s): converged \($t.converged)/\($t.trials) (rate \($t.convergence_rate)), accepted \($t.accepted); worst rotation \($t.max_rotation_error_deg) deg, worst translation axis \($t.max_translation_axis_error_m) m",
    "  rotation deg (camera x, y, z):    mean \($t.rotation_error_deg.mean | map(. * 10000 | round / 10000))  std \($t.rotation_error_deg.std | map(. * 10000 | round / 10000))  max|.| \($t.rotation_error_deg.max_abs | map(. * 10000 | round / 10000))",
    "  translation m (camera x, y, z):   mean \($t.translation_error_m.mean | map(. * 10000 | round / 10000))  std \($t.translation_error_m.std | map(. * 10000 | round / 10000))  max|.| \($t.translation_error_m.max_abs | map(. * 10000 | round / 10000))"' "$R"
done
echo
echo "target (>= 95 % within 0.1 deg and 1 cm per axis, noise model): $(jq -r '.target_met' "$R"); wall time ${wall} s"
echo "report: $R; figures: $OUT/figures; log: $OUT/log.txt"
