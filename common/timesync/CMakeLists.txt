# thermolio_common_timesync: maps a device clock (Livox LiDAR/IMU, GigE Vision camera) onto the host clock
# from (device stamp, host receive time) pairs. Pure computation; the daemon feeds it and reads the mapping.
thermolio_library(thermolio_common_timesync
  SOURCES
    ClockSyncConfig.cpp
    LowerEnvelopeFit.cpp
    ClockSync.cpp
  PUBLIC_LINK thermolio_common_config)
