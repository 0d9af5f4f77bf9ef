#pragma once
// The tunables of the many-viewpoints merge (`thermolio-analyze merge`, issue 13 section 4), declared once
// with their defaults, units and ranges (config::key: the command's --set KEY=VALUE and its help read them).
#include <string>

#include "common/config/Key.hpp"

namespace thermolio::analyze::merge {

struct MergeConfig {
  // Surface patches: the cubes in which the sessions are compared. Coarser than the maps' 2 cm voxels so that
  // a registration error of a centimetre or two, or a surface 1-2 cm thick, still puts both sessions' voxels
  // of one patch of surface in one patch.
  double patch_size_m = config::key(&patch_size_m, "patch_size_m", 0.05, {0.005, 1.0},
                                    "Edge of the patches (cubes) coverage, areas and the best view are "
                                    "decided in, m");
  // A patch counts as seen by a session when that session holds voxels in it or in a patch this many patches
  // away (26-neighbourhood at 1): the tolerance of "the same surface" for view counts and added area.
  int view_tolerance_patches = config::key(&view_tolerance_patches, "view_tolerance_patches", 1, {0, 3},
                                           "Patches around a patch whose voxels count as seeing it");
  // A session's own anomaly is the same defect as a merged anomaly when its centroid lies within this of one
  // of the merged anomaly's voxels and its temperature difference has the same sign.
  double anomaly_match_distance_m =
      config::key(&anomaly_match_distance_m, "anomaly_match_distance_m", 0.3, {0.0, 10.0},
                  "A session's anomaly is a merged one's when its centroid is within this of the merged "
                  "anomaly's voxels (same sign), m");
  // A session observed a merged anomaly when it saw at least this share of the anomaly's voxels.
  double observed_min_fraction = config::key(
      &observed_min_fraction, "observed_min_fraction", 0.5, {0.0, 1.0},
      "Share of a merged anomaly's voxels a session must have seen to count as having observed it");
};

}  // namespace thermolio::analyze::merge
