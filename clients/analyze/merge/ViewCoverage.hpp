#pragma once
// What each view adds to the model: per session, the surface area it saw (SurfacePatches::area_m2 of its
// patches, in the reference frame) and the area of its patches that no session before it (in the merge's
// order) saw, within view_tolerance_patches: the coverage it adds.
#include <cstddef>
#include <span>
#include <vector>

#include "clients/analyze/merge/SurfacePatches.hpp"

namespace thermolio::analyze::merge {

struct ViewCoverage {
  double area_m2 = 0;
  double added_area_m2 = 0;
  std::size_t patches = 0, added_patches = 0;
};

std::vector<ViewCoverage> view_coverage(std::span<const SurfacePatches> patches, int tolerance_patches);

}  // namespace thermolio::analyze::merge
