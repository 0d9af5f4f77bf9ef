#pragma once
// The picture of the epochs' curves (OpenCV, kept out of this header): temperature against the local time
// of day, one panel per class (the mean as a line through the epochs, the 5-95 % of the cells as a dark band
// and min-max as a light one), and a first panel with every class's mean together. In the style of the
// trajectory plot (TrajectoryPlot.cpp): white ground, grey grid, Hershey text, the figures in the title.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "clients/analyze/epochs/EpochStatistics.hpp"
#include "common/config/Key.hpp"

namespace thermolio::analyze::epochs {

struct CurvesPlotConfig {
  int width_px = config::key(&width_px, "width_px", 1600, {480, 10000}, "Width of the curves plot, pixels");
  int panel_height_px = config::key(&panel_height_px, "panel_height_px", 360, {160, 4000},
                                    "Height of each panel of the curves plot, pixels");
  int columns = config::key(&columns, "columns", 3, {1, 6}, "Panels side by side in the curves plot");
  std::string label = config::key(&label, "label", "", "Label of the structure in the plot's title");
};

struct CurvesPlotInput {
  const EpochCurves* curves = nullptr;
  std::vector<std::string> epoch_names;  // per epoch, as the curves hold them
  std::vector<double> time_of_day_h;     // per epoch, local time of day, hours
  double cell_size_m = 0;
};

// The line colour (B, G, R) of a class's curve (nullopt: every cell), so tests and readers can find it.
std::array<uint8_t, 3> curve_colour_bgr(const std::optional<segment::SurfaceClass>& surface_class);

// Writes the plot to `path` (format from its extension, e.g. .png). Throws std::invalid_argument naming the
// path for no curves or inputs of unequal length, or a config its keys refuse; std::runtime_error naming the
// path when it cannot be written.
void write_curves_plot(const std::string& path, const CurvesPlotInput& input, const CurvesPlotConfig& config);

}  // namespace thermolio::analyze::epochs
