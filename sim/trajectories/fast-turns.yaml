# Static start, then fast turns (scene: overpass), the LIO benchmark's fast-motion sequence. The inspector
# stands on the road at (-7, -3) facing the deck's west side face, holds still for 2 s (a little tremor),
# then walks slowly (0.35 m steps) to x = -3 and back while swinging the rig left and right (yaw -45 .. +60:
# the south pier and the trees, the side face, the north pier) and up and down (pitch -35 .. +5: the
# underside, the piers), each swing as fast as the walk's limit of 60 deg/s allows. About 2 minutes.
version: "1"
kind: walk
scene: overpass
description: "Still start, then fast left-right and up-down swings at up to 60 deg/s under the overpass"
start_time_of_day: "12:45"
seed: 47
start_hold_s: 2.0
start_hold_jitter_scale: 0.1
duration_s: 120
motion:
  speed_m_s: 0.4
  max_speed_m_s: 1.0
  max_accel_m_s2: 1.0
  max_turn_rate_deg_s: 60
  height_m: 1.6
jitter:                    # a steadier hand than walk.yaml's 0.5 deg: the 60 deg/s bound includes the jitter,
  position_rms_m: 0.003    # so less of it leaves the swings themselves up to ~56 deg/s
  attitude_rms_deg: 0.1
waypoints:
  - {position: [-7, -3], yaw_deg: 0, pitch_deg: -15}    # the deck's west side face ahead, still for 2 s
  - {position: [-6.65, -3], yaw_deg: -45, pitch_deg: -5}
  - {position: [-6.3, -3], yaw_deg: 50, pitch_deg: -30}
  - {position: [-5.95, -3], yaw_deg: -40, pitch_deg: 5}
  - {position: [-5.6, -3], yaw_deg: 60, pitch_deg: -20}
  - {position: [-5.25, -3], yaw_deg: -45, pitch_deg: 0}
  - {position: [-4.9, -3], yaw_deg: 35, pitch_deg: -35}
  - {position: [-4.55, -3], yaw_deg: -45, pitch_deg: 5}
  - {position: [-4.2, -3], yaw_deg: 55, pitch_deg: -10}
  - {position: [-3.85, -3], yaw_deg: -30, pitch_deg: -25}
  - {position: [-3.5, -3], yaw_deg: 60, pitch_deg: 5}
  - {position: [-3.15, -3], yaw_deg: -45, pitch_deg: -15}
  - {position: [-3.5, -3], yaw_deg: 45, pitch_deg: -35}
  - {position: [-3.85, -3], yaw_deg: -45, pitch_deg: 5}
  - {position: [-4.2, -3], yaw_deg: 30, pitch_deg: -20}
  - {position: [-4.55, -3], yaw_deg: -45, pitch_deg: 0}
  - {position: [-4.9, -3], yaw_deg: 60, pitch_deg: -30}
  - {position: [-5.25, -3], yaw_deg: -45, pitch_deg: 5}
  - {position: [-5.6, -3], yaw_deg: 40, pitch_deg: -5}
  - {position: [-5.95, -3], yaw_deg: -45, pitch_deg: -25}
  - {position: [-6.3, -3], yaw_deg: 55, pitch_deg: 5}
  - {position: [-6.65, -3], yaw_deg: -35, pitch_deg: -35}
  - {position: [-7, -3], yaw_deg: 50, pitch_deg: -10}
  - {position: [-6.65, -3], yaw_deg: -45, pitch_deg: 5}
  - {position: [-6.3, -3], yaw_deg: 60, pitch_deg: -20}
  - {position: [-5.95, -3], yaw_deg: -40, pitch_deg: 5}
  - {position: [-5.6, -3], yaw_deg: 45, pitch_deg: -30}
  - {position: [-5.25, -3], yaw_deg: -45, pitch_deg: 0}
  - {position: [-4.9, -3], yaw_deg: 35, pitch_deg: -15}
  - {position: [-4.55, -3], yaw_deg: -45, pitch_deg: 5}
  - {position: [-4.2, -3], yaw_deg: 55, pitch_deg: -35}
  - {position: [-3.85, -3], yaw_deg: -45, pitch_deg: -5}
  - {position: [-3.5, -3], yaw_deg: 60, pitch_deg: -25}
  - {position: [-3.15, -3], yaw_deg: -45, pitch_deg: 5}
  - {position: [-3.5, -3], yaw_deg: 40, pitch_deg: 0}
  - {position: [-3.85, -3], yaw_deg: 0, pitch_deg: -15}
