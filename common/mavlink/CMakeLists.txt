# thermolio_common_mavlink: the MAVLink v1/v2 framing and the few messages a companion computer reads for an
# external IMU and the flight controller's clock (HIGHRES_IMU, SCALED_IMU, RAW_IMU, TIMESYNC, SYSTEM_TIME,
# HEARTBEAT), written by hand: no MAVLink library is packaged for Debian. For the daemon's MAVLink IMU
# driver and the simulator's flight-controller emulator.
thermolio_library(thermolio_common_mavlink
  SOURCES
    MavlinkFrame.cpp
    MavlinkMessages.cpp)
target_link_libraries(thermolio_common_mavlink PUBLIC thermolio_common_util)
