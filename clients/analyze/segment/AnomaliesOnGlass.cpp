#include "clients/analyze/segment/AnomaliesOnGlass.hpp"

#include <utility>
#include <vector>

namespace thermolio::analyze::segment {

std::size_t set_aside_anomalies_on_glass(anomaly::DetectionResult& result, const Segmentation& segmentation) {
  std::vector<anomaly::Anomaly> kept;
  std::size_t moved = 0;
  for (anomaly::Anomaly& a : result.anomalies) {
    std::size_t on_glass = 0;
    for (std::uint32_t i : a.voxel_indices) {
      if (i >= segmentation.voxel_component.size()) continue;
      if (segmentation.class_of_voxel(i) == SurfaceClass::kWindow) ++on_glass;
    }
    if (!a.voxel_indices.empty() && 2 * on_glass > a.voxel_indices.size()) {
      result.set_aside.push_back({a.centroid_m, a.area_m2, a.delta_temperature_c, a.edge_width_m,
                                  "on glass (a window component): a reflection, not the pane's temperature"});
      ++moved;
    } else {
      kept.push_back(std::move(a));
    }
  }
  result.anomalies = std::move(kept);
  return moved;
}

}  // namespace thermolio::analyze::segment
