#include "common/calib/lidar_edges/PlaneIntersection.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace thermolio::calib {
namespace {

struct Line {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

// The intersection of n_a.p + o_a = 0 and n_b.p + o_b = 0: the point of it nearest the origin (the LiDAR).
Line intersection_line(const FittedPlane& a, const FittedPlane& b) {
  Line line;
  line.direction = a.normal.cross(b.normal).normalized();
  Eigen::Matrix3d m;
  m.row(0) = a.normal.transpose();
  m.row(1) = b.normal.transpose();
  m.row(2) = line.direction.transpose();
  line.point = m.colPivHouseholderQr().solve(Eigen::Vector3d(-a.offset_m, -b.offset_m, 0.0));
  return line;
}

// Range of t over the plane's inliers near the line; false when none is near.
bool support_range(const FittedPlane& plane, const Line& line, double max_d, double& lo, double& hi) {
  const double max_d2 = max_d * max_d;
  bool any = false;
  for (const Eigen::Vector3d& p : plane.inliers_m) {
    const Eigen::Vector3d r = p - line.point;
    const double t = r.dot(line.direction);
    if ((r - t * line.direction).squaredNorm() > max_d2) continue;
    lo = any ? std::min(lo, t) : t;
    hi = any ? std::max(hi, t) : t;
    any = true;
  }
  return any;
}

}  // namespace

std::vector<LidarEdgeLine> intersect_planes(const std::vector<FittedPlane>& planes,
                                            const std::vector<Eigen::Vector3d>& scan_m, const LidarEdgeConfig& config) {
  config.validate();
  const double max_cos = std::cos(config.min_plane_angle_deg * std::numbers::pi / 180.0);
  const auto max_gap_bins = std::size_t(std::floor(config.max_gap_m / config.support_bin_m + 1e-9));
  std::vector<LidarEdgeLine> out;
  for (std::size_t a = 0; a < planes.size(); ++a) {
    for (std::size_t b = a + 1; b < planes.size(); ++b) {
      const double c = planes[a].normal.dot(planes[b].normal);
      if (std::abs(c) >= max_cos) continue;  // (nearly) parallel: no well-defined line
      const Line line = intersection_line(planes[a], planes[b]);
      // Both planes' inliers must come near the line over an overlapping range (a cheap first cut).
      double lo_a = 0, hi_a = 0, lo_b = 0, hi_b = 0;
      if (!support_range(planes[a], line, config.pair_search_distance_m, lo_a, hi_a)) continue;
      if (!support_range(planes[b], line, config.pair_search_distance_m, lo_b, hi_b)) continue;
      const double lo = std::max(lo_a, lo_b) - config.pair_search_distance_m;
      const double hi = std::min(hi_a, hi_b) + config.pair_search_distance_m;
      if (hi - lo < config.min_edge_length_m) continue;
      // The band beside the line where each plane's own points are looked for: far enough out that the
      // other plane's points (which are within d sin(angle) of this plane at distance d) never count.
      const double sin_angle = std::sqrt(std::max(0.0, 1.0 - c * c));
      const double band_start =
          std::max(config.support_band_start_m, 1.5 * config.support_inlier_distance_m / sin_angle);
      const double band_end = band_start + config.support_band_m;
      const auto n_bins = std::size_t(std::ceil((hi - lo) / config.support_bin_m)) + 1;
      std::vector<bool> on_a(n_bins, false), on_b(n_bins, false);
      for (const Eigen::Vector3d& p : scan_m) {
        const Eigen::Vector3d r = p - line.point;
        const double t = r.dot(line.direction);
        if (t < lo || t > hi) continue;
        const double d = (r - t * line.direction).norm();
        if (d < band_start || d > band_end) continue;
        const auto bin = std::size_t((t - lo) / config.support_bin_m);
        if (bin >= n_bins) continue;
        if (std::abs(planes[a].signed_distance_m(p)) <= config.support_inlier_distance_m) on_a[bin] = true;
        if (std::abs(planes[b].signed_distance_m(p)) <= config.support_inlier_distance_m) on_b[bin] = true;
      }
      // Runs of bins where both planes reach the line, gaps up to max_gap_bins bridged.
      std::size_t i = 0;
      while (i < n_bins) {
        if (!(on_a[i] && on_b[i])) {
          ++i;
          continue;
        }
        const std::size_t first = i;
        std::size_t last = i, gap = 0;
        for (++i; i < n_bins; ++i) {
          if (on_a[i] && on_b[i]) {
            last = i;
            gap = 0;
          } else if (++gap > max_gap_bins) {
            break;
          }
        }
        const double t_start = lo + double(first) * config.support_bin_m;
        const double t_end = std::min(hi, lo + double(last + 1) * config.support_bin_m);
        if (t_end - t_start < config.min_edge_length_m) continue;
        LidarEdgeLine edge;
        edge.start_m = line.point + t_start * line.direction;
        edge.end_m = line.point + t_end * line.direction;
        edge.normal_a = planes[a].normal;
        edge.normal_b = planes[b].normal;
        edge.angle_between_planes_deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
        edge.plane_a = std::uint32_t(a);
        edge.plane_b = std::uint32_t(b);
        out.push_back(edge);
      }
    }
  }
  return out;
}

}  // namespace thermolio::calib
