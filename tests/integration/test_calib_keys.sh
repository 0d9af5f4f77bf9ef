#!/usr/bin/env bash
# thermolio-calib's algorithm keys (clients/calib/README.md), for extrinsic, intrinsic and radiometric:
#   --print-default-config loads back through --config unchanged (--print-config prints the same keys),
#   an edited file and --set change what --print-config shows (--set after the file),
#   an out-of-range value, a rule across keys and an unknown key exit 2 naming the key,
#   the key tables in clients/calib/*/README.md are the programs' --print-config-reference output.
# No input is read: the keys are settled before a subcommand looks at its inputs.
source "$(dirname "$0")/lib.sh"
CALIB=("$BIN/thermolio-calib")
contains_block() { python3 -c "import sys; sys.exit(0 if open(sys.argv[2]).read() in open(sys.argv[1]).read() else 1)" "$@"; }

for cmd in extrinsic intrinsic radiometric; do
  log "$cmd: defaults round trip, README table"
  "${CALIB[@]}" "$cmd" --print-default-config > "$WORK/$cmd-defaults.yaml" || fail "$cmd --print-default-config"
  "${CALIB[@]}" "$cmd" --config "$WORK/$cmd-defaults.yaml" --print-config > "$WORK/$cmd-loaded.yaml" \
    || fail "$cmd --config of its printed defaults"
  diff <(tail -n +2 "$WORK/$cmd-defaults.yaml") <(tail -n +2 "$WORK/$cmd-loaded.yaml") \
    || fail "$cmd: the printed defaults did not load back unchanged"
  "${CALIB[@]}" "$cmd" --print-config-reference > "$WORK/$cmd-keys.md" || fail "$cmd --print-config-reference"
  contains_block "$THERMOLIO_SOURCE_DIR/clients/calib/$cmd/README.md" "$WORK/$cmd-keys.md" \
    || fail "clients/calib/$cmd/README.md's key table differs from thermolio-calib $cmd --print-config-reference (run deploy/update-docs.sh)"
done

log "extrinsic: a file, then --set on top"
sed 's/^    pixel_sigma_px: 1.5$/    pixel_sigma_px: 2.0/; s/^    min_contrast_k: 0.5$/    min_contrast_k: 0.7/' \
  "$WORK/extrinsic-defaults.yaml" > "$WORK/extrinsic.yaml"
"${CALIB[@]}" extrinsic --config "$WORK/extrinsic.yaml" --set solver.pixel_sigma_px=2.5 --print-config \
  > "$WORK/extrinsic-set.yaml" || fail "extrinsic --config --set"
grep -q '^    pixel_sigma_px: 2.5$' "$WORK/extrinsic-set.yaml" || fail "--set did not win over the file"
grep -q '^    min_contrast_k: 0.7$' "$WORK/extrinsic-set.yaml" || fail "the file's min_contrast_k was lost"

log "refusals exit 2 and name the key"
refused() {  # refused KEY ARGS...: exit code 2 and KEY in the message
  local key="$1"; shift
  run_rc rc "${CALIB[@]}" "$@"
  expect_eq "$rc" 2 "thermolio-calib $* exit code ($rc_OUT)"
  [[ "$rc_OUT" == *"$key"* ]] || fail "thermolio-calib $*: the message does not name $key: $rc_OUT"
}
refused extrinsic.solver.pixel_sigma_px extrinsic --set solver.pixel_sigma_px=0
refused extrinsic.thermal_edges.clip_low_pct extrinsic --set thermal_edges.clip_low_pct=50
refused extrinsic.solver.match_radius_px extrinsic --set "solver.match_radius_px=[5, 10]"
refused extrinsic.capture.duration_s extrinsic --sim --duration-s -1
refused solver.no_such_key extrinsic --set solver.no_such_key=1
refused intrinsic.calibration.min_views intrinsic --min-views 2
refused intrinsic.detector.preprocess.high_percentile intrinsic --set detector.preprocess.low_percentile=99.9
refused radiometric.settle.window_s radiometric --settle-window-s 0
refused radiometric.nominal_band_max_um radiometric --band 14,8
log "ok"
