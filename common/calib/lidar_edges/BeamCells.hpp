#pragma once
// Denoising a static LiDAR scan along the beams before anything looks at its geometry. A Livox range
// error (~2 cm, 1 sigma) lies along the beam, i.e. across a surface seen face-on: Cartesian voxels of a
// few centimetres then cut the noise cloud of one wall into 2-3 layers of centroids, and normals from
// such a slab are meaningless. Averaging the points that share a beam direction instead (an angular cell
// of the accumulated non-repetitive pattern) keeps every mean on the surface and divides the range noise
// by sqrt(points in the cell). Points of one cell whose ranges differ by more than a gap belong to
// different surfaces (a silhouette crosses the cell) and are averaged separately.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct BeamCellConfig {
  // 0.2 deg: 1 cm at 3 m, 2.4 cm at 7 m
  double cell_size_deg = config::key(&cell_size_deg, "cell_size_deg", 0.2, {config::positive, 10.0},
                                     "Azimuth and elevation bin of the beam cells, degrees");
  double range_gap_m =
      config::key(&range_gap_m, "range_gap_m", 0.10, config::positive,
                  "A larger jump between the sorted ranges of a cell starts another surface, "
                  "metres");
  int min_points = config::key(&min_points, "min_points", 3, config::at_least(1),
                               "A cell's range cluster with fewer points is dropped (stray returns)");
  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "extrinsic.lidar_edges.beam_cells") const;
};

// One mean point per (angular cell, range cluster), LiDAR frame. Non-finite points and the origin are
// ignored.
std::vector<Eigen::Vector3d> beam_cell_means(const std::vector<Eigen::Vector3f>& points_m, const BeamCellConfig& config);

}  // namespace thermolio::calib
