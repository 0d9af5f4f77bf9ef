# As calib-tripod.yaml, with the residual tremor of a tripod in light wind (0.5 mm, 0.03 deg rms): over the
# 750 averaged frames it moves each edge across a fraction of a pixel, so the mean image locates edges
# between pixel centres, which the simulator's one-ray-per-pixel rendering of a perfectly still view cannot
# (tests/bench/calib_extrinsic/README.md: the half-pixel bias of calib-tripod goes away).
version: "1"
kind: hold
scene: calibration
description: "Tripod at (0, 0, 1.5) facing the calibration scene's wall 7 m north, light wind"
start_time_of_day: "10:30"
duration_s: 15
seed: 3
jitter:
  position_rms_m: 0.0005
  attitude_rms_deg: 0.03
waypoints:
  - {position: [0.0, 0.0, 1.5], look_at: [6.0, 0.0, 0.9]}
