thermolio_library(thermolio_calib_cli_extrinsic
  SOURCES ExtrinsicCommand.cpp
  PUBLIC_LINK CLI11::CLI11)
