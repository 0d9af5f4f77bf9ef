#pragma once
// `thermolio-analyze foxglove IN.mcap OUT.mcap`: a copy of a recording with Foxglove's own message types
// beside ours (transforms, poses, path, point clouds, thermal images), so that Foxglove's 3D and Image panels
// draw it (foxglove/FoxgloveConverter.hpp).
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_foxglove_command(CLI::App& parent);

}  // namespace thermolio::analyze
