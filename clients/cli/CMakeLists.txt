# thermolio_client_cli: what the client programs with subcommands share (the exit codes, the Subcommand
# slot, the main() that parses and dispatches).
thermolio_library(thermolio_client_cli SOURCES SubcommandMain.cpp PUBLIC_LINK CLI11::CLI11)
