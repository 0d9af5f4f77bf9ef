#include "clients/analyze/session/SessionAnomalies.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace thermolio::analyze {

float map_voxel_size_m(std::span<const fusion::VoxelRecord> records) {
  float size_m = 0;
  for (const fusion::VoxelRecord& r : records) size_m = std::max(size_m, r.voxel_size_m);
  return size_m;
}

SessionAnomalies detect_session_anomalies(std::span<const fusion::VoxelRecord> records,
                                          const anomaly::AnomalyConfig& config) {
  if (records.empty()) throw std::invalid_argument("the map holds no voxels");
  SessionAnomalies out;
  out.voxel_size_m = map_voxel_size_m(records);
  std::vector<anomaly::SurfaceVoxel> voxels;
  voxels.reserve(records.size());
  for (const fusion::VoxelRecord& r : records) voxels.push_back(anomaly::surface_voxel(r));
  out.result = anomaly::AnomalyDetector(config, out.voxel_size_m).detect(voxels);
  return out;
}

}  // namespace thermolio::analyze
