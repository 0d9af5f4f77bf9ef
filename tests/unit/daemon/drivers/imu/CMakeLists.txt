# The MAVLink IMU driver (daemon/drivers/imu) against the simulator's flight-controller emulator over real UDP
# on 127.0.0.1 (ephemeral ports): the samples, their units, the FC clock mapped onto the host's against the
# emulator's truth, TIMESYNC, losses, a reboot, hostile datagrams.
thermolio_unit_test(test_daemon_drivers_imu
  SOURCES MavlinkImuDriverTest.cpp
  LINK thermolio_daemon_imu thermolio_sim_mavlink thermolio_sim_livox)
