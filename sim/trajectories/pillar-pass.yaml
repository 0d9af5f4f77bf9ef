# Handheld pass in front of the pillar scene's wall (scene: pillar, wall face x = 10 facing -x, columns at
# (7.5, -2) and (7.8, 2.5)): 2 s still, then the inspector sidesteps along x = 3 from y = -6 to +6 facing
# the wall, steps forward to x = 5 and sidesteps back to y = -6. The columns' "shadows" on the wall (what
# they hide from the camera) sweep across it, over the damp patch between them, at 7 m and again at 5 m from
# the wall. At 22:00 the columns are about 7 degC colder than the wall. About 35 s.
version: "1"
kind: walk
scene: pillar
description: "Sidestep past two columns in front of a wall, there and back closer"
start_time_of_day: "22:00"
seed: 41
start_hold_s: 2.0             # static start: the LIO initialises from a still IMU
start_hold_jitter_scale: 0.1
after_end: hold
motion:
  speed_m_s: 0.8
  max_turn_rate_deg_s: 60
  height_m: 1.6
waypoints:
  - {position: [3, -6], look_at: [10, -4.5, 1.8]}
  - {position: [3, 0], look_at: [10, 0, 1.8]}
  - {position: [3, 6], look_at: [10, 4.5, 1.8]}
  - {position: [5, 6], look_at: [10, 4.0, 1.8]}
  - {position: [5, 0], look_at: [10, 0, 1.8]}
  - {position: [5, -6], look_at: [10, -4.0, 1.8]}
