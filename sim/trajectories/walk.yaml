# Handheld walk under the pedestrian overpass (scene: overpass). The inspector walks along the road at
# y = -3 from x = -15 to +15, looking at the deck's west side face (x = -1.5) and then up at the underside
# and the -y pier, turns round on the spot at x = +15 and walks back looking at the east side face
# (x = +1.5) and the underside, slowing to 0.7 m/s under the deck. About 82 s; the first 30 s
# (thermolio-sim --duration 30) cover the west face and the underside.
version: "1"
kind: walk
scene: overpass
description: "Walk along the road under the overpass and back, looking at the deck sides and underside"
start_time_of_day: "12:45"
seed: 11
start_hold_s: 2.0             # static start: the LIO initialises from a still IMU
start_hold_jitter_scale: 0.1
after_end: hold
motion:
  speed_m_s: 1.0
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
  - {position: [-15, -3], look_at: [-1.5, -3, 5.3]}    # west side face ahead, 13.5 m away
  - {position: [-8, -3], look_at: [-1.5, -4, 5.3]}
  - {position: [-3.5, -3], look_at: [0, -7.5, 4.0], speed_m_s: 0.7}    # slower: underside and -y pier
  - {position: [0, -3], look_at: [0, -10, 5.0], speed_m_s: 0.7}        # under the deck: underside toward -y
  - {position: [3.5, -3], look_at: [0, -6, 5.0], speed_m_s: 0.7}       # looking back up at the underside
  - {position: [8, -3]}                                # along the road
  - {position: [15, -3], dwell_s: 1.0}                 # turn round on the spot
  - {position: [8, -3], look_at: [1.5, -3, 5.3]}       # east side face ahead
  - {position: [3.5, -3], look_at: [0, -1, 5.0], speed_m_s: 0.7}       # underside over the road
  - {position: [-1, -3], look_at: [0, -7.5, 4.0], speed_m_s: 0.7}      # the -y pier
  - {position: [-6, -3]}
  - {position: [-15, -3]}
