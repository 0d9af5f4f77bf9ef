#pragma once
// `thermolio-analyze sessions`: the saved sessions given (--session, repeatable) or of a site folder (--site),
// with when each was taken (UTC and local time of day), what it holds, and what stands in the way of
// analysing them together (missing files; different rigs, calibrations or sites).
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_sessions_command(CLI::App& parent);

}  // namespace thermolio::analyze
