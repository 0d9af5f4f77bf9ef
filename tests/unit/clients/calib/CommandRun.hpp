#pragma once
// Runs one thermolio-calib subcommand in-process as its main() would, stdout and stderr captured: the
// command-line tests of extrinsic, intrinsic and radiometric.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "clients/calib/Subcommand.hpp"

namespace thermolio::test {

struct CommandRun {
  int exit_code = -1;
  std::string out, err;
};

// Parses `thermolio-calib NAME ARGS` with the subcommands add_commands(app) registers and runs the first
// (which, with --print-config or a refused key, ends before it looks at any input).
template <class AddCommands>
CommandRun run_calib_command(const std::string& name, AddCommands&& add_commands,
                             std::vector<std::string> args) {
  CLI::App app{"thermolio-calib"};
  const std::vector<calib_cli::Subcommand> commands = add_commands(app);
  args.insert(args.begin(), {"thermolio-calib", name});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
  CommandRun run;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  run.exit_code = commands.at(0).run();
  run.out = ::testing::internal::GetCapturedStdout();
  run.err = ::testing::internal::GetCapturedStderr();
  return run;
}

}  // namespace thermolio::test
