#pragma once
// How a client program with subcommands (thermolio-analyze, thermolio-calib) plugs them into main(): each
// file registers its CLI11 subcommand with its options and returns what runs it once the command line has
// been parsed; run_subcommands() is the main() they share.
#include <CLI/CLI.hpp>
#include <functional>
#include <string_view>
#include <vector>

namespace thermolio::cli {

// Exit codes every subcommand keeps (a program may add its own above these).
inline constexpr int kExitOk = 0;
inline constexpr int kExitOutputError = 1;  // an output (report, plot, rig file) could not be written
inline constexpr int kExitBadInput = 2;     // usage error, missing or malformed input

struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;  // called when `app` was given on the command line
};

// Parses the command line and runs the subcommand given: --help and --version exit kExitOk, a parse error
// kExitBadInput (CLI11 prints both); an exception out of a subcommand is printed as "PROGRAM: what" and
// exits kExitOutputError (subcommands catch their input errors themselves).
int run_subcommands(CLI::App& app, const std::vector<Subcommand>& commands, std::string_view program,
                    int argc, char** argv);

}  // namespace thermolio::cli
