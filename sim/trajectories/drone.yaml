# Drone pass along the overpass's west side (scene: overpass) at 6-8 m altitude, gimbal pointing at the
# deck's side face (x = -1.5, z 5.0 .. 5.6) 8.5 m away; it flies out along +y, hovers, and returns lower,
# looking at the deck's edge and underside. x = -10 keeps it clear of the tree row (x in -8 .. 8 on the
# -y side). About 31 s; past the end it hovers.
version: "1"
kind: drone
scene: overpass
description: "Drone along the deck's west side face and back, 6-8 m altitude"
start_time_of_day: "09:00"
seed: 23
start_hold_s: 2.0             # static start: the LIO initialises from a still IMU
start_hold_jitter_scale: 0.1
after_end: hold
motion:
  speed_m_s: 2.0
  max_speed_m_s: 3.0
  max_accel_m_s2: 1.5
  max_turn_rate_deg_s: 45
jitter:
  position_rms_m: 0.002
  attitude_rms_deg: 0.1
  min_frequency_hz: 0.5
  max_frequency_hz: 8.0
waypoints:
  - {position: [-10, -13, 7.0], look_at: [-1.5, -13, 5.3]}
  - {position: [-10, -5, 7.5], look_at: [-1.5, -5, 5.3]}
  - {position: [-10, 5, 8.0], look_at: [-1.5, 5, 5.3]}
  - {position: [-10, 13, 7.5], look_at: [-1.5, 13, 5.3], dwell_s: 2.0}
  - {position: [-10, 5, 6.0], look_at: [-1.5, 5, 5.25]}
  - {position: [-10, -5, 6.0], look_at: [-1.5, -5, 5.25]}
  - {position: [-10, -13, 6.0], look_at: [-1.5, -13, 5.25]}
