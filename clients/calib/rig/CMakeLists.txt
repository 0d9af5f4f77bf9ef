# thermolio-calib show | apply | rollback | capture: a live daemon's rig calibration over its calib-* commands,
# through thermolio-ctl's command client (clients/ctl).
thermolio_library(thermolio_calib_cli_rig
  SOURCES RigConnection.cpp RigCommand.cpp
  PUBLIC_LINK thermolio_client_ctl thermolio_common_rig thermolio_common_dds nlohmann_json::nlohmann_json CLI11::CLI11)
