#pragma once
// `thermolio-analyze align`: registers session B onto session A on their maps' geometry (issue 13 section 2)
// and prints the pose T_A_B that maps B's LIO world into A's, with its figures, or refuses (exit 2) when the
// sessions do not overlap or the registration is not trustworthy. The algorithm is align/SessionAligner;
// this file loads the sessions, prints and writes.
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_align_command(CLI::App& parent);

}  // namespace thermolio::analyze
