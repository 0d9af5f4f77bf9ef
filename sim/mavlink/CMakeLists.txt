# thermolio_sim_mavlink: a flight controller's MAVLink stream over UDP (HEARTBEAT, SYSTEM_TIME, HIGHRES_IMU or
# SCALED_IMU from the simulator's IMU model, TIMESYNC answered), the external IMU of a drone rig in
# thermolio-sim --live --imu external.
thermolio_library(thermolio_sim_mavlink
  SOURCES
    FlightControllerEmulator.cpp
  PUBLIC_LINK thermolio_common_mavlink thermolio_common_livox thermolio_common_net thermolio_common_config Threads::Threads)
