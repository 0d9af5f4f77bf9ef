# thermolio-daemon configuration (generated with `thermolio-daemon --print-default-config`).
# Rig name used as the DDS key of every sample; empty: host name [empty or 1..64 of A-Z a-z 0-9 _ . -]
device_id: ""
# DDS partition of the site this rig works on [1..64 of A-Z a-z 0-9 _ . -]
site: "default"
dds:
  # DDS domain id; -1: the domain of CYCLONEDDS_URI [-1 .. 232]
  domain_id: -1
  # Cyclone DDS XML profile (deploy/cyclonedds/*.xml); empty: CYCLONEDDS_URI
  profile: ""
health:
  # Period of the Health topic in seconds [0.1 .. 60.0] (settable at run time)
  period_s: 1.0
output:
  # Folder for saved trajectories, maps and reports [a non-empty path]
  directory: "out"
log:
  # Log level [one of: trace, debug, info, warn, error] (settable at run time)
  level: "info"
sensors:
  lidar:
    # LiDAR driver (none until a driver is configured) [one of: none]
    driver: "none"
  camera:
    # Thermal camera driver (none until one is configured) [one of: none]
    driver: "none"
pipeline:
  # Start acquisition at launch instead of on `start` [true or false]
  start_on_launch: false
raw:
  # Publish the sensor streams on raw/lidar, raw/imu, raw/thermal (lossless) [true or false]
  publish: false
replay:
  # MCAP recording with raw topics to use as the sensor source instead of the drivers (--replay)
  file: ""
  # Replay only this device's streams; empty: all [empty or 1..64 of A-Z a-z 0-9 _ . -]
  device_id: ""
  # Replay speed: 1 = as recorded, 0 = as fast as possible [0.0 .. 1000.0]
  rate: 1.0
  # Shut down when the replay has been delivered [true or false]
  exit_when_done: false
