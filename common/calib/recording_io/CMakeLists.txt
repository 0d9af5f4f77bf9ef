# thermolio_common_calib_recording_io: the calibration's I/O, apart from its maths: a StaticCapture read out
# of a recording's raw topics (MCAP + CDR through common/recording, LiDAR packets through common/livox). The
# maths targets (capture, lidar_edges, extrinsic, procedures, ...) link only pure common/ libraries.
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_library(thermolio_common_calib_recording_io
  SOURCES
    CaptureFromRecording.cpp
  PUBLIC_LINK thermolio_common_calib_capture thermolio_common_radiometry
  PRIVATE_LINK thermolio_common_mcap thermolio_common_dds thermolio_common_recording thermolio_common_livox spdlog::spdlog)
