# `thermolio-calib intrinsic` (paper §3.2b): frames of the simulator's heated checkerboard (rendered by
# thermolio-sim checkerboard-views), an image folder or a recording's raw/thermal topic ->
# thermolio_common_calib_intrinsic -> report, coverage map, rig file.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
thermolio_library(thermolio_calib_cli_intrinsic
  SOURCES
    IntrinsicCommand.cpp
    IntrinsicInputs.cpp
    RecordingFrames.cpp
  PUBLIC_LINK CLI11::CLI11 thermolio_calib_cli_command_config thermolio_common_calib_intrinsic
  PRIVATE_LINK thermolio_calib_cli_sim_input thermolio_common_rig
               thermolio_common_mcap thermolio_common_recording thermolio_common_util nlohmann_json::nlohmann_json
               opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
target_include_directories(thermolio_calib_cli_intrinsic SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
