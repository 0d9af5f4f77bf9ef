#pragma once
// The background temperature of a surface patch (SurfacePatches): the dominant temperature of its own
// surface around it — of the medians of the patches within AnomalyConfig::background_radius_m whose planes
// agree with its own in orientation and offset, weighted by their voxel counts, the most common value (the
// window of +-max(background_window_c, 2 scatter) holding the most weight, then the weighted median inside
// it); and the local scatter, the weighted median of their median absolute deviations (x 1.4826: a standard
// deviation for Gaussian noise). The dominant value ignores an anomaly, or a window's glass, as long as the
// surface's own temperature is the most common one around (a median would need it to be more than half), and
// the same-plane rule keeps the floor out of a wall's background and a step out of its riser's.
// AnomalyDetector gathers the patches around (it keeps them across examinations); this is the statistic.
#include <cstdint>
#include <utility>
#include <vector>

#include "common/anomaly/AnomalyConfig.hpp"

namespace thermolio::anomaly {

struct PatchBackground {
  float background_c = 0;
  float scatter_c = 0;         // robust standard deviation of a voxel about its patch's median
  std::uint32_t support = 0;   // voxels of the patches that made it
  bool valid = false;          // false: no examined voxel around

  friend bool operator==(const PatchBackground&, const PatchBackground&) = default;
};

// The same-surface patches around one: their (median, examined voxels) and (MAD, examined voxels) pairs, in
// any order (both are sorted here), and the sum of their examined voxels. Invalid when there are none.
PatchBackground background_of(std::vector<std::pair<float, std::uint32_t>>& medians,
                              std::vector<std::pair<float, std::uint32_t>>& scatters, std::uint32_t support,
                              const AnomalyConfig& config);

}  // namespace thermolio::anomaly
