# thermolio-calib intrinsic's inputs (clients/calib/intrinsic/IntrinsicInputs): the frames taken from a
# recording written here against what went in; and the algorithm keys the command runs with (--set and
# the options that are shorthands for keys).
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_unit_test(test_clients_calib_intrinsic
  SOURCES RecordingFramesTest.cpp IntrinsicConfigTest.cpp
  LINK thermolio_calib_cli_intrinsic thermolio_common_recording thermolio_common_mcap opencv_core GTest::gmock)
target_include_directories(test_clients_calib_intrinsic SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
