#include "clients/analyze/merge/ViewFusion.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/geometry/VoxelGrid.hpp"

namespace thermolio::analyze::merge {

namespace {

// What a cell of the reference grid holds: one voxel of one session.
struct Kept {
  uint32_t session = 0;
  uint32_t index = 0;  // into that session's voxels
};

float quality_of(const fusion::VoxelRecord& v) {
  return v.observations > 0 ? v.weight_sum / static_cast<float>(v.observations) : 0.0f;
}

}  // namespace

uint32_t views_of_patch(std::span<const SurfacePatches> patches, const geometry::VoxelKey& key,
                        int tolerance) {
  uint32_t mask = 0;
  for (std::size_t s = 0; s < patches.size(); ++s)
    if (patches[s].near(key, tolerance)) mask |= uint32_t{1} << s;
  return mask;
}

FusedViews fuse_views(std::span<const std::vector<fusion::VoxelRecord>> sessions,
                      std::span<const SurfacePatches> patches, double voxel_size_m,
                      double stationary_voxel_size_m, const MergeConfig& config) {
  if (sessions.size() > kMaxViews)
    throw std::invalid_argument("merge takes at most " + std::to_string(kMaxViews) + " sessions, got " +
                                std::to_string(sessions.size()));
  if (sessions.size() != patches.size())
    throw std::invalid_argument("fuse_views: " + std::to_string(sessions.size()) + " sessions but " +
                                std::to_string(patches.size()) + " patch sets");
  if (!(voxel_size_m > 0 && stationary_voxel_size_m > 0))
    throw std::invalid_argument("fuse_views: the reference grid's voxel sizes must be positive");
  const std::size_t n = sessions.size();
  FusedViews out;
  out.voxels_kept.assign(n, 0);
  out.patches_won.assign(n, 0);

  // The best view of each patch: the session with the highest mean observation weight there (the first on a
  // tie, so the reference wins ties).
  geometry::VoxelGrid<uint32_t> best;
  for (std::size_t s = 0; s < n; ++s) {
    patches[s].for_each_key([&](const geometry::VoxelKey& key) {
      const auto [index, created] = best.insert(key);
      if (created || patches[s].quality(key) > patches[best[index]].quality(key))
        best[index] = static_cast<uint32_t>(s);
    });
  }
  best.for_each([&](geometry::VoxelGrid<uint32_t>::Index, const geometry::VoxelKey&, uint32_t s) {
    ++out.patches_won[s];
  });

  // Cells of the reference grid, the coarse level and the stationary one apart.
  geometry::VoxelGrid<Kept> cells[2];
  const double size_of_level[2] = {voxel_size_m, stationary_voxel_size_m};
  const auto level_of = [&](const fusion::VoxelRecord& v) {
    return v.voxel_size_m < voxel_size_m * (1 - 1e-4) ? 1 : 0;
  };
  const auto cell_key = [&](const fusion::VoxelRecord& v, int level) {
    return geometry::voxel_key_of_scaled(Eigen::Vector3d(v.position_m.cast<double>() / size_of_level[level]));
  };
  const auto usable = [&](const fusion::VoxelRecord& v) {
    return v.position_m.allFinite() &&
           geometry::has_voxel_key(Eigen::Vector3d(v.position_m.cast<double>() / stationary_voxel_size_m));
  };
  // Puts voxel i of session s into its cell; within one session the better voxel of a cell stays.
  const auto place = [&](uint32_t s, uint32_t i) {
    const fusion::VoxelRecord& v = sessions[s][i];
    const int level = level_of(v);
    const auto [index, created] = cells[level].insert(cell_key(v, level));
    Kept& k = cells[level][index];
    if (created) {
      k = {s, i};
      return;
    }
    if (k.session != s) {
      ++out.dropped_voxels;  // two best views' patches meet in this cell: the first placed stays
      return;
    }
    ++out.same_cell_voxels;
    if (quality_of(v) > quality_of(sessions[s][k.index])) k.index = i;
  };
  // Pass 1: every voxel of each patch's best view.
  for (std::size_t s = 0; s < n; ++s) {
    const std::vector<fusion::VoxelRecord>& voxels = sessions[s];
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      if (!usable(voxels[i])) continue;
      const auto b = best.find(patches[s].key_of(voxels[i].position_m));
      if (b != best.kNone && best[b] == s) place(static_cast<uint32_t>(s), static_cast<uint32_t>(i));
    }
  }
  // Pass 2: the other views' voxels where no other session's voxel is kept next to them.
  for (std::size_t s = 0; s < n; ++s) {
    const std::vector<fusion::VoxelRecord>& voxels = sessions[s];
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      const fusion::VoxelRecord& v = voxels[i];
      if (!usable(v)) continue;
      const auto b = best.find(patches[s].key_of(v.position_m));
      if (b != best.kNone && best[b] == s) continue;
      const int level = level_of(v);
      const geometry::VoxelKey key = cell_key(v, level);
      bool other_near = false;
      for (int dx = -1; dx <= 1 && !other_near; ++dx)
        for (int dy = -1; dy <= 1 && !other_near; ++dy)
          for (int dz = -1; dz <= 1 && !other_near; ++dz) {
            const auto c = cells[level].find(key + geometry::VoxelKey{dx, dy, dz});
            other_near = c != cells[level].kNone && cells[level][c].session != s;
          }
      if (other_near) {
        ++out.dropped_voxels;
        continue;
      }
      const std::size_t before = cells[level].size();
      place(static_cast<uint32_t>(s), static_cast<uint32_t>(i));
      if (cells[level].size() > before) ++out.gap_voxels;
    }
  }

  for (int level = 0; level < 2; ++level) {
    cells[level].for_each([&](geometry::VoxelGrid<Kept>::Index, const geometry::VoxelKey&, const Kept& k) {
      fusion::VoxelRecord r = sessions[k.session][k.index];
      r.session_index = k.session;
      r.voxel_size_m = static_cast<float>(size_of_level[level]);
      out.views_mask.push_back(
          views_of_patch(patches, patches[k.session].key_of(r.position_m), config.view_tolerance_patches));
      out.voxels.push_back(r);
      ++out.voxels_kept[k.session];
    });
  }
  return out;
}

}  // namespace thermolio::analyze::merge
