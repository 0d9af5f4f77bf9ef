# Handheld walk along the apartment block's facade (scene: residential, facade x = 12 facing -x) at x = 4,
# 8 m from the wall, facing it and sidestepping, looking at the balconies, the lintels and the slab edge.
# In the evening (22:10) the thermal bridges show warm. About 30 s; past the end the inspector stands still.
version: "1"
kind: walk
scene: residential
description: "Walk along the apartment block's facade at x = 4, facing it"
start_time_of_day: "22:10"
seed: 47
start_hold_s: 2.0
start_hold_jitter_scale: 0.1
after_end: hold
motion:
  speed_m_s: 1.0
  max_turn_rate_deg_s: 60
  height_m: 1.6
waypoints:
  - {position: [4, -12], yaw_deg: 0, pitch_deg: -10}
  - {position: [4, -8], look_at: [12, -8, 4.0]}
  - {position: [4, -3], look_at: [12, -3, 3.0]}
  - {position: [4, 0], look_at: [12, 0, 2.0]}
  - {position: [4, 3], look_at: [12, 3, 2.5]}
  - {position: [4, 8], look_at: [12, 8, 5.0]}
  - {position: [4, 12], yaw_deg: 0, pitch_deg: -10}
