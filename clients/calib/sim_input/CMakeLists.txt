# thermolio_calib_cli_sim_input: --sim of every procedure runs the simulator's program (thermolio-sim) for its
# inputs; nothing of sim/ is linked.
thermolio_library(thermolio_calib_cli_sim_input
  SOURCES SimProgram.cpp
  PUBLIC_LINK CLI11::CLI11)
