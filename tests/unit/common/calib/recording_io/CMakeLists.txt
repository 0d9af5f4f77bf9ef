# StaticCapture from a recording against the simulator's truth: a short in-process record_run of the
# calibration scene, its points on the scene's surfaces, its mean image against the true temperatures, and
# the refusals (no thermal, empty window, missing file).
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_unit_test(test_common_calib_recording_io
  SOURCES CaptureFromRecordingTest.cpp
  LINK thermolio_common_calib_recording_io thermolio_sim_app thermolio_common_camera thermolio_common_mcap opencv_core)
target_include_directories(test_common_calib_recording_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
