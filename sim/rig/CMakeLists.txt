# thermolio_sim_rig: the simulator's truth about the rig that no rig file carries: the paper's nominal rig it
# starts from (default_rig) and the true device clocks (clocks.yaml of a truth folder).
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_sim_rig
  SOURCES
    DefaultRig.cpp
    DeviceClockTruth.cpp
  PUBLIC_LINK thermolio_common_rig Eigen3::Eigen)
