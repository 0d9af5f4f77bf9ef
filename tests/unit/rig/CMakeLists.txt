# Rig calibration file: round trip, validation messages, the default rig against the paper's numbers.
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
thermolio_unit_test(test_common_rig
  SOURCES
    RigCalibrationTest.cpp
    StrictYamlTest.cpp
  LINK thermolio_common_rig opencv_core opencv_calib3d)
