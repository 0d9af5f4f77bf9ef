#include "common/calib/lidar_edges/LidarEdgeExtractor.hpp"

#include <cmath>

#include "common/calib/lidar_edges/BeamCells.hpp"
#include "common/calib/lidar_edges/PlaneFit.hpp"
#include "common/calib/lidar_edges/PlaneIntersection.hpp"

namespace thermolio::calib {

LidarEdges extract_lidar_edges(const std::vector<Eigen::Vector3f>& points_lidar_m, const LidarEdgeConfig& config) {
  config.validate();
  LidarEdges edges;
  edges.input_points = points_lidar_m.size();
  // Beam-cell means (range noise averaged along the beams), voxelised to an even density, then planes.
  const std::vector<Eigen::Vector3d> means = beam_cell_means(points_lidar_m, config.beam_cells);
  const std::vector<Eigen::Vector3f> means_f = [&] {
    std::vector<Eigen::Vector3f> out;
    out.reserve(means.size());
    for (const Eigen::Vector3d& m : means) out.push_back(m.cast<float>());
    return out;
  }();
  const std::vector<FittedPlane> planes = fit_planes(voxel_centroids(means_f, config.voxel_size_m), config);
  edges.plane_count = planes.size();
  edges.lines = intersect_planes(planes, means, config);
  for (std::size_t l = 0; l < edges.lines.size(); ++l) {
    const LidarEdgeLine& line = edges.lines[l];
    const Eigen::Vector3d along = line.end_m - line.start_m;
    const double length = along.norm();
    const Eigen::Vector3d direction = along / length;
    const auto n = std::size_t(std::floor(length / config.sample_spacing_m));
    // Centred on the stretch, so both ends keep the same margin.
    const double margin = 0.5 * (length - double(n) * config.sample_spacing_m);
    for (std::size_t k = 0; k <= n; ++k) {
      LidarEdgePoint p;
      p.point_m = line.start_m + (margin + double(k) * config.sample_spacing_m) * direction;
      p.direction = direction;
      p.line = std::uint32_t(l);
      edges.points.push_back(p);
    }
  }
  return edges;
}

std::string lidar_edges_verdict(const LidarEdges& edges, std::size_t min_lines) {
  const std::string of = " in the LiDAR scan of " + std::to_string(edges.input_points) + " points";
  if (edges.input_points == 0) return "no LiDAR points";
  if (edges.plane_count < 2) {
    return "no planes" + of + " (" + std::to_string(edges.plane_count) +
           " fitted): the scene needs flat faces meeting at edges (boxes, steps, walls)";
  }
  if (edges.lines.size() < min_lines) {
    return "too few depth-continuous edges" + of + ": " + std::to_string(edges.lines.size()) + " from " +
           std::to_string(edges.plane_count) + " planes (at least " + std::to_string(min_lines) +
           " needed, in several directions)";
  }
  return "";
}

}  // namespace thermolio::calib
