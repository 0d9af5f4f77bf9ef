// PLACEHOLDER until its owner replaces it: registers nothing.
#include "clients/calib/rig/RigCommand.hpp"

namespace thermolio::calib_cli {

std::vector<Subcommand> add_rig_commands(CLI::App&) { return {}; }

}  // namespace thermolio::calib_cli
