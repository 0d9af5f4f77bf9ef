#pragma once
// `thermolio-analyze render`: a PNG view of the thermal map (common/render): perspective or orthographic,
// fitted to the model from an azimuth/elevation, with a °C colour bar and a scale bar.
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_render_command(CLI::App& parent);

}  // namespace thermolio::analyze
