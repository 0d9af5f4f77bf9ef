# thermolio_daemon_imu: an external IMU over MAVLink (a flight controller's HIGHRES_IMU / SCALED_IMU on UDP,
# its clock from the stream and from TIMESYNC), for a LiDAR without one (the Mid-70 on a drone).
thermolio_library(thermolio_daemon_imu
  SOURCES
    MavlinkImuDriver.cpp
  PUBLIC_LINK thermolio_common_mavlink thermolio_common_livox thermolio_common_net thermolio_common_timesync thermolio_common_status Threads::Threads
  PRIVATE_LINK spdlog::spdlog)
