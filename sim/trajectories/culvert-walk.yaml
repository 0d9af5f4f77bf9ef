# Handheld walk along the culvert's headwall (scene: culvert, headwall face x = 10 facing -x): the
# inspector sidesteps north along x = 4.8, 5.2 m from the headwall, facing it, from y = -10 (beyond the
# south wing wall's end at y = -7.7) across the gravel channel to y = +10 (beyond the north wing's end),
# looking at the wing walls, the headwall with the pipe and the parapet, the apron and the cracks and
# stains. In the afternoon (15:30) the west-facing headwall is in the sun. About 45 s; past the end the
# inspector stands still.
version: "1"
kind: walk
scene: culvert
description: "Walk along the culvert headwall at x = 4.8, facing it, past both wing walls"
start_time_of_day: "15:30"
seed: 53
start_hold_s: 2.0             # static start: the LIO initialises from a still IMU
start_hold_jitter_scale: 0.1
after_end: hold
motion:
  speed_m_s: 0.47
  max_turn_rate_deg_s: 60
  height_m: 1.6
waypoints:
  - {position: [4.8, -10], look_at: [10, -5, 1.8]}     # the south wing wall and the headwall's south end
  - {position: [4.8, -6], look_at: [9, -5, 1.5]}       # along the south wing's face (its crack)
  - {position: [4.8, -2.5], look_at: [10, -2.5, 2.2]}  # the headwall's south half, the leaking joint
  - {position: [4.8, 0], look_at: [10, 0, 1.1]}        # the pipe, the wet stain below it, the apron
  - {position: [4.8, 2.5], look_at: [10, 2.5, 2.2]}    # the delamination
  - {position: [4.8, 6], look_at: [9, 5, 1.5]}         # along the north wing's face (its crack)
  - {position: [4.8, 10], look_at: [10, 5, 1.8]}       # the north wing wall and the headwall's north end
