# thermolio_daemon_lidar: the Livox SDK1 host driver (discovery, handshake, heartbeat, sampling, IMU push,
# point and IMU packets with host-clock stamps, loss counting, reconnect), written by hand because the Livox
# SDK is not packaged for Debian.
thermolio_library(thermolio_daemon_lidar
  SOURCES
    LivoxDriver.cpp
    LivoxDriverConfig.cpp
    LivoxModel.cpp
    LivoxStatusText.cpp
  PUBLIC_LINK thermolio_common_livox thermolio_common_net thermolio_common_timesync thermolio_common_status Threads::Threads
  PRIVATE_LINK spdlog::spdlog)
