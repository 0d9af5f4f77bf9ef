# Fixed view (the paper's fixed-angle monitoring mode): a tripod on the road verge looking up at the
# overpass's west side face, the underside and the -y pier, in the afternoon sun. Tiny residual tremor of
# the tripod in wind.
version: "1"
kind: hold
scene: overpass
description: "Tripod on the road verge looking at the deck's west side, underside and -y pier"
start_time_of_day: "16:01"
duration_s: 60
seed: 5
jitter:
  position_rms_m: 0.0002
  attitude_rms_deg: 0.02
waypoints:
  - {position: [-7.0, -4.0, 1.5], look_at: [-1.5, -7.0, 4.3]}
