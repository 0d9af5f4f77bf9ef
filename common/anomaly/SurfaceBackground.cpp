#include "common/anomaly/SurfaceBackground.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace thermolio::anomaly {

namespace {

// The value at half the total weight of (value, weight) pairs.
float weighted_median(std::vector<std::pair<float, std::uint32_t>>& items) {
  std::sort(items.begin(), items.end());
  std::uint64_t total = 0;
  for (const auto& [value, weight] : items) total += weight;
  std::uint64_t cumulative = 0;
  for (const auto& [value, weight] : items) {
    cumulative += weight;
    if (2 * cumulative >= total) return value;
  }
  return items.back().first;
}

// The dominant value: the centre of the window of width 2 half_width holding the most weight (two pointers over
// the sorted values), refined to the weighted median of the values in that window. Unlike the median it holds
// when an anomaly or a window's glass covers more of the neighbourhood than the surface itself does locally, as
// long as the surface's own temperature is the most common one.
float dominant_value(std::vector<std::pair<float, std::uint32_t>>& items, float half_width) {
  std::sort(items.begin(), items.end());
  std::size_t best_lo = 0, best_hi = 0, lo = 0;
  std::uint64_t window = 0, best = 0;
  for (std::size_t hi = 0; hi < items.size(); ++hi) {
    window += items[hi].second;
    while (items[hi].first - items[lo].first > 2 * half_width) window -= items[lo++].second;
    if (window > best) best = window, best_lo = lo, best_hi = hi;
  }
  std::vector<std::pair<float, std::uint32_t>> inside(items.begin() + static_cast<std::ptrdiff_t>(best_lo),
                                                      items.begin() + static_cast<std::ptrdiff_t>(best_hi) + 1);
  return weighted_median(inside);
}

}  // namespace

std::vector<PatchBackground> surface_backgrounds(const SurfacePatches& patches, const AnomalyConfig& config) {
  const std::vector<SurfacePatch>& all = patches.patches();
  std::vector<PatchBackground> result(all.size());
  const double radius = config.background_radius_m;
  const double cos_same = std::cos(config.same_surface_angle_deg * M_PI / 180.0);
  const int reach = static_cast<int>(std::ceil(radius / patches.cell_size_m()));
  std::vector<std::pair<float, std::uint32_t>> medians, scatters;
  for (std::size_t p = 0; p < all.size(); ++p) {
    const SurfacePatch& patch = all[p];
    medians.clear();
    scatters.clear();
    std::uint32_t support = 0;
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dz = -reach; dz <= reach; ++dz) {
          if (dx * dx + dy * dy + dz * dz > (reach + 1) * (reach + 1)) continue;
          for (std::uint32_t q : patches.patches_in_cell(patch.cell + geometry::VoxelKey{dx, dy, dz})) {
            const SurfacePatch& other = all[q];
            if (other.examined == 0) continue;
            if ((other.plane.centroid_m - patch.plane.centroid_m).norm() > radius) continue;
            if (std::abs(other.plane.normal.dot(patch.plane.normal)) < cos_same) continue;
            if (std::abs(patch.plane.signed_distance_m(other.plane.centroid_m)) > config.same_surface_offset_m ||
                std::abs(other.plane.signed_distance_m(patch.plane.centroid_m)) > config.same_surface_offset_m)
              continue;
            medians.emplace_back(other.median_c, other.examined);
            scatters.emplace_back(other.mad_c, other.examined);
            support += other.examined;
          }
        }
    if (medians.empty()) continue;
    result[p].scatter_c = 1.4826f * weighted_median(scatters);
    const float half_width = std::max<float>(static_cast<float>(config.background_window_c), 2 * result[p].scatter_c);
    result[p].background_c = dominant_value(medians, half_width);
    result[p].support = support;
    result[p].valid = true;
  }
  return result;
}

}  // namespace thermolio::anomaly
