# thermolio_common_calib_capture: what a static scene for the extrinsic calibration (paper §3.3) is
# (StaticCapture: accumulated LiDAR points + mean thermal image) and which window of a recording makes one
# (CaptureConfig). Pure data; reading it out of a recording is thermolio_common_calib_recording_io.
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_library(thermolio_common_calib_capture
  SOURCES
    CaptureConfig.cpp
  PUBLIC_LINK thermolio_common_config Eigen3::Eigen opencv_core)
target_include_directories(thermolio_common_calib_capture SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
