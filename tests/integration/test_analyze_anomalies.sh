#!/usr/bin/env bash
# Anomaly detection on the simulator's scenes (issue 13 §5 and §9): a walk recorded, replayed into a session
# (--save-out), then `thermolio-analyze anomalies --session DIR --json` scored against the scene's defects
# (tests/integration/anomaly_score.py: footprints clipped to their faces, the true contrast of each at the
# session's time from `thermolio-sim truth-temperature`, the LIO frame mapped onto the world with the
# trajectory truth). Two scenes: the demo's own walk on the overpass at 12:45 (sun, shadows), and the hall
# walk at 22:10 (glass, night). Prints recall, precision, false alarms per 100 m^2, centroid and area errors
# and the kinds beside the issue's targets; asserts the figures this detector reaches per scene (the issue's
# note says how far from the targets that is, and why).
# timeout-s: 480
source "$(dirname "$0")/lib.sh"

# scene trajectory duration_s min_recall min_precision max_centroid_median_m max_area_median min_kind_rate
score_scene() {
  local scene="$1" trajectory="$2" duration="$3"
  session_fixture S "$scene-$trajectory-${duration}s" --scene "$scene" --trajectory "$trajectory" --duration "$duration" \
    --thermal-rate-hz 10 --seed 3
  mkdir -p "$WORK/site" && ln -sfn "$S" "$WORK/site/$scene" && ln -sfn "$S_TRUTH" "$WORK/$scene.mcap.truth"
  grep -q "anomaly: [0-9]* examinations" "$S_LOG" || fail "the daemon examined no map for anomalies"

  log "$scene: anomalies --json (the issue's contract), the map as CSV for the truth's coverage"
  "$BIN/thermolio-analyze" anomalies --session "$WORK/site/$scene" --json > "$WORK/$scene.json" 2> "$WORK/$scene.err" \
    || fail "anomalies: $(cat "$WORK/$scene.err")"
  "$BIN/thermolio-analyze" export --map "$WORK/site/$scene/map.tlmap" --out "$WORK/$scene.csv" > /dev/null \
    || fail "export --out $scene.csv"
  python3 "$THERMOLIO_SOURCE_DIR/tests/integration/anomaly_score.py" queries "$WORK/$scene.mcap.truth" \
    "$WORK/site/$scene" > "$WORK/$scene-queries.txt" || fail "truth queries"
  "$BIN/thermolio-sim" truth-temperature --truth "$WORK/$scene.mcap.truth" --tolerance-m 0.05 \
    < "$WORK/$scene-queries.txt" > "$WORK/$scene-answers.txt" 2> "$WORK/truth.err" \
    || fail "truth-temperature: $(cat "$WORK/truth.err")"
  python3 "$THERMOLIO_SOURCE_DIR/tests/integration/anomaly_score.py" score "$WORK/$scene.mcap.truth" \
    "$WORK/site/$scene" "$WORK/$scene.json" "$WORK/$scene.csv" "$WORK/$scene-answers.txt" \
    --json "$WORK/$scene-figures.json" || fail "$scene: scoring"
  python3 - "$WORK/$scene.json" "$WORK/$scene-figures.json" "${@:4}" <<'PY' || fail "$scene: anomaly figures (above)"
import json, math, sys
result, f = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
min_recall, min_precision, max_centroid, max_area, min_kind = map(float, sys.argv[3:8])
# The contract: a list `anomalies` whose objects have centroid_m [x, y, z], area_m2, delta_temperature_c, kind.
assert isinstance(result["anomalies"], list) and result["anomalies"], "no anomalies at all"
for a in result["anomalies"]:
    assert len(a["centroid_m"]) == 3 and all(math.isfinite(x) for x in a["centroid_m"]), a
    assert a["area_m2"] > 0 and math.isfinite(a["delta_temperature_c"]), a
    assert a["kind"] in ("moisture", "crack", "delamination", "thermal_bridge", "unknown"), a["kind"]
assert f["eligible"] >= 5, f"only {f['eligible']} eligible defects: the walk no longer sees them"
assert f["recall"] >= min_recall, f"recall {f['recall']:.2f} < {min_recall}"
assert f["precision"] >= min_precision, f"precision {f['precision']:.2f} < {min_precision}"
assert f["centroid_error_median_m"] <= max_centroid, f"centroid median {f['centroid_error_median_m']:.3f} m"
assert f["area_error_median"] <= max_area, f"area error median {f['area_error_median']:.2f}"
assert f["kind_rate"] >= min_kind, f"kinds {f['kind_rate']:.2f}"
PY
}

# Bounds a regression would cross, under what was measured on 2026-12-25 (overpass walk: recall 1.0,
# precision ~0.5, centroid median ~3 cm, area median ~2 %, kinds 7/7; hall walk: recall 5/6, precision
# ~0.24, centroid ~7 cm, area ~3 %, kinds 5/5), short of the issue's targets where they fall short.
score_scene overpass walk 30 0.8 0.25 0.08 0.25 0.7
score_scene hall hall-walk 32 0.6 0.12 0.15 0.25 0.7

log "bad input: a folder that is no session, and an unknown key"
run_rc rc "$BIN/thermolio-analyze" anomalies --session "$WORK"
expect_eq "$rc" 2 "anomalies on a folder without session.json"
expect_contains "$rc_OUT" "$WORK" "the folder named"
run_rc rc "$BIN/thermolio-analyze" anomalies --session "$WORK/site/hall" --set no_such_key=1
expect_eq "$rc" 2 "anomalies --set no_such_key=1"
expect_contains "$rc_OUT" "no_such_key" "the key named"
log "ok"
