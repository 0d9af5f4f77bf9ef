# thermolio_sim_livox: a Livox SDK1 LiDAR (Mid-70, Avia, Horizon) on real UDP sockets — broadcast discovery,
# handshake, heartbeat, sampling, IMU push, point and IMU packets in real time — plus the synchronous packet
# maker the simulator's as-fast-as-possible mode uses, so both modes produce the same bytes.
thermolio_library(thermolio_sim_livox
  SOURCES
    AnalyticSources.cpp
    LivoxDeviceModel.cpp
    LivoxEmulator.cpp
    LivoxEmulatorConfig.cpp
    LivoxPacketMaker.cpp
    PacketLoss.cpp
  PUBLIC_LINK thermolio_common_livox thermolio_common_net thermolio_sim_sensors Threads::Threads)
