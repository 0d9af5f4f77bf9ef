#pragma once
#include <vector>

#include "clients/calib/Subcommand.hpp"

namespace thermolio::calib_cli {

// Registers the `rig` subcommand(s) on parent.
std::vector<Subcommand> add_rig_commands(CLI::App& parent);

}  // namespace thermolio::calib_cli
