# Handheld walk along the retaining wall (scene: retaining-wall, face x = 8 facing -x): the inspector walks
# north along the footpath at x = 3.5, 4.5 m from the wall, from y = -20 to +20, facing the wall and
# looking a little ahead along it (about 13 deg), at the weep holes, the joints and the coping. The wall's
# ends (y = +-28) stay out of view. In the evening (21:30) the moisture shows best. About 55 s; past the
# end the inspector stands still.
version: "1"
kind: walk
scene: retaining-wall
description: "Walk along the retaining wall at x = 3.5, facing it obliquely"
start_time_of_day: "21:30"
seed: 59
start_hold_s: 2.0             # static start: the LIO initialises from a still IMU
start_hold_jitter_scale: 0.1
after_end: hold
motion:
  speed_m_s: 0.75
  max_turn_rate_deg_s: 60
  height_m: 1.6
waypoints:
  - {position: [3.5, -20], look_at: [8, -19, 1.8]}
  - {position: [3.5, -10], look_at: [8, -9, 1.5]}      # the wet weep hole
  - {position: [3.5, 0], look_at: [8, 1, 2.0]}
  - {position: [3.5, 10], look_at: [8, 11, 2.0]}
  - {position: [3.5, 20], look_at: [8, 21, 1.8]}       # the crack behind, rising damp ahead
