#include "clients/analyze/merge/ViewCoverage.hpp"

namespace thermolio::analyze::merge {

std::vector<ViewCoverage> view_coverage(std::span<const SurfacePatches> patches, int tolerance_patches) {
  std::vector<ViewCoverage> out(patches.size());
  for (std::size_t s = 0; s < patches.size(); ++s) {
    const auto seen_before = [&](const geometry::VoxelKey& key) {
      for (std::size_t e = 0; e < s; ++e)
        if (patches[e].near(key, tolerance_patches)) return true;
      return false;
    };
    ViewCoverage& c = out[s];
    c.patches = patches[s].size();
    c.area_m2 = patches[s].area_m2();
    const auto is_new = [&](const geometry::VoxelKey& key) { return !seen_before(key); };
    patches[s].for_each_key([&](const geometry::VoxelKey& key) { c.added_patches += is_new(key) ? 1 : 0; });
    c.added_area_m2 = patches[s].area_m2(is_new);
  }
  return out;
}

}  // namespace thermolio::analyze::merge
