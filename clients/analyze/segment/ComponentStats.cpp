#include "clients/analyze/segment/ComponentStats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/util/Percentile.hpp"

namespace thermolio::analyze::segment {

std::vector<SegmentedComponent> component_statistics(std::span<const fusion::VoxelRecord> voxels,
                                                     const VoxelCells& cells,
                                                     std::vector<uint32_t>& voxel_component,
                                                     const std::vector<SurfaceClass>& classes) {
  constexpr uint32_t kNone = Segmentation::kNoComponent;
  // Renumber: components in order of their first appearance in `classes`, empty ones dropped.
  std::vector<std::size_t> count(classes.size(), 0);
  for (const uint32_t c : voxel_component)
    if (c != kNone) ++count[c];
  std::vector<uint32_t> renumber(classes.size(), kNone);
  std::vector<SegmentedComponent> out;
  for (std::size_t c = 0; c < classes.size(); ++c)
    if (count[c] > 0) {
      renumber[c] = static_cast<uint32_t>(out.size());
      SegmentedComponent s;
      s.id = renumber[c];
      s.surface_class = classes[c];
      s.min_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
      s.max_m = -s.min_m;
      out.push_back(s);
    }
  for (uint32_t& c : voxel_component)
    if (c != kNone) c = renumber[c];

  std::vector<std::vector<float>> temperatures(out.size());
  std::vector<double> sum(out.size(), 0.0);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const uint32_t c = voxel_component[i];
    if (c == kNone) continue;
    SegmentedComponent& s = out[c];
    const fusion::VoxelRecord& v = voxels[i];
    ++s.voxels;
    const Eigen::Vector3d p = v.position_m.cast<double>();
    s.min_m = s.min_m.cwiseMin(p);
    s.max_m = s.max_m.cwiseMax(p);
    const uint32_t cell = cells.cell_of_voxel(i);
    const double dominant = cell != VoxelCells::kNoCell && cells.has_normal(cell)
                                ? std::max(double(cells.normal(cell).cwiseAbs().maxCoeff()), 1.0 / std::sqrt(3.0))
                                : 1.0;
    s.area_m2 += double(v.voxel_size_m) * double(v.voxel_size_m) / dominant;
    temperatures[c].push_back(v.temperature_c);
    sum[c] += v.temperature_c;
  }
  for (std::size_t c = 0; c < out.size(); ++c) {
    std::vector<float>& t = temperatures[c];
    std::sort(t.begin(), t.end());
    TemperatureSummary& s = out[c].temperature;
    s.mean_c = sum[c] / double(t.size());
    s.min_c = t.front();
    s.max_c = t.back();
    s.p5_c = util::sorted_percentile(t, 5, util::PercentileMethod::kNearest);
    s.p95_c = util::sorted_percentile(t, 95, util::PercentileMethod::kNearest);
  }
  // Hot and cold spots: the cell means of each component's voxels in that cell.
  std::vector<double> hottest(out.size(), -std::numeric_limits<double>::infinity());
  std::vector<double> coldest(out.size(), std::numeric_limits<double>::infinity());
  struct Part {
    uint32_t component;
    double sum_c;
    Eigen::Vector3d sum_m;
    uint32_t count;
  };
  std::vector<Part> parts;
  for (uint32_t cell = 0; cell < cells.size(); ++cell) {
    parts.clear();
    for (const uint32_t i : cells.voxels_of(cell)) {
      const uint32_t c = voxel_component[i];
      if (c == kNone) continue;
      auto it = std::find_if(parts.begin(), parts.end(), [&](const Part& p) { return p.component == c; });
      if (it == parts.end()) it = parts.insert(parts.end(), Part{c, 0.0, Eigen::Vector3d::Zero(), 0});
      it->sum_c += voxels[i].temperature_c;
      it->sum_m += voxels[i].position_m.cast<double>();
      ++it->count;
    }
    for (const Part& p : parts) {
      const double mean = p.sum_c / p.count;
      if (mean > hottest[p.component]) {
        hottest[p.component] = mean;
        out[p.component].temperature.hottest_m = p.sum_m / p.count;
      }
      if (mean < coldest[p.component]) {
        coldest[p.component] = mean;
        out[p.component].temperature.coldest_m = p.sum_m / p.count;
      }
    }
  }
  return out;
}

}  // namespace thermolio::analyze::segment
