#pragma once
// Fuses the voxel maps of several sessions (views) of one structure, already taken into the reference
// (first) session's frame, on the reference's voxel grid. Not an average: each patch of surface
// (SurfacePatches) keeps the voxels of the session that viewed it best, by the fusion's quality weight (the
// mean weight of its observations there: incidence, range, image border and motion blur, paper §3.4),
// so that a sharp, head-on view is not blurred by a grazing or distant one. A voxel of another session is
// kept too where the best view left a gap: when no kept voxel of another session lies next to it on the
// voxel grid (26-neighbourhood), it shows surface the best view did not (a hole, the other face of an
// edge). Two voxels of one session that fall into one cell of the reference grid (its voxels turned by the
// registration) keep the better one, not their mean.
//
// Each merged voxel carries session_index = the input session it comes from, its own statistics unchanged
// but for the position (in the reference frame) and voxel_size_m (the reference grid's level), and a
// `views` mask: the sessions that saw its patch (held voxels in it or within view_tolerance_patches).
//
// Single-threaded, no I/O.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "clients/analyze/merge/MergeConfig.hpp"
#include "clients/analyze/merge/SurfacePatches.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::merge {

// The most sessions one merge takes (a view mask is 32 bits).
inline constexpr std::size_t kMaxViews = 32;

struct FusedViews {
  std::vector<fusion::VoxelRecord> voxels;
  std::vector<uint32_t> views_mask;      // per voxel, bit s: session s saw its patch
  std::vector<std::size_t> voxels_kept;  // per session: its voxels in the merged map
  std::vector<std::size_t> patches_won;  // per session: patches where it was the best view
  std::size_t gap_voxels = 0;            // voxels kept from a session that was not the patch's best view
  std::size_t dropped_voxels = 0;        // voxels of a worse view next to a better one's
  std::size_t same_cell_voxels = 0;      // voxels of one session that fell into a cell it already held
};

// sessions[s]: session s's voxels in the reference frame; patches[s]: its SurfacePatches (of the same voxels,
// config.patch_size_m). voxel_size_m, stationary_voxel_size_m: the reference map's grid (its FusionConfig); a
// voxel whose voxel_size_m is below voxel_size_m goes on the stationary (fine) level. Throws
// std::invalid_argument for more than kMaxViews sessions, sizes that disagree or a grid that is not positive.
FusedViews fuse_views(std::span<const std::vector<fusion::VoxelRecord>> sessions,
                      std::span<const SurfacePatches> patches, double voxel_size_m,
                      double stationary_voxel_size_m, const MergeConfig& config);

// Bit s set for every session whose patches come within `tolerance` patches of `key`.
uint32_t views_of_patch(std::span<const SurfacePatches> patches, const geometry::VoxelKey& key,
                        int tolerance);

}  // namespace thermolio::analyze::merge
