#pragma once
// A histogram of temperatures as a PNG (OpenCV): bars coloured by the palette at their temperature (the same
// colours as the renderings), the share of values per bin in % up the side, the mean and the 5th / 95th
// percentiles marked, and a note of what lies beyond the range (counted in the end bins' arrows).
#include <span>
#include <string>

#include "common/config/Key.hpp"
#include "common/mapio/Colormap.hpp"

namespace thermolio::analyze::report {

struct HistogramConfig {
  int width_px = config::key(&width_px, "width_px", 1400, {320, 8000}, "Width of the plot, pixels");
  int height_px = config::key(&height_px, "height_px", 480, {200, 8000}, "Height of the plot, pixels");
  int bins = config::key(&bins, "bins", 60, {2, 1000}, "Bins across the range");
  // Tick labels' height; the title's is 1.3 times it. A plot shown small in the report needs larger text.
  double font_px = config::key(&font_px, "font_px", 21.0, {6.0, 200.0}, "Height of the labels, pixels");
  bool show_info = config::key(&show_info, "show_info", true, "A line under the title: count, mean, percentiles");
  mapio::Colormap colormap = mapio::Colormap::kIron;
};

// Throws std::invalid_argument for a range that is not finite or not increasing, std::runtime_error naming
// `png_path` when it cannot be written.
void write_temperature_histogram(const std::string& png_path, std::span<const float> temperatures_c,
                                 const mapio::TemperatureRange& range, const std::string& title,
                                 const HistogramConfig& config);

}  // namespace thermolio::analyze::report
