# thermolio-calib radiometric: blackbody frames (simulated or a folder) -> the radiometric calibration.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_library(thermolio_calib_cli_radiometric
  SOURCES
    RadiometricCommand.cpp
    SetPointList.cpp
    ImageFolderInput.cpp
    RadiometricReport.cpp
  PUBLIC_LINK CLI11::CLI11
  PRIVATE_LINK thermolio_common_calib_radiometric thermolio_sim_calib_blackbody thermolio_sim_app thermolio_common_rig
               nlohmann_json::nlohmann_json opencv_imgcodecs)
