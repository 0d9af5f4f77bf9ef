# thermolio_sim_sensors: what an emulated sensor measures (Livox scan pattern, IMU noise). Pure computation,
# seeded and deterministic; no sockets, no threads.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_sim_sensors
  SOURCES
    LivoxScanPattern.cpp
    ImuNoiseModel.cpp
  PUBLIC_LINK thermolio_common_config Eigen3::Eigen)
