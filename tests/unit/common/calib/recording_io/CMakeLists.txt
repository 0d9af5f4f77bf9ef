# StaticCapture from a recording against the simulator's truth: a short in-process record_run of the
# calibration scene, its points on the scene's surfaces, its mean image against the true temperatures, and
# the refusals (no thermal, empty window, missing file).
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_unit_test(test_common_calib_recording_io
  SOURCES CaptureFromRecordingTest.cpp
  LINK thermolio_common_calib_recording_io thermolio_sim_app thermolio_common_camera thermolio_common_mcap opencv_core)
target_include_directories(test_common_calib_recording_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Still-position files (StillFiles, LasPoints): an independently written LAS read back, a synthetic capture
# written as PCD / PLY / LAS / PNGs and read back, float TIFF as degC, the refusals naming the file.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_common_calib_still_files
  SOURCES StillFilesTest.cpp
  LINK thermolio_common_calib_recording_io thermolio_common_radiometry opencv_core opencv_imgcodecs)
target_include_directories(test_common_calib_still_files SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
