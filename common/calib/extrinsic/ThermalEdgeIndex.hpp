#pragma once
// A k-d tree over the thermal edge pixels (PCL KdTreeFLANN: exact single-tree search; PCL stays in the .cpp), for the k nearest
// edge pixels of a projected LiDAR edge point (paper §3.3, before Eq. 5).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "common/calib/extrinsic/ThermalEdges.hpp"

namespace thermolio::calib {

struct EdgeNeighbour {
  std::size_t index = 0;        // into ThermalEdges::pixels
  double distance_px = 0;
};

class ThermalEdgeIndex {
 public:
  // Copies the pixels; an empty edge set gives an index that finds nothing.
  explicit ThermalEdgeIndex(const ThermalEdges& edges);
  ~ThermalEdgeIndex();
  ThermalEdgeIndex(const ThermalEdgeIndex&) = delete;
  ThermalEdgeIndex& operator=(const ThermalEdgeIndex&) = delete;

  std::size_t size() const { return pixels_.size(); }
  const Eigen::Vector2d& pixel(std::size_t index) const { return pixels_[index]; }

  // Up to k nearest edge pixels of `query` within radius_px, nearest first.
  std::vector<EdgeNeighbour> nearest(const Eigen::Vector2d& query, int k, double radius_px) const;

 private:
  struct Impl;
  std::vector<Eigen::Vector2d> pixels_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace thermolio::calib
