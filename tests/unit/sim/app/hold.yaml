# A test trajectory: a tripod 10 m in front of the wall of wall.yaml, looking straight at it, no jitter.
version: "1"
kind: hold
start_time_of_day: "12:00"
duration_s: 10
seed: 1
jitter: {position_rms_m: 0.0, attitude_rms_deg: 0.0}
waypoints:
  - {position: [0.0, 0.0, 2.0], look_at: [10.0, 0.0, 2.0]}
