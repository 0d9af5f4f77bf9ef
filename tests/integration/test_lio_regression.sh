#!/usr/bin/env bash
# LIO regression (issue 4): a short simulated sequence (20 s of overpass-loop: the 2 s still start, then the
# walk along the west side looking at the deck and the piers; Avia with its IMU, no camera) recorded, replayed
# through the daemon as fast as possible (`--replay FILE --trajectory-out EST.tum`, the issue's command
# line), and scored with thermolio-analyze against the simulator's ground truth. Asserts: the daemon exits
# 0, the estimate covers the recording (from the end of the still start to the last scan), and ATE RMSE
# <= 5 cm (the benchmark target is 3 cm; a good LIO sits well under it here). Nothing about time.
source "$(dirname "$0")/lib.sh"
SECONDS_SIM=20
ATE_BOUND_M=0.05

log "record $SECONDS_SIM s of overpass-loop (Avia, no camera)"
"$BIN/thermolio-sim" --scene overpass --trajectory overpass-loop --lidar avia --thermal-rate-hz 0 \
  --duration "$SECONDS_SIM" --seed 4 --record "$WORK/seq.mcap" > "$WORK/sim.log" 2>&1 ||
  fail "thermolio-sim --record: $(tail -3 "$WORK/sim.log")"
TRUTH="$WORK/seq.mcap.truth/trajectory.tum"
[[ -s "$TRUTH" ]] || fail "no ground truth $TRUTH"

log "daemon replay"
rc=0
"$BIN/thermolio-daemon" --config "$THERMOLIO_SOURCE_DIR/deploy/config/sim.yaml" --replay "$WORK/seq.mcap" \
  --trajectory-out "$WORK/estimate.tum" > "$WORK/daemon.log" 2>&1 || rc=$?
expect_eq "$rc" 0 "daemon exit code after the replay"
[[ -s "$WORK/estimate.tum" ]] || fail "the daemon wrote no trajectory"

log "the estimate covers the recording"
python3 - "$WORK/estimate.tum" "$TRUTH" <<'PY' || fail "estimate does not cover the recording"
import sys
from tum_poses import check_covers
# Tracking from at most 1.5 s after the 2 s still start to within 0.5 s of the end, at >= 8 poses/s.
print(check_covers(sys.argv[1], sys.argv[2], first_pose_within_s=3.5))
PY

log "thermolio-analyze traj"
"$BIN/thermolio-analyze" traj --estimate "$WORK/estimate.tum" --truth "$TRUTH" --json "$WORK/traj.json" \
  --png "$WORK/traj.png" > "$WORK/analyze.log" 2>&1 || fail "thermolio-analyze traj: $(tail -3 "$WORK/analyze.log")"
ate=$(json "d['ate_rmse_m']" < "$WORK/traj.json")
log "ATE RMSE $ate m (bound $ATE_BOUND_M m), path $(json "d['path_length_m']" < "$WORK/traj.json") m"
python3 -c "import sys; sys.exit(0 if $ate <= $ATE_BOUND_M else 1)" || fail "ATE RMSE $ate m > $ATE_BOUND_M m"
[[ -s "$WORK/traj.png" ]] || fail "no trajectory plot"
log "PASS"
