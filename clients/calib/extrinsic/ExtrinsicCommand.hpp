#pragma once
#include <string>
#include <vector>

#include "clients/calib/Subcommand.hpp"
#include "common/calib/capture/CaptureConfig.hpp"
#include "common/calib/extrinsic/ExtrinsicFigures.hpp"
#include "common/calib/procedures/ExtrinsicProcedure.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib_cli {

// The algorithm's settings `extrinsic` runs with, the keys of --config / --set: extrinsic.capture.* (the
// window of the recording and what a capture needs), extrinsic.lidar_edges.*, extrinsic.thermal_edges.*,
// extrinsic.solver.* (the procedure's stages) and extrinsic.figures.*.
struct ExtrinsicSettings {
  calib::CaptureConfig capture = config::group(&capture, "capture");
  calib::ExtrinsicProcedureConfig procedure = config::group(&procedure, "");
  calib::ExtrinsicFigureConfig figures = config::group(&figures, "figures");
  // Every Config's keys and rules; throws config::KeyRefused naming `where`.<key>.
  void validate(const std::string& where = "extrinsic") const;
};

// The keys of *settings under "extrinsic." (the object must outlive the schema).
config::ConfigSchema extrinsic_schema(ExtrinsicSettings* settings);

// Registers the `extrinsic` subcommand(s) on parent.
std::vector<Subcommand> add_extrinsic_commands(CLI::App& parent);

}  // namespace thermolio::calib_cli
