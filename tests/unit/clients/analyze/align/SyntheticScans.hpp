#pragma once
// Synthetic sessions for the alignment's tests: scenes of axis-aligned boxes (the ground is a thin box)
// scanned by an ideal LiDAR ray caster from a row of viewpoints, the hits voxelised as the thermal map keeps
// them (mean position, first observation stamp) and expressed in the session's own LIO frame, with the
// trajectory the viewpoints make. Independent of the code under test: its own ray-box intersection (slab
// method), its own voxel map, and the truth is the pose each session was placed at.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "clients/analyze/trajectory/TumTrajectory.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::align::test {

inline constexpr int64_t kStartNs = 1'780'000'000'000'000'000;  // a UTC stamp of 2026

struct Box {
  Eigen::Vector3d min_m, max_m;
};

using Scene = std::vector<Box>;

// A yard in front of a facade: ground, the facade (x = 15), a side wall, a crate, a bench, a pillar, a
// step, a long box and a low wall; no symmetry fixes any pose but one.
inline Scene courtyard() {
  return {{{-5, -14, -0.2}, {20, 14, 0}}, {{15, -14, 0}, {15.4, 14, 6}}, {{4, 11.6, 0}, {15, 12, 4}},
          {{8, -5, 0}, {9, -4, 1}},       {{10, 1, 0}, {10.6, 3, 0.5}},  {{6, 4, 0}, {6.4, 4.4, 3}},
          {{13.8, -2, 0}, {15, 2, 0.3}},  {{11, -8, 0}, {13, -7, 1.5}},  {{3, -10, 0}, {3.3, -6, 1}}};
}

// Ground and one facade, both far longer than the scanner reaches: nothing fixes a pose along the wall.
inline Scene long_wall() { return {{{-5, -200, -0.2}, {20, 200, 0}}, {{15, -200, 0}, {15.4, 200, 6}}}; }

// Another site: a few blocks and a column on open ground, nothing like the courtyard.
inline Scene block_field() {
  return {{{-10, -14, -0.2}, {25, 14, 0}}, {{4, 3, 0}, {6, 5, 2}},     {{9, -6, 0}, {9.5, -5.5, 4}},
          {{12, 4, 0}, {16, 5, 1}},        {{0, -9, 0}, {3, -8, 2.5}}, {{15, -3, 0}, {16, 0, 0.8}}};
}

// The nearest hit of the ray o + t d (t > 0) on the scene; infinity for none.
inline double cast_ray(const Scene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& b : scene) {
    double t0 = 0, t1 = best;
    bool miss = false;
    for (int i = 0; i < 3 && !miss; ++i) {
      if (std::abs(d(i)) < 1e-12) {
        miss = o(i) < b.min_m(i) || o(i) > b.max_m(i);
        continue;
      }
      double near = (b.min_m(i) - o(i)) / d(i), far = (b.max_m(i) - o(i)) / d(i);
      if (near > far) std::swap(near, far);
      t0 = std::max(t0, near);
      t1 = std::min(t1, far);
      miss = t0 > t1;
    }
    if (!miss && t0 > 1e-6) best = t0;
  }
  return best;
}

struct SyntheticSession {
  std::vector<fusion::VoxelRecord> voxels;  // in the session's frame
  Trajectory trajectory;                    // the viewpoints, in the session's frame, one per second
};

struct ScanOptions {
  double angle_step_deg = 1.0;
  double max_range_m = 14.0;
  double range_noise_m = 0.005;
  double voxel_m = 0.04;
  uint32_t seed = 1;
};

// Scans `scene` from each viewpoint (world frame, 1.6 m up) over the full azimuth and -65..+35 deg of
// elevation; points and viewpoints end up in the session frame, world_from_session^-1.
inline SyntheticSession scan(const Scene& scene, const std::vector<Eigen::Vector2d>& viewpoints_xy,
                             const Eigen::Isometry3d& world_from_session, const ScanOptions& options = {}) {
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    int64_t first_ns = 0;
  };
  std::unordered_map<int64_t, Cell> cells;
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> noise(0.0, options.range_noise_m);
  const Eigen::Isometry3d session_from_world = world_from_session.inverse();
  SyntheticSession session;
  const double step = options.angle_step_deg * std::numbers::pi / 180.0;
  for (std::size_t v = 0; v < viewpoints_xy.size(); ++v) {
    const Eigen::Vector3d o(viewpoints_xy[v].x(), viewpoints_xy[v].y(), 1.6);
    const int64_t stamp_ns = kStartNs + static_cast<int64_t>(v) * 1'000'000'000;
    StampedPose pose;
    pose.stamp_ns = stamp_ns;
    pose.position_m = session_from_world * o;
    session.trajectory.push_back(pose);
    for (double elevation = -65 * std::numbers::pi / 180; elevation <= 35 * std::numbers::pi / 180;
         elevation += step) {
      for (double azimuth = -std::numbers::pi; azimuth < std::numbers::pi; azimuth += step) {
        const Eigen::Vector3d d(std::cos(elevation) * std::cos(azimuth),
                                std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
        const double t = cast_ray(scene, o, d);
        if (!(t < options.max_range_m)) continue;
        const Eigen::Vector3d p = session_from_world * (o + (t + noise(rng)) * d);
        const auto k = [&](int i) {
          return static_cast<int64_t>(std::floor(p(i) / options.voxel_m)) & 0x1FFFFF;
        };
        Cell& cell = cells[(k(0) << 42) | (k(1) << 21) | k(2)];
        if (cell.count == 0) cell.first_ns = stamp_ns;
        cell.sum += p;
        ++cell.count;
      }
    }
  }
  session.voxels.reserve(cells.size());
  for (const auto& [key, cell] : cells) {
    fusion::VoxelRecord r;
    r.position_m = (cell.sum / cell.count).cast<float>();
    r.observations = static_cast<uint32_t>(cell.count);
    r.first_ns = r.last_ns = cell.first_ns;
    r.voxel_size_m = static_cast<float>(options.voxel_m);
    session.voxels.push_back(r);
  }
  // unordered_map order is the library's: sort for a deterministic input.
  std::sort(session.voxels.begin(), session.voxels.end(),
            [](const fusion::VoxelRecord& x, const fusion::VoxelRecord& y) {
              return std::tie(x.position_m.x(), x.position_m.y(), x.position_m.z()) <
                     std::tie(y.position_m.x(), y.position_m.y(), y.position_m.z());
            });
  return session;
}

inline Eigen::Isometry3d yaw_pose(double yaw_deg, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// A row of viewpoints from (x, y0) to (x, y1), one per metre.
inline std::vector<Eigen::Vector2d> row(double x, double y0, double y1) {
  std::vector<Eigen::Vector2d> out;
  for (double y = y0; y <= y1 + 1e-9; y += 1.0) out.emplace_back(x, y);
  return out;
}

}  // namespace thermolio::analyze::align::test
