#pragma once
// How thermolio-calib's subcommands plug into main(): each folder registers its CLI11 subcommand with its
// options and returns what runs it once the command line has been parsed (clients/cli, shared with
// thermolio-analyze).
#include "clients/cli/SubcommandMain.hpp"

namespace thermolio::calib_cli {

// Exit codes of every subcommand: kExitOutputError an output (rig file, report, picture) could not be
// written, kExitBadInput a usage error, missing or malformed input, and:
using cli::kExitBadInput;
using cli::kExitOk;
using cli::kExitOutputError;
inline constexpr int kExitRefused = 3;  // the procedure ran and refused its result (too few views, no
                                        // edges, no planes, diverged): the calibration in force stays
using cli::Subcommand;

}  // namespace thermolio::calib_cli
