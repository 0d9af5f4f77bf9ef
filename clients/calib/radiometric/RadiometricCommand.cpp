// PLACEHOLDER until its owner replaces it: registers nothing.
#include "clients/calib/radiometric/RadiometricCommand.hpp"

namespace thermolio::calib_cli {

std::vector<Subcommand> add_radiometric_commands(CLI::App&) { return {}; }

}  // namespace thermolio::calib_cli
