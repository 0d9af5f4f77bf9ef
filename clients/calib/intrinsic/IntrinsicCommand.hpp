#pragma once
#include <vector>

#include "clients/calib/Subcommand.hpp"

namespace thermolio::calib_cli {

// Registers the `intrinsic` subcommand(s) on parent.
std::vector<Subcommand> add_intrinsic_commands(CLI::App& parent);

}  // namespace thermolio::calib_cli
