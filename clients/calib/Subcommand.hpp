#pragma once
// How thermolio-calib's subcommands plug into main(): each folder registers its CLI11 subcommand with its
// options and returns what runs it once the command line has been parsed.
#include <CLI/CLI.hpp>
#include <functional>

namespace thermolio::calib_cli {

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitOutputError = 1;  // an output (rig file, report, picture) could not be written
inline constexpr int kExitBadInput = 2;     // usage error, missing or malformed input
inline constexpr int kExitRefused = 3;      // the procedure ran and refused its result (too few views, no
                                            // edges, no planes, diverged): the calibration in force stays

struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;  // called when `app` was given on the command line
};

}  // namespace thermolio::calib_cli
