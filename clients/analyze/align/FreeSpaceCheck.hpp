#pragma once
// A test of an alignment that overlap cannot fool: where one session's LiDAR saw through, the other
// session must have no surface. A wrong pose that lays a wall onto a wall still puts the other session's
// columns, steps or corners in space this session's rays crossed (two flat walls agree anywhere; what stands
// in front of them does not).
//
// The viewer's rays run from its viewpoints (the body's position at each point's first observation,
// AlignCloud::viewpoints_m) to its points, from start_margin_m after the rig to end_margin_m short of the
// point, through a grid of cell_m cells holding the other session's points moved into the viewer's frame.
// A cell of the other session counts as observed by the viewer when min_rays_through rays cross it or the
// viewer has points in it or next to it (26 neighbours), and as seen through when rays cross it and the
// viewer has no point in or next to it. Rays grazing their end point's surface (incidence above
// max_incidence_deg) are left out: near their end they run along the surface, inside its cells.
// Single-threaded; no PCL.
#include <Eigen/Geometry>
#include <cstddef>

#include "clients/analyze/align/AlignCloud.hpp"
#include "common/config/Key.hpp"

namespace thermolio::analyze::align {

struct FreeSpaceConfig {
  double cell_m = config::key(&cell_m, "cell_m", 0.1, {0.02, 2.0}, "Cell of the free-space grid, m");
  double start_margin_m = config::key(&start_margin_m, "start_margin_m", 0.5, {0.0, 10.0},
                                      "A ray is free space from this far from the rig ...");
  double end_margin_m =
      config::key(&end_margin_m, "end_margin_m", 0.5, {0.0, 10.0}, "... up to this short of its point, m");
  double max_incidence_deg =
      config::key(&max_incidence_deg, "max_incidence_deg", 75.0, {0.0, 90.0},
                  "Rays more oblique than this to their point's surface are left out, deg");
  int max_rays = config::key(&max_rays, "max_rays", 40000, {100, 10000000},
                             "Rays cast per session at most (its points evenly thinned)");
  int min_rays_through = config::key(&min_rays_through, "min_rays_through", 3, {1, 1000},
                                     "A cell is seen through when at least this many rays cross it");
};

struct FreeSpaceConflicts {
  std::size_t rays = 0;                // cast by the viewer
  std::size_t cells = 0;               // of the other session
  std::size_t cells_observed = 0;      // of those, the viewer's rays crossed or its points are next to
  std::size_t cells_seen_through = 0;  // of those, crossed with no viewer point next to them
  // cells_seen_through / cells_observed (0 when nothing was observed).
  double conflict_fraction = 0;
};

// `viewer` needs viewpoints and normals; `other` is moved into the viewer's frame by viewer_from_other. A
// viewer without viewpoints casts no ray (rays = 0).
FreeSpaceConflicts free_space_conflicts(const AlignCloud& viewer, const AlignCloud& other,
                                        const Eigen::Isometry3d& viewer_from_other,
                                        const FreeSpaceConfig& config);

}  // namespace thermolio::analyze::align
