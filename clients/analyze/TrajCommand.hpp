#pragma once
// `thermolio-analyze traj`: an estimated trajectory against the simulator's truth (ATE, RPE, end drift),
// printed as a table, optionally as JSON and a PNG plot.
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_traj_command(CLI::App& parent);

}  // namespace thermolio::analyze
