# thermolio_common_calib_capture: a static scene (accumulated LiDAR points + mean thermal image) from a
# recording's raw topics, for the extrinsic calibration (paper §3.3).
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_library(thermolio_common_calib_capture
  SOURCES
    CaptureConfig.cpp
    CaptureFromRecording.cpp
  PUBLIC_LINK thermolio_common_radiometry Eigen3::Eigen opencv_core
  PRIVATE_LINK thermolio_common_mcap thermolio_common_dds thermolio_common_recording thermolio_common_livox spdlog::spdlog)
target_include_directories(thermolio_common_calib_capture SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
