#pragma once
// `thermolio-analyze anomalies`: the thermal anomalies on a saved session's model (common/anomaly): each
// cluster's kind, centroid, extent, area on its surface, mean and peak dT against its surface's background,
// and confidence; what was set aside as a reflection; how much surface was examined. --json prints it all as
// one object (the contract: `anomalies`, a list of objects with centroid_m, area_m2,
// delta_temperature_c, kind).
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_anomalies_command(CLI::App& parent);

}  // namespace thermolio::analyze
