#pragma once
// How thermolio-analyze's subcommands plug into main(): each file registers its CLI11 subcommand with its
// options and returns what runs it once the command line has been parsed (clients/cli, shared with
// thermolio-calib).
#include "clients/cli/SubcommandMain.hpp"

namespace thermolio::analyze {

// Exit codes of every subcommand: kExitOutputError an output (report, plot) could not be written,
// kExitBadInput a usage error, missing or malformed input, no overlap.
using cli::kExitBadInput;
using cli::kExitOk;
using cli::kExitOutputError;
using cli::Subcommand;

}  // namespace thermolio::analyze
