#include "clients/analyze/segment/WindowFinder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "common/util/Percentile.hpp"

namespace thermolio::analyze::segment {

namespace {

// A window's edge moves out by at most this many grid cells from its core.
constexpr int kMaxEdgeGrowthCells = 8;
// A strip joins the window when this share of its occupied cells is colder than the half-way temperature.
constexpr double kEdgeColdShare = 0.5;

struct PlaneCell {
  double sum_c = 0;
  uint32_t count = 0;
  double mean_c() const { return sum_c / count; }
};

int64_t pack(int32_t u, int32_t v) {
  return (static_cast<int64_t>(u) << 32) | static_cast<int64_t>(static_cast<uint32_t>(v));
}

// The upper median of an even count. Reorders `values`.
double median_of(std::vector<double>& values) {
  return util::percentile(values, 50, util::PercentileMethod::kNearest);
}

struct Rect {
  int32_t u0, u1, v0, v1;  // inclusive cell bounds
};

}  // namespace

std::vector<std::vector<uint32_t>> find_windows(std::span<const fusion::VoxelRecord> voxels,
                                                std::span<const uint32_t> candidates, const WallPlane& wall,
                                                const SegmenterConfig& config) {
  std::vector<std::vector<uint32_t>> windows;
  const Eigen::Vector3d u_axis = Eigen::Vector3d::UnitZ().cross(wall.normal).normalized();
  const double cell = config.cell_size_m;
  struct InPlane {
    uint32_t voxel;
    int32_t u, v;
  };
  std::vector<InPlane> near;
  std::vector<double> temperatures;
  std::unordered_map<int64_t, PlaneCell> grid;
  for (const uint32_t i : candidates) {
    const Eigen::Vector3d d = voxels[i].position_m.cast<double>() - wall.point_m;
    if (std::abs(wall.normal.dot(d)) > config.window_plane_distance_m) continue;
    const InPlane p{i, static_cast<int32_t>(std::floor(u_axis.dot(d) / cell)),
                    static_cast<int32_t>(std::floor(d.z() / cell))};
    near.push_back(p);
    temperatures.push_back(voxels[i].temperature_c);
    PlaneCell& c = grid[pack(p.u, p.v)];
    c.sum_c += voxels[i].temperature_c;
    ++c.count;
  }
  if (near.empty()) return windows;
  const double wall_c = median_of(temperatures);
  const auto cold = [&](int32_t u, int32_t v, double below_c) {
    const auto it = grid.find(pack(u, v));
    return it == grid.end() ? -1 : (it->second.mean_c() < below_c ? 1 : 0);  // -1: no cell there
  };
  // Cores: 8-connected cells colder than the wall by the contrast.
  std::unordered_map<int64_t, int> core_of;
  const double core_below_c = wall_c - config.window_min_contrast_c;
  std::vector<Rect> rects;
  for (const auto& [key, c] : grid) {
    if (c.mean_c() >= core_below_c || core_of.count(key)) continue;
    const int id = static_cast<int>(rects.size());
    Rect r{static_cast<int32_t>(key >> 32), static_cast<int32_t>(key >> 32), static_cast<int32_t>(key & 0xFFFFFFFF),
           static_cast<int32_t>(key & 0xFFFFFFFF)};
    std::vector<int64_t> stack{key};
    core_of[key] = id;
    std::size_t cells = 0;
    std::vector<double> core_temperatures;
    while (!stack.empty()) {
      const int64_t k = stack.back();
      stack.pop_back();
      ++cells;
      const int32_t u = static_cast<int32_t>(k >> 32), v = static_cast<int32_t>(k & 0xFFFFFFFF);
      core_temperatures.push_back(grid[k].mean_c());
      r = {std::min(r.u0, u), std::max(r.u1, u), std::min(r.v0, v), std::max(r.v1, v)};
      for (int32_t du = -1; du <= 1; ++du)
        for (int32_t dv = -1; dv <= 1; ++dv) {
          const int64_t n = pack(u + du, v + dv);
          if (core_of.count(n) || cold(u + du, v + dv, core_below_c) != 1) continue;
          core_of[n] = id;
          stack.push_back(n);
        }
    }
    rects.push_back(r);
    std::size_t occupied = 0;
    for (int32_t u = r.u0; u <= r.u1; ++u)
      for (int32_t v = r.v0; v <= r.v1; ++v) occupied += grid.count(pack(u, v));
    const double area_m2 = double(cells) * cell * cell;
    if (area_m2 < config.window_min_area_m2 || double(cells) < config.window_min_fill * double(occupied)) {
      rects.back().u0 = 1;  // refused: an empty rectangle
      rects.back().u1 = 0;
      continue;
    }
    // Grow each side while the next strip is mostly colder than half-way between core and wall.
    const double half_c = 0.5 * (median_of(core_temperatures) + wall_c);
    Rect& g = rects.back();
    const auto strip_is_cold = [&](int32_t a0, int32_t a1, bool along_u, int32_t at) {
      int cold_cells = 0, occupied_cells = 0;
      for (int32_t a = a0; a <= a1; ++a) {
        const int is_cold = along_u ? cold(a, at, half_c) : cold(at, a, half_c);
        if (is_cold < 0) continue;
        ++occupied_cells;
        cold_cells += is_cold;
      }
      return occupied_cells > 0 && cold_cells >= kEdgeColdShare * occupied_cells;
    };
    for (int step = 0; step < kMaxEdgeGrowthCells && strip_is_cold(g.v0, g.v1, false, g.u0 - 1); ++step) --g.u0;
    for (int step = 0; step < kMaxEdgeGrowthCells && strip_is_cold(g.v0, g.v1, false, g.u1 + 1); ++step) ++g.u1;
    for (int step = 0; step < kMaxEdgeGrowthCells && strip_is_cold(g.u0, g.u1, true, g.v0 - 1); ++step) --g.v0;
    for (int step = 0; step < kMaxEdgeGrowthCells && strip_is_cold(g.u0, g.u1, true, g.v1 + 1); ++step) ++g.v1;
  }
  std::vector<int> window_of_rect(rects.size(), -1);
  for (std::size_t r = 0; r < rects.size(); ++r)
    if (rects[r].u0 <= rects[r].u1) {
      window_of_rect[r] = static_cast<int>(windows.size());
      windows.emplace_back();
    }
  for (const InPlane& p : near) {
    for (std::size_t r = 0; r < rects.size(); ++r) {
      const Rect& g = rects[r];
      if (window_of_rect[r] < 0 || p.u < g.u0 || p.u > g.u1 || p.v < g.v0 || p.v > g.v1) continue;
      windows[static_cast<std::size_t>(window_of_rect[r])].push_back(p.voxel);
      break;
    }
  }
  return windows;
}

}  // namespace thermolio::analyze::segment
