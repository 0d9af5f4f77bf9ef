# thermolio_common_calib_recording_io: the calibration's I/O, apart from its maths: a StaticCapture read out
# of a recording's raw topics (MCAP + CDR through common/recording, LiDAR packets through common/livox), or
# out of files of one still position (a PCD/PLY cloud through PCL, LAS by hand, an image through OpenCV),
# and a capture written out as such files. The maths targets (capture, lidar_edges, extrinsic,
# procedures, ...) link only pure common/ libraries.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PCL 1.10 REQUIRED COMPONENTS common io)
thermolio_library(thermolio_common_calib_recording_io
  SOURCES
    CaptureFromRecording.cpp
    LasPoints.cpp
    StillFiles.cpp
  PUBLIC_LINK thermolio_common_calib_capture thermolio_common_radiometry
  PRIVATE_LINK thermolio_common_mcap thermolio_common_dds thermolio_common_recording thermolio_common_livox
               thermolio_common_mapio thermolio_common_fusion opencv_imgproc opencv_imgcodecs ${PCL_LIBRARIES}
               spdlog::spdlog)
# PCL's headers only reach StillFiles.cpp; SYSTEM keeps their warnings out of -Werror.
target_include_directories(thermolio_common_calib_recording_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
