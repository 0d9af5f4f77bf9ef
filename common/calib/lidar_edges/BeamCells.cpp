#include "common/calib/lidar_edges/BeamCells.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>

namespace thermolio::calib {

void BeamCellConfig::validate(const std::string& where) const { config::validate_keys(*this, where); }

std::vector<Eigen::Vector3d> beam_cell_means(const std::vector<Eigen::Vector3f>& points_m, const BeamCellConfig& config) {
  config.validate();
  const double cell_rad = config.cell_size_deg * std::numbers::pi / 180.0;
  struct Entry {
    std::uint64_t cell;
    float range;
    std::uint32_t index;
  };
  std::vector<Entry> entries;
  entries.reserve(points_m.size());
  for (std::size_t i = 0; i < points_m.size(); ++i) {
    const Eigen::Vector3f& p = points_m[i];
    if (!p.allFinite()) continue;
    const double range = p.norm();
    if (range < 1e-6) continue;
    const double azimuth = std::atan2(double(p.y()), double(p.x()));        // -pi .. pi
    const double elevation = std::asin(std::clamp(double(p.z()) / range, -1.0, 1.0));  // -pi/2 .. pi/2
    const auto a = std::uint64_t(std::floor((azimuth + std::numbers::pi) / cell_rad));
    const auto e = std::uint64_t(std::floor((elevation + std::numbers::pi / 2) / cell_rad));
    entries.push_back({(a << 32) | e, float(range), std::uint32_t(i)});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.cell != y.cell ? x.cell < y.cell : x.range < y.range;
  });
  std::vector<Eigen::Vector3d> means;
  std::size_t i = 0;
  while (i < entries.size()) {
    // One range cluster of one cell: consecutive entries of the cell without a jump above the gap.
    std::size_t j = i + 1;
    while (j < entries.size() && entries[j].cell == entries[i].cell &&
           entries[j].range - entries[j - 1].range <= float(config.range_gap_m)) {
      ++j;
    }
    if (j - i >= std::size_t(config.min_points)) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t k = i; k < j; ++k) sum += points_m[entries[k].index].cast<double>();
      means.push_back(sum / double(j - i));
    }
    i = j;
  }
  return means;
}

}  // namespace thermolio::calib
