#pragma once
// `thermolio-analyze segment`: a saved session's thermal voxel map split into structural components
// (ground, walls, windows, columns, stairs, ramps, canopies, decks, railings, other) with their area and
// temperatures (clients/analyze/segment/SurfaceSegmenter.hpp); optionally every voxel's component and class
// to a CSV or PLY file.
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_segment_command(CLI::App& parent);

}  // namespace thermolio::analyze
