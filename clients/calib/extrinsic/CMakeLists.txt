# thermolio-calib extrinsic: targetless LiDAR-thermal extrinsic calibration (paper §3.3) on a recording or
# one the simulator's program records of its calibration scene (--sim), or on files of still positions
# (--cloud/--image); export-still writes a recording's still capture as such files.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_calib_cli_extrinsic
  SOURCES
    PoseScore.cpp
    InitialGuess.cpp
    TrialStatistics.cpp
    SimInput.cpp
    ExtrinsicCommand.cpp
    ExportStillCommand.cpp
  PUBLIC_LINK CLI11::CLI11 Eigen3::Eigen nlohmann_json::nlohmann_json thermolio_calib_cli_command_config
              thermolio_common_calib_procedures thermolio_common_calib_capture thermolio_common_calib_extrinsic
  PRIVATE_LINK thermolio_common_calib_recording_io thermolio_common_calib_lidar_edges thermolio_calib_cli_sim_input
               thermolio_common_rig thermolio_common_util spdlog::spdlog)
