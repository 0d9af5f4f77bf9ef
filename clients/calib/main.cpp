// thermolio-calib: radiometric, intrinsic and targetless LiDAR-thermal extrinsic calibration (paper
// §3.2-3.3), offline on recordings, files or the simulator, or driving a live rig over DDS commands.
#include <CLI/CLI.hpp>
#include <vector>

#include "clients/calib/extrinsic/ExtrinsicCommand.hpp"
#include "clients/calib/intrinsic/IntrinsicCommand.hpp"
#include "clients/calib/radiometric/RadiometricCommand.hpp"
#include "clients/calib/rig/RigCommand.hpp"
#include "common/util/Version.hpp"

int main(int argc, char** argv) {
  using namespace thermolio::calib_cli;
  CLI::App app{
      "thermolio-calib: calibrate a Thermo-LIO rig - radiometric (DN -> degC), intrinsic (lens) and\n"
      "targetless LiDAR-thermal extrinsic - from the simulator (--sim), recordings or files, or a live rig;\n"
      "show, apply and roll back the rig calibration a daemon has in force.\n"
      "Exit codes: 0 ok, 1 an output could not be written, 2 bad usage or input, 3 the procedure refused its\n"
      "result (the calibration in force stays)."};
  app.set_version_flag("--version", std::string(thermolio::util::software_version()));
  app.require_subcommand(1);
  std::vector<Subcommand> commands;
  for (auto add : {add_radiometric_commands, add_intrinsic_commands, add_extrinsic_commands, add_rig_commands}) {
    for (Subcommand& c : add(app)) commands.push_back(std::move(c));
  }
  return thermolio::cli::run_subcommands(app, commands, "thermolio-calib", argc, argv);
}
