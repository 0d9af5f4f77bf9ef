thermolio_library(thermolio_calib_cli_rig
  SOURCES RigCommand.cpp
  PUBLIC_LINK CLI11::CLI11)
