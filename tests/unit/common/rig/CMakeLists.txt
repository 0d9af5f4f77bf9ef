# Rig calibration file: round trip, validation messages, the LiDAR-only rig of a daemon without a rig file.
thermolio_unit_test(test_common_rig
  SOURCES
    RigCalibrationTest.cpp
  LINK thermolio_common_rig thermolio_common_camera)
