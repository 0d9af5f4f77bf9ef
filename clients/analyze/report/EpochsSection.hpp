#pragma once
// The report's last section: the sessions it covers and, for several sessions of the structure at different
// times of day, the epochs analysis (clients/analyze/epochs, as `thermolio-analyze epochs`): each class's
// temperature curves across the day and the dT maps between consecutive sessions, with a table of the
// changes and captions that say how to read them. One session: the section says what several would show.
//
// ReportCommand.cpp runs the analysis (epochs::analyse_epochs, its files into REPORT_DIR/epochs) and passes
// epoch_figures() of its result here.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "clients/analyze/epochs/EpochsAnalysis.hpp"
#include "clients/analyze/epochs/EpochsOutputs.hpp"
#include "clients/analyze/report/ReportContent.hpp"
#include "common/session/SessionFolder.hpp"

namespace thermolio::analyze::report {

// The change between two consecutive sessions, for the section's table.
struct EpochChange {
  std::string earlier, later;                                // "22:10 (walk)"
  double hours_apart = 0;                                    // between the sessions' middles
  std::size_t cells = 0;                                     // seen in both
  double mean_c = 0, median_c = 0, p5_c = 0, p95_c = 0;      // later - earlier
  std::vector<std::pair<std::string, double>> class_mean_c;  // per class: mean dT
};

struct EpochFigures {
  std::vector<ReportImage> figures;  // the curves across the day, then the dT map of each consecutive pair
  std::vector<EpochChange> changes;  // consecutive pairs, by time of day
  std::vector<std::string> notes;    // the frames the sessions were compared in, warnings
};

// The figures and their captions from an epochs analysis and the files it wrote (curves.png, delta_*.png).
// `data_dir` is where the analysis' files are (named in a note).
EpochFigures epoch_figures(const epochs::EpochsResult& result, const epochs::EpochsOutputs& outputs,
                           const std::string& data_dir);

// The HTML of the section (a <section> element). Throws std::runtime_error when a figure's PNG cannot be
// read.
std::string epochs_section(std::span<const session::SessionFolder> sessions,
                           const std::optional<EpochFigures>& epochs);

}  // namespace thermolio::analyze::report
