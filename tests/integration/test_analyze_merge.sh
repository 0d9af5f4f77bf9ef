#!/usr/bin/env bash
# thermolio-analyze merge (issue 13 section 4) on simulated sessions: two views of the hall, hall-walk (32 s along
# the facade, facing it) and hall-loop (60 s round a rectangle in front of it, looking into the corners, at the
# wings and the entrance), which start 3.2 m and 31 deg apart, recorded by the simulator and replayed through the
# daemon into saved sessions (lib.sh's fixtures, shared with the align test), merged with the loop registered by
# align. Checked against a truth computed apart from the merge (tests/integration/merge_truth.py: each session's
# map.ply placed in the world by its own trajectory fit, not by the registration): the area each view sees and
# the area the loop adds, view counts on what both or only the loop saw, the merged anomalies against the scene's
# defects and against what each session found alone. The merged folder must be a session the other commands take;
# a session of another scene must be refused with exit 2 naming it; bad input named.
# labels: slow
# timeout-s: 1500
source "$(dirname "$0")/lib.sh"
A="$BIN/thermolio-analyze"

# session NAME SCENE TRAJECTORY DURATION SEED: the saved session as $WORK/site/NAME, its truth as
# $WORK/NAME.mcap.truth (the options of test_analyze_align.sh's, so both tests share the recordings).
session() {
  local name="$1" scene="$2" trajectory="$3" duration="$4" seed="$5"
  session_fixture S "$scene-$trajectory-${duration}s" --scene "$scene" --trajectory "$trajectory" --duration "$duration" \
    --thermal-rate-hz 10 --seed "$seed"
  mkdir -p "$WORK/$6" && ln -sfn "$S" "$WORK/$6/$name" && ln -sfn "$S_TRUTH" "$WORK/$name.mcap.truth"
  [[ -s "$WORK/$6/$name/map.tlmap" && -s "$WORK/$6/$name/trajectory.tum" ]] || fail "no saved session $name"
}

log "simulate and save: hall-walk (32 s), hall-loop (60 s), pillar-pass (10 s)"
session walk hall hall-walk 32 3 site
session loop hall hall-loop 60 3 site
session pillar pillar pillar-pass 10 5 other

log "merge walk and loop (loop registered by align)"
t0=$(date +%s%N)
"$A" merge --session "$WORK/site/walk" --session "$WORK/site/loop" --out "$WORK/merged" --json \
  > "$WORK/merge.json" 2> "$WORK/merge.log" || fail "merge exited $?: $(tail -3 "$WORK/merge.log")"
log "merge took $(python3 -c "print(round(($(date +%s%N) - $t0) / 1e9, 1))") s"
grep -q "fusing the voxels on the reference grid" "$WORK/merge.log" || fail "no progress on stderr: $(cat "$WORK/merge.log")"

log "against the truth (areas, view counts, defects)"
python3 - "$WORK" <<'PY' || fail "the merge against the truth (above)"
import json, math, sys, time
from defect_truth import clip_to_faces, match, read_defects
from merge_truth import area_m2, cells_of, near, to_world, world_fit
from ply_vertices import read_ply

work = sys.argv[1]
t0 = time.time()
d = json.load(open(f"{work}/merge.json"))
assert d == json.load(open(f"{work}/merged/merge.json")), "--json prints merge.json"
m = json.load(open(f"{work}/merged/session.json"))
assert [s["folder"] for s in m["merged_from"]] == ["walk", "loop"], m["merged_from"]
assert {"map", "cloud", "trajectory", "rig", "merge"} <= set(m["files"]), m["files"]
assert m["map_voxels"] == d["voxels"] > 0
walk, loop = d["sessions"]
assert walk["name"] == "walk" and walk["registration"] == "reference" and walk["fitness"] is None, walk
assert loop["name"] == "loop" and loop["registration"] == "align", loop
assert isinstance(loop["fitness"], float) and 0 < loop["fitness"] < 0.03 ** 2, loop["fitness"]
assert walk["added_area_m2"] == walk["area_m2"] > 0, walk
assert d["warnings"] == [], d["warnings"]

bad = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        bad.append(what)

# Areas: the truth's cells are the merge's patch size, in the world.
cell = d["patch_size_m"]
W = {n: world_fit(f"{work}/site/{n}", f"{work}/{n}.mcap.truth") for n in ("walk", "loop")}
C = {n: cells_of(to_world(*W[n], read_ply(f"{work}/site/{n}/map.ply")), cell) for n in ("walk", "loop")}
truth = {"walk": area_m2(C["walk"], lambda k: True, cell), "loop": area_m2(C["loop"], lambda k: True, cell),
         "added": area_m2(C["loop"], lambda k: not near(C["walk"], k, 1), cell)}
# Measured (2026-12-25): walk +1.8 %, loop +1.4 %, added +0.9 % (the merge's normals tilt a little off the axes:
# 1 / |n_a| > 1; the truth takes every surface as axis-aligned).
for name, s in (("walk", walk), ("loop", loop)):
    e = s["area_m2"] / truth[name] - 1
    check(abs(e) <= 0.05, f"{name}: area {s['area_m2']:.1f} m2, truth {truth[name]:.1f} m2 ({100 * e:+.1f} %)")
e = loop["added_area_m2"] / truth["added"] - 1
check(loop["added_area_m2"] > 0 and abs(e) <= 0.10,
      f"loop adds {loop['added_area_m2']:.1f} m2 beyond walk, truth {truth['added']:.1f} m2 ({100 * e:+.1f} %)")
check(d["merged_area_m2"] >= max(walk["area_m2"], loop["area_m2"]),
      f"merged {d['merged_area_m2']:.1f} m2 >= each view's ({walk['area_m2']:.1f}, {loop['area_m2']:.1f})")
union = walk["area_m2"] + loop["added_area_m2"]
check(abs(d["merged_area_m2"] / union - 1) <= 0.1,
      f"merged {d['merged_area_m2']:.1f} m2 within 10 % of walk + what loop adds ({union:.1f} m2)")
print(f"     (truth computed in {time.time() - t0:.0f} s)")

# View counts, read back from the merged map.ply, against who saw which cell in the truth.
merged = read_ply(f"{work}/merged/map.ply", ("x", "y", "z", "views", "session"))
world = to_world(*W["walk"], [p[:3] for p in merged])
both, loop_only, by_session = [0, 0], [0, 0], [0, 0]
for (x, y, z), p in zip(world, merged):
    k = (math.floor(x / cell), math.floor(y / cell), math.floor(z / cell))
    by_session[p[4]] += 1
    if k in C["walk"] and k in C["loop"]:
        both[0] += 1
        both[1] += p[3] == 2
    elif k in C["loop"] and not near(C["walk"], k, 2):
        loop_only[0] += 1
        loop_only[1] += p[3] == 1
check(sum(p[3] for p in merged) == sum(int(k) * v for k, v in d["views_histogram"].items()),
      "map.ply's views match views_histogram")
check(by_session == [walk["voxels_kept"], loop["voxels_kept"]], f"voxels per view {by_session}")
check(both[0] > 100000 and both[1] >= 0.95 * both[0],
      f"views = 2 on {both[1]} of {both[0]} voxels in cells both sessions saw ({100 * both[1] / max(1, both[0]):.1f} %)")
check(loop_only[0] > 10000 and loop_only[1] >= 0.95 * loop_only[0], f"views = 1 on {loop_only[1]} of {loop_only[0]} "
      f"voxels in cells only loop saw ({100 * loop_only[1] / max(1, loop_only[0]):.1f} %)")

# Anomalies against the defects; which sessions found each defect on their own (their own anomalies placed by
# their own trajectory fit, not by the merge's registration).
defects = clip_to_faces(read_defects(f"{work}/walk.mcap.truth"), f"{work}/walk.mcap.truth")


def centroid_error(found, k):
    best = max(found, key=lambda a: a["area_m2"])
    return best, math.dist(best["centroid_world_m"], defects[k]["centroid_m"])


def median(values):
    values = sorted(values)
    return values[len(values) // 2] if values else math.inf


found_by, alone_error = {}, {}
for s in (walk, loop):
    matches, _ = match(defects, s["anomalies"], *W[s["name"]])
    for k in matches:
        found_by.setdefault(k, set()).add(s["name"])
    alone_error[s["name"]] = median([centroid_error(found, k)[1] for k, found in matches.items()])
merged_matches, unmatched = match(defects, d["anomalies"], *W["walk"])
agree, two_views, errors = 0, 0, []
for k, found in sorted(merged_matches.items()):
    dd = defects[k]
    best, err = centroid_error(found, k)
    views = max(a["views"] for a in found)
    truth_views = len(found_by.get(k, ()))
    errors.append(err)
    agree += views == truth_views
    two_views += views == 2 and truth_views == 2
    print(f"     defect {k} {dd['kind']:12s} at ({dd['centroid_m'][0]:.1f}, {dd['centroid_m'][1]:.1f}, "
          f"{dd['centroid_m'][2]:.1f}): merged {best['kind']} {100 * err:.1f} cm off, views {views} (found alone "
          f"by {sorted(found_by.get(k, ()))}), confidence {best['confidence']:.2f} (merged {best['merged_confidence']:.2f})")
n = len(merged_matches)
alone = {s: len([k for k in found_by if s in found_by[k]]) for s in ("walk", "loop")}
# Measured (2026-12-25): 6, each view alone 6. Merging must not lose what a view finds; one defect may cross the
# detector's thresholds either way between runs (the daemon's maps differ by a few mm), hence the one of slack.
check(n >= max(alone.values()) - 1, f"the merged model finds {n} defects, each view alone {alone}")
# Measured (2026-12-25): 6 of 6 agree, 3 defects with views = 2 (moisture patches both views found).
check(n > 0 and agree >= 0.75 * n, f"views agree with the sessions' own finds on {agree} of {n} defects")
check(two_views >= 1, f"{two_views} defects found by both views have views = 2")
# Merging must not blur where a defect is: the merged centroids' median error against the single views'.
# Measured: merged 8.8 cm; walk alone 13.1, loop alone 22.4 cm (long cracks and streaks found in pieces weigh).
worst_alone = max(alone_error.values())
check(median(errors) <= worst_alone + 0.03, f"median centroid error {100 * median(errors):.1f} cm over {n} defects; "
      "each view alone " + ", ".join(f"{s} {100 * e:.1f} cm" for s, e in alone_error.items()))
for a in d["anomalies"]:
    assert 0 <= a["confidence"] <= 1 and 0 <= a["views"] <= 2 and a["views"] == len(a["detected_by"]), a
    if a["views"] >= 1:
        assert a["confidence"] >= a["best_single_confidence"] - 1e-9, a
    else:
        assert a["confidence"] == a["merged_confidence"], a
print(f"     {len(d['anomalies'])} merged anomalies, {len(unmatched)} on no defect")
assert not bad, "; ".join(bad)
PY

log "the merged folder is a session: anomalies (the same as merge's), render, export"
"$A" anomalies --session "$WORK/merged" --json > "$WORK/anomalies.json" 2> "$WORK/anomalies.log" \
  || fail "anomalies on the merged folder exited $?: $(tail -3 "$WORK/anomalies.log")"
python3 - "$WORK/merge.json" "$WORK/anomalies.json" <<'PY' || fail "anomalies of the merged folder differ from merge's (above)"
import json, sys
merged, alone = (json.load(open(p)) for p in sys.argv[1:3])
a = [(x["kind"], [round(v, 4) for v in x["centroid_m"]]) for x in merged["anomalies"]]
b = [(x["kind"], [round(v, 4) for v in x["centroid_m"]]) for x in alone["anomalies"]]
print(f"{len(a)} anomalies in merge.json, {len(b)} from `anomalies --session MERGED`")
assert a == b and alone["voxels"] == merged["voxels"], (a[:3], b[:3])
PY
"$A" render --map "$WORK/merged/map.tlmap" --out "$WORK/merged.png" --width-px 800 --height-px 500 > "$WORK/render.log" 2>&1 \
  || fail "render of the merged map exited $?: $(tail -3 "$WORK/render.log")"
[[ "$(head -c 8 "$WORK/merged.png" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] || fail "render wrote no PNG"
"$A" export --map "$WORK/merged/map.tlmap" --out "$WORK/merged.csv" --json > "$WORK/export.json" 2> "$WORK/export.log" \
  || fail "export of the merged map exited $?: $(tail -3 "$WORK/export.log")"
expect_eq "$(json 'd["voxels"]' < "$WORK/export.json")" "$(json 'd["voxels"]' < "$WORK/merge.json")" "voxels exported"

log "pillar onto walk: another scene, refused"
run_rc rc "$A" merge --session "$WORK/site/walk" --session "$WORK/other/pillar" --out "$WORK/refused" -q
expect_eq "$rc" 2 "exit code of a session of another scene"
expect_contains "$rc_OUT" "refused to register pillar ($WORK/other/pillar) onto walk ($WORK/site/walk)" "refusal names both"
[[ ! -e "$WORK/refused" ]] || fail "a refused merge left $WORK/refused"

log "bad input: one session, --out not empty, --transform naming no session or the reference"
both=(--session "$WORK/site/walk" --session "$WORK/site/loop")  # not --site: both start at one stamp, and a tie goes by name
run_rc rc "$A" merge --session "$WORK/site/walk" --out "$WORK/bad"
expect_eq "$rc" 2 "one session"
expect_contains "$rc_OUT" "needs 2 sessions, got 1" "one session named"
run_rc rc "$A" merge "${both[@]}" --out "$WORK/merged"
expect_eq "$rc" 2 "--out holding a merge"
expect_contains "$rc_OUT" "$WORK/merged: exists and is not an empty folder" "--out named"
echo '{"transform": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}' > "$WORK/identity.json"
run_rc rc "$A" merge "${both[@]}" --out "$WORK/bad" --transform "nosuch=$WORK/identity.json"
expect_eq "$rc" 2 "--transform naming no session"
expect_contains "$rc_OUT" "no session named 'nosuch' among walk, loop" "the name and the sessions"
run_rc rc "$A" merge "${both[@]}" --out "$WORK/bad" --transform "walk=$WORK/identity.json"
expect_eq "$rc" 2 "--transform of the reference"
expect_contains "$rc_OUT" "walk is the reference" "the reference named"
[[ ! -e "$WORK/bad" ]] || fail "a failed merge left $WORK/bad"
log "ok"
