# thermolio_common_rig: the rig calibration file (intrinsics, radiometry, extrinsics, clock offsets) and the
# strict YAML reader the simulator's trajectory files still use.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_common_rig
  SOURCES
    StrictYaml.cpp
    RigCalibration.cpp
  PUBLIC_LINK thermolio_common_config thermolio_common_radiometry yaml-cpp Eigen3::Eigen)
