#pragma once
// Tunables of the LiDAR side of the targetless extrinsic calibration (paper §3.3 a): voxelise the static
// scan, fit planes, intersect non-parallel ones, keep the depth-continuous part of each line, sample it.
// Defaults suit a Livox Avia / Mid-70 scan of ~15 s of a scene 2..15 m away (2 cm range noise).
#include <string>

#include "common/calib/lidar_edges/BeamCells.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct LidarEdgeConfig {
  // First the range noise is averaged along the beams (BeamCells.hpp: Cartesian voxels would layer it).
  BeamCellConfig beam_cells = config::group(&beam_cells, "beam_cells");
  // Then voxelisation of those means (one centroid per voxel): the density made uniform for the normals
  // and the region growing (near surfaces have many beam cells per voxel).
  double voxel_size_m = config::key(&voxel_size_m, "voxel_size_m", 0.03, config::positive,
                                    "Voxel edge of the beam-cell means' voxelisation, metres");
  // Normals from the neighbours within this radius (several voxels: the range noise left in a centroid
  // would tilt a normal from only the adjacent ones).
  double normal_radius_m = config::key(&normal_radius_m, "normal_radius_m", 0.09, config::positive,
                                       "Normals from the neighbours within this radius, metres; at least "
                                       "voxel_size_m");
  // Region growing (PCL): neighbours joined while their normals differ by less than this and a region
  // grows on only from points whose curvature is below the threshold.
  int region_neighbours = config::key(&region_neighbours, "region_neighbours", 20, config::at_least(3),
                                      "Neighbours region growing looks at per point");
  double smoothness_threshold_deg =
      config::key(&smoothness_threshold_deg, "smoothness_threshold_deg", 4.0, config::positive,
                  "Region growing joins neighbours whose normals differ by less than this, degrees");
  double curvature_threshold =
      config::key(&curvature_threshold, "curvature_threshold", 0.03, config::positive,
                  "A region grows on only from points whose curvature is below this");
  // A region becomes a plane with at least this many voxels, after dropping voxels farther than
  // plane_inlier_distance_m from its least-squares plane, when the RMS distance of the rest is below
  // max_plane_rms_m.
  int min_plane_points = config::key(&min_plane_points, "min_plane_points", 80, config::at_least(3),
                                     "A region becomes a plane with at least this many voxels (inliers)");
  double plane_inlier_distance_m =
      config::key(&plane_inlier_distance_m, "plane_inlier_distance_m", 0.03, config::positive,
                  "Voxels farther than this from a region's least-squares plane are dropped, metres");
  double max_plane_rms_m = config::key(&max_plane_rms_m, "max_plane_rms_m", 0.012, config::positive,
                                       "A region is a plane when its inliers' RMS distance is below this, "
                                       "metres");
  // Only planes meeting at more than this angle (and less than 180 minus it) make an edge: the paper's
  // non-parallel pairs; shallower ones locate their line poorly.
  double min_plane_angle_deg =
      config::key(&min_plane_angle_deg, "min_plane_angle_deg", 30.0, config::interval(0, false, 90, false),
                  "Only planes meeting at more than this angle (and less than 180 minus it) make an edge, "
                  "degrees");
  // Depth continuity: a stretch of the line is kept where BOTH planes have scan points (beam-cell means)
  // on them (within support_inlier_distance_m) in a band beside the line: from
  // max(support_band_start_m, 1.5 * support_inlier_distance_m / sin(angle)) - so the other face's points
  // at the line never count - to support_band_m beyond that. Two faces that really meet have points right
  // up to the line; a foreground face in front of a background never reaches the background plane, so its
  // silhouette is dropped.
  double support_inlier_distance_m =
      config::key(&support_inlier_distance_m, "support_inlier_distance_m", 0.03, config::positive,
                  "Depth continuity: scan points within this of a plane support it beside the line, metres");
  double support_band_start_m =
      config::key(&support_band_start_m, "support_band_start_m", 0.03, config::positive,
                  "Depth continuity: the band beside the line starts at least this far from it, metres");
  double support_band_m = config::key(&support_band_m, "support_band_m", 0.15, config::positive,
                                      "Depth continuity: width of the band beside the line, metres");
  // Pairs whose fitted planes' inlier voxels come no closer than this to the line are not examined.
  double pair_search_distance_m = config::key(
      &pair_search_distance_m, "pair_search_distance_m", 0.5, config::positive,
      "Plane pairs whose inliers come no closer than this to their line are not examined, metres");
  // The line is scanned in bins of this length; support gaps up to max_gap_m are bridged, and kept
  // stretches must be at least min_edge_length_m long.
  double support_bin_m = config::key(&support_bin_m, "support_bin_m", 0.04, config::positive,
                                     "The line is scanned for support in bins of this length, metres");
  double max_gap_m = config::key(&max_gap_m, "max_gap_m", 0.12, config::non_negative,
                                 "Support gaps along the line up to this long are bridged, metres");
  double min_edge_length_m = config::key(&min_edge_length_m, "min_edge_length_m", 0.30, config::positive,
                                         "Kept stretches of a line are at least this long, metres");
  // Edge points every sample_spacing_m along each kept stretch.
  double sample_spacing_m = config::key(&sample_spacing_m, "sample_spacing_m", 0.02, config::positive,
                                        "Edge points are sampled this far apart along each kept stretch, "
                                        "metres");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "extrinsic.lidar_edges") const;
};

}  // namespace thermolio::calib
