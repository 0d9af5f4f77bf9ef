#pragma once
// The files of an epochs analysis (EpochsAnalysis.hpp) in a folder, and its JSON: epoch_NAME.ply per session
// (its cells), delta_A_B.ply and .png per consecutive pair (the dT cloud and its rendering, rainbow over a
// symmetric range), cells.csv and curves.png; epochs.json is epochs_json() with what was written added. The
// README's `epochs` section lists every key. `thermolio-analyze epochs` writes them into --out, the report
// into its epochs/ folder and shows the PNGs.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "clients/analyze/epochs/CurvesPlot.hpp"
#include "clients/analyze/epochs/EpochsAnalysis.hpp"
#include "common/mapio/Colormap.hpp"
#include "common/render/RenderConfig.hpp"

namespace thermolio::analyze::epochs {

struct EpochsOutputConfig {
  render::RenderConfig render;  // the dT maps' view (the range is set per map); title prefixed when set
  CurvesPlotConfig curves;
  EpochsOutputConfig() { render.colormap = mapio::Colormap::kRainbow; }  // dT maps: a hue per sign
};

struct DeltaMapFile {
  std::size_t pair = 0;  // into EpochsResult::pairs (a consecutive one)
  std::filesystem::path png;
  mapio::TemperatureRange range;  // the colours' symmetric range, degC
};

struct EpochsOutputs {
  std::vector<DeltaMapFile> delta_maps;  // the ones written, by time of day
  std::filesystem::path curves_png;      // empty when it could not be written
  std::vector<std::string> errors;       // outputs that could not be written, each naming its file
};

// epochs.json without "outputs" filled in and without "timings_s".
nlohmann::json epochs_json(const EpochsRequest& request, const EpochsResult& result);

// Writes every file into `out_dir` (which must exist) and records in `report` (epochs_json's object) what was
// written ("outputs", and per consecutive pair "delta_cloud", "delta_png", "delta_png_range_c"). An output
// that cannot be written goes into errors and the others still are.
EpochsOutputs write_epochs_outputs(const EpochsResult& result, const EpochsOutputConfig& config,
                                   const std::filesystem::path& out_dir, nlohmann::json& report);

}  // namespace thermolio::analyze::epochs
