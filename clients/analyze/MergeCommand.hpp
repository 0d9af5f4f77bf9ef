#pragma once
// `thermolio-analyze merge`: sessions of one structure taken from different viewpoints fused into one model
// (issue 13 section 4, paper §4.5): every session registered into the first (align's SessionAligner, or a
// transform file), the voxels fused on the first's grid, each patch from its best view, with per-voxel view
// counts; the area each view adds; the merged model's anomalies with the views that saw them and a
// confidence raised by persistence. Writes the merged model as a session folder. The computation is in
// merge/ (SessionMerger and its stages).
#include "clients/analyze/Subcommand.hpp"

namespace thermolio::analyze {

Subcommand add_merge_command(CLI::App& parent);

}  // namespace thermolio::analyze
