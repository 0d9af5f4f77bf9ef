#pragma once
// `thermolio-analyze epochs`: sessions of one structure at different times of day compared in one grid (the
// reference session's frame): each epoch's temperature per cell, the change between epochs (dT maps as
// clouds and renderings, statistics overall and per structural class) and per class the curves of mean,
// 5-95 % and min-max over the day. The computation is in epochs/ (EpochGrid, EpochStatistics, CurvesPlot).
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_epochs_command(CLI::App& parent);

}  // namespace thermolio::analyze
