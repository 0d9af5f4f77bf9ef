// PLACEHOLDER until its owner replaces it: registers nothing.
#include "clients/calib/intrinsic/IntrinsicCommand.hpp"

namespace thermolio::calib_cli {

std::vector<Subcommand> add_intrinsic_commands(CLI::App&) { return {}; }

}  // namespace thermolio::calib_cli
