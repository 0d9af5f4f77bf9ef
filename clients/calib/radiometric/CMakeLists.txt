thermolio_library(thermolio_calib_cli_radiometric
  SOURCES RadiometricCommand.cpp
  PUBLIC_LINK CLI11::CLI11)
