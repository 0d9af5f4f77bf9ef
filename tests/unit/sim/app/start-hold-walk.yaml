# A test trajectory: 2 s perfectly still 10 m in front of the wall of wall.yaml, then a walk along it while
# swinging the view (angular velocity and acceleration for the IMU tests), with the usual hand jitter.
version: "1"
kind: walk
start_time_of_day: "12:00"
seed: 9
start_hold_s: 2.0
waypoints:
  - {position: [0, -2], yaw_deg: 0, pitch_deg: 0}
  - {position: [0.5, -1], yaw_deg: 30, pitch_deg: -15}
  - {position: [1, 0], yaw_deg: -30, pitch_deg: 10}
  - {position: [1.5, 1], yaw_deg: 25, pitch_deg: -10}
  - {position: [2, 2], yaw_deg: 0, pitch_deg: 0}
