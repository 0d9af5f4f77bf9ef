# thermolio-calib: the calibration suite's client (paper §3.2-3.3). One folder per procedure, each a
# library registering its subcommands; main.cpp only parses and dispatches.
foreach(part command_config sim_input radiometric intrinsic extrinsic rig)
  add_subdirectory(${part})
endforeach()
thermolio_program(thermolio-calib
  SOURCES main.cpp
  LINK thermolio_calib_cli_radiometric thermolio_calib_cli_intrinsic thermolio_calib_cli_extrinsic
       thermolio_calib_cli_rig thermolio_common_util thermolio_client_cli CLI11::CLI11)
