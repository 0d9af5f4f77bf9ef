#pragma once
// Thermal colormaps for exports and renderings, and the robust temperature range they are stretched over.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::mapio {

// kIron: the "ironbow" palette of thermography (black, indigo, magenta, red, orange, yellow, white), with a
// luminance that rises monotonically so a grey-scale print still reads cold-to-hot.
// kRainbow: blue, cyan, green, yellow, red (no dark ends; luminance is NOT monotonic).
// kGrey: black to white, linear in sRGB value.
enum class Colormap { kIron, kRainbow, kGrey };

// "iron" (or "ironbow"), "rainbow", "grey" (or "gray"); anything else throws std::invalid_argument naming it.
Colormap parse_colormap(const std::string& name);
// The canonical name: "iron", "rainbow", "grey".
std::string_view colormap_name(Colormap colormap);

// sRGB colour at t01 in [0, 1] (clamped; NaN maps to 0), piecewise linear between the palette's anchors.
std::array<uint8_t, 3> colour(Colormap colormap, double t01);

struct TemperatureRange {
  double min_c = 0;
  double max_c = 0;
};

// Position of temperature_c in range, in [0, 1] (clamped). A degenerate range (max <= min) maps to 0.5.
double range_fraction(const TemperatureRange& range, double temperature_c);

// The low_pct and high_pct percentiles of the finite voxel temperatures (linear interpolation between order
// statistics, as numpy.percentile's default), so a few hot or cold outliers do not wash out the colours.
// No finite temperature: {0, 0}. Throws std::invalid_argument unless 0 <= low_pct <= high_pct <= 100.
TemperatureRange robust_range(std::span<const fusion::VoxelRecord> voxels, double low_pct = 1,
                              double high_pct = 99);

}  // namespace thermolio::mapio
