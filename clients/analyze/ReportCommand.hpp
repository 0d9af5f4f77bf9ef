#pragma once
// `thermolio-analyze report`: an inspection report of a saved session (or of every session of a site) for a
// structural engineer: REPORT_DIR/report.html, self-contained (images embedded, CSS inline, no script), and
// REPORT_DIR/report.pdf printed from it by headless Chromium. The model's views, the anomalies (table,
// overview, a crop and close-up each), the components, temperature histograms, the rig's calibration and
// the run's figures (clients/analyze/report/).
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_report_command(CLI::App& parent);

}  // namespace thermolio::analyze
