#pragma once
// How thermolio-analyze's subcommands plug into main(): each file registers its CLI11 subcommand with its
// options and returns what runs it once the command line has been parsed.
#include <CLI/CLI.hpp>
#include <functional>

namespace thermolio::analyze {

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitOutputError = 1;   // an output (report, plot) could not be written
inline constexpr int kExitBadInput = 2;      // usage error, missing or malformed input, no overlap

struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;   // called when `app` was given on the command line
};

}  // namespace thermolio::analyze
