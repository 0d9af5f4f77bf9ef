#!/usr/bin/env bash
# The fusion accuracy benchmark's own yardstick (tests/bench/fusion_accuracy), on maps made straight from
# the simulator's truth (bench_fusion_accuracy synthetic: true temperatures + 0.1 degC noise per
# observation, in a LIO world turned 30 deg and moved): on the pillar pass it must align the map, find the
# RMSE near the noise, no occlusion leak and the damp patch within 1 cm; and when the map is painted
# through the columns (what a fusion without occlusion test does) it must count the leaks and see them in
# the true view geometry. The figures against the daemon come from run_fusion_accuracy.sh.
source "$(dirname "$0")/lib.sh"
TOOL="$BIN/bench_fusion_accuracy"
[[ -x "$TOOL" ]] || { log "SKIP: $TOOL not built (THERMOLIO_BUILD_BENCH=OFF)"; exit 0; }

log "record 12 s of the pillar pass (1 Hz camera: only the truth folder is used)"
(cd "$THERMOLIO_SOURCE_DIR" && "$BIN/thermolio-sim" --scene sim/scenes/pillar.yaml --trajectory sim/trajectories/pillar-pass.yaml \
  --duration 12 --thermal-rate-hz 1 --record "$WORK/pillar.mcap") > "$WORK/sim.log" 2>&1 || fail "thermolio-sim: $(tail -3 "$WORK/sim.log")"
truth="$WORK/pillar.mcap.truth"

log "a clean synthetic map"
"$TOOL" synthetic --truth "$truth" --map "$WORK/clean.ply" --trajectory "$WORK/clean.tum" || fail "synthetic"
"$TOOL" evaluate --map "$WORK/clean.ply" --trajectory "$WORK/clean.tum" --truth "$truth" --json "$WORK/clean.json" \
  > "$WORK/clean.txt" || fail "evaluate clean: $(cat "$WORK/clean.txt")"
log "a map painted through the columns"
"$TOOL" synthetic --truth "$truth" --map "$WORK/leak.ply" --trajectory "$WORK/leak.tum" --leak-occluded || fail "synthetic --leak-occluded"
"$TOOL" evaluate --map "$WORK/leak.ply" --trajectory "$WORK/leak.tum" --truth "$truth" --json "$WORK/leak.json" \
  > "$WORK/leak.txt" || fail "evaluate leak"
grep -v '^JSON' "$WORK/clean.txt"
python3 - "$WORK/clean.json" "$WORK/leak.json" <<'PY' || fail "figures (above)"
import json, sys
clean, leak = (json.load(open(p)) for p in sys.argv[1:])
bad = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok: bad.append(what)
e = clean["temperature_error"]
check(clean["alignment"]["ate_rmse_m"] < 1e-6, f"alignment recovers the made-up LIO world (ATE {clean['alignment']['ate_rmse_m']:.2e} m)")
check(clean["voxels"]["no_surface_within_tolerance"] < 0.001 * clean["voxels"]["total"], "every voxel finds its surface")
check(0.03 < e["rmse_c"] < 0.12, f"RMSE {e['rmse_c']:.3f} degC: the 0.1 degC observation noise averaged over a voxel's views")
check(abs(e["mean_error_c"]) < 0.01, f"no bias ({e['mean_error_c']:+.4f} degC)")
o = clean["occlusion"]
check(o["leak_signature_voxels"] == 0, f"clean map: {o['leak_signature_voxels']} leak signatures (0)")
check(o["sampled_with_occluded_views"] > 0.05 * o["sampled_for_exposure"], f"the wall is exposed to occlusion ({o['sampled_with_occluded_views']} of {o['sampled_for_exposure']} sampled)")
d = [x for x in clean["defects"] if x["surface"] == "wall"]
check(len(d) == 1 and d[0].get("centroid_error_m", 1) < 0.01, f"damp patch located within 1 cm ({d[0].get('centroid_error_m') if d else None})")
ol = leak["occlusion"]
check(ol["leaks_signature_and_occluded_view"] > 1000, f"leaky map: {ol['leaks_signature_and_occluded_view']} leaks found")
check(ol["signature_without_occluded_view"] < 0.01 * ol["leak_signature_voxels"], f"nearly all in occluded views ({ol['signature_without_occluded_view']} not)")
check(leak["temperature_error"]["mean_error_c"] < -0.05, "leaks pull the wall towards the colder columns")
sys.exit(1 if bad else 0)
PY
log "PASS"
