# Extrinsic calibration capture (paper §3.3, issue 6): the rig on a tripod, perfectly still (no jitter:
# the LiDAR's non-repetitive pattern fills in over the 15 s and the thermal frames average), looking
# north at the calibration scene's wall, pilaster, window, steps, crate, cabinet and tilted block in the
# late-morning sun.
version: "1"
kind: hold
scene: calibration
description: "Static tripod at (0, 0, 1.5) facing the calibration scene's wall 7 m north"
start_time_of_day: "10:30"
duration_s: 15
seed: 3
jitter:
  position_rms_m: 0
  attitude_rms_deg: 0
waypoints:
  - {position: [0.0, 0.0, 1.5], look_at: [6.0, 0.0, 0.9]}
