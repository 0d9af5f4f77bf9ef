# thermolio_common_rig: the rig calibration file (intrinsics, radiometry, extrinsics, clock offsets), read
# through the configuration schema.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_common_rig
  SOURCES
    RigCalibration.cpp
  PUBLIC_LINK thermolio_common_config thermolio_common_radiometry Eigen3::Eigen)
