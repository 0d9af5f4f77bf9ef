# Handheld loop round the pedestrian overpass (scene: overpass), the LIO benchmark's overpass sequence. The
# inspector stands still for 2 s (holding the rig still: a little tremor), then walks north along the west
# side at x = -9 looking at the deck's west side face, the underside and the piers, crosses under the deck
# at y = +12 (between the north pier and the stair) looking at the north pier, walks south along the east
# side at x = +9 looking at the east side face and the piers, and crosses back under the deck at y = -12
# past the tree row, looking at the south pier, to the start. One lap is about 2 minutes; past it the walk
# starts again (after_end: loop) for long runs. The rig always has the deck, a pier and the ground in view.
version: "1"
kind: walk
scene: overpass
description: "Loop round the overpass: west side, under the deck at y = +12, east side, back under at y = -12"
start_time_of_day: "12:45"
seed: 41
start_hold_s: 2.0
start_hold_jitter_scale: 0.1
after_end: loop
motion:
  speed_m_s: 0.8
  max_speed_m_s: 1.4
  max_accel_m_s2: 1.0
  max_turn_rate_deg_s: 60
  height_m: 1.6
jitter:
  position_rms_m: 0.004
  attitude_rms_deg: 0.5
gait:
  step_frequency_hz: 1.8
  vertical_amplitude_m: 0.01
  lateral_amplitude_m: 0.01
waypoints:
  - {position: [-9, -12], look_at: [0, -7.5, 2.5]}      # south pier and the underside beyond it
  - {position: [-9, -6], look_at: [-1.5, -4, 5.2]}      # west side face
  - {position: [-9, -1], look_at: [0, -7.5, 3.5]}       # back to the south pier
  - {position: [-9, 3], look_at: [0, 7.5, 3.5]}         # sweep across the underside to the north pier
  - {position: [-9, 8], look_at: [-1.5, 9, 5.2]}        # west side face beyond the north pier
  - {position: [-9, 12], look_at: [0, 7.5, 2.5]}        # north pier
  - {position: [-3, 12], look_at: [-1.2, 7.9, 2.0], speed_m_s: 0.6}   # under the deck: the north pier's corners
  - {position: [3, 12], look_at: [1.2, 7.9, 2.0], speed_m_s: 0.6}
  - {position: [9, 12], look_at: [0, 7.5, 2.5]}         # north pier from the east
  - {position: [9, 6], look_at: [1.5, 4, 5.2]}          # east side face
  - {position: [9, 1], look_at: [0, 7.5, 3.5]}          # back to the north pier
  - {position: [9, -3], look_at: [0, -7.5, 3.5]}        # sweep across to the south pier
  - {position: [9, -8], look_at: [1.5, -9, 5.2]}        # east side face beyond the south pier
  - {position: [9, -12], look_at: [0, -7.5, 2.5]}       # south pier
  - {position: [2, -12], look_at: [0, -7.5, 2.5], speed_m_s: 0.6}  # under the deck past the trees
  - {position: [-2, -12], look_at: [0, -7.5, 2.5], speed_m_s: 0.6}
  - {position: [-9, -12], look_at: [0, -7.5, 2.5]}      # the start again
