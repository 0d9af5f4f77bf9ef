#include "common/mapio/Colormap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/util/Percentile.hpp"

namespace thermolio::mapio {
namespace {

struct Anchor {
  double t;
  uint8_t r, g, b;
};

// Ironbow anchors. Rec. 709 luma (0.2126 R + 0.7152 G + 0.0722 B) of consecutive anchors rises
// (0, 12.9, 36.3, 70.5, 109, 153, 207, 255); linear interpolation keeps it monotonic in between.
constexpr Anchor kIronAnchors[] = {
    {0.00, 0, 0, 0},     {0.10, 30, 0, 90},   {0.25, 120, 0, 150},  {0.40, 190, 30, 120},
    {0.55, 230, 80, 40}, {0.70, 250, 140, 0}, {0.85, 255, 210, 40}, {1.00, 255, 255, 255},
};
constexpr Anchor kRainbowAnchors[] = {
    {0.00, 0, 0, 255}, {0.25, 0, 255, 255}, {0.50, 0, 255, 0}, {0.75, 255, 255, 0}, {1.00, 255, 0, 0},
};
constexpr Anchor kGreyAnchors[] = {{0.0, 0, 0, 0}, {1.0, 255, 255, 255}};

std::array<uint8_t, 3> interpolate(std::span<const Anchor> anchors, double t) {
  std::size_t i = 1;
  while (i + 1 < anchors.size() && t > anchors[i].t) ++i;
  const Anchor& a = anchors[i - 1];
  const Anchor& b = anchors[i];
  const double f = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  auto mix = [f](uint8_t x, uint8_t y) {
    return static_cast<uint8_t>(std::lround(x + f * (static_cast<double>(y) - x)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

}  // namespace

Colormap parse_colormap(const std::string& name) {
  if (name == "iron" || name == "ironbow") return Colormap::kIron;
  if (name == "rainbow") return Colormap::kRainbow;
  if (name == "grey" || name == "gray") return Colormap::kGrey;
  throw std::invalid_argument("unknown colormap '" + name + "'; allowed: iron, rainbow, grey");
}

std::string_view colormap_name(Colormap colormap) {
  switch (colormap) {
    case Colormap::kIron:
      return "iron";
    case Colormap::kRainbow:
      return "rainbow";
    case Colormap::kGrey:
      return "grey";
  }
  return "iron";
}

std::array<uint8_t, 3> colour(Colormap colormap, double t01) {
  const double t = std::isnan(t01) ? 0.0 : std::clamp(t01, 0.0, 1.0);
  switch (colormap) {
    case Colormap::kIron:
      return interpolate(kIronAnchors, t);
    case Colormap::kRainbow:
      return interpolate(kRainbowAnchors, t);
    case Colormap::kGrey:
      return interpolate(kGreyAnchors, t);
  }
  return interpolate(kGreyAnchors, t);
}

double range_fraction(const TemperatureRange& range, double temperature_c) {
  if (!(range.max_c > range.min_c)) return 0.5;
  const double t = (temperature_c - range.min_c) / (range.max_c - range.min_c);
  return std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
}

TemperatureRange robust_range(std::span<const fusion::VoxelRecord> voxels, double low_pct, double high_pct) {
  if (!(low_pct >= 0 && low_pct <= high_pct && high_pct <= 100)) {
    throw std::invalid_argument("robust_range: percentiles " + std::to_string(low_pct) + " .. " +
                                std::to_string(high_pct) + " are not within 0 <= low <= high <= 100");
  }
  std::vector<double> temperatures;
  temperatures.reserve(voxels.size());
  for (const auto& v : voxels) {
    if (std::isfinite(v.temperature_c)) temperatures.push_back(v.temperature_c);
  }
  if (temperatures.empty()) return {};
  const double low = util::percentile(temperatures, low_pct, util::PercentileMethod::kLinear);
  const double high = util::percentile(temperatures, high_pct, util::PercentileMethod::kLinear);
  return {low, high};
}

}  // namespace thermolio::mapio
