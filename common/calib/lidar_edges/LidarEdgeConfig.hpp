#pragma once
// Tunables of the LiDAR side of the targetless extrinsic calibration (paper §3.3 a): voxelise the static
// scan, fit planes, intersect non-parallel ones, keep the depth-continuous part of each line, sample it.
// Defaults suit a Livox Avia / Mid-70 scan of ~15 s of a scene 2..15 m away (2 cm range noise).
#include "common/calib/lidar_edges/BeamCells.hpp"

namespace thermolio::calib {

struct LidarEdgeConfig {
  // First the range noise is averaged along the beams (BeamCells.hpp: Cartesian voxels would layer it).
  BeamCellConfig beam_cells;
  // Then voxelisation of those means (one centroid per voxel): the density made uniform for the normals
  // and the region growing (near surfaces have many beam cells per voxel).
  double voxel_size_m = 0.03;
  // Normals from the neighbours within this radius (several voxels: the range noise left in a centroid
  // would tilt a normal from only the adjacent ones).
  double normal_radius_m = 0.09;
  // Region growing (PCL): neighbours joined while their normals differ by less than this and a region
  // grows on only from points whose curvature is below the threshold.
  int region_neighbours = 20;
  double smoothness_threshold_deg = 4.0;
  double curvature_threshold = 0.03;
  // A region becomes a plane with at least this many voxels, after dropping voxels farther than
  // plane_inlier_distance_m from its least-squares plane, when the RMS distance of the rest is below
  // max_plane_rms_m.
  int min_plane_points = 80;
  double plane_inlier_distance_m = 0.03;
  double max_plane_rms_m = 0.012;
  // Only planes meeting at more than this angle (and less than 180 minus it) make an edge: the paper's
  // non-parallel pairs; shallower ones locate their line poorly.
  double min_plane_angle_deg = 30.0;
  // Depth continuity: a stretch of the line is kept where BOTH planes have scan points (beam-cell means)
  // on them (within support_inlier_distance_m) in a band beside the line: from
  // max(support_band_start_m, 1.5 * support_inlier_distance_m / sin(angle)) - so the other face's points
  // at the line never count - to support_band_m beyond that. Two faces that really meet have points right
  // up to the line; a foreground face in front of a background never reaches the background plane, so its
  // silhouette is dropped.
  double support_inlier_distance_m = 0.03;
  double support_band_start_m = 0.03;
  double support_band_m = 0.15;
  // Pairs whose fitted planes' inlier voxels come no closer than this to the line are not examined.
  double pair_search_distance_m = 0.5;
  // The line is scanned in bins of this length; support gaps up to max_gap_m are bridged, and kept
  // stretches must be at least min_edge_length_m long.
  double support_bin_m = 0.04;
  double max_gap_m = 0.12;
  double min_edge_length_m = 0.30;
  // Edge points every sample_spacing_m along each kept stretch.
  double sample_spacing_m = 0.02;

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

}  // namespace thermolio::calib
