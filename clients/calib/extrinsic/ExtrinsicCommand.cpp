// PLACEHOLDER until its owner replaces it: registers nothing.
#include "clients/calib/extrinsic/ExtrinsicCommand.hpp"

namespace thermolio::calib_cli {

std::vector<Subcommand> add_extrinsic_commands(CLI::App&) { return {}; }

}  // namespace thermolio::calib_cli
