#pragma once
// `thermolio-analyze export`: the thermal map (saved map, recording's map tiles or a PLY) as a point cloud
// file for other tools: PLY, PCD, LAS 1.4 or CSV, optionally with RGB from a thermal colormap.
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_export_command(CLI::App& parent);

}  // namespace thermolio::analyze
