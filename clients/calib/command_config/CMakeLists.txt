# thermolio_calib_cli_command_config: --config FILE, --set KEY=VALUE and --print-default-config of the
# subcommands, over their algorithm Configs' keys (common/config).
thermolio_library(thermolio_calib_cli_command_config
  SOURCES CommandConfig.cpp
  PUBLIC_LINK thermolio_common_config CLI11::CLI11)
