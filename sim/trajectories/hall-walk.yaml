# Handheld walk along the hall's facade (scene: hall, facade plane x = 12 facing -x): the inspector walks
# along y at x = 3, 9 m from the wall, facing the facade and sidestepping, looking at the windows, the
# glass door at y = 0 with its stair and ramp, and the stains and cracks. At night (22:10) the moisture
# shows best. About 31 s; past the end the inspector stands still.
version: "1"
kind: walk
scene: hall
description: "Walk along the hall facade at x = 3, facing it"
start_time_of_day: "22:10"
seed: 31
start_hold_s: 2.0             # static start: the LIO initialises from a still IMU
start_hold_jitter_scale: 0.1
after_end: hold
motion:
  speed_m_s: 1.0
  max_turn_rate_deg_s: 60
  height_m: 1.6
waypoints:
  - {position: [3, -15], yaw_deg: 0, pitch_deg: -15}
  - {position: [3, -8], look_at: [12, -8, 5.0]}
  - {position: [3, -3], look_at: [12, -2, 3.0]}
  - {position: [3, 0], look_at: [12, 0, 1.5]}          # the glass door, stair and ramp
  - {position: [3, 3], look_at: [12, 2, 3.0]}
  - {position: [3, 8], look_at: [12, 8, 5.0]}
  - {position: [3, 15], yaw_deg: 0, pitch_deg: -15}
