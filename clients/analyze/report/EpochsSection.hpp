#pragma once
// The place of the epochs analysis in the report: the curves of each anomaly's dT across the day and the dT
// maps between sessions that `thermolio-analyze epochs` (clients/analyze/epochs) draws. Until that command is
// wired in, the report calls epochs_section() without results: the section lists the site's sessions (when
// and how long) and says how to get the curves.
//
// Wiring it in: build EpochFigures from the epochs' results (their plots written as PNG files into the
// report folder, one caption each) in ReportCommand.cpp and pass them here.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "clients/analyze/report/ReportContent.hpp"
#include "common/session/SessionFolder.hpp"

namespace thermolio::analyze::report {

struct EpochFigures {
  std::vector<ReportImage> figures;  // dT curves across epochs, dT maps between sessions
  std::vector<std::string> notes;
};

// The HTML of the section (a <section> element). Throws std::runtime_error when a figure's PNG cannot be read.
std::string epochs_section(std::span<const session::SessionFolder> sessions,
                           const std::optional<EpochFigures>& epochs);

}  // namespace thermolio::analyze::report
