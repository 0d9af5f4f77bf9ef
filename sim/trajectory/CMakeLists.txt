# thermolio_sim_trajectory: the rig's true motion from a trajectory file (walk, hold, drone) with exact
# derivatives, and the ground-truth files written beside a run (trajectory.tum, rig.yaml).
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_sim_trajectory
  SOURCES
    QuinticSpline.cpp
    BandLimitedNoise.cpp
    TrajectoryConfig.cpp
    Trajectory.cpp
    TumFile.cpp
    GroundTruthWriter.cpp
  PUBLIC_LINK thermolio_common_rig thermolio_sim_sensors Eigen3::Eigen)
