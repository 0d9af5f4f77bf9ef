# thermolio_common_calib_procedures: whole calibration procedures composed of the stages, so that
# thermolio-calib (offline) and the daemon (calib-capture solved on the rig) run the same code.
thermolio_library(thermolio_common_calib_procedures
  SOURCES
    ExtrinsicProcedure.cpp
  PUBLIC_LINK thermolio_common_calib_capture thermolio_common_calib_lidar_edges thermolio_common_calib_extrinsic
              thermolio_common_rig nlohmann_json::nlohmann_json
  PRIVATE_LINK spdlog::spdlog)
