# thermolio-calib radiometric: blackbody frames (a folder, a recording, a live rig, or --sim: a folder the
# simulator's program writes) -> the radiometric calibration. The command's inputs (set-point lists, the
# --images folder, a recording) are a library of their own so the unit tests link them alone.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_library(thermolio_calib_cli_radiometric_inputs
  SOURCES
    SetPointList.cpp
    ImageFolderInput.cpp
    RecordingInput.cpp
  PUBLIC_LINK thermolio_common_calib_radiometric
  PRIVATE_LINK thermolio_common_mcap thermolio_common_dds thermolio_common_recording thermolio_common_util opencv_imgcodecs)
thermolio_library(thermolio_calib_cli_radiometric
  SOURCES
    RadiometricCommand.cpp
    RadiometricReport.cpp
    LiveCapture.cpp
  PUBLIC_LINK CLI11::CLI11 thermolio_calib_cli_rig thermolio_calib_cli_command_config thermolio_common_calib_radiometric
  PRIVATE_LINK thermolio_calib_cli_radiometric_inputs thermolio_calib_cli_sim_input
               thermolio_common_rig nlohmann_json::nlohmann_json opencv_imgcodecs)
