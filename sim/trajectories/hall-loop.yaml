# Handheld loop in front of the hall (scene: hall: facade x = 12 facing -x, wings forward from both ends at
# |y| >= 18, x >= 5), the LIO benchmark's hall sequence. The facade and the paving are two planes; what fixes
# the rig along the facade (y) is the wings' inner faces, the entrance (landing, stair, canopy, porch
# columns, ramp), the lamp posts and planters. So after a 2 s still start (a little tremor) the inspector
# walks twice round a 5 m x 24 m rectangle in front of the facade (x 2 .. 7, y -12 .. 12), looking into the
# corners with the wings near the ends and at the entrance in the middle, the first lap low, the second
# higher (first-floor windows). About 2 minutes; then it starts again (after_end: loop).
version: "1"
kind: walk
scene: hall
description: "Two loops in front of the hall's facade, looking at the wings' corners and the entrance"
start_time_of_day: "22:10"
seed: 43
start_hold_s: 2.0
start_hold_jitter_scale: 0.1
after_end: loop
motion:
  speed_m_s: 1.1
  max_turn_rate_deg_s: 60
  height_m: 1.6
waypoints:
  - {position: [2, -12], look_at: [12, -18, 2.0]}       # the south wing's inner corner
  - {position: [2, -5], look_at: [12, -12, 2.5]}
  - {position: [2, 2], look_at: [11, 1, 1.0]}           # the entrance
  - {position: [2, 8], look_at: [12, 14, 2.5]}
  - {position: [2, 12], look_at: [12, 18, 2.0]}         # the north wing's inner corner
  - {position: [4.5, 12], look_at: [12, 18, 2.5], speed_m_s: 0.7}
  - {position: [7, 12], look_at: [12, 18, 2.0]}
  - {position: [7, 6], look_at: [12, 12, 2.5]}
  - {position: [7, 0], look_at: [11, 0, 1.0]}           # the entrance, close
  - {position: [7, -6], look_at: [12, -12, 2.5]}
  - {position: [7, -12], look_at: [12, -18, 2.0]}
  - {position: [4.5, -12], look_at: [12, -18, 3.0], speed_m_s: 0.7}
  - {position: [2, -12], look_at: [12, -18, 3.5]}       # second lap: higher up
  - {position: [2, -5], look_at: [12, -11, 4.5]}
  - {position: [2, 2], look_at: [12, 1, 4.5]}
  - {position: [2, 8], look_at: [12, 13, 4.5]}
  - {position: [2, 12], look_at: [12, 18, 3.5]}
  - {position: [4.5, 12], look_at: [12, 18, 3.0], speed_m_s: 0.7}
  - {position: [7, 12], look_at: [12, 18, 3.0]}
  - {position: [7, 6], look_at: [12, 12, 3.5]}
  - {position: [7, 0], look_at: [11, 0, 2.5]}
  - {position: [7, -6], look_at: [12, -12, 3.5]}
  - {position: [7, -12], look_at: [12, -18, 3.0]}
  - {position: [4.5, -12], look_at: [12, -18, 2.5], speed_m_s: 0.7}
  - {position: [2, -12], look_at: [12, -18, 2.0]}
