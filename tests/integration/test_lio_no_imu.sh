#!/usr/bin/env bash
# LiDAR-only odometry (issue 14 §2): the paper's rig, a Livox Mid-70 without any IMU. 25 s of overpass-loop
# (the 2 s still start, then the walk along the west side looking at the deck and the piers) recorded with
# --lidar mid70 --imu none, replayed through the daemon with the stock sim.yaml (lio.motion_model auto), and
# scored with thermolio-analyze against the simulator's ground truth. Asserts: the daemon exits 0 and says it
# runs LiDAR-only (constant velocity) instead of waiting for an IMU, the estimate covers the recording from
# the first scans (no static period to wait for), ATE RMSE <= 5 cm (the issue's target), and a daemon
# replaying it as recorded answers `thermolio-ctl status` with lio.mode "LiDAR-only (constant velocity)" and
# status tracking. Nothing about time.
source "$(dirname "$0")/lib.sh"
SECONDS_SIM=25
ATE_BOUND_M=0.05

log "record $SECONDS_SIM s of overpass-loop (Mid-70, no IMU, no camera)"
"$BIN/thermolio-sim" --scene overpass --trajectory overpass-loop --lidar mid70 --imu none --thermal-rate-hz 0 \
  --duration "$SECONDS_SIM" --seed 4 --record "$WORK/seq.mcap" > "$WORK/sim.log" 2>&1 ||
  fail "thermolio-sim --record: $(tail -3 "$WORK/sim.log")"
TRUTH_DIR="$WORK/seq.mcap.truth"
[[ -s "$TRUTH_DIR/trajectory.tum" ]] || fail "no ground truth in $TRUTH_DIR"

log "daemon replay"
rc=0
"$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --replay "$WORK/seq.mcap" \
  --trajectory-out "$WORK/estimate.tum" --lio-stats-out "$WORK/lio-stats.csv" > "$WORK/daemon.log" 2>&1 || rc=$?
expect_eq "$rc" 0 "daemon exit code after the replay"
[[ -s "$WORK/estimate.tum" ]] || fail "the daemon wrote no trajectory"
grep -q "LiDAR-only (constant velocity)" "$WORK/daemon.log" ||
  fail "the daemon log does not say it runs LiDAR-only: $(grep 'lio:' "$WORK/daemon.log" | head -5)"

log "the estimate covers the recording"
python3 - "$WORK/estimate.tum" "$TRUTH_DIR/trajectory.tum" "$WORK/lio-stats.csv" <<'PY' || fail "estimate does not cover the recording"
import csv, sys
from tum_poses import check_covers
# No static IMU period to wait for: tracking from the first scans (the LiDAR's first second) to the end.
summary = check_covers(sys.argv[1], sys.argv[2], first_pose_within_s=1.5)
status = [r["status"] for r in csv.DictReader(open(sys.argv[3]))]
assert "diverged" not in status, "the LIO diverged"
assert status.count("tracking") + status.count("degenerate") >= 0.9 * len(status), f"statuses {set(status)}"
print(summary)
PY

log "thermolio-analyze traj"
"$BIN/thermolio-analyze" traj --estimate "$WORK/estimate.tum" --truth-dir "$TRUTH_DIR" --json "$WORK/traj.json" \
  > "$WORK/analyze.log" 2>&1 || fail "thermolio-analyze traj: $(tail -3 "$WORK/analyze.log")"
ate=$(json "d['ate_rmse_m']" < "$WORK/traj.json")
log "ATE RMSE $ate m (bound $ATE_BOUND_M m), path $(json "d['path_length_m']" < "$WORK/traj.json") m, end drift $(json "d['end_drift_pct']" < "$WORK/traj.json") %"
python3 -c "import sys; sys.exit(0 if $ate <= $ATE_BOUND_M else 1)" || fail "ATE RMSE $ate m > $ATE_BOUND_M m"

log "a running daemon's status says LiDAR-only, not waiting for IMU (the recording replayed as recorded)"
start daemon "$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --replay "$WORK/seq.mcap" \
  --replay-rate 1
lio_mode() {
  "$BIN/thermolio-ctl" --json -t 2 status -d sim-rig > "$WORK/status.json" 2>/dev/null &&
    [[ "$(json "d['result']['lio']['mode']" < "$WORK/status.json")" == "LiDAR-only (constant velocity)" ]]
}
wait_until 20 "status lio.mode 'LiDAR-only (constant velocity)'" lio_mode
expect_eq "$(json "d['result']['lio']['status']" < "$WORK/status.json")" tracking "status lio.status"
expect_contains "$(json "d['result']['lio']['detail']" < "$WORK/status.json")" "LiDAR-only (constant velocity)" \
  "status lio.detail"
stop_and_wait daemon INT 20
log "PASS"
