#pragma once
// thermolio-calib --sim runs the simulator's program, thermolio-sim, to make its inputs (a recording, a
// folder of frames, a truth folder) and then reads them as it reads real ones: the client links no simulator
// code. Which program: --sim-program PATH, else $THERMOLIO_SIM, else thermolio-sim beside this executable
// (build/bin holds both).
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace thermolio::calib_cli {

// The simulator could not be found or run, or it failed (exit status != 0); what() names the program.
class SimProgramError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Adds --sim-program PATH to `app` (bound to `path`).
void add_sim_program_option(CLI::App& app, std::string& path);

// The program to run (see above). Throws SimProgramError when none is found (naming where it looked).
std::string find_sim_program(const std::string& given);

// Runs `program` with `args`, its stdout and stderr those of this process, and waits for it. Throws
// SimProgramError naming the command when it cannot start, is killed, or exits with a non-zero status.
void run_sim_program(const std::string& program, const std::vector<std::string>& args);

// A number as the simulator's command line reads it back to the same double.
std::string exact_number(double value);

}  // namespace thermolio::calib_cli
