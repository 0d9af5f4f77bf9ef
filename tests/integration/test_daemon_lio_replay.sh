#!/usr/bin/env bash
# The issue's command-line contract for the LIO (issue 4, section 4), on a short simulator recording:
#   thermolio-daemon --config deploy/config/sim.yaml --replay FILE.mcap --trajectory-out EST.tum
# replays as fast as possible, exits 0 by itself, and writes a TUM trajectory in the truth's time base that
# covers the recording; --lio-stats-out gives one CSV line per scan. A recorder (a separate process on the
# isolated DDS domain) receives thermolio/pose at about lio.pose_rate_hz and thermolio/cloud per scan, and
# the last pose lies near the truth (a loose bound; the ATE regression is tests/integration/test_lio_*.sh).
source "$(dirname "$0")/lib.sh"
READER="$THERMOLIO_SOURCE_DIR/tests/mcap-reader"
[[ -d "$READER/node_modules" ]] || fail "tests/mcap-reader/node_modules missing: run deploy/install-deps.sh"

log "record 10 s of the hall walk"
"$BIN/thermolio-sim" --scene hall --trajectory hall-walk --duration 10 --thermal-rate-hz 1 --seed 3 \
  --record "$WORK/hall.mcap" > "$WORK/sim.log" 2>&1 || fail "thermolio-sim --record: $(tail -5 "$WORK/sim.log")"
truth="$WORK/hall.mcap.truth/trajectory.tum"
[[ -s "$truth" ]] || fail "no $truth"

log "a recorder for pose and cloud, then the daemon replays with --trajectory-out"
start rec "$BIN/thermolio-record" --output "$WORK/rec" --topics pose,cloud --status-interval-s 0
sleep 1  # the recorder is up before the daemon publishes (pose and cloud are volatile)
t0=$(date +%s%N)
start daemon "$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" \
  --rig "$WORK/hall.mcap.truth/rig.yaml" --replay "$WORK/hall.mcap" --trajectory-out "$WORK/est.tum" --lio-stats-out "$WORK/stats.csv" \
  --save-out "$WORK/site/batch"
wait_exit daemon 200
wall_s=$(python3 -c "print(($(date +%s%N) - $t0) / 1e9)")
expect_eq "$STOP_RC" 0 "daemon exit code after the replay"
log "daemon took $wall_s s"
grep -q "trajectory: .* poses written to $WORK/est.tum" "$WORK/daemon.log" || fail "no 'trajectory ... written' in the log"
sleep 1
stop_and_wait rec INT 10; expect_eq "$STOP_RC" 0 "recorder"
recorded=("$WORK"/rec/*.mcap)
[[ -s "${recorded[0]}" ]] || fail "the recorder wrote no file"

log "pose and cloud as received"
node "$READER/fields-mcap.mjs" "${recorded[0]}" --topic thermolio/pose \
  --fields stamp_ns,position_m.x,position_m.y,position_m.z,orientation.w,orientation.x,orientation.y,orientation.z,status,covariance \
  --out "$WORK/pose.jsonl" > "$WORK/pose-count.txt" || fail "pose messages do not decode"
node "$READER/fields-mcap.mjs" "${recorded[0]}" --topic thermolio/cloud --fields stamp_ns,point_count,has_temperature,has_point_time,draco \
  --out "$WORK/cloud.jsonl" > "$WORK/cloud-count.txt" || fail "cloud messages do not decode"
# The receive times (MCAP log times) of the poses: their rate is the wall-clock publication rate.
(cd "$READER" && node --input-type=module -e '
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { fileReadable } from "./indexed-file.mjs";
const h = await open(process.argv[1], "r");
const r = await McapIndexedReader.Initialize({ readable: fileReadable(h), decompressHandlers: await loadDecompressHandlers() });
const t = [];
for await (const m of r.readMessages({ topics: ["thermolio/pose"] })) t.push(m.logTime.toString());
console.log(t.join("\n"));
await h.close();' "${recorded[0]}") > "$WORK/pose-logtime.txt" || fail "reading the pose log times"

python3 - "$truth" "$WORK/est.tum" "$WORK/stats.csv" "$WORK/pose.jsonl" "$WORK/cloud.jsonl" "$WORK/pose-logtime.txt" <<'PY' || fail "LIO output checks (above)"
import bisect, csv, json, math, sys
from tum_poses import aligner, read_tum
truth_path, est_path, stats_path, pose_path, cloud_path, logtime_path = sys.argv[1:]

truth, est = read_tum(truth_path), read_tum(est_path)
assert len(est) > 50, f"only {len(est)} estimated poses for 10 s of 10 Hz scans"
assert all(b[0] > a[0] for a, b in zip(est, est[1:])), "estimated stamps not increasing"
assert all(abs(math.sqrt(sum(x * x for x in q)) - 1) < 1e-6 for _, _, q in est), "non-unit quaternions"
t_first, t_last = truth[0][0], truth[-1][0]
print(f"truth {t_first}..{t_last}, estimate {est[0][0]}..{est[-1][0]}, {len(est)} poses")
# Same time base: the estimate lies inside the truth's span, starts within the initialisation and ends at the
# last scan (10 Hz: within 0.2 s of the end).
assert t_first - 10**6 <= est[0][0] <= t_first + 2 * 10**9, "the estimate does not start at the recording's start"
assert t_last - 2 * 10**8 <= est[-1][0] <= t_last + 10**8, "the estimate does not reach the recording's end"

tt = [r[0] for r in truth]
def truth_at(t):
    i = min(max(bisect.bisect_left(tt, t), 1), len(tt) - 1)
    (ta, pa, qa), (tb, pb, qb) = truth[i - 1], truth[i]
    w = (t - ta) / (tb - ta)
    return [a + w * (b - a) for a, b in zip(pa, pb)], (qa if w < 0.5 else qb)

# The LIO world frame is the body at initialisation: align it on the first estimated pose and compare where
# the rig ends up.
t0, pe0, qe0 = est[0]
pt0, qt0 = truth_at(t0)
aligned = aligner(pe0, qe0, pt0, qt0)  # est world -> truth world
tn, pen, _ = est[-1]
ptn, _ = truth_at(tn)
err = math.dist(aligned(pen), ptn)
path = sum(math.dist(truth_at(a[0])[0], truth_at(b[0])[0]) for a, b in zip(est, est[1:]))
print(f"final position error {err:.3f} m after {path:.1f} m of path")
assert path > 3, f"the truth moved only {path:.1f} m: not a useful test"
assert err < 0.5, f"final position {err:.3f} m from the truth (loose bound 0.5 m)"

rows = list(csv.DictReader(open(stats_path)))
assert list(rows[0].keys()) == "stamp_ns,processing_ms,iterations,residuals,status,stationary,map_points,rss_bytes,min_eigenvalue".split(','), rows[0].keys()
assert abs(len(rows) - len(est)) <= 20, f"{len(rows)} stats lines vs {len(est)} poses"
tracking = sum(r['status'] == 'tracking' for r in rows)
assert tracking > len(rows) // 2, f"only {tracking} of {len(rows)} scans tracking"
assert all(int(r['rss_bytes']) > 0 and float(r['processing_ms']) >= 0 for r in rows)
assert int(rows[-1]['map_points']) > 1000, "no map"
assert not any(r['status'] == 'diverged' for r in rows), "diverged"

poses = [json.loads(l) for l in open(pose_path)]
assert len(poses) > 5, f"only {len(poses)} poses received"
stamps = [int(p[0]) for p in poses]
assert all(b > a for a, b in zip(stamps, stamps[1:])), "pose stamps not increasing"
assert all(p[9] == 36 for p in poses), "covariance is not 6x6"
log_t = [int(x) for x in open(logtime_path).read().split()]
span_s = (log_t[-1] - log_t[0]) / 1e9
rate = (len(log_t) - 1) / span_s if span_s > 0 else 0
print(f"{len(poses)} poses received over {span_s:.2f} s: {rate:.1f} Hz")
# 50 Hz (lio.pose_rate_hz); at most the configured rate, and not far below it on a loaded machine.
assert 15 < rate < 55, f"pose rate {rate:.1f} Hz, configured 50"
# The last pose published is near the end of the trajectory, and TRACKING (enum value 2).
last = poses[-1]
assert last[8] in ("LIO_TRACKING", 2), f"last pose status {last[8]}"
pl = [last[1], last[2], last[3]]
pt, _ = truth_at(int(last[0]))
err_pose = math.dist(aligned(pl), pt)
print(f"last pose at {int(last[0])}: {err_pose:.3f} m from the truth")
assert err_pose < 0.6, f"last pose {err_pose:.3f} m from the truth"

clouds = [json.loads(l) for l in open(cloud_path)]
assert len(clouds) > 0.8 * len(est), f"{len(clouds)} clouds for {len(est)} scans"
# With the fusion on (the default), a scan a thermal frame covered carries its painted points with temperatures.
assert all(c[1] > 100 and c[2] in (True, False) and c[3] is True and c[4] > 0 for c in clouds), clouds[:3]
PY
log "the session --save-out wrote, as thermolio-analyze sessions reads it, against the simulator's clock"
"$BIN/thermolio-analyze" sessions --session "$WORK/site/batch" --json > "$WORK/sessions.json" 2> "$WORK/sessions.err" \
  || fail "analyze sessions: $(cat "$WORK/sessions.err")"
python3 - "$WORK/sessions.json" "$WORK/est.tum" "$WORK/hall.mcap.truth/run.yaml" <<'PY' || fail "session manifest checks (above)"
import json, re, sys
sessions_path, est_path, run_path = sys.argv[1:]
report = json.load(open(sessions_path))
assert report["errors"] == [] and report["warnings"] == [] and report["skipped"] == [], report
(s,) = report["sessions"]
lines = [l.split() for l in open(est_path) if l.strip() and not l.startswith("#")]
stamps = [int(l[0].replace(".", "")) for l in lines]  # TUM seconds with nine decimals: the ns exactly
assert s["device_id"] == "sim-rig" and s["poses"] == len(lines), (s["device_id"], s["poses"], len(lines))
assert s["start_ns"] == stamps[0] and s["end_ns"] == stamps[-1], (s["start_ns"], s["end_ns"], stamps[0], stamps[-1])
assert s["map_voxels"] > 1000, s["map_voxels"]
assert {"map", "trajectory", "rig", "config", "status", "cloud"} <= set(s["files"]), s["files"]
# The simulator's own clock: its walk starts at start_time_of_day_h (local, the scene's site) at epoch_ns (UTC);
# the daemon's time of day comes from the stamps and session.utc_offset_h. They must agree to the nanosecond's
# worth of hours.
run = open(run_path).read()
start_h = float(re.search(r"^start_time_of_day_h: (\S+)", run, re.M).group(1))
epoch_ns = int(re.search(r"^epoch_ns: (\S+)", run, re.M).group(1))
expected_h = (start_h + (stamps[0] - epoch_ns) / 3.6e12) % 24
print(f"session: {s['poses']} poses, {s['map_voxels']} voxels, local {s['time_of_day_start_h']:.4f} h "
      f"(simulator {expected_h:.4f} h)")
assert abs(s["time_of_day_start_h"] - expected_h) < 1e-6, (s["time_of_day_start_h"], expected_h)
PY

log "save: the trajectory so far into the saved folder, the same poses as the batch run (deterministic)"
{ cat "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml"; printf 'output:\n  directory: "%s"\n' "$WORK/out"; } > "$WORK/save.yaml"
start daemon2 "$BIN/thermolio-daemon" --config "$WORK/save.yaml" --rig "$WORK/hall.mcap.truth/rig.yaml" --replay "$WORK/hall.mcap" --replay-rate 0
wait_until 20 "daemon answers" "$BIN/thermolio-ctl" status --device sim-rig --timeout 2
want=$(( $(grep -vc '^#' "$WORK/est.tum") - 1 ))  # all but (perhaps) the partial scan flushed at the end
saved_enough() {
  "$BIN/thermolio-ctl" save --device sim-rig --name s1 --timeout 5 > "$WORK/save.txt" 2>&1 || return 1
  [[ -f "$WORK/out/s1/trajectory.tum" ]] && (( $(grep -vc '^#' "$WORK/out/s1/trajectory.tum") >= want ))
}
wait_until 60 "a saved trajectory with $want poses" saved_enough
for f in config.yaml status.json trajectory.tum rig.yaml session.json; do [[ -s "$WORK/out/s1/$f" ]] || fail "save did not write $f"; done
python3 - "$WORK/est.tum" "$WORK/out/s1/trajectory.tum" <<'PY' || fail "saved trajectory differs from the batch run's"
import sys
a = [l for l in open(sys.argv[1]) if not l.startswith('#')]
b = [l for l in open(sys.argv[2]) if not l.startswith('#')]
assert len(b) >= len(a) - 1 and b == a[:len(b)], f"{len(b)} saved lines are not a prefix of the {len(a)} batch lines"
PY
log "ctl: save --trajectory writes the TUM where asked; lio-reset re-initialises the estimator"
"$BIN/thermolio-ctl" save --device sim-rig --name s2 --trajectory "$WORK/asked.tum" --timeout 5 > "$WORK/save2.txt" 2>&1 \
  || fail "ctl save --trajectory: $(cat "$WORK/save2.txt")"
[[ -s "$WORK/asked.tum" ]] || fail "save --trajectory did not write $WORK/asked.tum"
log "analyze sessions --site: s1 and s2 listed; s2 (its trajectory written elsewhere) cannot be analysed"
run_rc rc "$BIN/thermolio-analyze" sessions --site "$WORK/out"
expect_eq "$rc" 2 "sessions --site with a session without its trajectory"
expect_contains "$rc_OUT" "$WORK/out/s2: no trajectory" "the session without a trajectory named"
expect_contains "$rc_OUT" "s1 " "s1 listed"
run_rc rc "$BIN/thermolio-analyze" sessions --site "$WORK/out" --require map
expect_eq "$rc" 0 "sessions --site --require map: $rc_OUT"
"$BIN/thermolio-ctl" lio-reset --device sim-rig --why "integration test" --timeout 5 > "$WORK/reset.txt" 2>&1 \
  || fail "ctl lio-reset: $(cat "$WORK/reset.txt")"
wait_until 10 "the reset in the daemon's log" grep -q "integration test" "$WORK/daemon2.log"
stop_and_wait daemon2 INT 20; expect_eq "$STOP_RC" 0 "daemon exit code on SIGINT"
log "ok"
