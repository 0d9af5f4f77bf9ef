thermolio_library(thermolio_calib_cli_intrinsic
  SOURCES IntrinsicCommand.cpp
  PUBLIC_LINK CLI11::CLI11)
