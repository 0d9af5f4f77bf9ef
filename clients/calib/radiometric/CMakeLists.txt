# thermolio-calib radiometric: blackbody frames (simulated or a folder) -> the radiometric calibration.
# The command's inputs (set-point lists, the --images folder) are a library of their own so the unit tests
# link them without the simulator's app.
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
  PUBLIC_LINK CLI11::CLI11 thermolio_calib_cli_rig
  PRIVATE_LINK thermolio_calib_cli_radiometric_inputs thermolio_common_calib_radiometric thermolio_sim_calib_blackbody
               thermolio_sim_app thermolio_common_rig nlohmann_json::nlohmann_json opencv_imgcodecs)
