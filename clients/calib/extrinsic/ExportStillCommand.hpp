#pragma once
// thermolio-calib export-still: a recording's still capture (the window `extrinsic --recording` would use)
// written as the files `extrinsic --cloud/--image` reads: the accumulated LiDAR points as PCD, PLY and LAS,
// the mean thermal image as 16-bit raw DN, 8-bit grey and 8-bit colour PNG (common/calib/recording_io
// StillFiles). For other tools (livox_camera_calib) and for calibrating from files.
#include <vector>

#include "clients/calib/Subcommand.hpp"

namespace thermolio::calib_cli {

std::vector<Subcommand> add_export_still_command(CLI::App& parent);

}  // namespace thermolio::calib_cli
