#pragma once
// A picture of an evaluation (OpenCV, kept out of this header): the truth and the ATE-aligned estimate in
// a top view (x-y, equal axes, metric grid, scale bar) and a side view (height z against the distance
// along the true path), with a legend and the headline figures in the title.
#include <array>
#include <cstdint>
#include <string>

#include "clients/analyze/trajectory/Evaluation.hpp"
#include "common/config/Key.hpp"

namespace thermolio::analyze {

struct TrajectoryPlotConfig {
  // Readable on a screen and in a report at this size.
  int width_px = config::key(&width_px, "width_px", 1600, {320, 10000}, "Width of the plot, pixels");
  int height_px = config::key(&height_px, "height_px", 900, {240, 10000}, "Height of the plot, pixels");
  bool colour_by_error = config::key(&colour_by_error, "colour_by_error", false,
                                     "Colour the estimate by its ATE position error (turbo map, with a bar)");
  std::string label = config::key(&label, "label", "", "Label of the run in the plot's title");
};

// Line colours (B, G, R) so tests and readers can find them in the image.
inline constexpr std::array<uint8_t, 3> kTruthColourBgr{200, 110, 20};      // blue
inline constexpr std::array<uint8_t, 3> kEstimateColourBgr{20, 60, 230};    // red

// Writes the plot to `path` (format from its extension, e.g. .png). Throws std::runtime_error naming the
// path when it cannot be written, std::invalid_argument naming the path and the key for a config its keys
// refuse (a size below 320x240 or above 10000x10000).
void write_trajectory_plot(const std::string& path, const TrajectoryEvaluation& ev,
                           const TrajectoryPlotConfig& config);

}  // namespace thermolio::analyze
