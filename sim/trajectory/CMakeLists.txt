# thermolio_sim_trajectory: the rig's true motion from a trajectory file (walk, hold, drone) with exact
# derivatives, and the ground-truth files written beside a run (trajectory.tum, rig.yaml).
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_sim_trajectory
  SOURCES
    QuinticSpline.cpp
    BandLimitedNoise.cpp
    TrajectoryConfig.cpp
    SimulatedPath.cpp
    PoseTable.cpp
    TumFile.cpp
    GroundTruthWriter.cpp
  PUBLIC_LINK thermolio_common_rig thermolio_common_util thermolio_sim_sensors Eigen3::Eigen)
# The shipped trajectory files, for default_trajectory_directory() (overridable by THERMOLIO_TRAJECTORY_DIR),
# defined for that one file only (an absolute path misses ccache in a new clone; see sim/scene).
set_source_files_properties(SimulatedPath.cpp PROPERTIES
  COMPILE_DEFINITIONS "THERMOLIO_TRAJECTORY_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../trajectories\"")
